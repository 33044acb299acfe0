// The border and ground rings (thesis 4.3.4, Algorithm 6.7; docs/template.md, "Rings").
#include "fit/border_rings.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/numeric.h"
#include "grid/triangulated_validity.h"

namespace seat {
namespace {

// An empty grid one ring larger, the old vertices and faces copied inside.
SeatGrid grown(const SeatGrid& g) {
  SeatGrid out;
  out.rows = g.rows + 2;
  out.cols = g.cols + 2;
  out.planes = g.planes;
  out.structure = g.structure;
  out.fitted_rows = g.fitted_rows;
  out.floor_z = g.floor_z;
  out.vertices.assign(static_cast<size_t>(out.rows + 1) * (out.cols + 1), Eigen::Vector3d::Zero());
  out.faces.assign(static_cast<size_t>(out.rows) * out.cols, GridFace{});
  for (uint32_t k = 0; k <= g.rows; ++k) {
    for (uint32_t j = 0; j <= g.cols; ++j)
      out.vertices[out.vertex_index(k + 1, j + 1)] = g.vertex(k, j);
  }
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) out.faces[(r + 1) * out.cols + c + 1] = g.face(r, c);
  }
  return out;
}

void mark_ring(SeatGrid& g, int32_t kind) {
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      if (r == 0 || c == 0 || r + 1 == g.rows || c + 1 == g.cols) {
        GridFace& f = g.faces[r * g.cols + c];
        f = GridFace{};
        f.kind = kind;
      }
    }
  }
}

// The normal of the boundary face at vertex (k, j), towards the body.
Eigen::Vector3d boundary_normal(const SeatGrid& g, uint32_t k, uint32_t j) {
  const uint32_t r = std::min(k, g.rows - 1), c = std::min(j, g.cols - 1);
  const std::array<uint32_t, 4> q = g.quad(r, c);
  const Eigen::Vector3d n =
      (g.vertices[q[2]] - g.vertices[q[0]]).cross(g.vertices[q[3]] - g.vertices[q[1]]);
  return n.norm() > kNoDirection ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
}

// Away from the grid along its row or column line, turned half-way away from
// the body: the ring folds under the seat's edge, not out beside the hips
// where the hands hang.
Eigen::Vector3d outward(const SeatGrid& g, uint32_t k, uint32_t j, int dk, int dj) {
  const Eigen::Vector3d d = g.vertex(k, j) - g.vertex(k - dk, j - dj);
  if (d.norm() < kNoDirection) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d folded = d.normalized() - boundary_normal(g, k, j);
  return folded.norm() > kNoDirection ? Eigen::Vector3d(folded.normalized())
                                      : Eigen::Vector3d::Zero();
}

// min sum (x_i - target_i)^2 subject to x_{i+1} - x_i >= gap and lo <= x <= hi
// (the ends included): shifting by i*gap makes it isotonic regression, solved
// by pool-adjacent-violators, and with constant bounds the clamp is exact.
std::vector<double> spread(const std::vector<double>& target, double lo, double hi, double gap) {
  const size_t n = target.size();
  if (n == 0) return {};
  gap = std::min(gap, n > 1 ? (hi - lo) / static_cast<double>(n - 1) : 0.0);
  std::vector<double> y(n);
  for (size_t i = 0; i < n; ++i) y[i] = target[i] - gap * static_cast<double>(i);
  std::vector<double> value, weight;
  std::vector<size_t> count;
  for (size_t i = 0; i < n; ++i) {
    value.push_back(y[i]);
    weight.push_back(1.0);
    count.push_back(1);
    while (value.size() > 1 && value[value.size() - 2] > value.back()) {
      const double w = weight[weight.size() - 2] + weight.back();
      const double v =
          (value[value.size() - 2] * weight[weight.size() - 2] + value.back() * weight.back()) / w;
      const size_t c = count[count.size() - 2] + count.back();
      value.pop_back();
      weight.pop_back();
      count.pop_back();
      value.back() = v;
      weight.back() = w;
      count.back() = c;
    }
  }
  std::vector<double> x;
  x.reserve(n);
  const double ylo = lo, yhi = hi - gap * static_cast<double>(n - 1);
  for (size_t b = 0; b < value.size(); ++b) {
    for (size_t c = 0; c < count[b]; ++c) x.push_back(std::clamp(value[b], ylo, yhi));
  }
  for (size_t i = 0; i < n; ++i) x[i] += gap * static_cast<double>(i);
  return x;
}

