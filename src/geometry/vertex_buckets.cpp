#include "geometry/vertex_buckets.h"

#include <cmath>

namespace seat {
namespace {

// Cells per axis at most: a body with a far outlier gets coarser cells, not
// a grid the size of its bounding box.
constexpr int64_t kMaxCellsPerAxis = 128;

}  // namespace

VertexBuckets::VertexBuckets(const std::vector<Eigen::Vector3d>& points, double cell) {
  if (points.empty()) return;
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();
  cell_ = std::max({cell, extent / static_cast<double>(kMaxCellsPerAxis - 1), 1e-9});
  origin_ = lo;
  for (int a = 0; a < 3; ++a) {
    dims_[a] = std::min<int64_t>(kMaxCellsPerAxis,
                                 static_cast<int64_t>(std::floor((hi[a] - lo[a]) / cell_)) + 1);
  }
  const size_t cells = static_cast<size_t>(dims_[0] * dims_[1] * dims_[2]);
  std::vector<uint32_t> cell_of_point(points.size());
  start_.assign(cells + 1, 0);
  for (size_t i = 0; i < points.size(); ++i) {
    const size_t c = static_cast<size_t>(
        (cell_of(points[i].z(), 2) * dims_[1] + cell_of(points[i].y(), 1)) * dims_[0] +
        cell_of(points[i].x(), 0));
    cell_of_point[i] = static_cast<uint32_t>(c);
    ++start_[c + 1];
  }
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  ids_.resize(points.size());
  std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
  for (size_t i = 0; i < points.size(); ++i) ids_[fill[cell_of_point[i]]++] = static_cast<uint32_t>(i);
}

int64_t VertexBuckets::cell_of(double x, int axis) const {
  const double t = std::floor((x - origin_[axis]) / cell_);
  if (!(t > 0)) return 0;
  return std::min<int64_t>(dims_[axis] - 1, static_cast<int64_t>(std::min(t, 1e9)));
}

}  // namespace seat
