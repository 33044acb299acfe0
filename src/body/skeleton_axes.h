// The body's own axes, measured from its skeleton in the internal frame
// (docs/frames.md, "Rotated or mirrored"): what validate_body compares with
// the axes the caller declared, to tell a body given in the wrong axes from
// a mirrored one.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "core/frame.h"

namespace seat {

struct SkeletonAxes {
  Eigen::Vector3d up = Eigen::Vector3d::Zero();       // pelvis to the trunk above it
  Eigen::Vector3d left = Eigen::Vector3d::Zero();     // right hip to left (and shoulders)
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();  // where the knees and toes point
};

SkeletonAxes measure_skeleton_axes(const std::vector<Joint>& joints);

// The SEAT_AXIS_* of the caller's frame nearest to an internal direction.
int32_t nearest_caller_axis(const Frame& frame, const Eigen::Vector3d& internal);

}  // namespace seat
