// Thesis 5.3 (variables) and 5.5 (the rectangular base, by construction).
#include "optimize/grid_parameters.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace seat {
namespace {

// Coordinates that must be equal may differ by this much relative to the
// seat's size (rounding in the ring's construction).
constexpr double kEqualTolerance = 1e-9;

double extent(const SeatGrid& g) {
  Eigen::Vector3d lo = g.vertices[0], hi = g.vertices[0];
  for (const Eigen::Vector3d& v : g.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).norm();
}

[[noreturn]] void not_a_rectangle(const char* what) {
  fail(SEAT_ERR_INVALID_ARGUMENT, "the grid's ground ring %s", what);
}

}  // namespace

bool has_ground_ring(const SeatGrid& g) {
  if (g.rows < 3 || g.cols < 3) return false;
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      const bool outer = r == 0 || c == 0 || r + 1 == g.rows || c + 1 == g.cols;
      if (outer && g.face(r, c).kind != SEAT_FACE_GROUND) return false;
    }
  }
  return true;
}

int GridParameters::add_block(int size) {
  ParameterBlock b;
  b.offset = values_.size();
  b.size = size;
  values_.resize(values_.size() + static_cast<size_t>(size), 0.0);
  blocks_.push_back(b);
  return static_cast<int>(blocks_.size()) - 1;
}

GridParameters::GridParameters(const SeatGrid& g) {
  sources_.assign(g.vertices.size(), VertexSource{});
  has_base_ = has_ground_ring(g);
  for (uint32_t r = 0; r <= g.rows; ++r) {
    for (uint32_t c = 0; c <= g.cols; ++c) {
      const bool loop = r == 0 || c == 0 || r == g.rows || c == g.cols;
      if (has_base_ && loop) continue;
      const uint32_t v = g.vertex_index(r, c);
      const int b = add_block(3);
      sources_[v].role = VertexSource::kFree;
      sources_[v].index = static_cast<uint32_t>(b);
      for (int i = 0; i < 3; ++i) values_[blocks_[b].offset + i] = g.vertices[v][i];
    }
  }
  if (has_base_) read_base(g);
}

void GridParameters::read_base(const SeatGrid& g) {
  const uint32_t R = g.rows, C = g.cols;
  if (R - 1 > kMaxSideVertices || C - 1 > kMaxSideVertices) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "the grid's ground ring has more than %u vertices on a side",
         kMaxSideVertices);
  }
  const double tol = kEqualTolerance * (1.0 + extent(g));
  const Eigen::Vector3d& first = g.vertex(0, 0);
  const Eigen::Vector3d& last = g.vertex(R, C);
  const double x0 = first.x(), y0 = first.y(), h = first.z();
  const double wx = last.x() - x0, wy = last.y() - y0;
  if (!(wx > 0) || !(wy > 0)) not_a_rectangle("has no extent along x or y");
  for (uint32_t r = 0; r <= R; ++r) {
    for (uint32_t c = 0; c <= C; ++c) {
      if (r != 0 && c != 0 && r != R && c != C) continue;
      const Eigen::Vector3d& v = g.vertex(r, c);
      if (std::abs(v.z() - h) > tol) not_a_rectangle("is not at one height");
      if ((r == 0 && std::abs(v.x() - x0) > tol) || (r == R && std::abs(v.x() - x0 - wx) > tol) ||
          (c == 0 && std::abs(v.y() - y0) > tol) || (c == C && std::abs(v.y() - y0 - wy) > tol)) {
        not_a_rectangle("does not lie on an axis-aligned rectangle");
      }
    }
  }
  rect_block_ = add_block(4);
  double* rect = &values_[blocks_[rect_block_].offset];
  rect[0] = x0;
  rect[1] = std::log(wx);
  rect[2] = y0;
  rect[3] = std::log(wy);
  height_block_ = add_block(1);
  values_[blocks_[height_block_].offset] = h;
  for (uint32_t r : {0u, R}) {
    for (uint32_t c : {0u, C}) {
      VertexSource& s = sources_[g.vertex_index(r, c)];
      s.role = VertexSource::kCorner;
      s.far_x = r == R;
      s.far_y = c == C;
    }
  }
  // Each side's coordinates from one corner to the other, then its gaps.
  for (int side = kFrontSide; side <= kRightSide; ++side) {
    const bool along_y = side == kFrontSide || side == kBackSide;
    const uint32_t n = along_y ? C - 1 : R - 1;
    std::vector<double> at(n + 2);
    for (uint32_t j = 0; j <= n + 1; ++j) {
      const uint32_t r = along_y ? (side == kFrontSide ? 0 : R) : j;
      const uint32_t c = along_y ? j : (side == kLeftSide ? 0 : C);
      at[j] = along_y ? g.vertex(r, c).y() : g.vertex(r, c).x();
      if (j >= 1 && j <= n) {
        VertexSource& s = sources_[g.vertex_index(r, c)];
        s.role = VertexSource::kSide;
        s.side = static_cast<uint8_t>(side);
        s.index = j;
        s.far_x = side == kBackSide;
        s.far_y = side == kRightSide;
      }
    }
    for (uint32_t j = 0; j <= n; ++j) {
      if (!(at[j + 1] > at[j])) not_a_rectangle("has a side whose vertices are out of order");
    }
    side_count_[side] = n;
    if (n == 0) continue;
    side_block_[side] = add_block(static_cast<int>(n));
    double* u = &values_[blocks_[side_block_[side]].offset];
    const double closing = at[n + 1] - at[n];
    for (uint32_t m = 0; m < n; ++m) {
      u[m] = std::log((at[m + 1] - at[m]) / closing);
    }
  }
}