double lowest_z(const SeatGrid& g) {
  double z = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : g.vertices) z = std::min(z, v.z());
  return z;
}

// How far from vertical the ground ring's rungs lean backwards (degrees).
constexpr double kGroundSlopeDeg = 20.0;
// How far the floor rectangle stands off the ring's footprint (m).
constexpr double kGroundMargin = 0.03;

// A trunk bent forward puts the top of the back in front of the rows under
// it, and rungs that lean only kGroundSlopeDeg back from the top edge can
// pass through them. A back edge of the floor rectangle that surely clears
// them: the rung from every top-edge vertex T passes kGroundMargin behind
// every vertex V below it in its own and the neighbouring columns, which
// the ring faces beside the rung span (at V's height the rung from T to x
// lies at x_T + (x - x_T) (z_T - z_V) / (z_T - z_floor)). A vertex farther
// across is beside the rung, not under it. The margin is kept at V's height,
// so a V just below T asks for far more than the seat needs: this is the
// far end of clear_back_side's search, not the ring's edge.
double back_clearance(const SeatGrid& g, double zmin) {
  const uint32_t top = g.rows;
  double x = -std::numeric_limits<double>::infinity();
  for (uint32_t j = 0; j <= g.cols; ++j) {
    const Eigen::Vector3d& t = g.vertex(top, j);
    for (uint32_t k = 0; k < top; ++k) {
      for (uint32_t i = j > 0 ? j - 1 : 0; i <= std::min(j + 1, g.cols); ++i) {
        const Eigen::Vector3d& v = g.vertex(k, i);
        const double behind = v.x() + kGroundMargin - t.x();
        if (behind <= 0 || !(v.z() < t.z())) continue;
        x = std::max(x, t.x() + behind * (t.z() - zmin) / (t.z() - v.z()));
      }
    }
  }
  return x;
}

// The ground ring before its floor rectangle's back edge is chosen: the
// grown grid with its sides' vertices in landing order, and the rectangle
// around the ring's footprint (the back edge kGroundMargin behind it).
struct GroundPlan {
  SeatGrid out;
  double zmin = 0, xmin = 0, xmax = 0, ymin = 0, ymax = 0;
};

GroundPlan plan_ground_ring(const SeatGrid& g, double min_spacing) {
  GroundPlan plan;
  plan.out = grown(g);
  SeatGrid& out = plan.out;
  const uint32_t R = g.rows, C = g.cols;
  const double zmin = std::min(g.floor_z, lowest_z(g));
  plan.zmin = out.floor_z = zmin;
  // Every boundary vertex drops to the floor along one direction, sloping
  // backwards: parallel rungs never cross, and a back that rises keeps its
  // rungs in order however it curves (docs/template.md).
  const double slope = std::tan(radians(kGroundSlopeDeg));
  auto landing_x = [&](const Eigen::Vector3d& v) { return v.x() + (v.z() - zmin) * slope; };
  // A side of the ring that doubles back (a foot drawn back behind its knee)
  // would twist the ground faces under it: its vertices first move along x
  // until they land in order, so each rung has its own stretch of floor.
  for (uint32_t j : {0u, C}) {
    std::vector<double> landing;
    for (uint32_t k = 0; k <= R; ++k) landing.push_back(landing_x(g.vertex(k, j)));
    const std::vector<double> ordered =
        spread(landing, -std::numeric_limits<double>::infinity(),
               std::numeric_limits<double>::infinity(), 0.5 * min_spacing);
    for (uint32_t k = 0; k <= R; ++k)
      out.vertices[out.vertex_index(k + 1, j + 1)].x() += ordered[k] - landing[k];
  }
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (uint32_t k = 0; k <= R; ++k) {
    for (uint32_t j = 0; j <= C; ++j) {
      if (k != 0 && k != R && j != 0 && j != C) continue;
      const Eigen::Vector3d& v = out.vertex(k + 1, j + 1);
      xmin = std::min(xmin, landing_x(v));
      xmax = std::max(xmax, landing_x(v));
      ymin = std::min(ymin, v.y());
      ymax = std::max(ymax, v.y());
    }
  }
  // The rectangle stands off the ring's footprint so no rung has zero length
  // (the feet's plate lies on the floor).
  plan.xmin = xmin - kGroundMargin;
  plan.xmax = xmax + kGroundMargin;
  plan.ymin = ymin - kGroundMargin;
  plan.ymax = ymax + kGroundMargin;
  return plan;
}

