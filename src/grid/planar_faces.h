// Planar supporting faces (docs/template.md, "Planar supporting faces"): a
// host triangulates each quad (grid/triangulated_validity.h), and a
// supporting face that is not planar is two triangles at an angle, not the
// plane it was fitted to. The grid's vertices move as little as they can
// (least squares) until every SEAT_FACE_SUPPORT face is planar within half
// of the 1 % the metrics allow them.
#pragma once

#include <Eigen/Core>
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
struct PlanarizeOptions {
  // Per grid vertex, the unit line it may move along (a zero one holds
  // it), or null for any direction.
  const std::vector<Eigen::Vector3d>* directions = nullptr;
  // Each step shortened (halved, a few times) until it takes no vertex
  // below the lowest height and makes no convex face non-convex; a step
  // that breaks the grid even so is taken whole, and its pin round follows.
  bool shorten_steps = false;
};

PlanarizeReport planarize_support_faces(SeatGrid& grid, const std::vector<uint8_t>* pinned,
                                        const std::vector<double>* costs = nullptr,
                                        const PlanarizeOptions& options = {});

// Per grid vertex, the mean of the fitted normals (grid.planes) of the
// supporting faces at it, unit; zero at a vertex of none. A face's support
// is measured on its fitted plane, within its corners' outline on that
// plane (docs/metrics.md, "Total support"): a corner moved along the
// plane's normal leaves that outline where it was.
std::vector<Eigen::Vector3d> support_normals(const SeatGrid& grid);

}  // namespace seat
