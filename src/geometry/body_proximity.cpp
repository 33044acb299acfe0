// Body-to-seat proximity (docs/metrics.md, "Cost").
#include "geometry/body_proximity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/checked_fill.h"

namespace seat {
namespace {

// Cells of 10 cm (measured best of 5-15 cm, and better than 5 cm cells
// drawing on lists of 10-20 cm blocks): a seated body fills ~250. A body
// over 6.4 m across gets bigger cells, so the dense cell array stays small.
constexpr double kCellSize = 0.10;
// A fine surface (geometry/seat_surface_query.h) has many small triangles
// within a cell's reach: smaller cells keep the lists and walks short
// (docs/subdivide.md, "Cost").
constexpr double kFineCellSize = 0.05;
constexpr double kMaxCellsPerAxis = 64;
// Distances carry rounding of about 1e-16 m per metre; this margin, far
// above it, keeps the Lipschitz shortcuts exact.
constexpr double kSafety = 1e-9;
// A closest-point query tries tens of triangles: a cancel point every 64.
constexpr size_t kQueriesPerCheck = 64;

}  // namespace

BodyProximity::BodyProximity(const SeatSurface& surface,
                             const std::vector<Eigen::Vector3d>& positions, double radius,
                             double margin, const Progress& progress)
    : surface_(&surface),
      radius_(radius),
      margin_(margin),
      buckets_(positions, surface.fine() ? kFineCellSize : kCellSize, kMaxCellsPerAxis, progress) {
  const size_t n = positions.size();
  assign_checked(triangle_, n, kNoTriangle, progress);
  assign_checked(distance_, n, std::numeric_limits<double>::infinity(), progress);
  assign_checked<uint8_t>(inside_, n, 0, progress);
  if (n == 0 || surface.empty()) return;

  half_diagonal_ = 0.5 * std::sqrt(3.0) * buckets_.cell_size();
  const uint32_t cells = buckets_.cells();
  cell_bound_.assign(cells, std::numeric_limits<double>::infinity());
  list_begin_.assign(cells, 0);
  list_end_.assign(cells, 0);

  uint32_t hint = kNoTriangle;  // the last cell's nearest: the next is beside it
  for (uint32_t c = 0; c < cells; ++c) {
    progress.check();
    if (buckets_.begin(c) != buckets_.end(c))
      settle_cell(c, positions, buckets_.begin(c), buckets_.end(c), hint, progress);
  }

  if (surface.closed()) return;
  double deepest = 0;
  for (size_t v = 0; v < n; ++v)
    if (inside_[v]) deepest = std::max(deepest, distance_[v]);
  if (deepest <= 0.5 * radius_) return;
  // A deep cut: decide every far vertex by its true closest point.
  const double unbounded = std::numeric_limits<double>::infinity();
  for (size_t v = 0; v < n; ++v) {
    progress.check_every(v);
    if (found(v)) continue;
    const SurfaceHit h = surface.closest(positions[v], unbounded, hint);
    if (!h.found()) continue;
    hint = h.triangle;
    distance_[v] = std::sqrt(h.squared_distance);
    inside_[v] = surface.inside(positions[v], h);
    if (inside_[v]) triangle_[v] = h.triangle;  // its depth, for the penetration
  }
}

void BodyProximity::settle_cell(uint32_t cell, const std::vector<Eigen::Vector3d>& positions,
                                const uint32_t* first, const uint32_t* last, uint32_t& hint,
                                const Progress& progress) {
  const SeatSurface& s = *surface_;
  const Eigen::Vector3d c = buckets_.centre_of(cell);
  const double reach = half_diagonal_ + margin_;
  // Every point x within reach of c has its closest triangle within
  // d_c + 2 |x - c| of c, and any triangle within radius of x lies within
  // radius + |x - c| of c.
  const double limit = radius_ + reach;
  const uint32_t begin = static_cast<uint32_t>(list_.size());
  uint32_t nearest = kNoTriangle;
  const double d_c = s.triangles_near(c, limit, 2 * reach, hint, list_, &nearest);
  if (nearest != kNoTriangle) hint = nearest;
  cell_bound_[cell] = d_c;

  if (nearest == kNoTriangle) {
    // Far (nothing within limit, d_c a lower bound >= limit): no vertex here
    // is within radius. With the cell inside the empty
    // ball around c and clear of the floor plane, none crosses the solid's
    // boundary on its way from c: one ray decides the cell.
    // Under the floor plane the inside state also depends on the footprint
    // and the closest face's side (SeatSurface::inside), which an empty ball
    // does not keep: each vertex there is decided on its own.
    const double floor_z = s.floor_z();
    const bool above_floor = c.z() - floor_z > 0.5 * buckets_.cell_size() + kSafety;
    const bool shared = s.closed() && above_floor && d_c > half_diagonal_ + kSafety;
    const bool centre_inside = shared && s.inside_by_ray(c);
    for (const uint32_t* v = first; v != last; ++v) {
      distance_[*v] = d_c - (positions[*v] - c).norm() - kSafety;
      inside_[*v] = shared ? centre_inside : s.inside_unbounded(positions[*v], hint);
    }
    return;
  }
  list_begin_[cell] = begin;
  list_end_[cell] = static_cast<uint32_t>(list_.size());
  const double listed = std::min(limit, d_c + 2 * reach);
  const SeatSurface::Nearby* lf = list_.data() + list_begin_[cell];
  const SeatSurface::Nearby* ll = list_.data() + list_end_[cell];
  // A closed seat: the centre's own inside state, which a vertex inside the
  // empty ball of radius d_c around it shares when both are above the floor
  // plane. (An open seat's inside region also ends beside its rim, away
  // from the surface, so there nothing is shared; nor is it under the floor
  // plane, where it depends on the closest face, SeatSurface::inside.)
  const bool centre_inside = s.closed() && s.inside(c, s.closest_on(c, nearest));
  const double floor_z = s.floor_z();
  const double radius_sq = radius_ * radius_;
  uint32_t neighbour = kNoTriangle;  // the last vertex's closest: on this list
  for (const uint32_t* v = first; v != last; ++v) {
    progress.check_every(static_cast<size_t>(v - first), kQueriesPerCheck);
    const Eigen::Vector3d& x = positions[*v];
    const double offset = (x - c).norm();
    double nearest_sq;
    const SurfaceHit best =
        s.closest_among(x, lf, ll, offset + kSafety, radius_sq, &nearest_sq, neighbour);
    if (best.found()) neighbour = best.triangle;
    if (best.found()) {
      triangle_[*v] = best.triangle;
      distance_[*v] = std::sqrt(best.squared_distance);
    } else {
      // Triangles left off the list are at least listed - offset away.
      distance_[*v] = std::min(std::sqrt(nearest_sq), listed - offset - kSafety);
    }
    const bool shares =
        s.closed() && offset < d_c - kSafety && x.z() >= floor_z && c.z() >= floor_z;
    if (shares)
      inside_[*v] = centre_inside;
    else if (s.closed())
      inside_[*v] = best.found() ? s.inside(x, best) : s.inside_unbounded(x, nearest);
    else
      inside_[*v] = best.found() && s.inside(x, best);
  }
}

bool BodyProximity::closest_moved(uint32_t v, const Eigen::Vector3d& x, double bound_sq,
                                  SurfaceHit& hit) const {
  hit = SurfaceHit{};
  if (cell_bound_.empty() || bound_sq > radius_ * radius_) return surface_->empty();

  const uint32_t cell = buckets_.cell_of(v);
  const double from_centre = (x - buckets_.centre_of(cell)).norm();
  if (from_centre > half_diagonal_ + margin_) return false;
  if (list_end_[cell] == list_begin_[cell]) {
    // A far cell: nothing came within radius + reach of its centre.
    return cell_bound_[cell] - from_centre - kSafety >= std::sqrt(bound_sq);
  }
  hit = surface_->closest_among(x, list_.data() + list_begin_[cell], list_.data() + list_end_[cell],
                                from_centre + kSafety, bound_sq, nullptr, triangle_[v]);
  return true;
}

FaceCuts cuts_by_face(const BodyProximity& proximity, const std::vector<double>& softness,
                      size_t faces) {
  FaceCuts cuts;
  cuts.per_face.assign(faces, 0.0);
  for (size_t v = 0; v < proximity.size(); ++v) {
    if (!proximity.inside(v) || !proximity.found(v)) continue;
    const double beyond = proximity.distance(v) - softness[v];
    if (beyond <= 0) continue;
    double& face = cuts.per_face[proximity.triangle(v) / 2];
    face = std::max(face, beyond);
    cuts.deepest = std::max(cuts.deepest, beyond);
    cuts.vertices.push_back(static_cast<uint32_t>(v));
    cuts.beyond.push_back(beyond);
  }
  return cuts;
}

}  // namespace seat
