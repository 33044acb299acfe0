// The manikin's rest skeleton and tapered elliptical capsules from the anthropometric tables
// (docs/manikin.md).
#include "body/manikin_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/numeric.h"

namespace seat {
namespace {

using Eigen::Vector3d;

// Builds the rest skeleton: joint heights and lengths from the tables, arms
// hanging 12 degrees away from the body so they do not merge with the trunk.
struct SkeletonBuilder {
  const Anthropometry& a;
  std::vector<RestJoint> joints;

  int add(int32_t role, int parent, const Vector3d& head, const Vector3d& tail) {
    joints.push_back({role, parent, head, tail});
    return static_cast<int>(joints.size()) - 1;
  }

  void build() {
    const double h = a.stature;
    const double hip = a.hip_joint_height * h;
    const int pelvis = add(SEAT_ROLE_PELVIS, -1, {0, 0, hip}, {0, 0, hip + 0.06 * h});
    const int lower = add(SEAT_ROLE_SPINE_LOWER, pelvis, joints[pelvis].tail, {0, 0, 0.66 * h});
    const int middle = add(SEAT_ROLE_SPINE_MIDDLE, lower, joints[lower].tail, {0, 0, 0.74 * h});
    const int upper = add(SEAT_ROLE_SPINE_UPPER, middle, joints[middle].tail, {0, 0, 0.80 * h});
    const int neck =
        add(SEAT_ROLE_NECK, upper, joints[upper].tail, {0, 0, (a.chin_height - 0.01) * h});
    add(SEAT_ROLE_HEAD, neck, joints[neck].tail, {0, 0, h});
    for (int side = 0; side < 2; ++side) add_arm(side, upper);
    for (int side = 0; side < 2; ++side) add_leg(side, pelvis);
  }

  void add_arm(int side, int upper) {
    const double h = a.stature, sign = side ? 1.0 : -1.0;  // left is -Y
    const int32_t offset = side;                           // _r roles follow _l roles
    const Vector3d base(0, 0, 0.79 * h);
    const Vector3d shoulder(0, sign * a.shoulder_half_spacing * h, 0.80 * h);
    const int clavicle = add(SEAT_ROLE_CLAVICLE_L + offset, upper, base, shoulder);
    const double angle = radians(20.0);
    const Vector3d down(0, sign * std::sin(angle), -std::cos(angle));
    const Vector3d elbow = shoulder + down * a.upper_arm_length * h;
    const Vector3d wrist = elbow + down * a.forearm_length * h;
    const int arm = add(SEAT_ROLE_UPPER_ARM_L + offset, clavicle, shoulder, elbow);
    const int forearm = add(SEAT_ROLE_FOREARM_L + offset, arm, elbow, wrist);
    add(SEAT_ROLE_HAND_L + offset, forearm, wrist, wrist + down * a.hand_length * h);
  }

  void add_leg(int side, int pelvis) {
    const double h = a.stature, sign = side ? 1.0 : -1.0;
    const int32_t offset = side;
    const double y = sign * a.hip_joint_half_spacing * h;
    const double foot = a.foot_length * h;
    const Vector3d hip(0, y, a.hip_joint_height * h), knee(0, y, a.knee_height * h);
    const Vector3d ankle(0, y, a.ankle_height * h);
    const Vector3d ball(-0.50 * foot, y, 0.012 * h), tip(-0.75 * foot, y, 0.010 * h);
    const int thigh = add(SEAT_ROLE_THIGH_L + offset, pelvis, hip, knee);
    const int shin = add(SEAT_ROLE_SHIN_L + offset, thigh, knee, ankle);
    const int foot_joint = add(SEAT_ROLE_FOOT_L + offset, shin, ankle, ball);
    add(SEAT_ROLE_TOES_L + offset, foot_joint, ball, tip);
  }
};

// Adds the capsules. Radii are fractions of stature times the group scale;
// the head and feet are placed from their scaled radii so the top of the head
// stays at the stature and the soles on the floor.
struct CapsuleBuilder {
  const Anthropometry& a;
  const std::array<double, kGroupCount>& scale;
  ManikinModel& model;

  void add(int32_t role, MassGroup group, const Vector3d& p, const Vector3d& q,
           const Vector3d& depth_hint, double ad, double aw, double bd, double bw) {
    const double s = scale[group] * a.stature;
    Vector3d axis = q - p;
    Vector3d depth = depth_hint - depth_hint.dot(axis) / std::max(axis.squaredNorm(), 1e-30) * axis;
    model.capsules.push_back({joint_of_role(model, role), group, p, q, depth.normalized(), ad * s,
                              aw * s, bd * s, bw * s});
  }

