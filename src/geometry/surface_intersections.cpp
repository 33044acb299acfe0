// Self-intersections of a quad surface under both of its triangulations
// (docs/subdivide.md, "Never a broken surface").
#include "geometry/surface_intersections.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "geometry/box_tree.h"
#include "geometry/triangle_geometry.h"

namespace seat {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// A triangle's unit normal, or false for a (near) zero-area one.
bool unit_normal(const Vector3d& a, const Vector3d& b, const Vector3d& c, Vector3d& n) {
  const Vector3d m = (b - a).cross(c - a);
  const double size =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  if (!(m.norm() > 1e-14 * size)) return false;
  n = m.normalized();
  return true;
}

double snap(double x, double tolerance) { return std::abs(x) <= tolerance ? 0.0 : x; }

int sign_of(double x, double tolerance) { return x > tolerance ? 1 : x < -tolerance ? -1 : 0; }

// The 2-D frame of a plane: drop the normal's largest axis.
struct Drop {
  int u, v;
  explicit Drop(const Vector3d& n) {
    const Vector3d m = n.cwiseAbs();
    const int drop = m.x() >= m.y() && m.x() >= m.z() ? 0 : m.y() >= m.z() ? 1 : 2;
    u = (drop + 1) % 3;
    v = (drop + 2) % 3;
  }
  Vector2d operator()(const Vector3d& p) const { return Vector2d(p[u], p[v]); }
};

// Sign of the turn p q r, zero within tolerance of the line p q.
int turn(const Vector2d& p, const Vector2d& q, const Vector2d& r, double tolerance) {
  const double cross = (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  return sign_of(cross, tolerance * std::max((q - p).norm(), 1e-300));
}

bool on_segment(const Vector2d& p, const Vector2d& q, const Vector2d& r, double tolerance) {
  return turn(p, q, r, tolerance) == 0 && (r - p).dot(q - p) >= -tolerance * (q - p).norm() &&
         (r - q).dot(p - q) >= -tolerance * (q - p).norm();
}

bool segments_meet(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d,
                   double tol) {
  const int o1 = turn(a, b, c, tol), o2 = turn(a, b, d, tol);
  const int o3 = turn(c, d, a, tol), o4 = turn(c, d, b, tol);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment(a, b, c, tol) || on_segment(a, b, d, tol) || on_segment(c, d, a, tol) ||
         on_segment(c, d, b, tol);
}

bool in_triangle(const Vector2d& p, const Vector2d& a, const Vector2d& b, const Vector2d& c,
                 double tol) {
  const int s = turn(a, b, c, 0.0);
  if (s == 0) return false;
  return turn(a, b, p, tol) * s >= 0 && turn(b, c, p, tol) * s >= 0 && turn(c, a, p, tol) * s >= 0;
}

// Coplanar triangles (v, a, b) and (v, c, d) sharing v, in 2-D: overlap
// beyond v when an edge opposite v meets the other triangle, a corner lies
// in it, or their angular sectors at v overlap.
bool sectors_overlap(const Vector2d& v, const Vector2d& a, const Vector2d& b, const Vector2d& c,
                     const Vector2d& d, double tol) {
  if (segments_meet(a, b, c, d, tol) || in_triangle(c, v, a, b, tol) ||
      in_triangle(d, v, a, b, tol) || in_triangle(a, v, c, d, tol) || in_triangle(b, v, c, d, tol))
    return true;
  const int s1 = turn(v, a, b, 0.0), s2 = turn(v, c, d, 0.0);
  auto inside = [&](const Vector2d& x, const Vector2d& p, const Vector2d& q, int s) {
    return turn(v, p, x, tol) == s && turn(v, x, q, tol) == s;
  };
  if (inside(c, a, b, s1) || inside(d, a, b, s1) || inside(a, c, d, s2) || inside(b, c, d, s2))
    return true;
  for (const Vector2d* x : {&a, &b})
    for (const Vector2d* y : {&c, &d})
      if (turn(v, *x, *y, tol) == 0 && (*x - v).dot(*y - v) > 0) return true;
  return false;
}

// Closed segment p q against closed triangle (a, b, c) of unit normal n.
bool segment_meets_triangle(const Vector3d& p, const Vector3d& q, const Vector3d& a,
                            const Vector3d& b, const Vector3d& c, const Vector3d& n, double tol) {
  const double sp = snap(n.dot(p - a), tol), sq = snap(n.dot(q - a), tol);
  if (sp * sq > 0) return false;
  const Drop drop(n);
  if (sp == 0 && sq == 0) {
    const Vector2d p2 = drop(p), q2 = drop(q), a2 = drop(a), b2 = drop(b), c2 = drop(c);
    return in_triangle(p2, a2, b2, c2, tol) || in_triangle(q2, a2, b2, c2, tol) ||
           segments_meet(p2, q2, a2, b2, tol) || segments_meet(p2, q2, b2, c2, tol) ||
           segments_meet(p2, q2, c2, a2, tol);
  }
  const Vector3d x = sp == 0 ? p : sq == 0 ? q : p + (sp / (sp - sq)) * (q - p);
  const Vector3d corners[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const Vector3d e = corners[(k + 1) % 3] - corners[k];
    if (e.cross(x - corners[k]).dot(n) < -tol * e.norm()) return false;
  }
  return true;
}

}  // namespace

bool triangles_fold(const Vector3d& u, const Vector3d& w, const Vector3d& a, const Vector3d& b,
                    double tolerance) {
  Vector3d n;
  if (!unit_normal(u, w, a, n)) return false;
  if (std::abs(n.dot(b - u)) > tolerance) return false;
  const Vector3d e = w - u;
  return e.cross(a - u).dot(e.cross(b - u)) > 0;
}

bool triangles_meet_beyond_vertex(const Vector3d& v, const Vector3d& a, const Vector3d& b,
                                  const Vector3d& c, const Vector3d& d, double tolerance) {
  Vector3d n1, n2;
  if (!unit_normal(v, a, b, n1) || !unit_normal(v, c, d, n2)) return false;
  const bool coplanar = snap(n1.dot(c - v), tolerance) == 0 && snap(n1.dot(d - v), tolerance) == 0;
  if (coplanar) {
    const Drop drop(n1);
    return sectors_overlap(drop(v), drop(a), drop(b), drop(c), drop(d), tolerance);
  }
  // Off one plane, their common part starts at v along the planes' line and
  // ends where it leaves one of them: on the edge opposite v.
  return segment_meets_triangle(a, b, v, c, d, n2, tolerance) ||
         segment_meets_triangle(c, d, v, a, b, n1, tolerance);
}

namespace {

// A quad's four triangles, as corner numbers: the 0-2 split, then the 1-3 split.
constexpr int kTriangles[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 1, 3}, {1, 2, 3}};

bool triangles_meet(const std::vector<Vector3d>& x, const std::array<uint32_t, 3>& s,
                    const std::array<uint32_t, 3>& t, double tol) {
  int shared = 0, si[3], ti[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (s[i] == t[j]) {
        si[shared] = i;
        ti[shared] = j;
        ++shared;
      }
  if (shared == 0)
    return triangles_intersect(x[s[0]], x[s[1]], x[s[2]], x[t[0]], x[t[1]], x[t[2]], tol);
  if (shared == 1) {
    const int i = si[0], j = ti[0];
    return triangles_meet_beyond_vertex(x[s[i]], x[s[(i + 1) % 3]], x[s[(i + 2) % 3]],
                                        x[t[(j + 1) % 3]], x[t[(j + 2) % 3]], tol);
  }
  if (shared == 2)
    return triangles_fold(x[s[si[0]]], x[s[si[1]]], x[s[3 - si[0] - si[1]]],
                          x[t[3 - ti[0] - ti[1]]], tol);
  return true;  // the same triangle twice
}

double cross2(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool turns_left(const Vector2d& a, const Vector2d& b) {
  return cross2(a, b) > 1e-12 * a.norm() * b.norm();
}

// e strictly outside the closed sector from d_next counter-clockwise to
// d_prev (a convex corner's interior, under 180 degrees).
bool outside_sector(const Vector2d& d_next, const Vector2d& d_prev, const Vector2d& e) {
  return turns_left(e, d_next) || turns_left(d_prev, e);
}

// A sound shortcut for neighbours (docs/subdivide.md, "Never a broken
// surface"): two quads that share a vertex or an edge, whose eight triangles
// all face n (the sum of their normals) and whose projections along n are
// convex and lie on either side of the shared edge, or in sectors apart at
// the shared vertex, are the graph of one function over the plane of n, so
// no two of their triangles meet but where they share. False means "not
// shown", and the exact tests decide.
bool neighbours_apart(const std::vector<Vector3d>& x, const std::array<uint32_t, 4>& p,
                      const std::array<uint32_t, 4>& q) {
  const Vector3d np = (x[p[2]] - x[p[0]]).cross(x[p[3]] - x[p[1]]);
  const Vector3d nq = (x[q[2]] - x[q[0]]).cross(x[q[3]] - x[q[1]]);
  if (!(np.norm() > 0 && nq.norm() > 0)) return false;
  const Vector3d n = (np.normalized() + nq.normalized()).normalized();
  if (!n.allFinite()) return false;
  for (const std::array<uint32_t, 4>* quad : {&p, &q})
    for (const auto& t : kTriangles) {
      const Vector3d m =
          (x[(*quad)[t[1]]] - x[(*quad)[t[0]]]).cross(x[(*quad)[t[2]]] - x[(*quad)[t[0]]]);
      if (!(m.dot(n) > 1e-9 * m.norm())) return false;
    }
  const Vector3d u = n.unitOrthogonal(), w = n.cross(u);
  auto at = [&](uint32_t v) { return Vector2d(x[v].dot(u), x[v].dot(w)); };
  int ip[2], iq[2], shared = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (p[i] == q[j]) {
        if (shared == 2) return false;
        ip[shared] = i;
        iq[shared] = j;
        ++shared;
      }
  if (shared == 0) return false;
  if (shared == 1) {
    const Vector2d v = at(p[ip[0]]);
    const Vector2d pn = at(p[(ip[0] + 1) % 4]) - v, pp = at(p[(ip[0] + 3) % 4]) - v;
    const Vector2d qn = at(q[(iq[0] + 1) % 4]) - v, qp = at(q[(iq[0] + 3) % 4]) - v;
    return outside_sector(pn, pp, qn) && outside_sector(pn, pp, qp) && outside_sector(qn, qp, pn) &&
           outside_sector(qn, qp, pp);
  }
  const Vector2d a = at(p[ip[0]]), e = at(p[ip[1]]) - a;
  int p_side = 0, q_side = 0;
  for (int k = 0; k < 4; ++k) {
    if (k != ip[0] && k != ip[1])
      p_side += turns_left(e, at(p[k]) - a) ? 1 : turns_left(at(p[k]) - a, e) ? -1 : 0;
    if (k != iq[0] && k != iq[1])
      q_side += turns_left(e, at(q[k]) - a) ? 1 : turns_left(at(q[k]) - a, e) ? -1 : 0;
  }
  return (p_side == 2 && q_side == -2) || (p_side == -2 && q_side == 2);
}

bool quads_meet(const std::vector<Vector3d>& x, const std::array<uint32_t, 4>& p,
                const std::array<uint32_t, 4>& q, double tol) {
  if (neighbours_apart(x, p, q)) return false;
  for (const auto& a : kTriangles) {
    const std::array<uint32_t, 3> s = {p[a[0]], p[a[1]], p[a[2]]};
    for (const auto& b : kTriangles) {
      const std::array<uint32_t, 3> t = {q[b[0]], q[b[1]], q[b[2]]};
      if (triangles_meet(x, s, t, tol)) return true;
    }
  }
  return false;
}

bool quad_folds(const std::vector<Vector3d>& x, const std::array<uint32_t, 4>& q, double tol) {
  return triangles_fold(x[q[0]], x[q[2]], x[q[1]], x[q[3]], tol) ||
         triangles_fold(x[q[1]], x[q[3]], x[q[0]], x[q[2]], tol);
}

}  // namespace

SurfaceIntersections find_surface_intersections(const std::vector<Vector3d>& x,
                                                const std::vector<std::array<uint32_t, 4>>& quads,
                                                double tolerance) {
  SurfaceIntersections out;
  const uint32_t n = static_cast<uint32_t>(quads.size());
  std::vector<Box3> boxes(n);
  for (uint32_t f = 0; f < n; ++f) {
    for (uint32_t k : quads[f]) boxes[f].extend(x[k]);
    boxes[f].inflate(tolerance);
  }
  std::vector<uint8_t> involved(n, 0);
  for (uint32_t f = 0; f < n; ++f)
    if (quad_folds(x, quads[f], tolerance)) {
      involved[f] = 1;
      ++out.folded_quads;
    }
  // Sweep along x: by low x (index breaks ties), each quad against those
  // that start before it ends.
  std::vector<uint32_t> order(n);
  for (uint32_t f = 0; f < n; ++f) order[f] = f;
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return boxes[a].lo.x() < boxes[b].lo.x() || (boxes[a].lo.x() == boxes[b].lo.x() && a < b);
  });
  for (size_t i = 0; i < order.size(); ++i) {
    const uint32_t a = order[i];
    for (size_t j = i + 1; j < order.size() && boxes[order[j]].lo.x() <= boxes[a].hi.x(); ++j) {
      const uint32_t b = order[j];
      if (!boxes[a].overlaps(boxes[b]) || !quads_meet(x, quads[a], quads[b], tolerance)) continue;
      ++out.quad_pairs;
      involved[a] = involved[b] = 1;
    }
  }
  for (uint32_t f = 0; f < n; ++f)
    if (involved[f]) out.quads.push_back(f);
  return out;
}

}  // namespace seat
