// The weighted-fitting stage's parts (thesis 3.2, 6.2.6, 7.2.4;
// docs/subdivide.md): the control cage of a seat grid, its fits to the body
// and their sampled limit surfaces. The pipeline scores each surface with
// the metrics and, where one intersects itself or cuts into the body past
// the softness, asks for a fit with more smoothing there (raise), so the
// surface it hands out is one the metrics call whole.
#pragma once

#include <cstdint>
#include <vector>

#include "grid/seat_grid.h"
#include "grid/smooth_surface.h"
#include "seat.h"
#include "subdivide/control_cage.h"
#include "subdivide/fit_cache.h"
#include "subdivide/subdivide_settings.h"
#include "subdivide/surface_sampler.h"
#include "subdivide/weighted_fit.h"

namespace seat {

class SmoothSeatFitter {
 public:
  // The cage of `grid` (settings.refine_cage) and the stencils of its
  // surface at settings.levels subdivision steps from the grid, taken from
  // settings.cache where it holds this topology's.
  SmoothSeatFitter(const SeatGrid& grid, const FitBody& body, const SubdivideSettings& settings);

  const ControlCage& cage() const { return cage_; }
  // The cage moved to x, as the control mesh the ABI hands out.
  SeatGrid cage_at(const std::vector<Eigen::Vector3d>& x) const;
  // The first fit; then, after raise(), a refit from the last fit's cage,
  // or from the cage itself where the last fit cut deeper than the terms
  // reach; all the iterations each.
  CageFit fit();
  // The sampled limit surface of the cage at x.
  SmoothSurface surface(const std::vector<Eigen::Vector3d>& x) const;
  // Raises the thin plate around the broken surface quads (smoothly, over a
  // few cage steps), the penalty of the cut body vertices and the floor's
  // under the last fit's surface where it reached the floor.
  // deepest_cut: the guard's deepest cut past the softness (metres).
  void raise(const std::vector<uint32_t>& quads, const std::vector<uint32_t>& cut_vertices,
             double deepest_cut);

 private:
  void raise_floor();

  ControlCage cage_;
  FitCache own_cache_;  // when the settings bring none
  const SurfaceSampler& sampler_;
  CageSystem& system_;
  std::vector<Eigen::Vector3d> last_;  // the last fit's cage
  bool restart_ = false;               // the next refit starts from the cage
  FitBody body_;
  SubdivideSettings settings_;
  FitScales scales_;
};

// The control mesh itself as the surface (the stage skipped, or the last
// fallback): its own quads, vertex normals from them.
SmoothSurface control_mesh_surface(const SeatGrid& grid);

}  // namespace seat
