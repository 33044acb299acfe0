// A seat grid as the geometry layer's surface queries take it
// (geometry/seat_surface_query.h; docs/metrics.md, "The seat's solid").
#pragma once

#include "geometry/seat_surface_query.h"
#include "grid/seat_grid.h"

namespace seat {

// Face f = r cols + c becomes quad f (so triangles 2 f and 2 f + 1), the
// boundary loop runs round the grid's outermost vertices, and a grid with a
// ground face is closed.
QuadSurface grid_surface(const SeatGrid& grid);

}  // namespace seat
