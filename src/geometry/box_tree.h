// Boxes, and the bounding-box tree behind total support (docs/metrics.md,
// "Cost"): each body vertex near the seat asks which faces' slabs hold it,
// and the tree answers in about O(log F).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace seat {

struct Box3 {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Box3& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  void inflate(double r) {
    lo.array() -= r;
    hi.array() += r;
  }
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
  bool overlaps(const Box3& b) const {
    return (lo.array() <= b.hi.array()).all() && (b.lo.array() <= hi.array()).all();
  }
  double squared_distance(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d gap = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
    return gap.squaredNorm();
  }
};

// Every pair of overlapping boxes, each once, in a fixed order: a sweep along
// x over the boxes sorted by their low x (index breaking ties), each compared
// only with those that start before it ends. Near-linear for the boxes of a
// surface's faces. visit(a, b) gets the earlier box in that order first.
template <class Visit>
void for_each_overlapping_pair(const std::vector<Box3>& boxes, Visit&& visit) {
  std::vector<uint32_t> order(boxes.size());
  for (uint32_t f = 0; f < order.size(); ++f) order[f] = f;
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return boxes[a].lo.x() < boxes[b].lo.x() || (boxes[a].lo.x() == boxes[b].lo.x() && a < b);
  });
  for (size_t i = 0; i < order.size(); ++i) {
    const uint32_t a = order[i];
    for (size_t j = i + 1; j < order.size(); ++j) {
      const uint32_t b = order[j];
      if (boxes[b].lo.x() > boxes[a].hi.x()) break;
      if (boxes[a].overlaps(boxes[b])) visit(a, b);
    }
  }
}

// A median-split tree, built once per seat. Its leaves (their boxes and the
// items they hold) depend on the boxes alone; callers break ties by item, so
// no answer depends on the order a query happens to visit them in.
class BoxTree {
 public:
  BoxTree() = default;
  explicit BoxTree(const std::vector<Box3>& boxes);

  bool empty() const { return nodes_.empty(); }

  // visit(item) for the items whose box contains p, until one returns true;
  // returns whether one did.
  template <class Visit>
  bool any_containing(const Eigen::Vector3d& p, Visit&& visit) const {
    if (nodes_.empty()) return false;
    uint32_t stack[kMaxDepth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!n.box.contains(p)) continue;
      if (n.left < 0) {
        for (uint32_t k = n.begin; k < n.end; ++k)
          if (visit(items_[k])) return true;
      } else {
        stack[top++] = static_cast<uint32_t>(n.right);
        stack[top++] = static_cast<uint32_t>(n.left);
      }
    }
    return false;
  }

 private:
  // Median splits keep the depth at log2(items) + 1; 2 * 64 entries bound the
  // stack for any item count that fits in memory.
  static constexpr int kMaxDepth = 128;
  static constexpr uint32_t kLeafSize = 2;

  struct Node {
    Box3 box;
    uint32_t begin = 0, end = 0;    // items_[begin, end) for a leaf
    int32_t left = -1, right = -1;  // children; -1 for a leaf
  };

  int32_t build(const std::vector<Box3>& boxes, const std::vector<Eigen::Vector3d>& centres,
                uint32_t begin, uint32_t end);

  std::vector<Node> nodes_;
  std::vector<uint32_t> items_;
};

}  // namespace seat
