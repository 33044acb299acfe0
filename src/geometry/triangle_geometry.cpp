// Triangle primitives for the seat metrics (docs/metrics.md, "Penetration").
#include "geometry/triangle_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace seat {
namespace {

using Eigen::Vector3d;

Vector3d closest_on_segment(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double length_sq = ab.squaredNorm();
  if (length_sq <= 0) return a;
  const double s = std::clamp((p - a).dot(ab) / length_sq, 0.0, 1.0);
  return a + s * ab;
}

// Only reached for (near) zero-area triangles, whose interior is a segment.
ClosestOnTriangle closest_on_edges(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                                   const Vector3d& c) {
  const Vector3d candidates[3] = {closest_on_segment(p, a, b), closest_on_segment(p, b, c),
                                  closest_on_segment(p, c, a)};
  const TriangleFeature features[3] = {TriangleFeature::kEdgeAB, TriangleFeature::kEdgeBC,
                                       TriangleFeature::kEdgeCA};
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if ((p - candidates[k]).squaredNorm() < (p - candidates[best]).squaredNorm()) best = k;
  return {candidates[best], features[best]};
}

}  // namespace

ClosestOnTriangle closest_on_triangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                                      const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, TriangleFeature::kVertexA};
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, TriangleFeature::kVertexB};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    return {a + (d1 / (d1 - d3)) * ab, TriangleFeature::kEdgeAB};
  }
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, TriangleFeature::kVertexC};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    return {a + (d2 / (d2 - d6)) * ac, TriangleFeature::kEdgeCA};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), TriangleFeature::kEdgeBC};
  }
  const double total = va + vb + vc;
  if (!(total > 0)) return closest_on_edges(p, a, b, c);
  return {a + ab * (vb / total) + ac * (vc / total), TriangleFeature::kFace};
}

TriangleFrame::TriangleFrame(const Vector3d& a_, const Vector3d& b_, const Vector3d& c_)
    : a(a_), b(b_), c(c_), ab(b_ - a_), ac(c_ - a_) {
  ab_ab = ab.squaredNorm();
  ab_ac = ab.dot(ac);
  ac_ac = ac.squaredNorm();
  bc_bc = (c_ - b_).squaredNorm();
  const double det = ab_ab * ac_ac - ab_ac * ab_ac;
  // Below this the projection is ill-conditioned; the region walk copes.
  if (det > 1e-14 * ab_ab * ac_ac) inverse_det = 1.0 / det;
}

ClosestOnTriangle TriangleFrame::closest(const Vector3d& p) const {
  if (inverse_det == 0 || bc_bc <= 0) return closest_on_triangle(p, a, b, c);
  const Vector3d ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  const double s = (ac_ac * d1 - ab_ac * d2) * inverse_det;  // towards b
  const double t = (ab_ab * d2 - ab_ac * d1) * inverse_det;  // towards c
  if (s >= 0 && t >= 0 && s + t <= 1) return {a + s * ab + t * ac, TriangleFeature::kFace};
  // One or two edges face p; the nearest point of those is the answer.
  ClosestOnTriangle best{a, TriangleFeature::kVertexA};
  double best_d2 = std::numeric_limits<double>::infinity();
  auto edge = [&](const Vector3d& from, const Vector3d& along, double along_sq, double dot,
                  TriangleFeature start, TriangleFeature middle, TriangleFeature end) {
    const double u = std::clamp(dot / along_sq, 0.0, 1.0);
    const Vector3d q = from + u * along;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = {q, u == 0 ? start : u == 1 ? end : middle};
    }
  };
  if (t < 0)
    edge(a, ab, ab_ab, d1, TriangleFeature::kVertexA, TriangleFeature::kEdgeAB,
         TriangleFeature::kVertexB);
  if (s < 0)
    edge(a, ac, ac_ac, d2, TriangleFeature::kVertexA, TriangleFeature::kEdgeCA,
         TriangleFeature::kVertexC);
  if (s + t > 1)  // (p - b) . (c - b), from the dot products at hand
    edge(b, ac - ab, bc_bc, d2 - d1 - ab_ac + ab_ab, TriangleFeature::kVertexB,
         TriangleFeature::kEdgeBC, TriangleFeature::kVertexC);
  return best;
}

}  // namespace seat
