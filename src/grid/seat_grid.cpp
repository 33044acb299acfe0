// The seat grid's own questions (docs/architecture.md, "Layers").
#include "grid/seat_grid.h"

namespace seat {

std::vector<uint8_t> outer_ring(const SeatGrid& g) {
  std::vector<uint8_t> pinned(g.vertices.size(), 0);
  for (uint32_t k = 0; k <= g.rows; ++k) {
    for (uint32_t j = 0; j <= g.cols; ++j) {
      if (k == 0 || j == 0 || k == g.rows || j == g.cols) pinned[g.vertex_index(k, j)] = 1;
    }
  }
  return pinned;
}

}  // namespace seat
