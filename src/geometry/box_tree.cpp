// Building the metrics' bounding-box tree (docs/metrics.md, "Cost").
#include "geometry/box_tree.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace seat {

BoxTree::BoxTree(const std::vector<Box3>& boxes) {
  if (boxes.empty()) return;
  std::vector<Eigen::Vector3d> centres(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) centres[i] = 0.5 * (boxes[i].lo + boxes[i].hi);
  items_.resize(boxes.size());
  std::iota(items_.begin(), items_.end(), 0u);
  nodes_.reserve(2 * boxes.size());
  build(boxes, centres, 0, static_cast<uint32_t>(boxes.size()));
}

int32_t BoxTree::build(const std::vector<Box3>& boxes, const std::vector<Eigen::Vector3d>& centres,
                       uint32_t begin, uint32_t end) {
  const int32_t index = static_cast<int32_t>(nodes_.size());
  nodes_.emplace_back();
  Box3 box, spread;
  for (uint32_t k = begin; k < end; ++k) {
    box.extend(boxes[items_[k]]);
    spread.extend(centres[items_[k]]);
  }
  nodes_[index].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[index].begin = begin;
    nodes_[index].end = end;
    return index;
  }
  int axis = 0;
  const Eigen::Vector3d extent = spread.hi - spread.lo;
  if (extent.y() > extent[axis]) axis = 1;
  if (extent.z() > extent[axis]) axis = 2;
  // The index breaks ties, so the order is total and the two halves hold the
  // same items on every standard library (nth_element may order each half
  // differently, but a leaf's box and the set it holds are what queries see,
  // and the metrics break their own ties by index).
  const uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(items_.begin() + begin, items_.begin() + middle, items_.begin() + end,
                   [&](uint32_t a, uint32_t b) {
                     const double ca = centres[a][axis], cb = centres[b][axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  const int32_t left = build(boxes, centres, begin, middle);
  const int32_t right = build(boxes, centres, middle, end);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

}  // namespace seat
