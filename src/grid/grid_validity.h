// The grid's validity (docs/metrics.md, "Validity"; seat.h SEAT_INVALID_*):
// short edges, non-convex quads, and faces that intersect on the triangles a
// host would make of them (grid/triangulated_validity.h), adjacent ones
// included; and how far the quads are from planar.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/progress.h"
#include "grid/seat_grid.h"

namespace seat {

struct GridValidity {
  uint32_t validity = 0;  // SEAT_INVALID_* bits
  uint32_t self_intersecting_faces = 0;
  uint32_t non_convex_faces = 0;
  uint32_t short_edges = 0;
  double min_edge_length = 0;                     // the shortest grid edge; 0 without edges
  uint32_t self_intersecting_triangle_pairs = 0;  // over both splits of every quad
  double max_planarity = 0;                       // the least planar quad (quad_planarity)
  double max_support_planarity = 0;               // ... of the SEAT_FACE_SUPPORT faces
  std::vector<uint8_t> intersecting;   // per face, the grid's first: 1 when it intersects another
  std::vector<uint32_t> broken_faces;  // check_surface_validity only: every quad at fault
};

// progress (optional): cancel points in the exact pair test (docs/cancel.md).
GridValidity check_grid_validity(const SeatGrid& grid, double min_edge_length,
                                 const Progress* progress = nullptr);

// Whether a quad (corners in order) is convex, as the validity judges it.
bool is_convex(const std::array<Eigen::Vector3d, 4>& quad);

// The smooth surface's validity (docs/subdivide.md, "Never a broken
// surface"): the grid's test (grid/triangulated_validity.h: either diagonal
// of every quad, faces sharing a vertex included), non-convex quads and
// short edges as for the grid, and every quad at fault listed. The faces
// outside the grid (the initial model's armrests) are the control mesh's and
// are not part of it.
GridValidity check_surface_validity(const SeatGrid& surface, double min_edge_length,
                                    const Progress* progress = nullptr);

}  // namespace seat
