// The refinement rings (thesis 4.3.4, Algorithm 6.7: ExtrudeBorders,
// AddGroundBorderFaces, RearrangeBorderVerts): one ring of faces extruded
// outwards from the fitted grid by the border width, then one ring down to a
// rectangle on the floor whose vertices are spread so that every ground face
// stays a convex quad.
#pragma once

#include "grid/seat_grid.h"

namespace seat {

// A ring of faces around the grid, each boundary vertex moved outwards along
// its row or column line (corners along both) by width.
SeatGrid extrude_border_ring(const SeatGrid& grid, double width);

// A ring whose outer vertices lie on the floor (z = min(grid.floor_z, lowest
// vertex)) on the axis-aligned rectangle around the grid's footprint. Along
// each side they keep the order of the vertices above them, at least
// min_spacing apart: a small quadratic programme solved exactly (isotonic
// regression with bounds). The rectangle's back edge stands behind a back
// that leans forward over the seat (docs/template.md, "The back skirt").
SeatGrid add_ground_ring(const SeatGrid& grid, double min_spacing);

}  // namespace seat
