// The named sitting poses: the thesis's pose classes (3.4, 4.3.3, 8.2.1), docs/poses.md.
#include "body/pose_library.h"

#include <cmath>

#include "core/numeric.h"
#include "seat.h"

namespace seat {
namespace {

using Eigen::Vector3d;

double rad(double deg) { return radians(deg); }

// A limb direction: `pitch` degrees forward from straight down (90 =
// horizontal towards -X, 180 = straight up) and `out` degrees away from the
// body's midline (negative = across it). side 0 = left (-Y), 1 = right.
Vector3d limb(double pitch, double out, int side) {
  const double sign = side ? 1.0 : -1.0;
  return Vector3d(-std::sin(rad(pitch)) * std::cos(rad(out)), sign * std::sin(rad(out)),
                  -std::cos(rad(pitch)) * std::cos(rad(out)));
}

// A foot resting flat (its sole parallel to the floor), pointing forward.
Vector3d flat_foot(int side) { return limb(84, 6, side); }

struct LegSpec {
  double thigh_pitch, thigh_out, shin_pitch, shin_out;
  Vector3d foot;  // zero: keep the rest angle to the shin
};
struct ArmSpec {
  double upper_pitch, upper_out, fore_pitch, fore_out;
};

struct PoseSpec {
  double pelvis_pitch = 0;            // degrees, + = reclined (trunk leans towards +X)
  double spine_pitch[3] = {0, 0, 0};  // lower, middle, upper; - = flexed forward
  double neck_pitch = 0, head_pitch = 0;
  LegSpec leg[2];
  ArmSpec arm[2];
  Vector3d thigh_dir[2] = {Vector3d::Zero(), Vector3d::Zero()};  // overrides pitch/out
  Vector3d shin_dir[2] = {Vector3d::Zero(), Vector3d::Zero()};
};

LegSpec seated_leg(double thigh = 90, double shin = 5) {
  return {thigh, 4, shin, 2, Vector3d::Zero()};
}
ArmSpec resting_arm(double upper = 8, double fore = 35) { return {upper, 10, fore, 8}; }

PoseSpec symmetric(double pelvis, LegSpec leg, ArmSpec arm) {
  PoseSpec p;
  p.pelvis_pitch = pelvis;
  p.leg[0] = p.leg[1] = leg;
  p.arm[0] = p.arm[1] = arm;
  return p;
}

PoseSpec spec_for(int32_t id) {
  switch (id) {
    // Reclined: the upper arms lie along the trunk and the hands on the
    // thighs, so no arm hangs through where a backrest will be.
    case SEAT_POSE_RECLINED_100:
      return symmetric(10, seated_leg(88, 12), resting_arm(18, 60));
    case SEAT_POSE_RECLINED_110:
      return symmetric(20, seated_leg(84, 18), resting_arm(28, 65));
    case SEAT_POSE_RECLINED_120: {
      PoseSpec p = symmetric(30, seated_leg(80, 25), resting_arm(38, 70));
      p.neck_pitch = -8;
      p.head_pitch = -8;
      return p;
    }
    case SEAT_POSE_LEGS_ON_FOOTREST: {
      PoseSpec p = symmetric(15, {82, 4, 68, 2, Vector3d::Zero()}, resting_arm(25, 62));
      p.leg[0].foot = limb(150, 4, 0);
      p.leg[1].foot = limb(150, 4, 1);
      return p;
    }
    case SEAT_POSE_ASYMMETRIC_LEGS: {
      PoseSpec p = symmetric(0, seated_leg(), resting_arm());
      p.leg[0] = {92, 6, -28, 0, Vector3d::Zero()};
      p.leg[1] = {86, 10, 30, 6, Vector3d::Zero()};
      return p;
    }
    case SEAT_POSE_ONE_LEG_STRETCHED: {
      PoseSpec p = symmetric(5, seated_leg(), resting_arm());
      p.leg[1] = {70, 8, 62, 8, limb(150, 8, 1)};
      return p;
    }
    case SEAT_POSE_HANDS_ON_LAP: {
      PoseSpec p = symmetric(2, seated_leg(), {22, 6, 82, -18});
      return p;
    }
    case SEAT_POSE_FOREARMS_ON_ARMRESTS:
      return symmetric(3, seated_leg(), {12, 22, 90, 4});
    case SEAT_POSE_SLOUCHED: {
      PoseSpec p = symmetric(30, seated_leg(75, 42), {18, 8, 75, -10});
      p.spine_pitch[0] = p.spine_pitch[1] = -9;
      p.spine_pitch[2] = -6;
      p.neck_pitch = -10;
      p.head_pitch = -5;
      p.leg[0].foot = limb(120, 4, 0);
      p.leg[1].foot = limb(120, 4, 1);
      return p;
    }
    case SEAT_POSE_CROSSED_LEGS: {
      PoseSpec p = symmetric(3, seated_leg(90, 8), {20, 8, 75, -12});
      p.thigh_dir[1] = Vector3d(-0.94, -0.27, 0.20).normalized();  // right knee over the left
      p.shin_dir[1] = Vector3d(-0.18, -0.14, -0.97).normalized();
      p.leg[1].foot = limb(115, -10, 1);
      return p;
    }
    case SEAT_POSE_ANKLE_ON_KNEE: {
      PoseSpec p = symmetric(3, seated_leg(90, 8), resting_arm(20, 70));
      p.thigh_dir[1] = limb(95, 42, 1);                           // right thigh out to the side
      p.shin_dir[1] = Vector3d(-0.35, -0.93, 0.10).normalized();  // across, over the left knee
      p.leg[1].foot = Vector3d(-0.25, -0.35, 0.90).normalized();
      return p;
    }
    case SEAT_POSE_LEAN_FORWARD_ELBOWS_ON_KNEES: {
      PoseSpec p = symmetric(-12, seated_leg(90, -4), {38, 4, 110, -12});
      p.spine_pitch[0] = p.spine_pitch[1] = p.spine_pitch[2] = -12;
      p.neck_pitch = 15;
      p.head_pitch = 10;
      return p;
    }
    case SEAT_POSE_LEAN_FORWARD_NO_BACK: {
      PoseSpec p = symmetric(-8, seated_leg(90, 0), {30, 6, 80, -12});
      p.spine_pitch[0] = p.spine_pitch[1] = -8;
      p.spine_pitch[2] = -5;
      p.neck_pitch = 8;
      return p;
    }
    case SEAT_POSE_SIDEWAYS: {
      PoseSpec p = symmetric(0, seated_leg(), {15, 8, 60, -5});
      p.thigh_dir[0] = Vector3d(-0.42, -0.90, -0.05).normalized();
      p.thigh_dir[1] = Vector3d(-0.55, -0.83, -0.05).normalized();
      p.leg[0].foot = p.leg[1].foot = Vector3d(-0.40, -0.90, -0.12).normalized();
      return p;
    }
    case SEAT_POSE_FEET_TUCKED_UNDER: {
      PoseSpec p = symmetric(0, {90, 8, -170, 4, Vector3d::Zero()}, {20, 6, 80, -12});
      p.shin_dir[0] = Vector3d(0.97, -0.05, -0.22).normalized();
      p.shin_dir[1] = Vector3d(0.97, 0.05, -0.22).normalized();
      p.leg[0].foot = Vector3d(0.96, -0.05, 0.26).normalized();
      p.leg[1].foot = Vector3d(0.96, 0.05, 0.26).normalized();
      return p;
    }
    case SEAT_POSE_HIGH_STOOL_DANGLING: {
      PoseSpec p = symmetric(0, seated_leg(88, 14), {20, 6, 75, -12});
      p.leg[0].foot = limb(50, 4, 0);
      p.leg[1].foot = limb(50, 4, 1);
      return p;
    }
    case SEAT_POSE_HALF_STANDING_WALL:
      return symmetric(12, {28, 5, 22, 3, Vector3d::Zero()}, resting_arm(5, 15));
    case SEAT_POSE_CHAISE_LYING_BACK: {
      PoseSpec p = symmetric(55, {96, 4, 84, 3, Vector3d::Zero()}, {52, 14, 80, 0});
      p.spine_pitch[0] = p.spine_pitch[1] = p.spine_pitch[2] = -5;
      p.neck_pitch = -18;
      p.head_pitch = -12;
      p.leg[0].foot = limb(160, 4, 0);
      p.leg[1].foot = limb(160, 4, 1);
      return p;
    }
    default:
      return symmetric(0, seated_leg(), resting_arm());  // upright
  }
}

Eigen::Quaterniond pitch(double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rad(degrees), Vector3d::UnitY()));
}

