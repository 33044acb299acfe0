// seat_body_pose: gate the pose struct, read the rotations, skin the body.
#include <cmath>
#include <cstring>
#include <memory>

#include "bindings/c/body_handle.h"
#include "bindings/c/guard.h"
#include "bindings/c/struct_gate.h"
#include "body/linear_blend_skinning.h"
#include "body/rotation_input.h"

using namespace seat;

extern "C" {

SEAT_API void seat_pose_init(seat_pose_t* pose) {
  if (pose == nullptr) return;
  std::memset(pose, 0, sizeof *pose);
  pose->struct_size = sizeof *pose;
  pose->space = SEAT_ROTATION_LOCAL;
}

SEAT_API seat_status_t seat_body_pose(seat_context_t* ctx, const seat_body_t* rest,
                                      const seat_pose_t* pose, seat_body_t** out) {
  if (out != nullptr) *out = nullptr;
  return capi::guarded(ctx, [&] {
    if (out == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "out is NULL");
    if (rest == nullptr) fail(SEAT_ERR_INVALID_ARGUMENT, "rest is NULL");
    const seat_pose_t p =
        capi::gate_struct(pose, offsetof(seat_pose_t, root_translation), "seat_pose_t");
    capi::check_flags_zero(p.flags, "seat_pose_t");
    capi::check_reserved_zero(p.reserved, "seat_pose_t");
    if (p.reserved0 != 0) fail(SEAT_ERR_INVALID_ARGUMENT, "seat_pose_t.reserved0 is not zero");
    if (p.space != SEAT_ROTATION_LOCAL && p.space != SEAT_ROTATION_WORLD) {
      fail(SEAT_ERR_INVALID_ARGUMENT, "space %d is not SEAT_ROTATION_LOCAL or SEAT_ROTATION_WORLD",
           p.space);
    }
    const PosedBody& body = rest->body;
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(p.root_translation[c])) {
        fail(SEAT_ERR_NOT_FINITE, "root_translation[%d] is not finite", c);
      }
    }
    if (!p.rotations.data) fail(SEAT_ERR_INVALID_ARGUMENT, "rotations is required (data is NULL)");
    const std::vector<Eigen::Matrix3d> rotations =
        read_rotations(make_view("rotations", p.rotations), body.joints.size(), body.frame);
    const Eigen::Vector3d translation = body.frame.displacement_in(
        Eigen::Vector3d(p.root_translation[0], p.root_translation[1], p.root_translation[2]));
    auto made = std::make_unique<seat_body_t>();
    made->body =
        pose_body(body, rotations,
                  p.space == SEAT_ROTATION_WORLD ? RotationSpace::kWorld : RotationSpace::kLocal,
                  translation);
    *out = made.release();
  });
}

}  // extern "C"
