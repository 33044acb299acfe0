// Thesis 5.4.1, "Vertex importance weights" and "Border weights".
#include "optimize/energy_weights.h"

namespace seat {
namespace {

bool is_primary(const GridFace& f) {
  return f.kind == SEAT_FACE_SUPPORT || f.kind == SEAT_FACE_ARMREST;
}

}  // namespace

EnergyWeights energy_weights(const SeatGrid& g) {
  EnergyWeights w;
  const size_t vertices = g.vertices.size(), faces = g.faces.size();
  w.importance.assign(vertices, kMinimalImportance);
  w.laplacian.assign(vertices, 1.0);
  w.regular_angle.assign(faces, 1.0);
  w.max_angle.assign(faces, 1.0);
  w.planarity.assign(faces, 0.0);
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      const size_t f = static_cast<size_t>(r) * g.cols + c;
      // The faces a host's triangles must keep flat (docs/optimize.md).
      if (g.faces[f].kind == SEAT_FACE_SUPPORT) w.planarity[f] = 1.0;
      if (is_primary(g.faces[f])) {
        for (uint32_t v : g.quad(r, c)) w.importance[v] += kPrimaryImportance;
      }
      const bool outer_row = r == 0 || r + 1 == g.rows;
      const bool outer_col = c == 0 || c + 1 == g.cols;
      if (outer_row && outer_col) {
        w.regular_angle[f] = 0.0;
      } else if (outer_row || outer_col) {
        w.regular_angle[f] = kOuterRingRegularWeight;
      }
    }
  }
  for (uint32_t r = 0; r <= g.rows; ++r) {
    for (uint32_t c = 0; c <= g.cols; ++c) {
      if (r == 0 || c == 0 || r == g.rows || c == g.cols) {
        w.laplacian[g.vertex_index(r, c)] = kOuterLoopLaplacianWeight;
      }
    }
  }
  return w;
}

}  // namespace seat