// The ring of the plan on the rectangle whose back edge lies at xmax.
SeatGrid lay_ground_ring(const SeatGrid& g, const GroundPlan& plan, double xmax,
                         double min_spacing) {
  SeatGrid out = plan.out;
  const uint32_t R = g.rows, C = g.cols;
  const double zmin = plan.zmin, xmin = plan.xmin, ymin = plan.ymin, ymax = plan.ymax;
  const double slope = std::tan(radians(kGroundSlopeDeg));
  auto landing_x = [&](const Eigen::Vector3d& v) { return v.x() + (v.z() - zmin) * slope; };
  // Front (k = 0) and back (k = R) sides run along y; left and right along x.
  std::vector<double> front, back, left, right;
  for (uint32_t j = 0; j <= C; ++j) {
    front.push_back(g.vertex(0, j).y());
    back.push_back(g.vertex(R, j).y());
  }
  for (uint32_t k = 0; k <= R; ++k) {
    left.push_back(landing_x(out.vertex(k + 1, 1)));
    right.push_back(landing_x(out.vertex(k + 1, C + 1)));
  }
  // The corners are the rectangle's; the side vertices keep a gap from them.
  const double gy = std::min(min_spacing, 0.25 * (ymax - ymin) / (C + 1));
  const double gx = std::min(min_spacing, 0.25 * (xmax - xmin) / (R + 1));
  const std::vector<double> fy = spread(front, ymin + gy, ymax - gy, gy);
  const std::vector<double> by = spread(back, ymin + gy, ymax - gy, gy);
  const std::vector<double> lx = spread(left, xmin + gx, xmax - gx, gx);
  const std::vector<double> rx = spread(right, xmin + gx, xmax - gx, gx);
  auto put = [&](uint32_t k, uint32_t j, double x, double y) {
    out.vertices[out.vertex_index(k, j)] = Eigen::Vector3d(x, y, zmin);
  };
  for (uint32_t j = 0; j <= C; ++j) {
    put(0, j + 1, xmin, fy[j]);
    put(R + 2, j + 1, xmax, by[j]);
  }
  for (uint32_t k = 0; k <= R; ++k) {
    put(k + 1, 0, lx[k], ymin);
    put(k + 1, C + 2, rx[k], ymax);
  }
  put(0, 0, xmin, ymin);
  put(0, C + 2, xmin, ymax);
  put(R + 2, 0, xmax, ymin);
  put(R + 2, C + 2, xmax, ymax);
  mark_ring(out, SEAT_FACE_GROUND);
  return out;
}

