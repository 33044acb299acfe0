#include "body/skeleton_axes.h"

#include <cmath>

#include "seat.h"

namespace seat {
namespace {

bool is_trunk_above_pelvis(int32_t role) {
  return role == SEAT_ROLE_SPINE_LOWER || role == SEAT_ROLE_SPINE_MIDDLE ||
         role == SEAT_ROLE_SPINE_UPPER || role == SEAT_ROLE_NECK || role == SEAT_ROLE_HEAD;
}

// Mean head of the joints with `role`; false when there are none.
bool mean_head(const std::vector<Joint>& joints, int32_t role, Eigen::Vector3d& out) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const Joint& joint : joints) {
    if (joint.role != role) continue;
    sum += joint.head;
    ++n;
  }
  if (n > 0) out = sum / n;
  return n > 0;
}

// Pelvis head to the mean of the trunk joints above it.
Eigen::Vector3d measured_up(const std::vector<Joint>& joints) {
  Eigen::Vector3d pelvis = Eigen::Vector3d::Zero(), trunk = Eigen::Vector3d::Zero();
  int n = 0;
  if (!mean_head(joints, SEAT_ROLE_PELVIS, pelvis)) return Eigen::Vector3d::Zero();
  for (const Joint& joint : joints) {
    if (!is_trunk_above_pelvis(joint.role)) continue;
    trunk += joint.head + joint.tail;
    n += 2;
  }
  return n > 0 ? Eigen::Vector3d(trunk / n - pelvis) : Eigen::Vector3d::Zero();
}

// The proximal left/right pairs (hips always, shoulders when mapped): legs
// and arms may cross, hips and shoulders cannot.
Eigen::Vector3d measured_left(const std::vector<Joint>& joints) {
  static const int32_t pairs[][2] = {{SEAT_ROLE_THIGH_L, SEAT_ROLE_THIGH_R},
                                     {SEAT_ROLE_CLAVICLE_L, SEAT_ROLE_CLAVICLE_R},
                                     {SEAT_ROLE_UPPER_ARM_L, SEAT_ROLE_UPPER_ARM_R}};
  Eigen::Vector3d left = Eigen::Vector3d::Zero();
  for (const auto& pair : pairs) {
    Eigen::Vector3d l, r;
    if (mean_head(joints, pair[0], l) && mean_head(joints, pair[1], r)) left += l - r;
  }
  return left;
}

// Per leg: the knee ahead of the line from hip to ankle (a bent knee points
// forward) and the toes ahead of the ankle (the foot points forward).
Eigen::Vector3d measured_forward(const std::vector<Joint>& joints) {
  static const int32_t legs[][3] = {{SEAT_ROLE_THIGH_L, SEAT_ROLE_SHIN_L, SEAT_ROLE_FOOT_L},
                                    {SEAT_ROLE_THIGH_R, SEAT_ROLE_SHIN_R, SEAT_ROLE_FOOT_R}};
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  for (const auto& leg : legs) {
    Eigen::Vector3d hip, knee, ankle;
    if (!mean_head(joints, leg[0], hip) || !mean_head(joints, leg[1], knee) ||
        !mean_head(joints, leg[2], ankle))
      continue;
    forward += knee - 0.5 * (hip + ankle);
    for (const Joint& joint : joints) {
      if (joint.role == leg[2]) forward += joint.tail - joint.head;
    }
  }
  return forward;
}

}  // namespace

SkeletonAxes measure_skeleton_axes(const std::vector<Joint>& joints) {
  SkeletonAxes axes;
  axes.up = measured_up(joints);
  axes.left = measured_left(joints);
  axes.forward = measured_forward(joints);
  return axes;
}

int32_t nearest_caller_axis(const Frame& frame, const Eigen::Vector3d& internal) {
  const Eigen::Vector3d d = frame.direction_out(internal);
  int axis = 0;
  for (int a = 1; a < 3; ++a) {
    if (std::abs(d[a]) > std::abs(d[axis])) axis = a;
  }
  // SEAT_AXIS_POS_X, _NEG_X, _POS_Y, ... in pairs
  return SEAT_AXIS_POS_X + 2 * axis + (d[axis] < 0 ? 1 : 0);
}

}  // namespace seat
