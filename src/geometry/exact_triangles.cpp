// Exact triangle-triangle tests on closed triangles: two crossing triangles
// meet in a segment whose ends lie on their edges, so each edge is tested
// against the other triangle; coplanar ones are compared in the plane.
// Every sign comes from Shewchuk's predicates (geometry/exact_predicates.h).
#include "geometry/exact_triangles.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>

#include "geometry/exact_predicates.h"

namespace seat {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// Collinear r: is it within the closed segment pq?
bool within(const Vector2d& p, const Vector2d& q, const Vector2d& r) {
  return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
         std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
}

bool segments_meet_2d(const Vector2d& p, const Vector2d& q, const Vector2d& r, const Vector2d& s) {
  const int o1 = orient2d(p, q, r), o2 = orient2d(p, q, s);
  const int o3 = orient2d(r, s, p), o4 = orient2d(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(p, q, r)) || (o2 == 0 && within(p, q, s)) ||
         (o3 == 0 && within(r, s, p)) || (o4 == 0 && within(r, s, q));
}

bool point_in_triangle_2d(const Vector2d& p, const Vector2d& a, const Vector2d& b,
                          const Vector2d& c) {
  const int o1 = orient2d(a, b, p), o2 = orient2d(b, c, p), o3 = orient2d(c, a, p);
  return !((o1 > 0 || o2 > 0 || o3 > 0) && (o1 < 0 || o2 < 0 || o3 < 0));
}

// Drops the coordinate along which the plane of (a, b, c) is steepest: an
// exact projection (a coordinate is dropped, nothing is rounded).
std::function<Vector2d(const Vector3d&)> projection(const Vector3d& a, const Vector3d& b,
                                                    const Vector3d& c) {
  const Vector3d n = (b - a).cross(c - a).cwiseAbs();
  int k = 0;
  if (n.y() > n[k]) k = 1;
  if (n.z() > n[k]) k = 2;
  const int i = k == 0 ? 1 : 0, j = k == 2 ? 1 : 2;
  return [i, j](const Vector3d& p) { return Vector2d(p[i], p[j]); };
}

bool coplanar_triangles_meet(const std::array<Vector2d, 3>& t, const std::array<Vector2d, 3>& u) {
  for (const Vector2d& p : t)
    if (point_in_triangle_2d(p, u[0], u[1], u[2])) return true;
  for (const Vector2d& p : u)
    if (point_in_triangle_2d(p, t[0], t[1], t[2])) return true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (segments_meet_2d(t[i], t[(i + 1) % 3], u[j], u[(j + 1) % 3])) return true;
  return false;
}

// The closed segment st and the closed triangle abc, given the sides of
// abc that s and t lie on (os, ot: orient3d(a, b, c, s) and of t).
bool segment_meets_triangle(const Vector3d& s, const Vector3d& t, const Vector3d& a,
                            const Vector3d& b, const Vector3d& c, int os, int ot) {
  if (os == ot && os != 0) return false;
  if (os == 0 && ot == 0) {
    const auto pr = projection(a, b, c);
    const Vector2d S = pr(s), T = pr(t), A = pr(a), B = pr(b), C = pr(c);
    return point_in_triangle_2d(S, A, B, C) || point_in_triangle_2d(T, A, B, C) ||
           segments_meet_2d(S, T, A, B) || segments_meet_2d(S, T, B, C) ||
           segments_meet_2d(S, T, C, A);
  }
  // st passes through abc where no two of the three sides turn opposite
  // ways; opposite first two decide it without the third
  const int o1 = orient3d(s, t, a, b), o2 = orient3d(s, t, b, c);
  if (o1 * o2 < 0) return false;
  const int o3 = orient3d(s, t, c, a);
  return !((o1 > 0 || o2 > 0 || o3 > 0) && (o1 < 0 || o2 < 0 || o3 < 0));
}

// Sharing no vertex. Crossing planes meet where an edge of one triangle
// meets the other (their common segment ends on edges).
bool disjoint_triangles_meet(const std::array<Vector3d, 3>& p, const std::array<Vector3d, 3>& q) {
  const int d0 = orient3d(q[0], q[1], q[2], p[0]), d1 = orient3d(q[0], q[1], q[2], p[1]),
            d2 = orient3d(q[0], q[1], q[2], p[2]);
  if (d0 == d1 && d1 == d2 && d0 != 0) return false;
  const int e0 = orient3d(p[0], p[1], p[2], q[0]), e1 = orient3d(p[0], p[1], p[2], q[1]),
            e2 = orient3d(p[0], p[1], p[2], q[2]);
  if (e0 == e1 && e1 == e2 && e0 != 0) return false;
  if (d0 == 0 && d1 == 0 && d2 == 0) {
    const auto pr = projection(p[0], p[1], p[2]);
    return coplanar_triangles_meet({pr(p[0]), pr(p[1]), pr(p[2])}, {pr(q[0]), pr(q[1]), pr(q[2])});
  }
  // Each edge's ends' sides are the signs above.
  const int d[3] = {d0, d1, d2}, e[3] = {e0, e1, e2};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (segment_meets_triangle(p[i], p[j], q[0], q[1], q[2], d[i], d[j])) return true;
    if (segment_meets_triangle(q[i], q[j], p[0], p[1], p[2], e[i], e[j])) return true;
  }
  return false;
}

