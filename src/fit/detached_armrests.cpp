// The initial model's detached armrests (thesis 4.2.4; docs/template.md,
// "The initial model").
#include "fit/detached_armrests.h"

#include <Eigen/Geometry>

#include "geometry/body_proximity.h"
#include "geometry/seat_surface_query.h"
#include "grid/extra_faces.h"
#include "grid/grid_surface.h"

namespace seat {
namespace {

// How far behind the connector and the armrest a body vertex counts as cut
// (m): the metrics' band, so the path the fit calls free is one the metrics
// call clear.
constexpr double kBand = 0.1;
// The armrest drops by at most this (m), in a few passes, past its cut by the margin.
constexpr double kMaxDrop = 0.03;
constexpr int kDropPasses = 3;
constexpr double kDropMargin = 0.002;

// The seat face the armrests join: the support face of the seat row.
bool seat_face(const SeatGrid& g, uint32_t& row, uint32_t& col) {
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      const GridFace& f = g.face(r, c);
      if (f.kind == SEAT_FACE_SUPPORT && f.part == SEAT_ROW_SEAT) {
        row = r;
        col = c;
        return true;
      }
    }
  }
  return false;
}

FaceCuts sheet_cuts(const PosedBody& body, const std::vector<double>& softness,
                    const SeatGrid& sheet, const Progress& progress) {
  const SeatSurface surface(grid_surface(sheet));
  const BodyProximity proximity(surface, body.positions, kBand, 0.0, progress);
  return cuts_by_face(proximity, softness, sheet.faces.size());
}

// The forearm may sink into its rectangle a little deeper than its softness
// where the RANSAC plane runs under a bulge: the rectangle drops along its
// normal by the cut (plus a margin), at most kMaxDrop, as the last repair
// moves the grid's faces. Whether the path to the seat face is then free is
// the connector's own cut. Returns false when a cut stays.
bool clear_armrest(const PosedBody& body, const std::vector<double>& softness, SeatGrid& g,
                   DetachedArmrest& a, const Progress& progress) {
  double dropped = 0;
  for (int pass = 0; pass < kDropPasses; ++pass) {
    const FaceCuts cuts = sheet_cuts(body, softness, detached_sheet(g, a), progress);
    if (cuts.per_face[0] > 0) return false;  // the connector: the path is blocked
    const double cut = cuts.per_face[1];
    if (cut <= 0) return true;
    dropped += cut + kDropMargin;
    if (dropped > kMaxDrop) return false;
    FittedPlane& plane = g.planes[a.plane];
    const Eigen::Vector3d drop = plane.normal * (cut + kDropMargin);
    for (Eigen::Vector3d& c : a.corners) c -= drop;
    plane.centre -= drop;
  }
  return false;
}

}  // namespace

void attach_detached_armrests(const PosedBody& body, const std::vector<double>& softness,
                              std::array<ArmrestFit, 2>& fits, SeatGrid& g,
                              const Progress& progress) {
  uint32_t row = 0, col = 0;
  if (!seat_face(g, row, col)) return;
  for (int i = 0; i < 2; ++i) {
    ArmrestFit& fit = fits[i];
    if (!fit.accepted) continue;
    const bool left = i == 0;
    DetachedArmrest a;
    const uint32_t j = left ? col : col + 1;  // the seat face's vertex column on that side
    a.seat_edge = {g.vertex_index(row, j), g.vertex_index(row + 1, j)};
    a.corners = fit.corners;
    a.part = left ? SEAT_PART_ARMREST_LEFT : SEAT_PART_ARMREST_RIGHT;
    a.plane = static_cast<int32_t>(g.planes.size());
    g.planes.push_back(fit.plane);
    if (!clear_armrest(body, softness, g, a, progress)) {
      g.planes.pop_back();
      fit.accepted = false;
      fit.code = SEAT_ARMREST_BLOCKED;
      fit.reason = left ? "the left armrest's connector is blocked by the body"
                        : "the right armrest's connector is blocked by the body";
      continue;
    }
    g.detached.push_back(a);
    g.structure |= left ? SEAT_STRUCTURE_ARMREST_LEFT : SEAT_STRUCTURE_ARMREST_RIGHT;
  }
}

}  // namespace seat
