// Planar supporting faces by least-change projection (docs/template.md,
// "Planar supporting faces"): Gauss-Newton steps of the minimum-norm
// problem min |dv|^2 subject to every supporting face's diagonals meeting.
#include "grid/planar_faces.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "grid/grid_validity.h"
#include "grid/triangulated_validity.h"

namespace seat {
namespace {

// Steps of the projection, and its target: each face's diagonals this far
// apart at most (over their mean length), half the 1 % the supporting
// faces must keep (docs/metrics.md), so the convexity pass after it has
// room. A face nearer planar is left alone; one farther is moved onto the
// target, not onto 0, which moves the seat less from the body. Each step
// is exact to first order, so a few do; the loop stops a little over.
// Shortened steps (project_step) each go a part of the way: they have a
// larger budget.
constexpr uint32_t kMaxIterations = 12;
constexpr uint32_t kMaxShortenedIterations = 40;
// How often a step that breaks the grid is halved before it is taken
// whole (1/16 of it is the shortest tried).
constexpr uint32_t kStepHalvings = 4;
constexpr double kTarget = 0.005;
constexpr double kDone = 0.0055;
// A face the projection moved onto the target stays there to the last
// digit; whether rounding leaves it a hair inside or outside must not
// decide whether the next step holds it (a host's cos(pi / 2) = 6e-17 had
// moved the seat 2 um, docs/stability.md). A face this close to the
// target (relative) is held at its gap; one farther inside is free.
constexpr double kHeldBand = 1e-6;
// Keeps the normal equations regular where two faces share all their free
// corners (their rows are unit-sized).
constexpr double kRegularisation = 1e-12;
// Rounds of pinning the vertices a projection sank below the floor or the
// base, or that made a face non-convex, and projecting again from the start.
constexpr uint32_t kPinRounds = 6;

// A face's gap: the common normal n of its diagonals (a c and b d) and the
// signed distance between them along it. With n held, the gap is
// n . ((b + d) - (a + c)) / 2, linear in the corners: -n/2 at a and c,
// +n/2 at b and d (n is normal to both diagonals, so a corner sliding along
// its diagonal changes nothing).
struct Gap {
  std::array<uint32_t, 4> corners{};
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double value = 0;
};

constexpr double kSign[4] = {-0.5, 0.5, -0.5, 0.5};

bool face_gap(const SeatGrid& g, uint32_t r, uint32_t c, Gap& out) {
  out.corners = g.quad(r, c);
  const auto& v = g.vertices;
  const Eigen::Vector3d& a = v[out.corners[0]];
  const Eigen::Vector3d& b = v[out.corners[1]];
  const Eigen::Vector3d& cc = v[out.corners[2]];
  const Eigen::Vector3d& d = v[out.corners[3]];
  const Eigen::Vector3d n = (cc - a).cross(d - b);
  if (!(n.norm() > 0)) return false;
  out.normal = n.normalized();
  const double gap = 0.5 * out.normal.dot((b + d) - (a + cc));
  const double allowed = kTarget * 0.5 * ((cc - a).norm() + (d - b).norm());
  if (std::abs(gap) <= allowed * (1.0 - kHeldBand)) return false;
  out.value = gap > 0 ? std::max(gap - allowed, 0.0) : std::min(gap + allowed, 0.0);
  return true;
}

double worst_planarity(const SeatGrid& g) {
  double worst = 0;
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      if (g.face(r, c).kind != SEAT_FACE_SUPPORT) continue;
      const std::array<uint32_t, 4> q = g.quad(r, c);
      worst = std::max(worst, quad_planarity(g.vertices[q[0]], g.vertices[q[1]], g.vertices[q[2]],
                                             g.vertices[q[3]]));
    }
  }
  return worst;
}

// The supporting faces' gaps with a corner that may move.
std::vector<Gap> support_gaps(const SeatGrid& g, const std::vector<uint8_t>& fixed) {
  std::vector<Gap> gaps;
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      Gap gap;
      if (g.face(r, c).kind != SEAT_FACE_SUPPORT || !face_gap(g, r, c, gap)) continue;
      bool movable = false;
      for (uint32_t v : gap.corners) movable = movable || fixed[v] == 0;
      if (movable) gaps.push_back(gap);
    }
  }
  return gaps;
}

