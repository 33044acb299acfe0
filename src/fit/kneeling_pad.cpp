// The kneeling seat: a pad under the shins and feet and a riser behind the
// body (docs/template.md, "Beyond the thesis"), laid on the advanced
// template's fitted grid.
#include "fit/kneeling_pad.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fit/segment_vertices.h"

namespace seat {
namespace {

// How far the pad reaches past the knees, the toes and the body's back, and
// the least length of each of its rows (m).
constexpr double kPadMargin = 0.03;
constexpr double kMinRowLength = 0.05;
constexpr uint32_t kPadRows = SEAT_ROW_SEAT + 1;  // vertex rows 0..3 lie on the floor
constexpr uint32_t kRiserTop = kPadRows;          // vertex row 4: the riser's top
constexpr uint32_t kBackTop = kPadRows + 1;       // vertex row 5: the lower back row's top
// Halvings of the riser's height range: far below a millimetre.
constexpr int kRiserSteps = 16;

constexpr uint32_t bit(int32_t role) { return 1u << role; }

struct PadExtent {
  double floor = std::numeric_limits<double>::infinity();
  double front = std::numeric_limits<double>::infinity();  // the knees
  double toes = -std::numeric_limits<double>::infinity();  // the back of the feet
  double behind = -std::numeric_limits<double>::infinity();
  double left = std::numeric_limits<double>::infinity(), right = -left;
};

// behind: the rearmost body vertex below the lower back row's top, whatever
// its role (the heels, the buttocks resting on them, the toes).
PadExtent pad_extent(const PosedBody& body, double back_top) {
  const uint32_t legs = bit(SEAT_ROLE_THIGH_L) | bit(SEAT_ROLE_THIGH_R) | bit(SEAT_ROLE_SHIN_L) |
                        bit(SEAT_ROLE_SHIN_R) | bit(SEAT_ROLE_FOOT_L) | bit(SEAT_ROLE_FOOT_R) |
                        bit(SEAT_ROLE_TOES_L) | bit(SEAT_ROLE_TOES_R);
  const uint32_t feet =
      bit(SEAT_ROLE_FOOT_L) | bit(SEAT_ROLE_FOOT_R) | bit(SEAT_ROLE_TOES_L) | bit(SEAT_ROLE_TOES_R);
  PadExtent e;
  for (size_t v = 0; v < body.positions.size(); ++v) {
    const Eigen::Vector3d& p = body.positions[v];
    if (p.z() < back_top) e.behind = std::max(e.behind, p.x());
    if (role_weight(body, v, legs) < 0.5) continue;
    e.floor = std::min(e.floor, p.z());
    e.front = std::min(e.front, p.x());
    e.left = std::min(e.left, p.y());
    e.right = std::max(e.right, p.y());
    if (role_weight(body, v, feet) >= 0.5) e.toes = std::max(e.toes, p.x());
  }
  return e;
}

// The fitted top edge of the lower back row at lateral position y: linear
// between its column lines.
Eigen::Vector3d back_top_at(const SeatGrid& g, double y) {
  for (uint32_t j = 0; j < g.cols; ++j) {
    const Eigen::Vector3d& a = g.vertex(kBackTop, j);
    const Eigen::Vector3d& b = g.vertex(kBackTop, j + 1);
    if (y > b.y() && j + 1 < g.cols) continue;
    const double span = b.y() - a.y();
    const double t = span > 0 ? std::clamp((y - a.y()) / span, 0.0, 1.0) : 0.0;
    return a + t * (b - a);
  }
  return g.vertex(kBackTop, 0);
}

// Whether the lower back row, from a riser top at (x, z) up to its fitted
// top edge, passes behind every body vertex beside it, less its softness
// (what the metrics call a cut, docs/metrics.md).
bool back_row_clears(const PosedBody& body, const std::vector<double>& softness, const SeatGrid& g,
                     double x, double z) {
  const double left = std::min(g.vertex(kBackTop, 0).y(), g.vertex(kRiserTop, 0).y());
  const double right = std::max(g.vertex(kBackTop, g.cols).y(), g.vertex(kRiserTop, g.cols).y());
  for (size_t v = 0; v < body.positions.size(); ++v) {
    const Eigen::Vector3d& p = body.positions[v];
    if (p.z() <= z || p.y() < left || p.y() > right) continue;
    const Eigen::Vector3d top = back_top_at(g, p.y());
    if (p.z() >= top.z()) continue;
    const double line = x + (top.x() - x) * (p.z() - z) / (top.z() - z);
    if (p.x() - (softness.empty() ? 0.0 : softness[v]) > line) return false;
  }
  return true;
}

// The riser's top: the lowest height at which the lower back row, leaning
// from the riser to the fitted back, clears the body (bisection: a higher
// top leaves the row more room, since it leans forwards over the body).
double riser_height(const PosedBody& body, const std::vector<double>& softness, const SeatGrid& g,
                    double x, double floor) {
  double top = std::numeric_limits<double>::infinity();
  for (uint32_t j = 0; j <= g.cols; ++j) top = std::min(top, g.vertex(kBackTop, j).z());
  double low = floor + kMinRowLength, high = top - kMinRowLength;
  if (!(high > low) || back_row_clears(body, softness, g, x, low)) return low;
  if (!back_row_clears(body, softness, g, x, high)) return high;
  for (int step = 0; step < kRiserSteps; ++step) {
    const double mid = 0.5 * (low + high);
    (back_row_clears(body, softness, g, x, mid) ? high : low) = mid;
  }
  return high;
}

// The planes only the replaced rows used go; the others are renumbered.
void drop_unused_planes(SeatGrid& g) {
  std::vector<int32_t> index(g.planes.size(), -1);
  std::vector<FittedPlane> kept;
  for (const GridFace& f : g.faces) {
    if (f.plane < 0 || index[f.plane] >= 0) continue;
    index[f.plane] = static_cast<int32_t>(kept.size());
    kept.push_back(g.planes[f.plane]);
  }
  for (GridFace& f : g.faces)
    if (f.plane >= 0) f.plane = index[f.plane];
  g.planes = std::move(kept);
}

// The pad's plane on the floor; its faces (under the shins and the feet)
// support, the rest of the floor and the riser connect, and the lower back
// row, whose foot left its fitted plane, is measured on its own quads.
void assign_pad_faces(SeatGrid& g, const std::array<double, kPadRows>& x,
                      const std::array<double, 4>& y, double floor) {
  FittedPlane pad;
  pad.centre = Eigen::Vector3d(0.5 * (x[0] + x[2]), 0.5 * (y[0] + y[3]), floor);
  pad.normal = Eigen::Vector3d::UnitZ();
  pad.part = SEAT_ROW_SHINS;
  pad.method = SEAT_FIT_SKELETON;
  g.planes.push_back(pad);
  const int32_t pad_plane = static_cast<int32_t>(g.planes.size()) - 1;
  for (uint32_t r = 0; r <= kPadRows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      GridFace& f = g.faces[r * g.cols + c];
      if (r == kPadRows) {
        f.plane = -1;
        continue;
      }
      const bool on_pad = r < SEAT_ROW_THIGHS;
      f.kind = on_pad ? SEAT_FACE_SUPPORT : SEAT_FACE_CONNECTOR;
      f.plane = on_pad ? pad_plane : -1;
    }
  }
  drop_unused_planes(g);
}

}  // namespace

