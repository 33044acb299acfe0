// The variables of the mesh optimisation (thesis 5.3) with the base
// constraints of 5.5 built in: a grid with a ground ring keeps its outer loop
// on an axis-aligned rectangle at one height by construction. That loop is
// not stored as vertices but as
//   rectangle  [x0, log wx, y0, log wy]: the floor rectangle, x0 .. x0 + wx
//              by y0 .. y0 + wy, its widths positive by construction;
//   height     [h]: the base's one height (its limits are penalties);
//   four sides [u_0 .. u_n-1]: the n vertices between a side's corners sit at
//              the cumulative shares of the gaps exp(u_0), ..., exp(u_n-1), 1,
//              so they stay on the side, strictly in order.
// Every other vertex is a free block of three. Without a ground ring every
// vertex is free. Nothing is bounded: Ceres's trust region solver follows
// every step on a bounded problem with a projected line search, which here
// tripled the Jacobian evaluations (docs/optimize.md).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "grid/seat_grid.h"

namespace seat {

enum FloorSide : uint8_t { kFrontSide, kBackSide, kLeftSide, kRightSide };

struct VertexSource {
  enum Role : uint8_t { kFree, kCorner, kSide } role = kFree;
  uint8_t side = kFrontSide;  // kSide: which side
  uint32_t index = 0;         // kFree: its block; kSide: 1..n along the side
  bool far_x = false;         // on x = x0 + wx rather than x0 (corners, back side)
  bool far_y = false;         // on y = y0 + wy rather than y0 (corners, right side)
};

struct ParameterBlock {
  size_t offset = 0;
  int size = 0;
};

// Where a floor vertex is, and its derivative by the rectangle block (3 x 4,
// row-major), by h (the z axis only) and by the side's u (along the side's
// axis only; d_u[m] for u_m).
struct FloorPoint {
  Eigen::Vector3d position;
  double d_rect[12];
  int along = 0;  // the axis a side vertex moves along: 1 (y) front/back, 0 (x) left/right
  double d_u[64];
};

// The most vertices a floor side may have between its corners.
constexpr uint32_t kMaxSideVertices = 64;

class GridParameters {
 public:
  // Throws SEAT_ERR_INVALID_ARGUMENT when a ground ring's outer loop is not an
  // axis-aligned rectangle at one height with strictly ordered sides.
  explicit GridParameters(const SeatGrid& grid);

  bool has_base() const { return has_base_; }
  std::vector<double>& values() { return values_; }
  const std::vector<double>& values() const { return values_; }
  const std::vector<ParameterBlock>& blocks() const { return blocks_; }
  const VertexSource& source(uint32_t vertex) const { return sources_[vertex]; }
  int rect_block() const { return rect_block_; }
  int height_block() const { return height_block_; }
  int side_block(int side) const { return side_block_[side]; }
  uint32_t side_count(int side) const { return side_count_[side]; }

  // The blocks a vertex's position is made of.
  void vertex_blocks(uint32_t vertex, std::vector<int>& out) const;
  // Every vertex's position from the current values.
  std::vector<Eigen::Vector3d> positions() const;

  // A floor vertex from its blocks' values (u may be null for a corner).
  static void floor_point(const VertexSource& s, const double* rect, double h, const double* u,
                          uint32_t n, FloorPoint& out);

 private:
  int add_block(int size);
  void read_base(const SeatGrid& grid);

  bool has_base_ = false;
  std::vector<double> values_;
  std::vector<ParameterBlock> blocks_;
  std::vector<VertexSource> sources_;
  int rect_block_ = -1, height_block_ = -1;
  int side_block_[4] = {-1, -1, -1, -1};
  uint32_t side_count_[4] = {0, 0, 0, 0};
};

// True when the grid's outermost ring of faces is all SEAT_FACE_GROUND.
bool has_ground_ring(const SeatGrid& grid);

}  // namespace seat
