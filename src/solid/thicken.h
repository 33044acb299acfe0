// Thickening an oriented triangle surface into a solid (docs/solid.md): the
// surface, its offset by the thickness away from the side it faces, and a
// rim along the boundary between the two.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "solid/triangle_mesh.h"

namespace seat {

// How far and which way each vertex moves per unit of thickness. The way is
// the unit d that leaves every face around the vertex most clearly, the
// largest least cosine m = min_f d . n_f (the point of the convex hull of
// the faces' unit normals nearest the origin, normalised; m is its length),
// so the offset vertex lies on the outer side of all their planes where a
// mean normal would not at a folded quad. It moves 1 / max(m, 1/2) along d:
// at least the thickness from each of those planes where they meet at up to
// 60 degrees from d, 2 m of it at sharper creases.
struct OffsetDirections {
  std::vector<Eigen::Vector3d> offset;  // per vertex, per unit of thickness
  // A vertex whose faces' normals surround the origin (m <= 0): no way leaves
  // them all, so no thickness works. kNoVertex where there is none.
  static constexpr uint32_t kNoVertex = std::numeric_limits<uint32_t>::max();
  uint32_t stuck_vertex = kNoVertex;
};
OffsetDirections offset_directions(const TriangleMesh& surface);

// The surface's smallest radius of curvature on the side the offset goes to,
// measured along its edges: for edge e = x_j - x_i with offsets o_i, o_j,
// r = |e|^2 / ((o_j - o_i) . e) where that is positive (a circle of radius r
// with its normals as offsets gives exactly r). An offset by t moves the
// edge's ends towards each other by t / r of its length: it collapses at r.
struct TightestBend {
  double radius = std::numeric_limits<double>::infinity();  // infinity: nothing bends that way
  uint32_t from = 0, to = 0;                                // the edge's vertices
};
TightestBend tightest_bend(const TriangleMesh& surface,
                           const std::vector<Eigen::Vector3d>& offsets);

// The solid of thickness t: vertices 0..V-1 the surface's, V..2V-1 their
// offsets x - t o; the surface's triangles as they are (facing out of the
// solid, as they faced), the offset's reversed, and two triangles along each
// boundary edge. The surface's boundary edges are its directed edges that
// no other triangle uses the other way.
TriangleMesh thicken(const TriangleMesh& surface, const std::vector<Eigen::Vector3d>& offsets,
                     double t);

// Offset triangles that face the same way as their surface triangle instead
// of the opposite way: the offset folded over there.
uint64_t count_flipped_offsets(const TriangleMesh& surface, const TriangleMesh& solid);

}  // namespace seat