void lay_kneeling_pad(const PosedBody& body, const std::vector<double>& softness, SeatGrid& g) {
  if (g.rows <= kBackTop || g.cols != 3) return;
  double back_top = std::numeric_limits<double>::infinity();
  for (uint32_t j = 0; j <= g.cols; ++j) back_top = std::min(back_top, g.vertex(kBackTop, j).z());
  const PadExtent e = pad_extent(body, back_top);
  const double ankle =
      0.5 * (joint_head(body, SEAT_ROLE_FOOT_L).x() + joint_head(body, SEAT_ROLE_FOOT_R).x());
  std::array<double, kPadRows> x = {e.front - kPadMargin, ankle, e.toes + kPadMargin,
                                    e.behind + kPadMargin};
  for (uint32_t k = 1; k < kPadRows; ++k) x[k] = std::max(x[k], x[k - 1] + kMinRowLength);
  std::array<double, 4> y = {std::min(e.left - kPadMargin, g.vertex(kRiserTop, 0).y()),
                             g.vertex(kRiserTop, 1).y(), g.vertex(kRiserTop, 2).y(),
                             std::max(e.right + kPadMargin, g.vertex(kRiserTop, 3).y())};
  for (uint32_t k = 0; k < kPadRows; ++k)
    for (uint32_t j = 0; j <= g.cols; ++j)
      g.vertices[g.vertex_index(k, j)] = Eigen::Vector3d(x[k], y[j], e.floor);
  // The riser stands behind the body from the pad's back edge; the lower
  // back row leans from its top to the fitted back.
  const double riser = riser_height(body, softness, g, x[kPadRows - 1], e.floor);
  for (uint32_t j = 0; j <= g.cols; ++j) {
    Eigen::Vector3d& v = g.vertices[g.vertex_index(kRiserTop, j)];
    v = Eigen::Vector3d(x[kPadRows - 1], v.y(), riser);
  }
  assign_pad_faces(g, x, y, e.floor);
  g.structure &= ~static_cast<uint32_t>(SEAT_STRUCTURE_MERGED_FEET | SEAT_STRUCTURE_MERGED_SHINS |
                                        SEAT_STRUCTURE_MERGED_THIGHS);
  g.structure |= SEAT_STRUCTURE_KNEELING;
}

}  // namespace seat