  void build() {
    const double h = a.stature;
    const Vector3d x = Vector3d::UnitX();
    const double hip = a.hip_joint_height * h;
    // Trunk: pelvis block, buttocks, abdomen, chest, shoulders.
    add(SEAT_ROLE_PELVIS, kTrunk, {0.01 * h, 0, hip - 0.02 * h}, {0.005 * h, 0, hip + 0.06 * h}, x,
        a.hip_half_depth, a.hip_half_breadth, a.waist_half_depth, a.hip_half_breadth * 0.95);
    for (double sign : {-1.0, 1.0}) {
      const Vector3d c(0.030 * h, sign * 0.045 * h, hip - 0.035 * h);
      add(SEAT_ROLE_PELVIS, kTrunk, c, c + Vector3d(0, 0, 0.02 * h), x, a.buttock_radius,
          a.buttock_radius, a.buttock_radius, a.buttock_radius);
    }
    add(SEAT_ROLE_SPINE_LOWER, kTrunk, {-0.005 * h, 0, hip + 0.04 * h}, {-0.002 * h, 0, 0.68 * h},
        x, a.waist_half_depth, a.waist_half_breadth, a.chest_half_depth * 0.95,
        a.chest_half_breadth * 0.95);
    add(SEAT_ROLE_SPINE_MIDDLE, kTrunk, {0, 0, 0.68 * h}, {0.005 * h, 0, 0.75 * h}, x,
        a.chest_half_depth, a.chest_half_breadth, a.chest_half_depth * 0.92, a.chest_half_breadth);
    add(SEAT_ROLE_SPINE_UPPER, kTrunk, {0.005 * h, 0, 0.75 * h}, {0.01 * h, 0, 0.785 * h}, x,
        a.chest_half_depth * 0.9, a.chest_half_breadth, a.chest_half_depth * 0.75,
        a.chest_half_breadth * 0.85);
    for (int side = 0; side < 2; ++side) add_limbs(side);
    add_head();
  }

  void add_limbs(int side) {
    const Vector3d x = Vector3d::UnitX(), y = Vector3d::UnitY(), z = Vector3d::UnitZ();
    const auto& j = model.joints;
    auto joint = [&](int32_t role) -> const RestJoint& { return j[joint_of_role(model, role)]; };
    const RestJoint& clavicle = joint(SEAT_ROLE_CLAVICLE_L + side);
    const RestJoint& arm = joint(SEAT_ROLE_UPPER_ARM_L + side);
    const RestJoint& forearm = joint(SEAT_ROLE_FOREARM_L + side);
    const RestJoint& hand = joint(SEAT_ROLE_HAND_L + side);
    add(SEAT_ROLE_CLAVICLE_L + side, kTrunk, clavicle.head + Vector3d(0, 0, -0.005 * a.stature),
        clavicle.tail, x, 0.030, 0.030, 0.028, 0.026);
    add(SEAT_ROLE_UPPER_ARM_L + side, kUpperArm, arm.head, arm.tail, x, a.upper_arm_radius,
        a.upper_arm_radius, a.elbow_radius, a.elbow_radius);
    add(SEAT_ROLE_FOREARM_L + side, kForearm, forearm.head, forearm.tail, x, a.elbow_radius * 1.05,
        a.elbow_radius * 0.95, a.wrist_radius * 1.1, a.wrist_radius * 0.8);
    add(SEAT_ROLE_HAND_L + side, kHand, hand.head, hand.head + 0.7 * (hand.tail - hand.head), y,
        0.012, 0.025, 0.010, 0.026);

    const RestJoint& thigh = joint(SEAT_ROLE_THIGH_L + side);
    const RestJoint& shin = joint(SEAT_ROLE_SHIN_L + side);
    const RestJoint& foot = joint(SEAT_ROLE_FOOT_L + side);
    add(SEAT_ROLE_THIGH_L + side, kThigh,
        thigh.head + Vector3d(0.005 * a.stature, 0, 0.01 * a.stature), thigh.tail, x,
        a.thigh_radius, a.thigh_radius * 0.95, a.knee_radius, a.knee_radius);
    const Vector3d calf =
        shin.head + 0.3 * (shin.tail - shin.head) + Vector3d(0.006 * a.stature, 0, 0);
    add(SEAT_ROLE_SHIN_L + side, kShank, shin.head, calf, x, a.knee_radius, a.knee_radius,
        a.calf_radius, a.calf_radius * 0.95);
    add(SEAT_ROLE_SHIN_L + side, kShank, calf, shin.tail, x, a.calf_radius, a.calf_radius * 0.95,
        a.ankle_radius, a.ankle_radius);
    // Foot and toes rest on the floor: each axis end sits one height radius up.
    const double s = scale[kFoot] * a.stature, f = a.foot_length * a.stature;
    const double heel_r = 0.020 * s, ball_r = 0.014 * s, toe_r = 0.010 * s;
    const double yy = foot.head.y();
    add(SEAT_ROLE_FOOT_L + side, kFoot, {0.25 * f - heel_r, yy, heel_r}, {-0.50 * f, yy, ball_r}, z,
        0.020, 0.020, 0.014, 0.028);
    add(SEAT_ROLE_TOES_L + side, kFoot, {-0.50 * f, yy, ball_r}, {-0.75 * f + toe_r, yy, toe_r}, z,
        0.014, 0.027, 0.010, 0.022);
  }

