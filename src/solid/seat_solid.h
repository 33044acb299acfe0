// The printable solid of a seat (docs/solid.md): the seat surface thickened
// away from the body into a closed, oriented, 2-manifold triangle mesh with
// no self-intersection, or a refusal that names the largest thickness that
// works.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "geometry/box_tree.h"
#include "grid/seat_grid.h"
#include "solid/triangle_mesh.h"

namespace seat {

constexpr double kDefaultSolidThickness = 0.01;  // metres

// The surface a solid is made of, facing the body. Today the grid, each quad
// split as the metrics split it (docs/metrics.md); the one place to switch
// to the smooth surface once weighted fitting hands one out.
TriangleMesh seat_surface_mesh(const SeatGrid& grid);

struct SeatSolid {
  TriangleMesh mesh;  // facing out of the solid
  double thickness = 0;
  double volume = 0;  // m^3
  Box3 box;
  uint32_t faces_left_out = 0;  // the faces outside the grid (docs/solid.md)
};

// thickness in metres, > 0 (the params are checked before). Throws
// SEAT_ERR_OUT_OF_RANGE when the surface cannot take it, the message in the
// body's units (units_per_metre) naming the largest thickness that works,
// and SEAT_ERR_INVALID_INPUT when no thickness works.
SeatSolid make_seat_solid(const SeatGrid& grid, double thickness, double units_per_metre);

// The largest thickness (metres) make_seat_solid accepts, as its refusal
// prints it in the body's units; 0 when none works.
double largest_solid_thickness(const SeatGrid& grid, double units_per_metre);

}  // namespace seat
