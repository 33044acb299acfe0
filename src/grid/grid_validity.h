// The grid's validity (docs/metrics.md, "Validity"; seat.h SEAT_INVALID_*):
// short edges, non-convex quads, and faces that share no vertex yet
// intersect.
#pragma once

#include <cstdint>

#include "grid/seat_grid.h"

namespace seat {

struct GridValidity {
  uint32_t validity = 0;  // SEAT_INVALID_* bits
  uint32_t self_intersecting_faces = 0;
  uint32_t non_convex_faces = 0;
  uint32_t short_edges = 0;
  double min_edge_length = 0;  // the shortest grid edge; 0 without edges
};

GridValidity check_grid_validity(const SeatGrid& grid, double min_edge_length);

}  // namespace seat