// One step of the weighted problem min sum cost_v |dv_v|^2:
// dv = C^-1 J^T lambda with (J C^-1 J^T) lambda = -gap, J the gaps'
// gradients at the corners that may move, C the corners' costs.
void project_once(SeatGrid& g, const std::vector<uint8_t>& fixed, const std::vector<double>& cost,
                  const std::vector<Eigen::Vector3d>* directions) {
  const std::vector<Gap> gaps = support_gaps(g, fixed);
  const size_t n = gaps.size();
  if (n == 0) return;
  // A corner held to its direction u moves by t u, which changes the gap
  // by sign (n . u) t: its column is the gap's gradient projected on u.
  auto column = [&](size_t i, int a) -> Eigen::Vector3d {
    const uint32_t v = gaps[i].corners[a];
    if (fixed[v] != 0) return Eigen::Vector3d::Zero();
    if (directions == nullptr) return kSign[a] * gaps[i].normal;
    const Eigen::Vector3d& u = (*directions)[v];
    return kSign[a] * u.dot(gaps[i].normal) * u;
  };
  Eigen::MatrixXd normal = Eigen::MatrixXd::Identity(n, n) * kRegularisation;
  Eigen::VectorXd rhs(n);
  for (size_t i = 0; i < n; ++i) {
    rhs[i] = -gaps[i].value;
    for (size_t j = 0; j < n; ++j)
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          if (gaps[i].corners[a] == gaps[j].corners[b])
            normal(i, j) += column(i, a).dot(column(j, b)) / cost[gaps[i].corners[a]];
  }
  const Eigen::VectorXd lambda = normal.ldlt().solve(rhs);
  if (directions == nullptr) {
    for (size_t i = 0; i < n; ++i)
      for (int a = 0; a < 4; ++a) {
        const uint32_t v = gaps[i].corners[a];
        g.vertices[v] += lambda[i] / cost[v] * column(i, a);
      }
    return;
  }
  // Summed as each corner's distance along its line, then moved: a gap no
  // line can close has a huge multiplier, and its cancelling terms summed
  // as vectors left the line by micrometres.
  std::vector<double> along(g.vertices.size(), 0.0);
  for (size_t i = 0; i < n; ++i)
    for (int a = 0; a < 4; ++a) {
      const uint32_t v = gaps[i].corners[a];
      if (fixed[v] == 0)
        along[v] += lambda[i] / cost[v] * kSign[a] * (*directions)[v].dot(gaps[i].normal);
    }
  for (size_t v = 0; v < along.size(); ++v) g.vertices[v] += along[v] * (*directions)[v];
}

// The lowest height a free vertex may take: the floor, and with a ground
// ring its base (no vertex inside the ring lies below it, thesis 5.5).
double lowest_height(const SeatGrid& g, const std::vector<uint8_t>& fixed) {
  double lowest = g.floor_z;
  for (size_t v = 0; v < g.vertices.size(); ++v)
    if (fixed[v] != 0) lowest = std::max(lowest, g.vertices[v].z());
  return lowest;
}

std::vector<uint8_t> convex_faces(const SeatGrid& g) {
  std::vector<uint8_t> convex(g.faces.size(), 0);
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      const std::array<uint32_t, 4> q = g.quad(r, c);
      convex[r * g.cols + c] =
          is_convex({g.vertices[q[0]], g.vertices[q[1]], g.vertices[q[2]], g.vertices[q[3]]});
    }
  }
  return convex;
}

// Pins, at its place before the projection, each free vertex the
// projection took below the lowest height, and the corners it moved of
// each face it made non-convex (any face: a border face shares corners
// with the supporting ones); true when it pinned one.
bool pin_broken_corners(const SeatGrid& g, const std::vector<Eigen::Vector3d>& start, double lowest,
                        const std::vector<uint8_t>& was_convex, std::vector<uint8_t>& fixed) {
  bool pinned = false;
  auto pin = [&](uint32_t v) {
    if (fixed[v] != 0 || g.vertices[v] == start[v]) return;
    fixed[v] = 1;
    pinned = true;
  };
  for (uint32_t v = 0; v < start.size(); ++v)
    if (g.vertices[v].z() < std::min(lowest, start[v].z())) pin(v);
  const std::vector<uint8_t> convex = convex_faces(g);
  for (uint32_t r = 0; r < g.rows; ++r)
    for (uint32_t c = 0; c < g.cols; ++c)
      if (was_convex[r * g.cols + c] != 0 && convex[r * g.cols + c] == 0)
        for (uint32_t v : g.quad(r, c)) pin(v);
  return pinned;
}

