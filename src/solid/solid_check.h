// Whether a triangle mesh is a solid a printer can take (docs/solid.md, "The
// checks"): closed, oriented and 2-manifold (every edge used once in each
// direction, every vertex's triangles one fan), no zero-area triangle, and
// no two triangles that meet where they should not, decided by the exact
// triangle test of the seat's own validity (geometry/triangle_geometry.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "solid/triangle_mesh.h"

namespace seat {

struct SolidDefects {
  uint64_t unpaired_edges = 0;        // directed edges without one reverse, or used twice
  uint64_t pinched_vertices = 0;      // vertices whose triangles form more than one fan
  uint64_t degenerate_triangles = 0;  // zero area (by triangles_intersect's rule)
  uint64_t intersecting_pairs = 0;
  std::array<uint32_t, 2> first_pair{};  // the first intersecting pair the sweep found

  bool sound() const {
    return unpaired_edges == 0 && pinched_vertices == 0 && degenerate_triangles == 0 &&
           intersecting_pairs == 0;
  }
  // "2 pairs of triangles intersect (the first: 12 and 40), 1 zero-area triangle"
  std::string words() const;
};

SolidDefects check_solid(const TriangleMesh& mesh);

// By the divergence theorem: positive when the triangles face outwards.
double enclosed_volume(const TriangleMesh& mesh);

}  // namespace seat
