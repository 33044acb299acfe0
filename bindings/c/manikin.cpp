// seat_manikin_*: gate the params struct and hand it to the manikin builder.
#include <cstring>
#include <memory>

#include "bindings/c/body_handle.h"
#include "bindings/c/guard.h"
#include "bindings/c/struct_gate.h"
#include "body/manikin.h"
#include "body/pose_library.h"

using namespace seat;

extern "C" {

SEAT_API const char* seat_pose_name(int32_t pose) {
  const NamedPose* p = find_pose(pose);
  return p ? p->name : nullptr;
}

SEAT_API void seat_manikin_params_init(seat_manikin_params_t* params) {
  if (params == nullptr) return;
  std::memset(params, 0, sizeof *params);
  params->struct_size = sizeof *params;
  params->stature_m = SEAT_MANIKIN_STATURE_DEFAULT_M;
  params->mass_kg = SEAT_MANIKIN_MASS_DEFAULT_KG;
  params->pose = SEAT_POSE_UPRIGHT;
  params->target_vertices = SEAT_MANIKIN_VERTICES_DEFAULT;
  params->units_per_metre = 1.0;
  params->up_axis = SEAT_AXIS_POS_Z;
  params->forward_axis = SEAT_AXIS_NEG_X;
}

SEAT_API seat_status_t seat_manikin_create(seat_context_t* ctx, const seat_manikin_params_t* params,
                                           seat_body_t** out) {
  if (out != nullptr) *out = nullptr;
  return capi::guarded(ctx, [&] {
    if (out == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "out is NULL");
    seat_manikin_params_t p;
    seat_manikin_params_init(&p);
    if (params != nullptr) {
      p = capi::gate_struct(params, sizeof(uint32_t), "seat_manikin_params_t");
      capi::check_flags_zero(p.flags, "seat_manikin_params_t");
      capi::check_reserved_zero(p.reserved, "seat_manikin_params_t");
    }
    ManikinInput in;
    in.female = p.female;
    in.stature_m = p.stature_m;
    in.mass_kg = p.mass_kg;
    in.pose = p.pose;
    in.target_vertices = p.target_vertices;
    in.joint_rotations = make_view("joint_rotations", p.joint_rotations);
    in.bone_directions = make_view("bone_directions", p.bone_directions);
    in.units_per_metre = p.units_per_metre;
    in.up_axis = p.up_axis;
    in.forward_axis = p.forward_axis;
    auto made = std::make_unique<seat_body_t>();
    made->body = make_manikin(in);
    *out = made.release();
  });
}

}  // extern "C"