void set_aim(const ManikinModel& m, std::vector<Vector3d>& aim, int32_t role, const Vector3d& d) {
  aim[joint_of_role(m, role)] = d;
}

}  // namespace

const std::vector<NamedPose>& named_poses() {
  static const std::vector<NamedPose> poses = {
      {SEAT_POSE_UPRIGHT, "upright", kRegularPose, "upright sitting, thighs level, shins vertical"},
      {SEAT_POSE_RECLINED_100, "reclined_100", kRegularPose,
       "backrest reclined: trunk-thigh angle about 100 degrees"},
      {SEAT_POSE_RECLINED_110, "reclined_110", kRegularPose,
       "backrest reclined: trunk-thigh angle about 110 degrees"},
      {SEAT_POSE_RECLINED_120, "reclined_120", kRegularPose,
       "backrest reclined: trunk-thigh angle about 120 degrees"},
      {SEAT_POSE_LEGS_ON_FOOTREST, "legs_on_footrest", kRegularPose,
       "legs lifted, calves near level on a footrest"},
      {SEAT_POSE_ASYMMETRIC_LEGS, "asymmetric_legs", kRegularPose,
       "left foot drawn back, right foot forward"},
      {SEAT_POSE_ONE_LEG_STRETCHED, "one_leg_stretched", kRegularPose,
       "right leg stretched out, heel on the floor"},
      {SEAT_POSE_HANDS_ON_LAP, "hands_on_lap", kRegularPose,
       "upright, hands resting on the thighs"},
      {SEAT_POSE_FOREARMS_ON_ARMRESTS, "forearms_on_armrests", kRegularPose,
       "upright, forearms level beside the body"},
      {SEAT_POSE_SLOUCHED, "slouched", kRegularPose,
       "pelvis slid forward and tilted back, back rounded"},
      {SEAT_POSE_CROSSED_LEGS, "crossed_legs", kSpecialPose, "right knee crossed over the left"},
      {SEAT_POSE_ANKLE_ON_KNEE, "ankle_on_knee", kSpecialPose,
       "right ankle resting on the left knee"},
      {SEAT_POSE_LEAN_FORWARD_ELBOWS_ON_KNEES, "lean_forward_elbows_on_knees", kSpecialPose,
       "trunk forward, elbows on the knees"},
      {SEAT_POSE_LEAN_FORWARD_NO_BACK, "lean_forward_no_back", kSpecialPose,
       "trunk forward, no back contact"},
      {SEAT_POSE_SIDEWAYS, "sideways", kChallengePose, "sitting sideways, both legs to the left"},
      {SEAT_POSE_FEET_TUCKED_UNDER, "feet_tucked_under", kChallengePose,
       "kneeling on the seat, feet under the buttocks"},
      {SEAT_POSE_HIGH_STOOL_DANGLING, "high_stool_dangling", kChallengePose,
       "on a high stool, legs dangling"},
      {SEAT_POSE_HALF_STANDING_WALL, "half_standing_wall", kChallengePose,
       "half standing, leaning back against a wall"},
      {SEAT_POSE_CHAISE_LYING_BACK, "chaise_lying_back", kChallengePose,
       "lying back on a chaise longue"},
      {SEAT_POSE_STANDING, "standing", kRestPose, "the standing rest pose the body is measured in"},
  };
  return poses;
}

