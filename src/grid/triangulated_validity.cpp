// Self-intersection of a quad mesh over both triangulations of every quad
// (docs/metrics.md, "Validity"), with exact predicates.
#include "grid/triangulated_validity.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "geometry/box_tree.h"
#include "geometry/exact_triangles.h"

namespace seat {
namespace {

struct SplitQuad {
  std::array<IndexedTriangle, 4> triangles;  // abc, acd (one split), abd, bcd (the other)
  std::array<Box3, 4> boxes;
  std::array<bool, 4> area{};  // false: a zero-area triangle (its quad is not convex)
  Box3 box;
};

SplitQuad split_quad(const std::vector<Eigen::Vector3d>& v, const std::array<uint32_t, 4>& q) {
  static constexpr int kCorners[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 1, 3}, {1, 2, 3}};
  SplitQuad s;
  for (int t = 0; t < 4; ++t) {
    IndexedTriangle& tri = s.triangles[t];
    for (int k = 0; k < 3; ++k) {
      tri.ids[k] = q[kCorners[t][k]];
      tri.p[k] = v[tri.ids[k]];
      s.boxes[t].extend(tri.p[k]);
    }
    s.area[t] = (tri.p[1] - tri.p[0]).cross(tri.p[2] - tri.p[0]).squaredNorm() > 0;
    s.box.extend(s.boxes[t]);
  }
  return s;
}

// The triangle pairs of two faces that meet; for one face with itself, the
// two halves of each split.
uint32_t meeting_pairs(const SplitQuad& a, const SplitQuad& b, bool same) {
  static constexpr int kHalves[2][2] = {{0, 1}, {2, 3}};
  uint32_t hits = 0;
  if (same) {
    for (const auto& h : kHalves) {
      if (a.area[h[0]] && a.area[h[1]] &&
          triangles_meet_exact(a.triangles[h[0]], a.triangles[h[1]]))
        ++hits;
    }
    return hits;
  }
  for (int i = 0; i < 4; ++i) {
    if (!a.area[i] || !a.boxes[i].overlaps(b.box)) continue;
    for (int j = 0; j < 4; ++j) {
      if (!b.area[j] || !a.boxes[i].overlaps(b.boxes[j])) continue;
      if (triangles_meet_exact(a.triangles[i], b.triangles[j])) ++hits;
    }
  }
  return hits;
}

}  // namespace

TriangulatedIntersections find_triangulated_intersections(
    const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<uint32_t, 4>>& quads,
    const Progress* progress) {
  TriangulatedIntersections out;
  const uint32_t faces = static_cast<uint32_t>(quads.size());
  std::vector<SplitQuad> split;
  split.reserve(faces);
  for (const auto& q : quads) split.push_back(split_quad(vertices, q));
  // Sweep along x: boxes sorted by their low x (index as tie-break), each
  // compared only with those that start before it ends; the pair order is fixed.
  std::vector<uint32_t> order(faces);
  for (uint32_t f = 0; f < faces; ++f) order[f] = f;
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    const double xa = split[a].box.lo.x(), xb = split[b].box.lo.x();
    return xa < xb || (xa == xb && a < b);
  });
  std::vector<uint8_t>& involved = out.involved;
  involved.assign(faces, 0);
  for (size_t i = 0; i < order.size(); ++i) {
    check_cancel(progress);
    const SplitQuad& a = split[order[i]];
    uint32_t self = meeting_pairs(a, a, true);
    if (self > 0) {
      out.triangle_pairs += self;
      involved[order[i]] = 1;
    }
    for (size_t j = i + 1; j < order.size(); ++j) {
      const SplitQuad& b = split[order[j]];
      if (b.box.lo.x() > a.box.hi.x()) break;
      if (!a.box.overlaps(b.box)) continue;
      const uint32_t hits = meeting_pairs(a, b, false);
      if (hits == 0) continue;
      out.triangle_pairs += hits;
      ++out.face_pairs;
      involved[order[i]] = involved[order[j]] = 1;
    }
  }
  for (uint8_t x : involved) out.faces += x;
  return out;
}

double quad_planarity(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& d) {
  const Eigen::Vector3d d1 = c - a, d2 = d - b;
  const Eigen::Vector3d w = d1.cross(d2);
  const double mean = 0.5 * (d1.norm() + d2.norm());
  if (!(mean > 0)) return 0.0;
  double distance = 0;
  if (w.norm() > 0) {
    distance = std::abs((b - a).dot(w)) / w.norm();
  } else if (d1.norm() > 0) {
    distance = (b - a).cross(d1).norm() / d1.norm();
  }
  return distance / mean;
}

}  // namespace seat