// Coplanar (v, a, b) and (v, c, d) overlap beyond v: an opposite edge
// meets the other triangle, a corner lies in it, or their sectors at v
// overlap (then they overlap right next to v).
bool coplanar_fans_overlap(const Vector3d& v3, const Vector3d& a3, const Vector3d& b3,
                           const Vector3d& c3, const Vector3d& d3) {
  const auto pr = projection(v3, a3, b3);
  const Vector2d v = pr(v3), a = pr(a3), b = pr(b3), c = pr(c3), d = pr(d3);
  if (segments_meet_2d(a, b, c, d) || point_in_triangle_2d(c, v, a, b) ||
      point_in_triangle_2d(d, v, a, b) || point_in_triangle_2d(a, v, c, d) ||
      point_in_triangle_2d(b, v, c, d)) {
    return true;
  }
  const int s1 = orient2d(v, a, b), s2 = orient2d(v, c, d);
  auto inside = [&](const Vector2d& x, const Vector2d& p, const Vector2d& q, int s) {
    return orient2d(v, p, x) == s && orient2d(v, x, q) == s;
  };
  if (inside(c, a, b, s1) || inside(d, a, b, s1) || inside(a, c, d, s2) || inside(b, c, d, s2))
    return true;
  for (const Vector2d& x : {a, b}) {  // collinear edges leaving v the same way
    for (const Vector2d& y : {c, d}) {
      if (orient2d(v, x, y) == 0 && (x - v).dot(y - v) > 0) return true;
    }
  }
  return false;
}

// The sides of (v, a, b) that c and d lie on serve both the coplanar test
// and the segment cd's, and the sides of (v, c, d) that a and b lie on the
// segment ab's. Where c and d lie strictly on one side of the plane of
// (v, a, b), all of (v, c, d) but v does, so it can meet (v, a, b), which
// lies in that plane, only at v: neither segment test can succeed (ab is
// in the plane and misses v; cd is off it). The same holds the other way
// round; on a smooth surface most fans are decided so, by two or four
// signs instead of up to ten.
bool fans_meet(const Vector3d& v, const Vector3d& a, const Vector3d& b, const Vector3d& c,
               const Vector3d& d) {
  const int oc = orient3d(v, a, b, c), od = orient3d(v, a, b, d);
  if (oc == 0 && od == 0) return coplanar_fans_overlap(v, a, b, c, d);
  if (oc == od) return false;
  const int oa = orient3d(v, c, d, a), ob = orient3d(v, c, d, b);
  if (oa == ob && oa != 0) return false;
  return segment_meets_triangle(a, b, v, c, d, oa, ob) ||
         segment_meets_triangle(c, d, v, a, b, oc, od);
}

// (u, w, a) and (u, w, b) folded flat onto the same side of uw.
bool folded_flat(const Vector3d& u, const Vector3d& w, const Vector3d& a, const Vector3d& b) {
  if (orient3d(u, w, a, b) != 0) return false;
  const auto pr = projection(u, w, a);
  const Vector2d U = pr(u), W = pr(w);
  return orient2d(U, W, pr(a)) * orient2d(U, W, pr(b)) > 0;
}

}  // namespace

bool triangles_meet_exact(const IndexedTriangle& a, const IndexedTriangle& b) {
  int shared = 0;
  std::array<int, 3> in_b{-1, -1, -1};  // a's corner k is b's corner in_b[k]
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (a.ids[i] == b.ids[j]) {
        in_b[i] = j;
        ++shared;
      }
    }
  }
  if (shared == 0) return disjoint_triangles_meet(a.p, b.p);
  if (shared == 3) return true;
  // The corners each keeps to itself.
  std::array<int, 2> own_a{}, own_b{};
  int na = 0, nb = 0;
  for (int i = 0; i < 3; ++i)
    if (in_b[i] < 0) own_a[na++] = i;
  for (int j = 0; j < 3; ++j)
    if (std::find(in_b.begin(), in_b.end(), j) == in_b.end()) own_b[nb++] = j;
  if (shared == 1) {
    const int v = in_b[0] >= 0 ? 0 : in_b[1] >= 0 ? 1 : 2;
    return fans_meet(a.p[v], a.p[own_a[0]], a.p[own_a[1]], b.p[own_b[0]], b.p[own_b[1]]);
  }
  int u = -1, w = -1;
  for (int i = 0; i < 3; ++i) {
    if (in_b[i] < 0) continue;
    (u < 0 ? u : w) = i;
  }
  return folded_flat(a.p[u], a.p[w], a.p[own_a[0]], b.p[own_b[0]]);
}

}  // namespace seat
