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
#include "core/progress.h"
#include "fit/armrests.h"
#include "grid/seat_grid.h"

namespace seat {

// Joins each accepted fit (left, right) to the seat face of grid (the
// finished grid, rings and all) unless its connector or the rectangle would
// cut the body beyond the softness; sets the structure bits of those joined
// and marks the others SEAT_ARMREST_BLOCKED.
void attach_detached_armrests(const PosedBody& body, const std::vector<double>& softness,
                              std::array<ArmrestFit, 2>& fits, SeatGrid& grid,
                              const Progress& progress);

}  // namespace seat
