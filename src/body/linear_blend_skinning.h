// Posing any body given in its rest pose by joint rotations (docs/manikin.md):
// forward kinematics of its skeleton and linear blend skinning of its
// vertices, v' = sum_j w_j (R_j (v - head_j) + head'_j) (Magnenat-Thalmann et
// al. 1988; the fixture bodies were made the same way, docs/fixture_format.md). The result is
// validated like any host body; its mass is the rest body's.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "body/posed_body.h"

namespace seat {

enum class RotationSpace { kLocal, kWorld };

// rotations: one per joint of `rest`, internal frame. kLocal: relative to the
// parent, composed from the root; kWorld: each bone's rest-to-pose rotation.
// root_translation (internal metres) moves every root joint.
PosedBody pose_body(const PosedBody& rest, const std::vector<Eigen::Matrix3d>& rotations,
                    RotationSpace space, const Eigen::Vector3d& root_translation);

}  // namespace seat
