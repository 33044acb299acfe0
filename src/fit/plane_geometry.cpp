// Plane intersections and least-squares vertex placement (thesis 4.3.2; Krumm 2000).
#include "fit/plane_geometry.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

namespace seat {
namespace {

// Two planes leave the direction across their intersection line to the guess
// when they are closer to parallel than about 33 degrees: the ratio of their
// singular values is tan(angle / 2). Nearer parallel, the line runs off to
// where the rows' parts no longer are (the thighs' plane meets the seat's
// behind the buttocks).
constexpr double kFreeDirectionRatio = 0.3;

}  // namespace

bool intersect_planes(const Plane& a, const Plane& b, const Eigen::Vector3d& near, Line* out) {
  const Eigen::Vector3d d = a.normal.cross(b.normal);
  const double s = d.norm();
  if (s < 1e-6) return false;
  // x = near + alpha n_a + beta n_b on both planes (Krumm's Lagrangian
  // solution reduces to this 2 x 2 system).
  const double c = a.normal.dot(b.normal);
  const double ra = a.normal.dot(a.centre - near);
  const double rb = b.normal.dot(b.centre - near);
  const double det = 1.0 - c * c;
  const double alpha = (ra - c * rb) / det;
  const double beta = (rb - c * ra) / det;
  out->point = near + alpha * a.normal + beta * b.normal;
  out->direction = d / s;
  return true;
}

Eigen::Vector3d solve_vertex(const std::vector<PointConstraint>& constraints,
                             const Eigen::Vector3d& guess) {
  if (constraints.empty()) return guess;
  // The truncated SVD of the constraint rows A through the 3 x 3 normal
  // matrix: its eigenvalues are A's squared singular values.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const PointConstraint& c : constraints) {
    normal += c.weight * c.normal * c.normal.transpose();
    rhs += c.weight * c.normal * c.normal.dot(c.point - guess);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(normal);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  if (!(lambda(2) > 0)) return guess;
  Eigen::Vector3d step = Eigen::Vector3d::Zero();
  const double floor = kFreeDirectionRatio * kFreeDirectionRatio * lambda(2);
  for (int k = 0; k < 3; ++k) {
    if (lambda(k) < floor) continue;
    const Eigen::Vector3d v = eig.eigenvectors().col(k);
    step += v * (v.dot(rhs) / lambda(k));
  }
  return guess + step;
}

}  // namespace seat
