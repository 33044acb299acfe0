// Planes, their intersections and the robust placement of grid vertices
// (thesis 4.3.2, "Plane intersections"; Krumm, "Intersection of Two Planes",
// 2000). docs/template.md explains why vertices are solved as one small
// least-squares problem rather than as averages of line intersections.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace seat {

struct Plane {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit
  double signed_distance(const Eigen::Vector3d& x) const { return (x - centre).dot(normal); }
};

struct Line {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit
};

// The intersection line of two planes, with the point on it nearest to near
// (Krumm's construction). False when the planes are (nearly) parallel.
bool intersect_planes(const Plane& a, const Plane& b, const Eigen::Vector3d& near, Line* out);

// One linear constraint n . x = n . p on a vertex, with a weight.
struct PointConstraint {
  Eigen::Vector3d normal;
  Eigen::Vector3d point;
  double weight = 1.0;
};

// The point that satisfies the constraints in the least-squares sense, taking
// every direction they leave (nearly) free from guess: a truncated SVD, so
// near-parallel planes never send a vertex to infinity.
Eigen::Vector3d solve_vertex(const std::vector<PointConstraint>& constraints,
                             const Eigen::Vector3d& guess);

}  // namespace seat
