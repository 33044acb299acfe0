// Triangle primitives for the seat metrics (docs/metrics.md): the closest
// point on a triangle, with the feature it lies on (penetration depth, the
// elastic bed's distances), and the toleranced triangle tests the solid's
// checks use (docs/solid.md). The exact triangle-triangle test behind
// SEAT_INVALID_SELF_INTERSECTION is geometry/exact_triangles.h.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace seat {

// Where on triangle (a, b, c) the closest point lies. The sign of a distance
// needs it: off the interior, the face normal alone can give the wrong side.
enum class TriangleFeature : uint8_t {
  kFace,
  kEdgeAB,
  kEdgeBC,
  kEdgeCA,
  kVertexA,
  kVertexB,
  kVertexC
};

struct ClosestOnTriangle {
  Eigen::Vector3d point;
  TriangleFeature feature;
};

// Ericson, Real-Time Collision Detection 5.1.5 (Voronoi regions). A
// zero-area triangle falls back to its edges instead of dividing by zero.
ClosestOnTriangle closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b, const Eigen::Vector3d& c);

// A triangle with what its closest-point query needs precomputed. The query
// solves for the projection's barycentric coordinates: inside the triangle
// (the common case for a body resting on a seat) that is the answer; outside,
// the closest point lies on an edge the point sees (one whose barycentric is
// negative), so only those are measured. A (near) zero-area triangle uses
// the Voronoi-region walk above.
struct TriangleFrame {
  Eigen::Vector3d a, b, c, ab, ac;
  double ab_ab = 0, ab_ac = 0, ac_ac = 0, bc_bc = 0, inverse_det = 0;  // inverse_det 0: no area

  TriangleFrame() = default;
  TriangleFrame(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
  ClosestOnTriangle closest(const Eigen::Vector3d& p) const;
};

// Whether two triangles share a point (closed sets: touching counts).
// Möller's interval test for crossing planes, an exact-orientation 2-D test
// for coplanar ones. Distances below tolerance (metres) count as zero, so a
// flat seat's faces are treated as coplanar despite rounding. Zero-area
// triangles never intersect: their quad is flagged as non-convex anyway.
bool triangles_intersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                         const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                         const Eigen::Vector3d& b1, const Eigen::Vector3d& b2, double tolerance);

// Whether segment (p, q) and triangle (a, b, c) share a point (closed sets),
// with the same tolerance and zero-area rule as triangles_intersect: what
// the solid's check (docs/solid.md) needs for triangles that share a vertex.
bool segment_meets_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                            const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c, double tolerance);

}  // namespace seat
