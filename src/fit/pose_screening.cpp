// The poses the template cannot seat (thesis 3.4, 7.2.5, 8.2.1; docs/template.md).
#include "fit/pose_screening.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/numeric.h"
#include "fit/segment_vertices.h"

namespace seat {
namespace {

// The template's rows run from the feet forward of the seat to the back
// behind it; thighs turned further than this from forward are fitted in
// their own frame.
constexpr double kMaxThighYawDeg = 45.0;
// A shin that runs backwards by more than half its length puts the foot
// under the seat, where the feet and shin rows would cut the thighs: a
// kneeling seat.
constexpr double kMaxBackwardShin = 0.5;
// The seat row needs the pelvis and thighs to carry weight.
constexpr double kMinSeatShare = 0.2;
// Thighs this close to vertical stand rather than sit. The importance map
// cannot tell: a rigid body supported from below anywhere puts load on the
// buttocks of a standing person too.
constexpr double kMinThighLiftDeg = 35.0;

void check_standing(const PosedBody& body) {
  const Eigen::Vector3d d =
      bone_direction(body, SEAT_ROLE_THIGH_L) + bone_direction(body, SEAT_ROLE_THIGH_R);
  if (d.norm() < kZeroLength) return;
  const double from_vertical = degrees(std::acos(std::min(1.0, -d.normalized().z())));
  if (from_vertical < kMinThighLiftDeg) {
    fail(SEAT_ERR_UNSUPPORTED_POSE,
         "no seat contact: the thighs hang %.0f degrees from vertical, so the person stands "
         "(the seat row needs %.0f)",
         from_vertical, kMinThighLiftDeg);
  }
}

void check_seat_contact(const ImportanceMap& map) {
  const ImportanceSummary& s = map.summary;
  const double seat = s.vertical_load_per_role[SEAT_ROLE_PELVIS] +
                      s.vertical_load_per_role[SEAT_ROLE_THIGH_L] +
                      s.vertical_load_per_role[SEAT_ROLE_THIGH_R];
  const double share = s.body_weight > 0 ? seat / s.body_weight : 0.0;
  if (share < kMinSeatShare) {
    fail(SEAT_ERR_UNSUPPORTED_POSE,
         "no seat contact: the pelvis and thighs carry %.0f%% of the body weight (the seat "
         "row needs %.0f%%)",
         100 * share, 100 * kMinSeatShare);
  }
}

// The shins' steepest fall for a leg rest: 45 degrees below level.
constexpr double kMaxLegRestFallDeg = 45.0;

}  // namespace

double thigh_yaw(const PosedBody& body) {
  const Eigen::Vector3d d =
      bone_direction(body, SEAT_ROLE_THIGH_L) + bone_direction(body, SEAT_ROLE_THIGH_R);
  const double forward = -d.x(), lateral = d.y();
  if (std::hypot(forward, lateral) < 1e-6) return 0.0;  // thighs straight down: no yaw
  return std::atan2(lateral, forward);
}

bool sitting_sideways(const PosedBody& body) {
  return std::abs(thigh_yaw(body)) > radians(kMaxThighYawDeg);
}

bool feet_under_body(const PosedBody& body) {
  return bone_direction(body, SEAT_ROLE_SHIN_L).x() > kMaxBackwardShin &&
         bone_direction(body, SEAT_ROLE_SHIN_R).x() > kMaxBackwardShin;
}

bool legs_stretched_out(const PosedBody& body) {
  const double max_fall = std::sin(radians(kMaxLegRestFallDeg));
  for (int32_t shin : {SEAT_ROLE_SHIN_L, SEAT_ROLE_SHIN_R}) {
    const Eigen::Vector3d d = bone_direction(body, shin);
    if (!(d.x() < 0) || -d.z() > max_fall) return false;
  }
  return true;
}

void screen_pose(const PosedBody& body, const ImportanceMap& map) {
  check_standing(body);
  check_seat_contact(map);
}

}  // namespace seat