  void add_head() {
    const double h = a.stature, s = scale[kHeadNeck] * h;
    const Vector3d x = Vector3d::UnitX();
    const RestJoint& neck = model.joints[joint_of_role(model, SEAT_ROLE_NECK)];
    add(SEAT_ROLE_NECK, kHeadNeck, neck.head + Vector3d(0, 0, -0.01 * h),
        neck.tail + Vector3d(0, 0, 0.01 * h), x, a.neck_radius, a.neck_radius, a.neck_radius * 0.95,
        a.neck_radius * 0.95);
    // A vertical capsule whose caps (semi-axis = half breadth) end at the
    // chin and at the stature.
    const double half_height = a.head_half_height * s, cap = a.head_half_breadth * s;
    const double centre = h - half_height;
    add(SEAT_ROLE_HEAD, kHeadNeck, {0.005 * h, 0, centre - (half_height - cap)},
        {0.005 * h, 0, centre + (half_height - cap)}, x, a.head_half_length, a.head_half_breadth,
        a.head_half_length, a.head_half_breadth);
  }
};

// Joints sorted by role. A parent's role always has a lower number than its
// child's, so parents still come first.
std::vector<RestJoint> in_role_order(const std::vector<RestJoint>& built) {
  std::vector<int> order(built.size());
  for (size_t j = 0; j < built.size(); ++j) order[j] = static_cast<int>(j);
  std::sort(order.begin(), order.end(),
            [&](int x, int y) { return built[x].role < built[y].role; });
  std::vector<int> position(built.size());
  for (size_t k = 0; k < order.size(); ++k) position[order[k]] = static_cast<int>(k);
  std::vector<RestJoint> sorted;
  for (int j : order) {
    RestJoint joint = built[j];
    joint.parent = joint.parent < 0 ? -1 : position[joint.parent];
    sorted.push_back(joint);
  }
  return sorted;
}

}  // namespace

int joint_of_role(const ManikinModel& model, int32_t role) {
  for (size_t j = 0; j < model.joints.size(); ++j) {
    if (model.joints[j].role == role) return static_cast<int>(j);
  }
  return -1;
}

SkeletonRest rest_skeleton(const ManikinModel& model) {
  SkeletonRest rest;
  for (const RestJoint& j : model.joints) {
    rest.parent.push_back(j.parent);
    rest.head.push_back(j.head);
    rest.tail.push_back(j.tail);
  }
  return rest;
}

double capsule_volume(const Capsule& c) {
  // Integral of pi * depth(t) * width(t) over the axis (both linear in t),
  // plus two half-ellipsoid caps.
  const double length = (c.b - c.a).norm();
  const double ad = c.a_depth, aw = c.a_width, bd = c.b_depth, bw = c.b_width;
  const double frustum =
      kPi * length *
      (ad * aw + 0.5 * (ad * (bw - aw) + aw * (bd - ad)) + (bd - ad) * (bw - aw) / 3.0);
  const double caps = 2.0 / 3.0 * kPi * (ad * aw * std::min(ad, aw) + bd * bw * std::min(bd, bw));
  return frustum + caps;
}

ManikinModel build_manikin_model(const Anthropometry& anthropometry,
                                 const std::array<double, kGroupCount>& group_scale) {
  ManikinModel model;
  model.anthropometry = anthropometry;
  SkeletonBuilder skeleton{anthropometry, {}};
  skeleton.build();
  model.joints = in_role_order(skeleton.joints);
  CapsuleBuilder capsules{anthropometry, group_scale, model};
  capsules.build();
  model.blend_radius = 0.018 * anthropometry.stature;
  return model;
}

}  // namespace seat
