// The fitted seat (thesis 4.3 and 6.2.3): one quad grid in the
// internal frame (metres, Z up, facing -X, left at -Y), the planes it was fitted
// to and what each face is for. Built by the fit stage; the metrics and the
// later stages read it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "seat.h"

namespace seat {

struct FittedPlane {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, towards the body
  int32_t part = SEAT_PART_NONE;                      // SEAT_ROW_* or SEAT_PART_*
  int32_t column = -1;                                // 0, 1, 2; -1 for a whole-row plane
  int32_t method = SEAT_FIT_PCA;                      // SEAT_FIT_*
  double supported_weight = 0;                        // w_P, eq. 4.6
};

struct GridFace {
  int32_t kind = SEAT_FACE_CONNECTOR;  // SEAT_FACE_*
  int32_t part = SEAT_PART_NONE;
  int32_t plane = -1;   // index into SeatGrid::planes
  int32_t column = -1;  // 0..2 inside the fitted grid
};

// A detached armrest of the initial model (thesis 4.2.4): a rectangle on its
// forearm's plane and the non-planar connector face that joins its inner edge
// to the seat face's side edge. Outside the grid; it names the grid's
// vertices of that edge, so it follows them when the grid moves.
struct DetachedArmrest {
  std::array<uint32_t, 2> seat_edge{};     // grid vertex indices: front, back
  std::array<Eigen::Vector3d, 4> corners;  // front-inner, back-inner, back-outer, front-outer
  int32_t part = SEAT_PART_NONE;           // SEAT_PART_ARMREST_*
  int32_t plane = -1;                      // into SeatGrid::planes
};

// rows x cols faces, (rows + 1) x (cols + 1) vertices, row-major. Row 0 is at
// the feet (front); columns run from the person's left (-Y) to right (+Y).
// Face (r, c) is the quad v(r, c), v(r + 1, c), v(r + 1, c + 1), v(r, c + 1),
// whose normal (by the right-hand rule) faces the body.
struct SeatGrid {
  uint32_t rows = 0, cols = 0;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<GridFace> faces;
  std::vector<FittedPlane> planes;
  std::vector<DetachedArmrest> detached;  // the initial model's, added last
  uint32_t structure = 0;                 // SEAT_STRUCTURE_* bits
  uint32_t fitted_rows = 0;               // template rows kept (7, fewer for a stool)
  double floor_z = 0;                     // metres

  uint32_t vertex_index(uint32_t r, uint32_t c) const { return r * (cols + 1) + c; }
  const Eigen::Vector3d& vertex(uint32_t r, uint32_t c) const {
    return vertices[vertex_index(r, c)];
  }
  std::array<uint32_t, 4> quad(uint32_t r, uint32_t c) const {
    return {vertex_index(r, c), vertex_index(r + 1, c), vertex_index(r + 1, c + 1),
            vertex_index(r, c + 1)};
  }
  const GridFace& face(uint32_t r, uint32_t c) const { return faces[r * cols + c]; }
};

// The outermost ring of the grid's vertices, pinned (1) or free (0): the
// ground ring's, which no later stage may move.
std::vector<uint8_t> outer_ring(const SeatGrid& grid);

}  // namespace seat
