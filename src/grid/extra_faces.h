// The faces outside the grid (seat.h, "Faces outside the grid"): the initial
// model's detached armrests (thesis 4.2.4) as the metrics measure them and as
// the ABI hands them out. The fit builds them (fit/detached_armrests.h); every
// later stage reads them through this description of their layout.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "grid/seat_grid.h"

namespace seat {

// The connector and the armrest as an open 2 x 1 grid (row 0 the connector
// from the seat's edge to the armrest's inner edge, row 1 the armrest, each
// normal towards the body) at the grid's current vertices: the metrics
// measure it as they do the grid.
SeatGrid detached_sheet(const SeatGrid& grid, const DetachedArmrest& armrest);

// The faces outside the grid as seat.h hands them out: the armrests'
// corners numbered on from the grid's vertices, and per armrest its
// connector quad, then its own.
struct ExtraFaces {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<uint32_t, 4>> quads;
  std::vector<GridFace> faces;
};
ExtraFaces extra_faces(const SeatGrid& grid);

}  // namespace seat
