// Points bucketed into cubic cells by a counting sort: each cell's points in
// ascending order, cells numbered with z fastest. Body proximity settles the
// body cell by cell (geometry/body_proximity.h), and the repair pass
// (fit/penetration_repair.cpp) asks which body vertices lie near a face.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/progress.h"

namespace seat {

class VertexBuckets {
 public:
  // Cells of `cell` across, bigger where the points span more than
  // max_cells_per_axis of them, so the dense cell array stays small.
  VertexBuckets(const std::vector<Eigen::Vector3d>& points, double cell, double max_cells_per_axis,
                const Progress& progress);

  bool empty() const { return cell_of_.empty(); }
  uint32_t cells() const { return static_cast<uint32_t>(start_.size() - 1); }
  double cell_size() const { return cell_size_; }
  uint32_t cell_of(size_t point) const { return cell_of_[point]; }
  const uint32_t* begin(uint32_t cell) const { return members_.data() + start_[cell]; }
  const uint32_t* end(uint32_t cell) const { return members_.data() + start_[cell + 1]; }
  Eigen::Vector3d centre_of(uint32_t cell) const;

  // Calls visit(i) for every point i within radius of centre, and for some
  // points a little farther (the cells' corners): callers test the distance.
  template <class Visit>
  void for_each_near(const Eigen::Vector3d& centre, double radius, Visit&& visit) const {
    if (empty()) return;
    std::array<int64_t, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      lo[a] = static_cast<int64_t>(std::floor((centre[a] - radius - origin_[a]) / cell_size_));
      hi[a] = static_cast<int64_t>(std::floor((centre[a] + radius - origin_[a]) / cell_size_));
      if (hi[a] < 0 || lo[a] >= dims_[a]) return;  // the sphere misses every cell
      lo[a] = std::max<int64_t>(lo[a], 0);
      hi[a] = std::min<int64_t>(hi[a], dims_[a] - 1);
    }
    for (int64_t x = lo[0]; x <= hi[0]; ++x) {
      for (int64_t y = lo[1]; y <= hi[1]; ++y) {
        const size_t column = static_cast<size_t>((x * dims_[1] + y) * dims_[2]);
        const uint32_t* first = members_.data() + start_[column + static_cast<size_t>(lo[2])];
        const uint32_t* last = members_.data() + start_[column + static_cast<size_t>(hi[2]) + 1];
        for (const uint32_t* p = first; p != last; ++p) visit(*p);
      }
    }
  }

 private:
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_size_ = 0;
  std::array<int64_t, 3> dims_{};
  std::vector<uint32_t> cell_of_;   // per point
  std::vector<uint32_t> start_{0};  // per cell, into members_; one past the last
  std::vector<uint32_t> members_;   // point indices, by cell
};

}  // namespace seat
