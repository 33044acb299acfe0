// The grid's validity (docs/metrics.md, "Validity"; seat.h SEAT_INVALID_*):
// short edges, non-convex quads, and faces that share no vertex yet
// intersect.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "grid/seat_grid.h"

namespace seat {

struct GridValidity {
  uint32_t validity = 0;  // SEAT_INVALID_* bits
  uint32_t self_intersecting_faces = 0;
  uint32_t non_convex_faces = 0;
  uint32_t short_edges = 0;
  double min_edge_length = 0;          // the shortest grid edge; 0 without edges
  std::vector<uint32_t> broken_faces;  // check_surface_validity only: every quad at fault
};

GridValidity check_grid_validity(const SeatGrid& grid, double min_edge_length);

// Whether q is a convex quad: every corner turns the same way about the
// best-fit normal (docs/metrics.md, "Validity").
bool quad_is_convex(const std::array<Eigen::Vector3d, 4>& q);

// The smooth surface's validity (docs/subdivide.md, "Never a broken
// surface"): stricter than the grid's, as a host triangulates it either
// way. Self-intersection: any two of its quads' triangles, under either
// diagonal, that meet other than where they share a vertex or an edge, or a
// quad whose two triangles fold onto each other (geometry/
// surface_intersections.h); self_intersecting_faces counts the quads
// involved. Non-convex and short edges as for the grid. The faces outside
// the grid (the initial model's armrests) are the control mesh's and are
// not part of it.
GridValidity check_surface_validity(const SeatGrid& surface, double min_edge_length);

}  // namespace seat
