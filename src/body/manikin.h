// The built-in parametric manikin (docs/manikin.md): from sex, stature, mass and a
// pose to a validated PosedBody. Calibrates the capsule radii so that each
// de Leva segment group carries its share of the mass and the standing body's
// volume x 1010 kg/m^3 equals the requested mass, then builds the skin
// directly in the requested pose.
#pragma once

#include "body/posed_body.h"
#include "core/array_view.h"

namespace seat {

struct ManikinInput {
  double female = 0;            // 0 = male .. 1 = female
  double stature_m = 0;         // 0 = SEAT_MANIKIN_STATURE_DEFAULT_M
  double mass_kg = 0;           // 0 = SEAT_MANIKIN_MASS_DEFAULT_KG
  int32_t pose = 0;             // SEAT_POSE_*
  int32_t target_vertices = 0;  // 0 = SEAT_MANIKIN_VERTICES_DEFAULT
  ArrayView joint_rotations;    // optional, SEAT_ROLE_COUNT x 4
  ArrayView bone_directions;    // optional, SEAT_ROLE_COUNT x 3
  double units_per_metre = 0;
  int32_t up_axis = 0, forward_axis = 0;
};

// Throws seat::Error (SEAT_ERR_OUT_OF_RANGE and the array errors) on bad input.
PosedBody make_manikin(const ManikinInput& input);

}  // namespace seat
