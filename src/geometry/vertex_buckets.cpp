// A uniform grid of points by counting sort (docs/metrics.md, "Cost").
#include "geometry/vertex_buckets.h"

#include "core/checked_fill.h"
#include "geometry/box_tree.h"

namespace seat {

VertexBuckets::VertexBuckets(const std::vector<Eigen::Vector3d>& points, double cell,
                             double max_cells_per_axis, const Progress& progress) {
  const size_t n = points.size();
  if (n == 0) return;
  Box3 box;
  for (const Eigen::Vector3d& x : points) box.extend(x);
  const Eigen::Vector3d extent = box.hi - box.lo;
  cell_size_ = std::max(cell, extent.maxCoeff() / max_cells_per_axis);
  origin_ = box.lo;
  for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int64_t>(extent[a] / cell_size_) + 1;
  const size_t cells = static_cast<size_t>(dims_[0] * dims_[1] * dims_[2]);

  assign_checked<uint32_t>(cell_of_, n, 0, progress);
  assign_checked<uint32_t>(start_, cells + 1, 0, progress);
  for (size_t v = 0; v < n; ++v) {
    progress.check_every(v);
    const Eigen::Vector3d q = (points[v] - origin_) / cell_size_;
    std::array<int64_t, 3> i{};
    for (int a = 0; a < 3; ++a) i[a] = std::min<int64_t>(dims_[a] - 1, static_cast<int64_t>(q[a]));
    cell_of_[v] = static_cast<uint32_t>((i[0] * dims_[1] + i[1]) * dims_[2] + i[2]);
    ++start_[cell_of_[v] + 1];
  }
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  assign_checked<uint32_t>(members_, n, 0, progress);
  std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
  for (uint32_t v = 0; v < n; ++v) {
    progress.check_every(v);
    members_[fill[cell_of_[v]]++] = v;
  }
}

Eigen::Vector3d VertexBuckets::centre_of(uint32_t cell) const {
  const int64_t iz = cell % dims_[2];
  const int64_t iy = (cell / dims_[2]) % dims_[1];
  const int64_t ix = cell / dims_[2] / dims_[1];
  return origin_ + cell_size_ * Eigen::Vector3d(static_cast<double>(ix) + 0.5,
                                                static_cast<double>(iy) + 0.5,
                                                static_cast<double>(iz) + 0.5);
}

}  // namespace seat
