// Triangle primitives for the seat metrics (docs/metrics.md, "Penetration") and
// the solid's checks (docs/solid.md).
#include "geometry/triangle_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace seat {
namespace {

using Eigen::Vector2d;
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

double orient2(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

int sign(double v) { return (v > 0) - (v < 0); }

bool on_segment_2d(const Vector2d& a, const Vector2d& b, const Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// Closed segments: touching and collinear overlap count.
bool segments_meet_2d(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  const int o1 = sign(orient2(a, b, c)), o2 = sign(orient2(a, b, d));
  const int o3 = sign(orient2(c, d, a)), o4 = sign(orient2(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment_2d(a, b, c)) || (o2 == 0 && on_segment_2d(a, b, d)) ||
         (o3 == 0 && on_segment_2d(c, d, a)) || (o4 == 0 && on_segment_2d(c, d, b));
}

bool point_in_triangle_2d(const Vector2d& p, const Vector2d& a, const Vector2d& b,
                          const Vector2d& c) {
  const double d1 = orient2(a, b, p), d2 = orient2(b, c, p), d3 = orient2(c, a, p);
  const bool negative = d1 < 0 || d2 < 0 || d3 < 0;
  const bool positive = d1 > 0 || d2 > 0 || d3 > 0;
  return !(negative && positive);
}

// Dropping the normal's largest axis keeps the projection non-degenerate.
struct Projection {
  int u, v;
  explicit Projection(const Vector3d& normal) {
    int drop = 0;
    const Vector3d n = normal.cwiseAbs();
    if (n.y() > n[drop]) drop = 1;
    if (n.z() > n[drop]) drop = 2;
    u = (drop + 1) % 3;
    v = (drop + 2) % 3;
  }
  Vector2d operator()(const Vector3d& p) const { return Vector2d(p[u], p[v]); }
};

bool coplanar_intersect(const Vector3d a[3], const Vector3d b[3], const Vector3d& normal) {
  const Projection project(normal);
  Vector2d pa[3], pb[3];
  for (int k = 0; k < 3; ++k) {
    pa[k] = project(a[k]);
    pb[k] = project(b[k]);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (segments_meet_2d(pa[i], pa[(i + 1) % 3], pb[j], pb[(j + 1) % 3])) return true;
  return point_in_triangle_2d(pa[0], pb[0], pb[1], pb[2]) ||
         point_in_triangle_2d(pb[0], pa[0], pa[1], pa[2]);
}

// Where triangle t meets the other triangle's plane, as an interval along the
// planes' common line (d: t's vertices' distances to that plane, snapped).
void plane_interval(const Vector3d t[3], const double d[3], const Vector3d& line, double& lo,
                    double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0) {
      const double s = line.dot(t[i]);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    const int j = (i + 1) % 3;
    if ((d[i] < 0 && d[j] > 0) || (d[i] > 0 && d[j] < 0)) {
      const Vector3d p = t[i] + (t[j] - t[i]) * (d[i] / (d[i] - d[j]));
      const double s = line.dot(p);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
  }
}

bool same_strict_side(const double d[3]) {
  return (d[0] > 0 && d[1] > 0 && d[2] > 0) || (d[0] < 0 && d[1] < 0 && d[2] < 0);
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

bool triangles_intersect(const Vector3d& a0, const Vector3d& a1, const Vector3d& a2,
                         const Vector3d& b0, const Vector3d& b1, const Vector3d& b2,
                         double tolerance) {
  const Vector3d a[3] = {a0, a1, a2}, b[3] = {b0, b1, b2};
  const Vector3d na = (a1 - a0).cross(a2 - a0), nb = (b1 - b0).cross(b2 - b0);
  const double la = na.norm(), lb = nb.norm();
  // Area relative to the squared size: below 1e-14 the normal is noise.
  const double size_a =
      std::max({(a1 - a0).squaredNorm(), (a2 - a1).squaredNorm(), (a0 - a2).squaredNorm()});
  const double size_b =
      std::max({(b1 - b0).squaredNorm(), (b2 - b1).squaredNorm(), (b0 - b2).squaredNorm()});
  if (!(la > 1e-14 * size_a) || !(lb > 1e-14 * size_b)) return false;
  const Vector3d ua = na / la, ub = nb / lb;
  double db[3], da[3];
  for (int k = 0; k < 3; ++k) {
    db[k] = ua.dot(b[k] - a0);
    if (std::abs(db[k]) <= tolerance) db[k] = 0;
    da[k] = ub.dot(a[k] - b0);
    if (std::abs(da[k]) <= tolerance) da[k] = 0;
  }
  if (same_strict_side(db) || same_strict_side(da)) return false;
  const bool b_in_a = db[0] == 0 && db[1] == 0 && db[2] == 0;
  const bool a_in_b = da[0] == 0 && da[1] == 0 && da[2] == 0;
  const Vector3d line = ua.cross(ub);
  if (b_in_a || a_in_b || line.squaredNorm() < 1e-24) return coplanar_intersect(a, b, ua);
  double lo_a, hi_a, lo_b, hi_b;
  plane_interval(a, da, line, lo_a, hi_a);
  plane_interval(b, db, line, lo_b, hi_b);
  return hi_a >= lo_b && hi_b >= lo_a;
}

bool segment_meets_triangle(const Vector3d& p, const Vector3d& q, const Vector3d& a,
                            const Vector3d& b, const Vector3d& c, double tolerance) {
  const Vector3d n = (b - a).cross(c - a);
  const double size =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  if (!(n.norm() > 1e-14 * size)) return false;  // as triangles_intersect
  const Vector3d u = n.normalized();
  double dp = u.dot(p - a), dq = u.dot(q - a);
  if (std::abs(dp) <= tolerance) dp = 0;
  if (std::abs(dq) <= tolerance) dq = 0;
  if ((dp > 0 && dq > 0) || (dp < 0 && dq < 0)) return false;
  const Projection project(u);
  const Vector2d ta = project(a), tb = project(b), tc = project(c);
  if (dp == 0 && dq == 0) {
    const Vector2d sp = project(p), sq = project(q);
    return point_in_triangle_2d(sp, ta, tb, tc) || segments_meet_2d(sp, sq, ta, tb) ||
           segments_meet_2d(sp, sq, tb, tc) || segments_meet_2d(sp, sq, tc, ta);
  }
  const Vector3d x = dp == 0 ? p : dq == 0 ? q : Vector3d(p + (q - p) * (dp / (dp - dq)));
  return point_in_triangle_2d(project(x), ta, tb, tc);
}

}  // namespace seat
