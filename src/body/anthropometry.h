// Published anthropometry for the built-in manikin (docs/manikin.md):
// segment lengths and joint heights as fractions of stature (Drillis and
// Contini 1966, as tabulated by Winter, Biomechanics and Motor Control of
// Human Movement, 4th ed., fig. 4.1), segment mass fractions (de Leva 1996,
// J. Biomech. 29(9), table 4, adjusted Zatsiorsky-Seluyanov data), and
// breadths and depths as fractions of stature for a reference body mass
// index, after ANSUR II (Gordon et al. 2014) summary means.
#pragma once

#include "seat.h"

namespace seat {

// A body's proportions, blended between the male and female tables.
struct Anthropometry {
  double stature = SEAT_MANIKIN_STATURE_DEFAULT_M;
  double mass = SEAT_MANIKIN_MASS_DEFAULT_KG;
  double female = 0.0;  // 0 = male table, 1 = female table, between = blend

  // Heights above the floor, as fractions of stature (standing).
  double hip_joint_height;  // greater trochanter level, 0.530
  double knee_height;       // 0.285
  double ankle_height;      // 0.039
  double shoulder_height;   // acromion, 0.818
  double chin_height;       // 0.870
  // Lengths as fractions of stature.
  double upper_arm_length;  // 0.186
  double forearm_length;    // 0.146
  double hand_length;       // 0.108
  double foot_length;       // 0.152
  // Half breadths (y) and half depths (x), fractions of stature, at the
  // reference BMI; the manikin scales them to reach the requested mass.
  double hip_joint_half_spacing;  // half distance of the hip joint centres
  double shoulder_half_spacing;   // half distance of the shoulder joint centres
  double hip_half_breadth, hip_half_depth;
  double waist_half_breadth, waist_half_depth;
  double chest_half_breadth, chest_half_depth;
  double thigh_radius, knee_radius, calf_radius, ankle_radius;
  double upper_arm_radius, elbow_radius, wrist_radius;
  double neck_radius;
  double head_half_length, head_half_breadth, head_half_height;
  double buttock_radius;
  // Segment mass fractions of body mass (de Leva 1996).
  struct MassFractions {
    double head_neck, trunk, upper_arm, forearm, hand, thigh, shank, foot;
  } mass_fraction;
};

// Proportions for a sex blend (0 male .. 1 female), stature and mass.
Anthropometry make_anthropometry(double female, double stature, double mass);

}  // namespace seat