void GridParameters::vertex_blocks(uint32_t vertex, std::vector<int>& out) const {
  out.clear();
  const VertexSource& s = sources_[vertex];
  if (s.role == VertexSource::kFree) {
    out.push_back(static_cast<int>(s.index));
    return;
  }
  out.push_back(rect_block_);
  out.push_back(height_block_);
  if (s.role == VertexSource::kSide) out.push_back(side_block_[s.side]);
}

void GridParameters::floor_point(const VertexSource& s, const double* rect, double h,
                                 const double* u, uint32_t n, FloorPoint& out) {
  std::fill(std::begin(out.d_rect), std::end(out.d_rect), 0.0);
  const double wx = std::exp(rect[1]), wy = std::exp(rect[3]);
  double fx = s.far_x ? 1.0 : 0.0, fy = s.far_y ? 1.0 : 0.0;
  if (s.role == VertexSource::kSide) {
    // Shares of exp(u_m) and the closing exp(0), scaled by the largest so
    // that no exp() overflows.
    double top = 0.0;
    for (uint32_t m = 0; m < n; ++m) top = std::max(top, u[m]);
    double total = std::exp(-top), before = 0.0;
    for (uint32_t m = 0; m < n; ++m) {
      const double gap = std::exp(u[m] - top);
      total += gap;
      if (m < s.index) before += gap;
    }
    const double share = before / total;
    const bool along_y = s.side == kFrontSide || s.side == kBackSide;
    out.along = along_y ? 1 : 0;
    const double width = along_y ? wy : wx;
    for (uint32_t m = 0; m < n; ++m) {
      const double gap = std::exp(u[m] - top);
      out.d_u[m] = width * gap * ((m < s.index ? 1.0 : 0.0) - share) / total;
    }
    if (along_y) {
      fy = share;
    } else {
      fx = share;
    }
  }
  out.position = Eigen::Vector3d(rect[0] + fx * wx, rect[2] + fy * wy, h);
  out.d_rect[0] = 1.0;
  out.d_rect[1] = fx * wx;  // by log wx
  out.d_rect[4 + 2] = 1.0;
  out.d_rect[4 + 3] = fy * wy;
}

std::vector<Eigen::Vector3d> GridParameters::positions() const {
  std::vector<Eigen::Vector3d> out(sources_.size());
  for (size_t v = 0; v < sources_.size(); ++v) {
    const VertexSource& s = sources_[v];
    if (s.role == VertexSource::kFree) {
      const double* p = &values_[blocks_[s.index].offset];
      out[v] = Eigen::Vector3d(p[0], p[1], p[2]);
      continue;
    }
    const double* rect = &values_[blocks_[rect_block_].offset];
    const double h = values_[blocks_[height_block_].offset];
    const int sb = s.role == VertexSource::kSide ? side_block_[s.side] : -1;
    FloorPoint p;
    floor_point(s, rect, h, sb >= 0 ? &values_[blocks_[sb].offset] : nullptr,
                s.role == VertexSource::kSide ? side_count_[s.side] : 0, p);
    out[v] = p.position;
  }
  return out;
}

}  // namespace seat
