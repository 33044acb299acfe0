// Thickening a surface into a solid (docs/solid.md, "Thickening").
#include "solid/thicken.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "geometry/triangle_geometry.h"

namespace seat {

namespace {

// Below it the least cosine counts as zero: the faces' normals surround the
// origin up to rounding.
constexpr double kLeastCosine = 1e-9;
// Offsets are scaled by 1 / max(m, kEvenLimit).
constexpr double kEvenLimit = 0.5;

// The point of the convex hull of `normals` nearest the origin: in 3-D it
// lies on a triangle (or edge, or point) of them, so the nearest over all
// triples, which the closest-point walk handles down to repeated corners.
Eigen::Vector3d nearest_hull_point(const std::vector<Eigen::Vector3d>& normals) {
  Eigen::Vector3d best = normals.front();
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < normals.size(); ++i)
    for (size_t j = i; j < normals.size(); ++j)
      for (size_t k = j; k < normals.size(); ++k) {
        const Eigen::Vector3d p =
            closest_on_triangle(origin, normals[i], normals[j], normals[k]).point;
        if (p.squaredNorm() < best.squaredNorm()) best = p;
      }
  return best;
}

}  // namespace

OffsetDirections offset_directions(const TriangleMesh& surface) {
  const size_t n = surface.vertices.size();
  std::vector<std::vector<Eigen::Vector3d>> around(n);
  for (const auto& t : surface.triangles) {
    const Eigen::Vector3d f = (surface.vertices[t[1]] - surface.vertices[t[0]])
                                  .cross(surface.vertices[t[2]] - surface.vertices[t[0]]);
    if (!(f.norm() > 0)) continue;
    for (uint32_t v : t) around[v].push_back(f.normalized());
  }
  OffsetDirections out;
  out.offset.assign(n, Eigen::Vector3d::Zero());
  for (uint32_t v = 0; v < n; ++v) {
    if (around[v].empty()) continue;
    const Eigen::Vector3d c = nearest_hull_point(around[v]);
    // Where the origin is inside the hull the nearest triangle point is no
    // separating direction: the least cosine itself says so.
    const Eigen::Vector3d d = c.norm() > 0 ? Eigen::Vector3d(c.normalized()) : c;
    double least = 1;
    for (const Eigen::Vector3d& f : around[v]) least = std::min(least, d.dot(f));
    if (!(least > kLeastCosine)) {
      if (out.stuck_vertex == OffsetDirections::kNoVertex) out.stuck_vertex = v;
      continue;
    }
    out.offset[v] = d / std::max(least, kEvenLimit);
  }
  return out;
}

TightestBend tightest_bend(const TriangleMesh& surface,
                           const std::vector<Eigen::Vector3d>& offsets) {
  TightestBend out;
  for (const auto& t : surface.triangles) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t i = std::min(t[k], t[(k + 1) % 3]), j = std::max(t[k], t[(k + 1) % 3]);
      const Eigen::Vector3d e = surface.vertices[j] - surface.vertices[i];
      const double bend = (offsets[j] - offsets[i]).dot(e);
      if (!(bend > 0)) continue;
      const double radius = e.squaredNorm() / bend;
      // Ties go to the lowest edge, so the message names the same one each run.
      if (radius < out.radius ||
          (radius == out.radius && std::make_pair(i, j) < std::make_pair(out.from, out.to))) {
        out = {radius, i, j};
      }
    }
  }
  return out;
}

TriangleMesh thicken(const TriangleMesh& surface, const std::vector<Eigen::Vector3d>& offsets,
                     double t) {
  const uint32_t n = static_cast<uint32_t>(surface.vertices.size());
  TriangleMesh solid;
  solid.vertices = surface.vertices;
  for (uint32_t v = 0; v < n; ++v) solid.vertices.push_back(surface.vertices[v] - t * offsets[v]);
  solid.triangles = surface.triangles;
  for (const auto& f : surface.triangles) solid.triangles.push_back({f[0] + n, f[2] + n, f[1] + n});
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  for (const auto& f : surface.triangles)
    for (int k = 0; k < 3; ++k) edges.emplace_back(f[k], f[(k + 1) % 3]);
  std::sort(edges.begin(), edges.end());
  for (const auto& f : surface.triangles) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = f[k], b = f[(k + 1) % 3];
      if (std::binary_search(edges.begin(), edges.end(), std::make_pair(b, a))) continue;
      // The rim uses b -> a (the surface has a -> b) and its offset a' -> b'.
      solid.triangles.push_back({b, a, a + n});
      solid.triangles.push_back({b, a + n, b + n});
    }
  }
  return solid;
}

uint64_t count_flipped_offsets(const TriangleMesh& surface, const TriangleMesh& solid) {
  const size_t faces = surface.triangles.size();
  uint64_t flipped = 0;
  for (size_t f = 0; f < faces; ++f) {
    const auto& s = surface.triangles[f];
    const auto& o = solid.triangles[faces + f];  // reversed
    const Eigen::Vector3d ns = (surface.vertices[s[1]] - surface.vertices[s[0]])
                                   .cross(surface.vertices[s[2]] - surface.vertices[s[0]]);
    const Eigen::Vector3d no = (solid.vertices[o[1]] - solid.vertices[o[0]])
                                   .cross(solid.vertices[o[2]] - solid.vertices[o[0]]);
    flipped += !(ns.dot(no) < 0);
  }
  return flipped;
}

}  // namespace seat
