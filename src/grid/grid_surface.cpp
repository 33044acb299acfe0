// A seat grid as a quad surface (docs/metrics.md, "The seat's solid").
#include "grid/grid_surface.h"

namespace seat {

QuadSurface grid_surface(const SeatGrid& grid) {
  QuadSurface s;
  s.vertices = grid.vertices;
  s.quads.reserve(grid.rows * grid.cols);
  for (uint32_t r = 0; r < grid.rows; ++r) {
    for (uint32_t c = 0; c < grid.cols; ++c) s.quads.push_back(grid.quad(r, c));
  }
  for (const GridFace& f : grid.faces) s.closed = s.closed || f.kind == SEAT_FACE_GROUND;
  if (grid.rows > 0 && grid.cols > 0) {
    for (uint32_t c = 0; c < grid.cols; ++c) s.boundary.push_back(grid.vertex_index(0, c));
    for (uint32_t r = 0; r < grid.rows; ++r) s.boundary.push_back(grid.vertex_index(r, grid.cols));
    for (uint32_t c = grid.cols; c > 0; --c) s.boundary.push_back(grid.vertex_index(grid.rows, c));
    for (uint32_t r = grid.rows; r > 0; --r) s.boundary.push_back(grid.vertex_index(r, 0));
  }
  s.floor_z = grid.floor_z;
  return s;
}

}  // namespace seat
