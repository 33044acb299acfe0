// The weighted-fitting stage (docs/subdivide.md).
#include "subdivide/smooth_seat.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "subdivide/generic_patch.h"

namespace seat {
namespace {

// A refit multiplies the thin plate by up to kRaise around a broken quad,
// falling off over kRaiseReach cage steps, and the penalty of a cut vertex
// by kPenaltyRaise (docs/subdivide.md, "Never a broken surface").
constexpr double kRaise = 4.0, kPenaltyRaise = 10.0;
constexpr double kRaiseReach = 2.0;
constexpr double kMaxScale = 1e4;

uint32_t per_face(uint32_t levels, bool refined) {
  const uint32_t left = refined ? (levels > 0 ? levels - 1 : 0) : levels;
  return 1u << left;
}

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

// The template's cage, or (settings.generic_patch) a generic patch of the
// same resolution standing on the same floor (docs/subdivide.md, "Generic
// patch comparison"): its lowest row kGenericFloorClear above the floor so
// that its limit surface starts above it.
constexpr double kGenericFloorClear = 0.01;

ControlCage cage_for(const SeatGrid& grid, const FitBody& body, const SubdivideSettings& settings) {
  ControlCage cage = make_control_cage(grid, settings.refine_cage);
  if (!settings.generic_patch) return cage;
  const double floor =
      std::isfinite(cage.floor_z) ? std::max(cage.floor_z, grid.floor_z) : grid.floor_z;
  return make_generic_cage(cage.grid.rows, cage.grid.cols, grid, *body.positions, cage.floor_z,
                           floor + kGenericFloorClear);
}

}  // namespace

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

SmoothSeatFitter::SmoothSeatFitter(const SeatGrid& grid, const FitBody& body,
                                   const SubdivideSettings& settings)
    : cage_(cage_for(grid, body, settings)),
      sampler_((settings.cache != nullptr ? *settings.cache : own_cache_)
                   .sampler(cage_.grid.rows, cage_.grid.cols,
                            per_face(settings.levels, cage_.grid.rows != grid.rows))),
      system_((settings.cache != nullptr ? *settings.cache : own_cache_).system(cage_.locked)),
      body_(body),
      settings_(settings) {
  scales_.smoothing.assign(cage_.grid.vertices.size(), 1.0);
  scales_.penetration.assign(body.positions->size(), 1.0);
  scales_.floor.assign(sampler_.samples(), 1.0);
}

// A refit resumes from the last fit, unless that fit cut into the body
// deeper than the terms reach: from there the cut vertices lie too far
// behind the surface for the raised penalty to act (docs/subdivide.md,
// "Terms": taken to be outside the seat's solid), and each refit cut
// deeper; such a refit starts again from the cage itself with the raised
// scales. Every fit runs all the iterations.
CageFit SmoothSeatFitter::fit() {
  const bool resume = !last_.empty() && !restart_;
  CageFit out = fit_cage(cage_, sampler_, system_, body_, settings_, scales_,
                         resume ? &last_ : nullptr, settings_.iterations);
  if (!out.cancelled && !out.solver_failed) last_ = out.vertices;
  return out;
}

SeatGrid SmoothSeatFitter::cage_at(const std::vector<Eigen::Vector3d>& x) const {
  SeatGrid g = cage_.grid;
  g.vertices = x;
  return g;
}

SmoothSurface SmoothSeatFitter::surface(const std::vector<Eigen::Vector3d>& x) const {
  return sample_surface(cage_, sampler_, x);
}

// The raise falls off smoothly with the distance (in cage steps) from a
// broken quad's control face: a raise confined to the patches of the broken
// quads leaves a step in the stiffness that folds the surface beside them.
void SmoothSeatFitter::raise(const std::vector<uint32_t>& quads,
                             const std::vector<uint32_t>& cut_vertices, double deepest_cut) {
  restart_ = deepest_cut >= kTermsReach;
  const SeatGrid& g = cage_.grid;
  std::vector<double> bump(g.vertices.size(), 0.0);
  for (uint32_t q : quads) {
    if (q >= size_t{sampler_.rows()} * sampler_.cols()) continue;
    const uint32_t face = sampler_.quad(q).face;
    const double fr = face / g.cols + 0.5, fc = face % g.cols + 0.5;
    for (uint32_t r = 0; r <= g.rows; ++r)
      for (uint32_t c = 0; c <= g.cols; ++c) {
        const double dr = (r - fr) / kRaiseReach, dc = (c - fc) / kRaiseReach;
        const uint32_t v = g.vertex_index(r, c);
        bump[v] = std::max(bump[v], std::exp(-0.5 * (dr * dr + dc * dc)));
      }
  }
  for (size_t v = 0; v < bump.size(); ++v)
    scales_.smoothing[v] = std::min(scales_.smoothing[v] * (1 + (kRaise - 1) * bump[v]), kMaxScale);
  for (uint32_t v : cut_vertices)
    if (v < scales_.penetration.size())
      scales_.penetration[v] = std::min(scales_.penetration[v] * kPenaltyRaise, kMaxScale);
  raise_floor();
}

// The guard also refuses a surface below the floor rectangle: where the last
// fit's surface went under it, the floor's term weighs kPenaltyRaise times
// more, as a cut body vertex's penalty does (only there: a seat part that
// lies on the floor, a kneeling pad, keeps its fit).
void SmoothSeatFitter::raise_floor() {
  if (last_.empty() || !std::isfinite(cage_.floor_z)) return;
  std::vector<Eigen::Vector3d> positions, normals;
  sampler_.evaluate(last_, positions, normals);
  for (size_t k = 0; k < positions.size(); ++k)
    if (positions[k].z() < cage_.floor_z)
      scales_.floor[k] = std::min(scales_.floor[k] * kPenaltyRaise, kMaxScale);
}

}  // namespace seat
