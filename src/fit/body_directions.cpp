// The rows' directions from the skeleton (thesis 4.3.1-4.3.2, Algorithm 6.1).
#include "fit/body_directions.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <initializer_list>
#include <limits>

#include "core/numeric.h"
#include "fit/segment_vertices.h"
#include "seat.h"

namespace seat {
namespace {

Eigen::Vector3d first_nonzero(std::initializer_list<Eigen::Vector3d> candidates) {
  for (const Eigen::Vector3d& d : candidates) {
    if (d.norm() > kZeroLength) return d.normalized();
  }
  return Eigen::Vector3d::UnitZ();
}

constexpr uint32_t bit(int32_t role) { return 1u << role; }

}  // namespace

uint32_t row_roles(int row, int side) {
  auto pick = [side](int32_t left, int32_t right) {
    return side < 0 ? bit(left) : side > 0 ? bit(right) : bit(left) | bit(right);
  };
  switch (row) {
    case SEAT_ROW_FEET:
      return pick(SEAT_ROLE_FOOT_L, SEAT_ROLE_FOOT_R) | pick(SEAT_ROLE_TOES_L, SEAT_ROLE_TOES_R);
    case SEAT_ROW_SHINS:
      return pick(SEAT_ROLE_SHIN_L, SEAT_ROLE_SHIN_R);
    case SEAT_ROW_THIGHS:
      return pick(SEAT_ROLE_THIGH_L, SEAT_ROLE_THIGH_R);
    case SEAT_ROW_SEAT:
      return bit(SEAT_ROLE_PELVIS);
    case SEAT_ROW_LOWER_BACK:
      return bit(SEAT_ROLE_SPINE_LOWER);
    case SEAT_ROW_MIDDLE_BACK:
      return bit(SEAT_ROLE_SPINE_MIDDLE);
    case SEAT_ROW_UPPER_BACK:
      return bit(SEAT_ROLE_SPINE_UPPER) | bit(SEAT_ROLE_CLAVICLE_L) | bit(SEAT_ROLE_CLAVICLE_R);
    default:
      return 0;
  }
}

Eigen::Vector3d row_direction(const PosedBody& b, int row, int side) {
  auto leg = [&](int32_t left, int32_t right) -> Eigen::Vector3d {
    const Eigen::Vector3d l = -bone_direction(b, left), r = -bone_direction(b, right);
    if (side < 0) return l;
    if (side > 0) return r;
    return l + r;
  };
  switch (row) {
    case SEAT_ROW_FEET:
      return first_nonzero({leg(SEAT_ROLE_FOOT_L, SEAT_ROLE_FOOT_R), Eigen::Vector3d::UnitX()});
    case SEAT_ROW_SHINS:
      return first_nonzero({leg(SEAT_ROLE_SHIN_L, SEAT_ROLE_SHIN_R), Eigen::Vector3d::UnitZ()});
    case SEAT_ROW_THIGHS:
      return first_nonzero({leg(SEAT_ROLE_THIGH_L, SEAT_ROLE_THIGH_R), Eigen::Vector3d::UnitX()});
    case SEAT_ROW_SEAT:
      return first_nonzero(
          {-bone_direction(b, SEAT_ROLE_THIGH_L) - bone_direction(b, SEAT_ROLE_THIGH_R),
           Eigen::Vector3d::UnitX()});
    case SEAT_ROW_LOWER_BACK:
      return first_nonzero({bone_direction(b, SEAT_ROLE_SPINE_LOWER),
                            bone_direction(b, SEAT_ROLE_SPINE_MIDDLE),
                            bone_direction(b, SEAT_ROLE_SPINE_UPPER)});
    case SEAT_ROW_MIDDLE_BACK:
      return first_nonzero({bone_direction(b, SEAT_ROLE_SPINE_MIDDLE),
                            bone_direction(b, SEAT_ROLE_SPINE_LOWER),
                            bone_direction(b, SEAT_ROLE_SPINE_UPPER)});
    default:
      return first_nonzero({bone_direction(b, SEAT_ROLE_SPINE_UPPER),
                            bone_direction(b, SEAT_ROLE_SPINE_MIDDLE),
                            bone_direction(b, SEAT_ROLE_SPINE_LOWER)});
  }
}

Eigen::Vector3d lateral_axis(const PosedBody& b, int row) {
  const Eigen::Vector3d hips = joint_head(b, SEAT_ROLE_THIGH_R) - joint_head(b, SEAT_ROLE_THIGH_L);
  const Eigen::Vector3d shoulders =
      joint_head(b, SEAT_ROLE_UPPER_ARM_R) - joint_head(b, SEAT_ROLE_UPPER_ARM_L);
  if (row >= SEAT_ROW_MIDDLE_BACK)
    return first_nonzero({shoulders, hips, Eigen::Vector3d::UnitY()});
  return first_nonzero({hips, shoulders, Eigen::Vector3d::UnitY()});
}

Eigen::Vector3d support_normal(const PosedBody& b, int row, int side) {
  const Eigen::Vector3d n = row_direction(b, row, side).cross(lateral_axis(b, row));
  return n.norm() > 1e-6 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
}

RowFrame make_frame(const Plane& plane, const Eigen::Vector3d& direction,
                    const std::vector<Eigen::Vector3d>& points) {
  RowFrame f;
  f.normal = plane.normal;
  Eigen::Vector3d up = direction - f.normal * direction.dot(f.normal);
  if (up.norm() < 0.2) {
    // The part runs across its plane (a foot seen from below): take the
    // direction orthogonal to the body's lateral axis instead.
    up = f.normal.cross(Eigen::Vector3d::UnitY());
    if (up.norm() < 1e-6) up = Eigen::Vector3d::UnitX();
  }
  f.up = up.normalized();
  f.side = f.normal.cross(f.up).normalized();
  double ulo = std::numeric_limits<double>::infinity(), uhi = -ulo, slo = ulo, shi = -ulo;
  for (const Eigen::Vector3d& x : points) {
    const Eigen::Vector3d d = x - plane.centre;
    ulo = std::min(ulo, d.dot(f.up));
    uhi = std::max(uhi, d.dot(f.up));
    slo = std::min(slo, d.dot(f.side));
    shi = std::max(shi, d.dot(f.side));
  }
  if (points.empty()) ulo = uhi = slo = shi = 0;
  f.width = shi - slo;
  f.centre = plane.centre + f.side * (0.5 * (slo + shi));
  f.lo = ulo;
  f.hi = uhi;
  return f;
}

}  // namespace seat
