// The weighted-fitting stage (docs/subdivide.md).
#include "subdivide/smooth_seat.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "geometry/body_proximity.h"
#include "geometry/box_tree.h"
#include "geometry/seat_surface_query.h"
#include "geometry/surface_intersections.h"
#include "grid/grid_surface.h"
#include "grid/grid_validity.h"

namespace seat {
namespace {

// Fits after the first, each with the smoothing of the broken regions raised
// by kRaise (docs/subdivide.md, "Never a broken surface").
constexpr uint32_t kMaxRefits = 3;
constexpr double kRaise = 4.0, kPenaltyRaise = 10.0;
constexpr double kRaiseReach = 2.0;  // cage steps
// Body vertices this near the surface are measured for cuts; deeper ones too.
constexpr double kBand = 0.1;

uint32_t per_face(uint32_t levels, bool refined) {
  const uint32_t left = refined ? (levels > 0 ? levels - 1 : 0) : levels;
  return 1u << left;
}

std::vector<std::array<uint32_t, 4>> quads_of(const SeatGrid& g) {
  std::vector<std::array<uint32_t, 4>> q;
  q.reserve(size_t{g.rows} * g.cols);
  for (uint32_t r = 0; r < g.rows; ++r)
    for (uint32_t c = 0; c < g.cols; ++c) q.push_back(g.quad(r, c));
  return q;
}

// What is wrong with a surface: the quads that intersect (under either
// diagonal) or hold a cut, and the body vertices cut past their softness.
struct Damage {
  std::vector<uint32_t> quads;
  std::vector<uint32_t> cut_vertices;
  bool whole() const { return quads.empty() && cut_vertices.empty(); }
};

Damage inspect(const SmoothSurface& s, const FitBody& body, const std::vector<double>& softness) {
  Damage d;
  Box3 all;
  for (const Eigen::Vector3d& v : s.mesh.vertices) all.extend(v);
  const double tolerance = 1e-9 * (all.hi - all.lo).norm();
  const std::vector<std::array<uint32_t, 4>> quads = quads_of(s.mesh);
  d.quads = find_surface_intersections(s.mesh.vertices, quads, tolerance).quads;
  for (uint32_t q = 0; q < quads.size(); ++q) {
    const std::array<Eigen::Vector3d, 4> p = {
        s.mesh.vertices[quads[q][0]], s.mesh.vertices[quads[q][1]], s.mesh.vertices[quads[q][2]],
        s.mesh.vertices[quads[q][3]]};
    bool bad = !quad_is_convex(p);
    for (int k = 0; k < 4; ++k) bad = bad || (p[k] - p[(k + 1) % 4]).norm() < kSurfaceMinEdgeLength;
    if (bad) d.quads.push_back(q);
  }
  const SeatSurface surface(grid_surface(s.mesh));
  const BodyProximity proximity(surface, *body.positions, kBand, 0.0);
  for (uint32_t v = 0; v < body.positions->size(); ++v) {
    if (!proximity.inside(v)) continue;
    const double soft = softness.empty() ? 0.0 : softness[v];
    if (proximity.found(v) && proximity.distance(v) <= soft) continue;
    d.cut_vertices.push_back(v);
    if (proximity.found(v)) d.quads.push_back(proximity.triangle(v) / 2);
  }
  std::sort(d.quads.begin(), d.quads.end());
  d.quads.erase(std::unique(d.quads.begin(), d.quads.end()), d.quads.end());
  return d;
}

// Raises the thin plate around the damaged quads and the penalty of the cut
// vertices. The raise falls off smoothly with the distance (in cage steps)
// from a damaged quad's control face, over kRaiseReach: a raise confined to
// the patches of the damaged quads leaves a step in the stiffness that folds
// the surface just beside them.
void raise_scales(const Damage& d, const ControlCage& cage, const SmoothSurface& s,
                  FitScales& scales) {
  const SeatGrid& g = cage.grid;
  std::vector<double> bump(g.vertices.size(), 0.0);
  for (uint32_t q : d.quads) {
    const uint32_t face = s.control_face[q];
    const double fr = face / g.cols + 0.5, fc = face % g.cols + 0.5;
    for (uint32_t r = 0; r <= g.rows; ++r)
      for (uint32_t c = 0; c <= g.cols; ++c) {
        const double dr = (r - fr) / kRaiseReach, dc = (c - fc) / kRaiseReach;
        const uint32_t v = g.vertex_index(r, c);
        bump[v] = std::max(bump[v], std::exp(-0.5 * (dr * dr + dc * dc)));
      }
  }
  for (size_t v = 0; v < bump.size(); ++v)
    scales.smoothing[v] = std::min(scales.smoothing[v] * (1 + (kRaise - 1) * bump[v]), 1e4);
  for (uint32_t v : d.cut_vertices)
    scales.penetration[v] = std::min(scales.penetration[v] * kPenaltyRaise, 1e4);
}

}  // namespace

SmoothSurface sample_surface(const ControlCage& cage, const SurfaceSampler& sampler,
                             const std::vector<Eigen::Vector3d>& x) {
  SmoothSurface s;
  SeatGrid& m = s.mesh;
  m.rows = sampler.rows();
  m.cols = sampler.cols();
  m.structure = cage.grid.structure;
  m.fitted_rows = cage.grid.fitted_rows;
  m.floor_z = cage.grid.floor_z;
  sampler.evaluate(x, m.vertices, s.normals);
  m.faces.resize(size_t{m.rows} * m.cols);
  s.control_face.resize(m.faces.size());
  for (uint32_t q = 0; q < m.faces.size(); ++q) {
    const uint32_t face = sampler.quad(q).face;
    s.control_face[q] = face;
    m.faces[q] = cage.grid.faces[face];
    m.faces[q].plane = -1;  // a curved face has no fitted plane
  }
  s.locked.assign(m.vertices.size(), 1);
  const SparseRows& a = sampler.position();
  for (Eigen::Index k = 0; k < a.outerSize(); ++k)
    for (SparseRows::InnerIterator it(a, k); it; ++it)
      if (!cage.locked[it.col()]) s.locked[k] = 0;
  return s;
}

SmoothSurface control_mesh_surface(const SeatGrid& grid) {
  SmoothSurface s;
  s.mesh = grid;
  s.mesh.detached.clear();
  s.normals.assign(grid.vertices.size(), Eigen::Vector3d::Zero());
  for (uint32_t r = 0; r < grid.rows; ++r) {
    for (uint32_t c = 0; c < grid.cols; ++c) {
      const std::array<uint32_t, 4> q = grid.quad(r, c);
      const Eigen::Vector3d n = (grid.vertices[q[2]] - grid.vertices[q[0]])
                                    .cross(grid.vertices[q[3]] - grid.vertices[q[1]]);
      for (uint32_t v : q) s.normals[v] += n;
      s.control_face.push_back(r * grid.cols + c);
    }
  }
  for (Eigen::Vector3d& n : s.normals)
    if (n.norm() > 0) n.normalize();
  s.locked = outer_ring(grid);
  bool ground = false;
  for (const GridFace& f : grid.faces) ground = ground || f.kind == SEAT_FACE_GROUND;
  if (!ground) s.locked.assign(grid.vertices.size(), 0);
  return s;
}

SmoothSeat smooth_seat(const SeatGrid& grid, const FitBody& body,
                       const SubdivideSettings& settings) {
  SmoothSeat out;
  out.cage = make_control_cage(grid, settings.refine_cage);
  const bool refined = out.cage.grid.rows != grid.rows;
  const SurfaceSampler sampler(out.cage.grid.rows, out.cage.grid.cols,
                               per_face(settings.levels, refined));
  FitScales scales;
  scales.smoothing.assign(out.cage.grid.vertices.size(), 1.0);
  scales.penetration.assign(body.positions->size(), 1.0);
  for (uint32_t round = 0; round <= kMaxRefits; ++round) {
    const CageFit fit = fit_cage(out.cage, sampler, body, settings, scales);
    if (fit.cancelled) {
      out.cancelled = true;
      return out;
    }
    if (fit.solver_failed) break;
    SmoothSurface surface = sample_surface(out.cage, sampler, fit.vertices);
    const Damage damage = inspect(surface, body, settings.softness);
    if (damage.whole()) {
      out.status = round == 0 ? SEAT_SURFACE_FITTED : SEAT_SURFACE_REFITTED;
      out.cage.grid.vertices = fit.vertices;
      out.surface = std::move(surface);
      out.iterations = fit.iterations;
      out.refits = round;
      out.distance_before = fit.distance_before;
      out.distance_after = fit.distance_after;
      return out;
    }
    raise_scales(damage, out.cage, surface, scales);
  }
  out.refits = kMaxRefits;
  SmoothSurface limit = sample_surface(out.cage, sampler, out.cage.grid.vertices);
  if (inspect(limit, body, settings.softness).whole()) {
    out.status = SEAT_SURFACE_LIMIT;
    out.surface = std::move(limit);
    return out;
  }
  out.status = SEAT_SURFACE_CONTROL_MESH;
  out.cage = make_control_cage(grid, false);
  out.surface = control_mesh_surface(grid);
  return out;
}

}  // namespace seat
