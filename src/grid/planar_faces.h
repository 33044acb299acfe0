// Planar supporting faces (docs/template.md, "Planar supporting faces"): a
// host triangulates each quad (grid/triangulated_validity.h), and a
// supporting face that is not planar is two triangles at an angle, not the
// plane it was fitted to. The grid's vertices move as little as they can
// (least squares) until every SEAT_FACE_SUPPORT face is planar within half
// of the 1 % the metrics allow them.
#pragma once

#include <cstdint>
#include <vector>

#include "grid/seat_grid.h"

namespace seat {

struct PlanarizeReport {
  uint32_t iterations = 0;
  double before = 0, after = 0;  // the worst supporting face's quad_planarity
  double largest_move = 0;       // metres, the farthest any vertex moved
};

// pinned: per grid vertex, 1 where it may not move (the floor ring), or
// null. Faces none of whose corners may move are left as they are. costs:
// per grid vertex, at least 1, what moving it a metre costs (the squared
// moves are weighted by it), or null for 1 everywhere. No free vertex
// ends below the floor (grid.floor_z) or, with a pinned ring, below the
// ring's highest vertex; one the projection took there is pinned.
PlanarizeReport planarize_support_faces(SeatGrid& grid, const std::vector<uint8_t>* pinned,
                                        const std::vector<double>* costs = nullptr);

}  // namespace seat
