// The built-in manikin as a set of tapered elliptical capsules attached to a
// canonical skeleton (one joint per role), in the standing rest pose of the
// internal frame (metres, Z up, facing -X, left at -Y, soles at z = 0).
// The surface is the smooth union of the capsules (manikin_surface.h), so it
// can be built directly in any pose without skinning artefacts.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "body/anthropometry.h"
#include "body/skeleton_pose.h"
#include "seat.h"

namespace seat {

// de Leva mass groups, one scale factor each.
enum MassGroup {
  kHeadNeck,
  kTrunk,
  kUpperArm,
  kForearm,
  kHand,
  kThigh,
  kShank,
  kFoot,
  kGroupCount
};

struct RestJoint {
  int32_t role;
  int32_t parent;  // index into the joint list, -1 for the pelvis
  Eigen::Vector3d head, tail;
};

// A capsule whose cross-section is an ellipse that varies linearly from end a
// to end b, closed by half-ellipsoid caps whose axial semi-axis is the smaller
// radius of that end. `depth_axis` fixes the cross-section's first axis.
struct Capsule {
  int joint;  // the bone it moves with
  MassGroup group;
  Eigen::Vector3d a, b;
  Eigen::Vector3d depth_axis;  // unit, perpendicular to b - a (rest frame)
  double a_depth, a_width, b_depth, b_width;
};

struct ManikinModel {
  Anthropometry anthropometry;
  std::vector<RestJoint> joints;  // index = position in this list
  std::vector<Capsule> capsules;
  double blend_radius = 0.0;  // smooth-union radius, metres
};

// The model for these proportions, with radii of each mass group multiplied
// by group_scale[g] (1 = the tables' reference body).
ManikinModel build_manikin_model(const Anthropometry& anthropometry,
                                 const std::array<double, kGroupCount>& group_scale);

// Joint index of a role in the model (every role except OTHER has one).
int joint_of_role(const ManikinModel& model, int32_t role);

// The model's joints as a skeleton for forward kinematics.
SkeletonRest rest_skeleton(const ManikinModel& model);

// Closed-form volume of one capsule (overlaps with others not removed).
double capsule_volume(const Capsule& capsule);

}  // namespace seat
