// Anthropometric tables (Drillis and Contini 1966 via Winter; de Leva 1996; ANSUR II):
// docs/manikin.md.
#include "body/anthropometry.h"

namespace seat {
namespace {

double blend(double male, double female, double t) { return male + (female - male) * t; }

}  // namespace

Anthropometry make_anthropometry(double female, double stature, double mass) {
  Anthropometry a;
  a.stature = stature;
  a.mass = mass;
  a.female = female;
  const double t = female;
  // Drillis-Contini heights and lengths (Winter fig. 4.1): the same fractions
  // for both sexes in the source; the female pelvis is slightly lower.
  a.hip_joint_height = blend(0.530, 0.525, t);
  a.knee_height = 0.285;
  a.ankle_height = 0.039;
  a.shoulder_height = 0.818;
  a.chin_height = 0.870;
  a.upper_arm_length = 0.186;
  a.forearm_length = 0.146;
  a.hand_length = 0.108;
  a.foot_length = 0.152;
  // Breadths: ANSUR II means (male / female) divided by mean stature
  // (1756 / 1629 mm): hip breadth 352/370 mm, waist breadth 305/285 mm (at the
  // omphalion), chest breadth 331/300 mm, biacromial 416/366 mm, bitrochanteric
  // joint spacing ~ 0.1 of stature; depths from chest depth 251/236 mm,
  // waist depth 238/211 mm, buttock depth 254/256 mm.
  a.hip_joint_half_spacing = blend(0.052, 0.056, t);
  a.shoulder_half_spacing = blend(0.104, 0.098, t);
  a.hip_half_breadth = blend(0.100, 0.114, t);
  a.hip_half_depth = blend(0.062, 0.066, t);
  a.waist_half_breadth = blend(0.087, 0.087, t);
  a.waist_half_depth = blend(0.066, 0.063, t);
  a.chest_half_breadth = blend(0.094, 0.092, t);
  a.chest_half_depth = blend(0.071, 0.072, t);
  // Limb circumferences (ANSUR II thigh 617/605, knee 389/370, calf 388/364,
  // ankle 228/212, biceps 340/296, forearm 294/253, wrist 175/152, neck 393/328
  // mm) as radii c / 2 pi over stature.
  a.thigh_radius = blend(0.056, 0.059, t);
  a.knee_radius = blend(0.035, 0.036, t);
  a.calf_radius = blend(0.035, 0.036, t);
  a.ankle_radius = blend(0.021, 0.021, t);
  a.upper_arm_radius = blend(0.031, 0.029, t);
  a.elbow_radius = blend(0.025, 0.023, t);
  a.wrist_radius = blend(0.016, 0.015, t);
  a.neck_radius = blend(0.036, 0.032, t);
  // Head: length 197/187, breadth 154/148, height (chin to vertex) 230/220 mm.
  a.head_half_length = blend(0.056, 0.057, t);
  a.head_half_breadth = blend(0.044, 0.045, t);
  a.head_half_height = 0.065;
  a.buttock_radius = blend(0.046, 0.050, t);
  // de Leva 1996, table 4 (male / female).
  a.mass_fraction = {blend(0.0694, 0.0668, t), blend(0.4346, 0.4257, t), blend(0.0271, 0.0255, t),
                     blend(0.0162, 0.0138, t), blend(0.0061, 0.0056, t), blend(0.1416, 0.1478, t),
                     blend(0.0433, 0.0481, t), blend(0.0137, 0.0129, t)};
  return a;
}

}  // namespace seat
