// The rigid-body minimum-squared-pressure problem (docs/importance.md, with
// friction 6.2) solved through its dual:
//
//   primal  min sum_g beta_g^2 / w_g   s.t.  sum_g beta_g a_g = b,  beta >= 0
//   dual    max_l  b.l - sum_g (w_g / 4) max(0, a_g.l)^2   (concave, C^1, 6-D)
//   KKT     beta_g = (w_g / 2) max(0, a_g.l)
//
// Each candidate point carries K generators, the edges of its friction
// pyramid e_j = (m + mu (cos phi_j t1 + sin phi_j t2)) / sqrt(1 + mu^2), with
// a_g = [e_j ; r x e_j] and w_g = k A / K, so that mu -> 0 gives back the
// frictionless problem with w = k A. Because a_g.l = e_j . (l_f + l_t x r),
// one point costs one cross product and three dot products per evaluation,
// and nothing of size K N is ever stored: O(N) time and memory per iteration.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/progress.h"
#include "importance/support_candidates.h"

namespace seat {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct FrictionPyramid {
  int edges = 1;  // 1: frictionless, a single generator along m
  double mu = 0;
  std::vector<double> mu_cos, mu_sin;  // mu cos(phi_j), mu sin(phi_j)
  double scale = 1;                    // 1 / sqrt(1 + mu^2)
};

FrictionPyramid make_pyramid(bool frictionless, int edges, double mu);

// The problem in normalised units: weights sum to 1 and |b| = 1, so the
// tolerances are relative to the body's weight whatever its mass and mesh.
struct DualProblem {
  const std::vector<SupportPoint>* points = nullptr;
  std::vector<double> weight;  // per point, w = k A / K, normalised
  FrictionPyramid pyramid;
  Vector6d wrench = Vector6d::Zero();  // b: the force and torque to supply
  // The residual accepted when rounding stops the iteration short of 1e-12:
  // far inside the 1e-6 of M g and 1e-6 N m the map promises.
  double acceptable_force = 1e-9;
  double acceptable_torque = 1e-9;
  const Progress* progress = nullptr;  // cancel points in each pass (docs/cancel.md)
};

// The force a point receives at the solution (normalised units), and its
// largest generator activation max_j a_j.l (> 0 exactly when loaded).
struct PointForce {
  Eigen::Vector3d force;
  double activation;
};

struct DualSolution {
  Vector6d multiplier = Vector6d::Zero();  // l
  Vector6d residual = Vector6d::Zero();    // b - sum beta a at l
  uint32_t iterations = 0;
  std::vector<PointForce> points;  // per candidate point, at the multiplier
};

// Throws SEAT_ERR_UNSUPPORTABLE when the dual is unbounded (no equilibrium
// exists: Farkas), SEAT_ERR_NO_CONVERGENCE at the iteration cap or a stalled
// line search.
DualSolution solve_equilibrium_dual(const DualProblem& problem, uint32_t max_iterations);

}  // namespace seat
