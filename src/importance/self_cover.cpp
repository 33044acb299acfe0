// Self-cover by ray casting (docs/importance.md, "Reach"): a uniform grid of
// the body's triangles walked cell by cell along each ray (Amanatides & Woo,
// "A fast voxel traversal algorithm", 1987). Each cell's triangles are
// screened by their planes in single precision, and the few that pass are
// decided exactly in double precision.
#include "importance/self_cover.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/checked_fill.h"

namespace seat {
namespace {

// Cells of about twice the edge length keep both the lists and the walks
// short; the cap keeps the grid small for a huge or sparse body.
constexpr double kMinCell = 0.005;
constexpr int kMaxCellsPerAxis = 128;
// Rounding at cell walls (m): a hit on a wall counts in both cells.
constexpr double kCellSlack = 1e-9;
// How much wider the single-precision screen is than the exact range (m).
constexpr float kScreenSlack = 1e-3f;
// A ray walks tens of cells: a cancel point every 64 of them.
constexpr size_t kRaysPerCheck = 64;

// The role of a vertex's largest skinning weight: the part it belongs to
// (role values fit the cells' 32-bit masks: SEAT_ROLE_CAPACITY).
uint8_t strongest_role(const PosedBody& body, size_t v) {
  double best = -1;
  int32_t role = SEAT_ROLE_OTHER;
  for (uint64_t k = body.influence_begin[v]; k < body.influence_begin[v + 1]; ++k) {
    const Influence& influence = body.influences[k];
    if (influence.weight > best) {
      best = influence.weight;
      role = body.joints[influence.joint].role;
    }
  }
  return static_cast<uint8_t>(std::clamp<int32_t>(role, 0, SEAT_ROLE_CAPACITY - 1));
}

class TriangleGrid {
 public:
  TriangleGrid(const PosedBody& body, const Progress& progress) : body_(body) {
    const auto& x = body.positions;
    lo_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo_;
    for (size_t v = 0; v < x.size(); ++v) {
      progress.check_every(v);
      lo_ = lo_.cwiseMin(x[v]);
      hi = hi.cwiseMax(x[v]);
    }
    const Eigen::Vector3d extent = hi - lo_;
    double edge = 0;
    for (size_t i = 0; i < body.triangles.size(); ++i) {
      progress.check_every(i);
      const auto& t = body.triangles[i];
      edge += (x[t[1]] - x[t[0]]).norm();
    }
    edge /= static_cast<double>(std::max<size_t>(1, body.triangles.size()));
    cell_ = std::max({kMinCell, 2 * edge, extent.maxCoeff() / kMaxCellsPerAxis});
    inverse_cell_ = 1.0 / cell_;
    role_.resize(x.size());
    for (size_t v = 0; v < x.size(); ++v) {
      progress.check_every(v);
      role_[v] = strongest_role(body, v);
    }
    for (int a = 0; a < 3; ++a) size_[a] = static_cast<int>(extent[a] / cell_) + 1;
    progress.check();
    fill_cells(progress);
  }

  // The nearest distance in (lo, hi] at which the ray from vertex v along
  // unit d meets a triangle of another part (strongest role) than v's;
  // infinity for none.
  double first_hit(uint32_t v, const Eigen::Vector3d& d, double lo, double hi) const {
    const Eigen::Vector3d o = body_.positions[v];
    std::array<int, 3> cell, step;
    std::array<double, 3> next, delta;
    for (int a = 0; a < 3; ++a) {
      cell[a] = std::clamp(static_cast<int>((o[a] - lo_[a]) / cell_), 0, size_[a] - 1);
      step[a] = d[a] > 0 ? 1 : -1;
      const double wall = lo_[a] + (cell[a] + (d[a] > 0 ? 1 : 0)) * cell_;
      const double inv = d[a] != 0 ? 1.0 / std::abs(d[a]) : std::numeric_limits<double>::infinity();
      next[a] = d[a] != 0 ? std::abs(wall - o[a]) * inv : inv;
      delta[a] = cell_ * inv;
    }
    const uint32_t others = ~(1u << role_[v]);
    double entered = 0;
    while (entered <= hi) {
      const size_t c = index(cell[0], cell[1], cell[2]);
      const int a = next[0] < next[1] ? (next[0] < next[2] ? 0 : 2) : (next[1] < next[2] ? 1 : 2);
      // Most cells near v hold only v's own part: nothing to test there.
      if ((cell_roles_[c] & others) != 0) {
        // A hit lies in its triangle's box, so in a cell that lists it: each
        // cell needs only the hits inside itself.
        const double from = std::max(lo, entered - kCellSlack);
        const double to = std::min(hi, next[a] + kCellSlack);
        const double nearest = nearest_in_cell(c, v, o, d, from, to);
        // The cells are walked in ray order, so a hit in this one is the first.
        if (nearest <= hi) return nearest;
      }
      entered = next[a];
      cell[a] += step[a];
      if (cell[a] < 0 || cell[a] >= size_[a]) break;
      next[a] += delta[a];
    }
    return std::numeric_limits<double>::infinity();
  }

