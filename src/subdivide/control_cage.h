// The control cage the weighted fitting moves (docs/subdivide.md, "The
// cage"): the seat grid itself, as in the thesis, or the grid refined once by
// Catmull-Clark, whose limit surface is the grid's own but which has four
// times the control vertices to follow two thighs and a buttock with.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "grid/seat_grid.h"

namespace seat {

struct ControlCage {
  SeatGrid grid;                    // faces keep their seat-grid face's kind, part, plane, column
  std::vector<uint8_t> locked;      // per vertex: never moved by the fit
  std::vector<uint32_t> grid_face;  // per cage face: the seat grid's face it lies in
  // The floor rectangle's height where the grid stands on a ground ring
  // (else -infinity): no surface vertex may go below it. Control vertices
  // may (a cage vertex is not on the seat: the limit surface near the locked
  // ring stays above the floor while the cage dips under it to bring the
  // surface down under the feet).
  double floor_z = -std::numeric_limits<double>::infinity();
};

// Locked: the outer vertex ring of a grid with a ground ring (the floor
// rectangle, thesis 6.2.6's vertex colours), and the seat-edge vertices a
// detached armrest's connector hangs on. A grid with detached armrests is
// never refined (its connectors name its vertices).
ControlCage make_control_cage(const SeatGrid& grid, bool refine);

}  // namespace seat
