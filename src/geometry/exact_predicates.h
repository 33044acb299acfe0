// Exact orientation predicates (Shewchuk 1997, "Adaptive precision
// floating-point arithmetic and fast robust geometric predicates"): the sign
// of a determinant of double coordinates, never decided by rounding. A
// floating-point filter answers almost every call; the rest are evaluated
// exactly as floating-point expansions (docs/metrics.md, "Validity").
#pragma once

#include <Eigen/Core>

namespace seat {

// +1 when d lies on the side of the plane (a, b, c) that (b - a) x (c - a)
// points to, -1 on the other side, 0 on the plane.
int orient3d(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
             const Eigen::Vector3d& d);

// +1 when (a, b, c) turn counter-clockwise, -1 clockwise, 0 collinear.
int orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

}  // namespace seat
