// Points bucketed in a uniform grid of cells (counting sort by cell), so a
// query visits only the points in the cells its sphere touches. The repair
// pass (fit/penetration_repair.cpp) asked every face about every body vertex:
// faces x vertices x passes, half of the fit's time.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace seat {

class VertexBuckets {
 public:
  VertexBuckets(const std::vector<Eigen::Vector3d>& points, double cell);

  // Calls visit(i) for every point i within radius of centre, and for some
  // points a little farther (the cells' corners): callers test the distance.
  template <class Visit>
  void for_each_near(const Eigen::Vector3d& centre, double radius, Visit&& visit) const {
    if (ids_.empty()) return;
    std::array<int64_t, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max<int64_t>(0, cell_of(centre[a] - radius, a));
      hi[a] = std::min<int64_t>(dims_[a] - 1, cell_of(centre[a] + radius, a));
      if (lo[a] > hi[a]) return;
    }
    for (int64_t z = lo[2]; z <= hi[2]; ++z) {
      for (int64_t y = lo[1]; y <= hi[1]; ++y) {
        const size_t row = static_cast<size_t>((z * dims_[1] + y) * dims_[0]);
        const uint32_t begin = start_[row + static_cast<size_t>(lo[0])];
        const uint32_t end = start_[row + static_cast<size_t>(hi[0]) + 1];
        for (uint32_t k = begin; k < end; ++k) visit(ids_[k]);
      }
    }
  }

 private:
  int64_t cell_of(double x, int axis) const;

  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_ = 1;
  std::array<int64_t, 3> dims_{};
  std::vector<uint32_t> start_;  // per cell, x fastest; one past the last
  std::vector<uint32_t> ids_;    // point indices, by cell, ascending within one
};

}  // namespace seat