 private:
  // The nearest hit in (from, to] among cell c's triangles of other parts
  // than v's: a single-precision screen by their planes, then the exact test.
  double nearest_in_cell(size_t c, uint32_t v, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                         double from, double to) const {
    const float of[3] = {static_cast<float>(o.x()), static_cast<float>(o.y()),
                         static_cast<float>(o.z())};
    const float df[3] = {static_cast<float>(d.x()), static_cast<float>(d.y()),
                         static_cast<float>(d.z())};
    const float from_f = static_cast<float>(from) - kScreenSlack;
    const float to_f = static_cast<float>(to) + kScreenSlack;
    const uint8_t own = role_[v];
    double nearest = std::numeric_limits<double>::infinity();
    for (uint32_t i = begin_[c]; i < begin_[c + 1]; ++i) {
      const uint32_t t = triangle_[i];
      if (triangle_role_[t] == own) continue;
      // n . (o + t d) = offset with unit n: t = (offset - n . o) / (n . d).
      const Screen& e = screen_[t];
      const float along = e.nx * df[0] + e.ny * df[1] + e.nz * df[2];
      const float ahead = e.offset - (e.nx * of[0] + e.ny * of[1] + e.nz * of[2]);
      const bool near = along > 0 ? ahead > from_f * along && ahead <= to_f * along
                                  : along < 0 && ahead < from_f * along && ahead >= to_f * along;
      if (near) nearest = std::min(nearest, hit_distance(t, v, o, d, from, to));
    }
    return nearest;
  }

  size_t index(int i, int j, int k) const {
    return (static_cast<size_t>(i) * size_[1] + j) * size_[2] + k;
  }
  int cell_of(double x, int axis) const {
    return std::clamp(static_cast<int>((x - lo_[axis]) * inverse_cell_), 0, size_[axis] - 1);
  }

  // Counting sort of (cell, triangle) pairs by the triangles' boxes; each
  // triangle's unit plane and part kept once.
  void fill_cells(const Progress& progress) {
    const auto& x = body_.positions;
    const size_t triangles = body_.triangles.size();
    const size_t cells = static_cast<size_t>(size_[0]) * size_[1] * size_[2];
    assign_checked<uint32_t>(begin_, cells + 1, 0, progress);
    for (size_t t = 0; t < triangles; ++t) {
      progress.check_every(t);
      for_cells(box_of(t), [&](size_t c) { ++begin_[c + 1]; });
    }
    for (size_t c = 0; c < cells; ++c) begin_[c + 1] += begin_[c];
    const size_t entries = begin_[cells];
    assign_checked<uint32_t>(triangle_, entries, 0, progress);
    assign_checked<uint32_t>(cell_roles_, cells, 0, progress);
    assign_checked(screen_, triangles, Screen{}, progress);
    assign_checked<uint8_t>(triangle_role_, triangles, 0, progress);
    std::vector<uint32_t> fill = copy_checked(begin_, progress);
    for (uint32_t t = 0; t < triangles; ++t) {
      progress.check_every(t);
      const auto& tri = body_.triangles[t];
      Eigen::Vector3d n = (x[tri[1]] - x[tri[0]]).cross(x[tri[2]] - x[tri[0]]);
      if (n.norm() > 0) n.normalize();
      screen_[t] = {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z()),
                    static_cast<float>(n.dot(x[tri[0]]))};
      const uint8_t role = role_[tri[0]];
      triangle_role_[t] = role;
      for_cells(box_of(t), [&](size_t c) {
        triangle_[fill[c]++] = t;
        cell_roles_[c] |= 1u << role;
      });
    }
  }

