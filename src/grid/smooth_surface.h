// The smooth seat (docs/subdivide.md): the Catmull-Clark limit surface of the
// control mesh, sampled at the vertices of its uniform refinement, as the
// weighted fitting hands it to the metrics and the ABI hands it to hosts.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "grid/seat_grid.h"

namespace seat {

// The surface's edges must be at least this long (docs/subdivide.md, "Never
// a broken surface"): a fine mesh has short edges by design; only a
// degenerate one is a fault, as the independent checker has it.
constexpr double kSurfaceMinEdgeLength = 1e-3;  // metres

struct SmoothSurface {
  // The samples as a grid: rows x cols quads, row-major, oriented towards the
  // body like the seat grid's; each face has its control face's kind, part
  // and column, and no fitted plane (plane -1).
  SeatGrid mesh;
  std::vector<Eigen::Vector3d> normals;  // per vertex: the limit normal, unit, towards the body
  std::vector<uint32_t> control_face;    // per face: the control mesh's face it lies on
  std::vector<uint8_t> locked;           // per vertex: 1 where no free control vertex moves it
  bool empty() const { return mesh.vertices.empty(); }
};

}  // namespace seat
