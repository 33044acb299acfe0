// A seat grid's topology as OpenSubdiv's refiner (docs/subdivide.md,
// "Stencils"). Internal: only the stencil code and its tests include
// OpenSubdiv's headers; nothing of it reaches seat.h.
#pragma once

#include <opensubdiv/far/topologyRefiner.h>
#include <cstdint>
#include <memory>

namespace seat {

// Face r cols + c is the quad v(r, c), v(r + 1, c), v(r + 1, c + 1),
// v(r, c + 1) (one ptex face each); Catmull-Clark, the boundary interpolated
// (VTX_BOUNDARY_EDGE_AND_CORNER: the default, VTX_BOUNDARY_NONE, drops every
// boundary face from the limit surface). Throws SEAT_ERR_INTERNAL for an
// empty grid or when OpenSubdiv rejects it.
std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> grid_refiner(uint32_t rows, uint32_t cols);

}  // namespace seat