// Whether the ring's back side (its last row of faces) meets no other face,
// split into triangles as a host would (grid/triangulated_validity.h).
bool back_side_clear(const SeatGrid& ring) {
  std::vector<std::array<uint32_t, 4>> quads;
  quads.reserve(size_t{ring.rows} * ring.cols);
  for (uint32_t r = 0; r < ring.rows; ++r)
    for (uint32_t c = 0; c < ring.cols; ++c) quads.push_back(ring.quad(r, c));
  const TriangulatedIntersections hits = find_triangulated_intersections(ring.vertices, quads);
  for (uint32_t c = 0; c < ring.cols; ++c)
    if (hits.involved[size_t{ring.rows - 1} * ring.cols + c] != 0) return false;
  return true;
}

// A back side that cuts through the seat (a trunk bent forward over it): the
// back edge moves back to the nearest place, within kClearanceSteps halvings
// between where it was and back_clearance's bound, where the back side
// clears the seat, and kGroundMargin further. If even the bound does not
// clear it, the bound's ring is kept and the metrics say what is wrong.
constexpr int kClearanceSteps = 8;

SeatGrid clear_back_side(const SeatGrid& g, const GroundPlan& plan, double min_spacing) {
  double cut = plan.xmax, clear = std::max(back_clearance(g, plan.zmin), plan.xmax);
  SeatGrid ring = lay_ground_ring(g, plan, clear, min_spacing);
  if (!back_side_clear(ring)) return ring;
  for (int step = 0; step < kClearanceSteps; ++step) {
    const double mid = 0.5 * (cut + clear);
    SeatGrid trial = lay_ground_ring(g, plan, mid, min_spacing);
    if (back_side_clear(trial)) {
      clear = mid;
      ring = std::move(trial);
    } else {
      cut = mid;
    }
  }
  SeatGrid margin = lay_ground_ring(g, plan, clear + kGroundMargin, min_spacing);
  return back_side_clear(margin) ? margin : ring;
}

}  // namespace

SeatGrid extrude_border_ring(const SeatGrid& g, double width) {
  SeatGrid out = grown(g);
  const uint32_t R = g.rows, C = g.cols;
  for (uint32_t k = 0; k <= R; ++k) {
    for (uint32_t j = 0; j <= C; ++j) {
      const int dk = k == 0 ? -1 : k == R ? 1 : 0;
      const int dj = j == 0 ? -1 : j == C ? 1 : 0;
      if (dk == 0 && dj == 0) continue;
      // Edge vertices move once; a corner moves along both lines.
      const Eigen::Vector3d& v = g.vertex(k, j);
      const Eigen::Vector3d along_row = dk != 0 ? outward(g, k, j, dk, 0) : Eigen::Vector3d::Zero();
      const Eigen::Vector3d along_col = dj != 0 ? outward(g, k, j, 0, dj) : Eigen::Vector3d::Zero();
      const uint32_t ok = static_cast<uint32_t>(static_cast<int>(k) + 1 + dk);
      const uint32_t oj = static_cast<uint32_t>(static_cast<int>(j) + 1 + dj);
      if (dk != 0) out.vertices[out.vertex_index(ok, j + 1)] = v + along_row * width;
      if (dj != 0) out.vertices[out.vertex_index(k + 1, oj)] = v + along_col * width;
      if (dk != 0 && dj != 0)
        out.vertices[out.vertex_index(ok, oj)] = v + (along_row + along_col) * width;
    }
  }
  // The ring never dips below the floor (the feet's plate lies on it).
  const double floor = std::min(g.floor_z, lowest_z(g));
  for (Eigen::Vector3d& v : out.vertices) v.z() = std::max(v.z(), floor);
  mark_ring(out, SEAT_FACE_BORDER);
  return out;
}

SeatGrid add_ground_ring(const SeatGrid& g, double min_spacing) {
  const GroundPlan plan = plan_ground_ring(g, min_spacing);
  SeatGrid ring = lay_ground_ring(g, plan, plan.xmax, min_spacing);
  if (back_side_clear(ring)) return ring;
  return clear_back_side(g, plan, min_spacing);
}

}  // namespace seat
