// The one place where a caller's body is checked (docs/validation.md): every
// array layout, every value, the skeleton, the skinning weights, the required
// roles, the scale, the handedness and the orientation. It either returns a
// complete PosedBody in the internal frame or throws seat::Error with a status
// and a message naming the field and index. It never repairs anything.
#pragma once

#include "body/posed_body.h"
#include "core/array_view.h"

namespace seat {

// The body description with the C struct gate already passed (the shim copies
// seat_body_desc_t into this). Arrays whose data is null are "not given".
struct BodyInput {
  ArrayView positions, normals, triangles;
  ArrayView skin_weights, skin_joints;
  ArrayView joint_parents, joint_roles, joint_heads, joint_tails;
  double units_per_metre = 0;  // 0 = metres
  int32_t up_axis = 0;
  int32_t forward_axis = 0;
  double mass_kg = 0;  // 0 = from the volume
};

// Limits of the counts, chosen far above any body mesh (the thesis's bodies
// have 11.8k vertices) but low enough that indices fit in 32 bits.
constexpr uint64_t kMaxVertices = 50000000;
constexpr uint64_t kMaxTriangles = 100000000;
constexpr uint64_t kMaxJoints = 65535;
constexpr int32_t kMaxInfluences = 64;

PosedBody validate_body(const BodyInput& input);

}  // namespace seat