const NamedPose* find_pose(int32_t id) {
  for (const NamedPose& p : named_poses()) {
    if (p.id == id) return &p;
  }
  return nullptr;
}

std::vector<Eigen::Quaterniond> pose_rotations(const ManikinModel& m, int32_t id) {
  std::vector<Eigen::Quaterniond> local(m.joints.size(), Eigen::Quaterniond::Identity());
  if (id == SEAT_POSE_STANDING) return local;
  const PoseSpec s = spec_for(id);
  local[joint_of_role(m, SEAT_ROLE_PELVIS)] = pitch(s.pelvis_pitch);
  for (int i = 0; i < 3; ++i)
    local[joint_of_role(m, SEAT_ROLE_SPINE_LOWER + i)] = pitch(s.spine_pitch[i]);
  local[joint_of_role(m, SEAT_ROLE_NECK)] = pitch(s.neck_pitch);
  local[joint_of_role(m, SEAT_ROLE_HEAD)] = pitch(s.head_pitch);
  std::vector<Vector3d> aim(m.joints.size(), Vector3d::Zero());
  for (int side = 0; side < 2; ++side) {
    const LegSpec& leg = s.leg[side];
    const ArmSpec& arm = s.arm[side];
    const Vector3d thigh = s.thigh_dir[side].squaredNorm() > 0
                               ? s.thigh_dir[side]
                               : limb(leg.thigh_pitch, leg.thigh_out, side);
    const Vector3d shin = s.shin_dir[side].squaredNorm() > 0
                              ? s.shin_dir[side]
                              : limb(leg.shin_pitch, leg.shin_out, side);
    set_aim(m, aim, SEAT_ROLE_THIGH_L + side, thigh);
    set_aim(m, aim, SEAT_ROLE_SHIN_L + side, shin);
    set_aim(m, aim, SEAT_ROLE_FOOT_L + side,
            leg.foot.squaredNorm() > 0 ? leg.foot : flat_foot(side));
    set_aim(m, aim, SEAT_ROLE_UPPER_ARM_L + side, limb(arm.upper_pitch, arm.upper_out, side));
    set_aim(m, aim, SEAT_ROLE_FOREARM_L + side, limb(arm.fore_pitch, arm.fore_out, side));
  }
  aim_bones(rest_skeleton(m), aim, local);
  return local;
}

}  // namespace seat
