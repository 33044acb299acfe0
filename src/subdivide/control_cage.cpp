// The control cage (docs/subdivide.md, "The cage").
#include "subdivide/control_cage.h"

#include <algorithm>
#include <cmath>

#include "subdivide/limit_stencils.h"

namespace seat {
namespace {

bool has_ground_ring(const SeatGrid& grid) {
  for (const GridFace& f : grid.faces)
    if (f.kind == SEAT_FACE_GROUND) return true;
  return false;
}

SeatGrid refined_grid(const SeatGrid& g) {
  SeatGrid out = g;
  out.rows = 2 * g.rows;
  out.cols = 2 * g.cols;
  const SparseRows refine = refine_once(g.rows, g.cols);
  out.vertices.assign(refine.rows(), Eigen::Vector3d::Zero());
  for (Eigen::Index k = 0; k < refine.outerSize(); ++k)
    for (SparseRows::InnerIterator it(refine, k); it; ++it)
      out.vertices[k] += it.value() * g.vertices[it.col()];
  out.faces.assign(size_t{out.rows} * out.cols, GridFace());
  for (uint32_t r = 0; r < out.rows; ++r)
    for (uint32_t c = 0; c < out.cols; ++c) out.faces[r * out.cols + c] = g.face(r / 2, c / 2);
  return out;
}

}  // namespace

ControlCage make_control_cage(const SeatGrid& grid, bool refine) {
  ControlCage cage;
  // A detached armrest's connector hangs on two grid vertices, which the
  // refinement would move: such a grid (the initial model's strip) is its
  // own cage.
  refine = refine && grid.detached.empty();
  cage.grid = refine ? refined_grid(grid) : grid;
  const uint32_t step = refine ? 2 : 1;
  for (uint32_t r = 0; r < cage.grid.rows; ++r)
    for (uint32_t c = 0; c < cage.grid.cols; ++c)
      cage.grid_face.push_back((r / step) * grid.cols + c / step);
  cage.locked = has_ground_ring(grid) ? outer_ring(cage.grid)
                                      : std::vector<uint8_t>(cage.grid.vertices.size(), 0);
  for (size_t v = 0; v < cage.locked.size(); ++v)
    if (cage.locked[v] && has_ground_ring(grid))
      cage.floor_z = std::isinf(cage.floor_z) ? cage.grid.vertices[v].z()
                                              : std::min(cage.floor_z, cage.grid.vertices[v].z());
  for (const DetachedArmrest& a : cage.grid.detached)
    for (uint32_t v : a.seat_edge) cage.locked[v] = 1;
  return cage;
}

}  // namespace seat
