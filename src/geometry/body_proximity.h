// What every seat metric needs to know about the seat near each body vertex
// (docs/metrics.md, "Cost"), found once: the closest seat point within a
// radius, a lower bound on the distance otherwise, and whether the vertex is
// inside the seat's solid.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/progress.h"
#include "geometry/seat_surface_query.h"
#include "geometry/vertex_buckets.h"

namespace seat {

// The body's vertices are bucketed into cubic cells. One query per cell,
// from its centre c (d_c: the distance there), settles the whole cell:
//   - d_c > radius + reach: every vertex of it is farther than radius; and
//     when the ball of radius d_c holds the cell, they share c's inside state;
//   - otherwise the cell keeps the triangles within d_c + 2 reach of c, which
//     (the distance being 1-Lipschitz) hold the closest triangle of every
//     point within reach of c, and its vertices search only those.
// reach = the cell's half-diagonal + margin, so the lists stay exact for a
// vertex the elastic bed has moved by up to margin.
//
// Open surfaces (no solid): a vertex farther than radius is outside, unless
// some inside vertex lies deeper than half the radius; the seat then cuts
// deep into the body, and the far vertices are decided with unbounded
// queries so the cut is measured in full.
class BodyProximity {
 public:
  // progress: a cancel point per cell and in the deep-cut pass (docs/cancel.md).
  BodyProximity(const SeatSurface& surface, const std::vector<Eigen::Vector3d>& positions,
                double radius, double margin, const Progress& progress);

  double radius() const { return radius_; }
  size_t size() const { return triangle_.size(); }
  // Whether v's closest seat point was found (within radius, or deeper for
  // an inside vertex of an open seat's deep cut), and its triangle.
  bool found(size_t v) const { return triangle_[v] != kNoTriangle; }
  uint32_t triangle(size_t v) const { return triangle_[v]; }
  const std::vector<uint32_t>& triangles() const { return triangle_; }
  // The distance to the seat: exact when found, a lower bound otherwise.
  double distance(size_t v) const { return distance_[v]; }
  const std::vector<double>& distances() const { return distance_; }
  bool inside(size_t v) const { return inside_[v] != 0; }

  // The closest point within sqrt(bound_sq) (at most radius) of x, vertex
  // v's position after the body moved, from v's cell's list (v's own closest
  // triangle, on that list, tried first). Returns false, answering nothing,
  // when x has left the reach the list was made for.
  bool closest_moved(uint32_t v, const Eigen::Vector3d& x, double bound_sq, SurfaceHit& hit) const;

 private:
  void settle_cell(uint32_t cell, const std::vector<Eigen::Vector3d>& positions,
                   const uint32_t* first, const uint32_t* last, uint32_t& hint,
                   const Progress& progress);

  const SeatSurface* surface_;
  double radius_, margin_;
  VertexBuckets buckets_;  // the body's vertices by cell
  double half_diagonal_ = 0;

  // Per vertex, kept small: these are the evaluation's largest arrays.
  std::vector<uint32_t> triangle_;
  std::vector<double> distance_;
  std::vector<uint8_t> inside_;

  std::vector<double> cell_bound_;    // per cell: d_c, or a lower bound on it if far; empty
                                      // when nothing was settled
  std::vector<uint32_t> list_begin_;  // per cell: its triangles, list_[begin, end)
  std::vector<uint32_t> list_end_;
  std::vector<SeatSurface::Nearby> list_;
};

// Where a grid seat cuts into the body, by face: per face f (triangles 2 f
// and 2 f + 1, geometry/seat_surface_query.h), the deepest that an inside
// vertex whose closest seat point was found on f lies beyond its softness (0
// where none does), and the deepest over all faces. The metrics compute it
// with the rest and the last repair (fit/penetration_repair.h) starts from
// it, so both answer the same question the same way.
struct FaceCuts {
  std::vector<double> per_face;
  double deepest = 0;
  // Each such vertex and how far beyond its softness it lies (the last
  // repair shares a cut among the faces near it, docs/stability.md).
  std::vector<uint32_t> vertices;
  std::vector<double> beyond;
};

FaceCuts cuts_by_face(const BodyProximity& proximity, const std::vector<double>& softness,
                      size_t faces);

}  // namespace seat