  // The cells (lo x, y, z, hi x, y, z) of triangle t's box; computed twice
  // rather than stored, which on a VM costs more in fresh pages.
  std::array<int, 6> box_of(size_t t) const {
    const auto& x = body_.positions;
    const auto& tri = body_.triangles[t];
    std::array<int, 6> box;
    for (int a = 0; a < 3; ++a) {
      box[a] = cell_of(std::min({x[tri[0]][a], x[tri[1]][a], x[tri[2]][a]}), a);
      box[a + 3] = cell_of(std::max({x[tri[0]][a], x[tri[1]][a], x[tri[2]][a]}), a);
    }
    return box;
  }
  template <class F>
  void for_cells(const std::array<int, 6>& box, F&& f) const {
    for (int i = box[0]; i <= box[3]; ++i)
      for (int j = box[1]; j <= box[4]; ++j)
        for (int k = box[2]; k <= box[5]; ++k) f(index(i, j, k));
  }

  // The exact test (Moeller & Trumbore 1997) of a triangle the screen
  // passed: the hit's distance when it lies in (lo, hi], else infinity.
  double hit_distance(uint32_t t, uint32_t v, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                      double lo, double hi) const {
    constexpr double kMiss = std::numeric_limits<double>::infinity();
    const auto& tri = body_.triangles[t];
    if (tri[0] == v || tri[1] == v || tri[2] == v) return kMiss;
    const Eigen::Vector3d& p0 = body_.positions[tri[0]];
    const Eigen::Vector3d e1 = body_.positions[tri[1]] - p0, e2 = body_.positions[tri[2]] - p0;
    const Eigen::Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (det == 0) return kMiss;
    const double inv = 1.0 / det;
    const Eigen::Vector3d s = o - p0;
    const double u = s.dot(h) * inv;
    if (u < 0 || u > 1) return kMiss;
    const Eigen::Vector3d q = s.cross(e1);
    const double w = d.dot(q) * inv;
    if (w < 0 || u + w > 1) return kMiss;
    const double dist = e2.dot(q) * inv;
    return dist > lo && dist <= hi ? dist : kMiss;
  }

  const PosedBody& body_;
  Eigen::Vector3d lo_;
  double cell_ = kMinCell, inverse_cell_ = 1 / kMinCell;
  int size_[3] = {1, 1, 1};
  std::vector<uint32_t> begin_;
  std::vector<uint32_t> triangle_;  // per entry
  // Per triangle: the screen reads only its unit plane, in single precision.
  struct Screen {
    float nx, ny, nz, offset;
  };
  std::vector<Screen> screen_;
  // A triangle's part is its first vertex's strongest role; a cell keeps the
  // mask of the parts it lists.
  std::vector<uint8_t> role_, triangle_role_;
  std::vector<uint32_t> cell_roles_;
};

}  // namespace

std::vector<double> distance_to_body(const PosedBody& body, const std::vector<uint8_t>& ask,
                                     double reach, const Progress& progress) {
  std::vector<double> distance =
      filled_checked(body.positions.size(), std::numeric_limits<double>::infinity(), progress);
  if (body.triangles.empty()) return distance;
  const TriangleGrid grid(body, progress);
  for (uint32_t v = 0; v < body.positions.size(); ++v) {
    progress.check_every(v, kRaysPerCheck);
    if (ask[v]) distance[v] = grid.first_hit(v, body.normals[v], kCoverMinDistance, reach);
  }
  return distance;
}

}  // namespace seat
