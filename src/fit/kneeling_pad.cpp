// The kneeling seat: a pad under the shins and feet (docs/template.md,
// "Beyond the thesis"), laid on the advanced template's fitted grid.
#include "fit/kneeling_pad.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fit/segment_vertices.h"

namespace seat {
namespace {

// How far the pad reaches past the knees, the toes and the buttocks, and
// the least length of each of its rows (m).
constexpr double kPadMargin = 0.03;
constexpr double kMinRowLength = 0.05;
constexpr uint32_t kPadRows = SEAT_ROW_SEAT + 1;  // vertex rows 0..3 move

constexpr uint32_t bit(int32_t role) { return 1u << role; }

struct PadExtent {
  double floor = std::numeric_limits<double>::infinity();
  double front = std::numeric_limits<double>::infinity();  // the knees
  double toes = -std::numeric_limits<double>::infinity();  // the back of the feet
  double behind = -std::numeric_limits<double>::infinity();
  double left = std::numeric_limits<double>::infinity(), right = -left;
};

PadExtent pad_extent(const PosedBody& body, double seat_top) {
  const uint32_t legs = bit(SEAT_ROLE_THIGH_L) | bit(SEAT_ROLE_THIGH_R) | bit(SEAT_ROLE_SHIN_L) |
                        bit(SEAT_ROLE_SHIN_R) | bit(SEAT_ROLE_FOOT_L) | bit(SEAT_ROLE_FOOT_R) |
                        bit(SEAT_ROLE_TOES_L) | bit(SEAT_ROLE_TOES_R);
  const uint32_t feet =
      bit(SEAT_ROLE_FOOT_L) | bit(SEAT_ROLE_FOOT_R) | bit(SEAT_ROLE_TOES_L) | bit(SEAT_ROLE_TOES_R);
  PadExtent e;
  for (size_t v = 0; v < body.positions.size(); ++v) {
    const Eigen::Vector3d& p = body.positions[v];
    if (p.z() < seat_top) e.behind = std::max(e.behind, p.x());
    if (role_weight(body, v, legs) < 0.5) continue;
    e.floor = std::min(e.floor, p.z());
    e.front = std::min(e.front, p.x());
    e.left = std::min(e.left, p.y());
    e.right = std::max(e.right, p.y());
    if (role_weight(body, v, feet) >= 0.5) e.toes = std::max(e.toes, p.x());
  }
  return e;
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

}  // namespace

void lay_kneeling_pad(const PosedBody& body, SeatGrid& g) {
  if (g.rows < kPadRows || g.cols != 3) return;
  // The seat row rises from behind the buttocks to the fitted back's foot,
  // never forwards over them.
  double seat_top = -std::numeric_limits<double>::infinity();
  double back_foot = -std::numeric_limits<double>::infinity();
  for (uint32_t j = 0; j <= g.cols; ++j) {
    seat_top = std::max(seat_top, g.vertex(kPadRows, j).z());
    back_foot = std::max(back_foot, g.vertex(kPadRows, j).x());
  }
  const PadExtent e = pad_extent(body, seat_top);
  const double ankle =
      0.5 * (joint_head(body, SEAT_ROLE_FOOT_L).x() + joint_head(body, SEAT_ROLE_FOOT_R).x());
  std::array<double, kPadRows> x = {e.front - kPadMargin, ankle, e.toes + kPadMargin,
                                    std::max(e.behind + kPadMargin, back_foot)};
  for (uint32_t k = 1; k < kPadRows; ++k) x[k] = std::max(x[k], x[k - 1] + kMinRowLength);
  std::array<double, 4> y = {std::min(e.left - kPadMargin, g.vertex(kPadRows, 0).y()),
                             g.vertex(kPadRows, 1).y(), g.vertex(kPadRows, 2).y(),
                             std::max(e.right + kPadMargin, g.vertex(kPadRows, 3).y())};
  for (uint32_t k = 0; k < kPadRows; ++k)
    for (uint32_t j = 0; j <= g.cols; ++j)
      g.vertices[g.vertex_index(k, j)] = Eigen::Vector3d(x[k], y[j], e.floor);
  FittedPlane pad;
  pad.centre = Eigen::Vector3d(0.5 * (x[0] + x[2]), 0.5 * (y[0] + y[3]), e.floor);
  pad.normal = Eigen::Vector3d::UnitZ();
  pad.part = SEAT_ROW_SHINS;
  pad.method = SEAT_FIT_SKELETON;
  g.planes.push_back(pad);
  const int32_t pad_plane = static_cast<int32_t>(g.planes.size()) - 1;
  for (uint32_t r = 0; r < kPadRows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      GridFace& f = g.faces[r * g.cols + c];
      const bool on_pad = r < SEAT_ROW_THIGHS;  // under the shins and the feet
      f.kind = on_pad ? SEAT_FACE_SUPPORT : SEAT_FACE_CONNECTOR;
      f.plane = on_pad ? pad_plane : -1;
    }
  }
  drop_unused_planes(g);
  g.structure &= ~static_cast<uint32_t>(SEAT_STRUCTURE_MERGED_FEET | SEAT_STRUCTURE_MERGED_SHINS |
                                        SEAT_STRUCTURE_MERGED_THIGHS);
  g.structure |= SEAT_STRUCTURE_KNEELING;
}

}  // namespace seat
