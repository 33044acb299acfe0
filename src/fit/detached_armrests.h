// The initial model's armrests (thesis 4.2.4, figure 4.3): each forearm's
// rectangle (fit_armrest, as for the advanced model) kept apart from the
// strip and joined to the seat face by one non-planar connector face,
// "inserted" only when the path from the armrest to the seat face is free of
// the body. Outside the grid: SeatGrid::detached, and for the ABI the faces
// outside the grid of seat.h.
#pragma once

#include <array>
#include <vector>

#include "body/posed_body.h"
#include "fit/armrests.h"
#include "fit/seat_grid.h"

namespace seat {

// Joins each accepted fit (left, right) to the seat face of grid (the
// finished grid, rings and all) unless its connector or the rectangle would
// cut the body beyond the softness; sets the structure bits of those joined.
void attach_detached_armrests(const PosedBody& body, const std::vector<double>& softness,
                              const std::array<ArmrestFit, 2>& fits, SeatGrid& grid);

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