// True when g has a vertex below the lowest height that was not in
// before, or a face non-convex that was convex in before.
bool step_breaks(const SeatGrid& g, const std::vector<Eigen::Vector3d>& before,
                 const std::vector<uint8_t>& was_convex, double lowest) {
  for (size_t v = 0; v < before.size(); ++v)
    if (g.vertices[v].z() < std::min(lowest, before[v].z())) return true;
  const std::vector<uint8_t> convex = convex_faces(g);
  for (size_t f = 0; f < convex.size(); ++f)
    if (was_convex[f] != 0 && convex[f] == 0) return true;
  return false;
}

// A step of the projection, shortened (halved, up to kStepHalvings times)
// until it breaks nothing: a twisted face's full first-order step can fold
// a neighbour it needs not fold, which pinned that neighbour's corners and
// froze the face (docs/template.md, "Planar supporting faces"). Where even
// the shortest step breaks a face, the full step is taken and the pin
// rounds pin what it broke.
void project_step(SeatGrid& g, const std::vector<uint8_t>& fixed, const std::vector<double>& cost,
                  const PlanarizeOptions& options, double lowest) {
  if (!options.shorten_steps) {
    project_once(g, fixed, cost, options.directions);
    return;
  }
  const std::vector<Eigen::Vector3d> before = g.vertices;
  const std::vector<uint8_t> was_convex = convex_faces(g);
  project_once(g, fixed, cost, options.directions);
  if (!step_breaks(g, before, was_convex, lowest)) return;
  const std::vector<Eigen::Vector3d> full = g.vertices;
  double t = 1.0;
  for (uint32_t halving = 0; halving < kStepHalvings; ++halving) {
    t *= 0.5;
    for (size_t v = 0; v < before.size(); ++v)
      g.vertices[v] = before[v] + t * (full[v] - before[v]);
    if (!step_breaks(g, before, was_convex, lowest)) return;
  }
  g.vertices = full;
}

void project(SeatGrid& g, const std::vector<uint8_t>& fixed, const std::vector<double>& cost,
             const PlanarizeOptions& options, double lowest, PlanarizeReport& report) {
  const uint32_t budget = options.shorten_steps ? kMaxShortenedIterations : kMaxIterations;
  report.iterations = 0;
  report.after = worst_planarity(g);
  while (report.after > kDone && report.iterations < budget) {
    project_step(g, fixed, cost, options, lowest);
    ++report.iterations;
    report.after = worst_planarity(g);
  }
}

}  // namespace

std::vector<Eigen::Vector3d> support_normals(const SeatGrid& g) {
  std::vector<Eigen::Vector3d> sum(g.vertices.size(), Eigen::Vector3d::Zero());
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      const GridFace& f = g.face(r, c);
      if (f.kind != SEAT_FACE_SUPPORT) continue;
      const std::array<uint32_t, 4> q = g.quad(r, c);
      const auto& v = g.vertices;
      const Eigen::Vector3d normal =
          f.plane >= 0 ? g.planes[f.plane].normal
                       : Eigen::Vector3d((v[q[2]] - v[q[0]]).cross(v[q[3]] - v[q[1]]));
      if (!(normal.norm() > 0)) continue;
      for (uint32_t k : q) sum[k] += normal.normalized();
    }
  }
  for (Eigen::Vector3d& u : sum) u = u.norm() > 0 ? Eigen::Vector3d(u.normalized()) : u;
  return sum;
}

PlanarizeReport planarize_support_faces(SeatGrid& g, const std::vector<uint8_t>* pinned,
                                        const std::vector<double>* costs,
                                        const PlanarizeOptions& options) {
  PlanarizeReport report;
  report.before = worst_planarity(g);
  std::vector<uint8_t> fixed =
      pinned != nullptr ? *pinned : std::vector<uint8_t>(g.vertices.size(), 0);
  const double lowest = pinned != nullptr ? lowest_height(g, fixed) : g.floor_z;
  const std::vector<double> cost =
      costs != nullptr ? *costs : std::vector<double>(g.vertices.size(), 1.0);
  const std::vector<Eigen::Vector3d> start = g.vertices;
  const std::vector<uint8_t> was_convex = convex_faces(g);
  for (uint32_t round = 0; round < kPinRounds; ++round) {
    project(g, fixed, cost, options, lowest, report);
    if (!pin_broken_corners(g, start, lowest, was_convex, fixed)) break;
    g.vertices = start;
    report.after = report.before;
  }
  for (size_t v = 0; v < start.size(); ++v)
    report.largest_move = std::max(report.largest_move, (g.vertices[v] - start[v]).norm());
  return report;
}

}  // namespace seat
