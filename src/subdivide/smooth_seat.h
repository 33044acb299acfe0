// The weighted-fitting stage (thesis 3.2, 6.2.6, 7.2.4; docs/subdivide.md):
// the control cage fitted to the body, its sampled limit surface, and the
// guard that never hands out a surface that intersects itself or cuts into
// the body past the softness.
#pragma once

#include <cstdint>
#include <vector>

#include "grid/seat_grid.h"
#include "grid/smooth_surface.h"
#include "seat.h"
#include "subdivide/control_cage.h"
#include "subdivide/subdivide_settings.h"
#include "subdivide/weighted_fit.h"

namespace seat {

struct SmoothSeat {
  uint32_t status = 0;  // SEAT_SURFACE_*
  ControlCage cage;     // the control mesh: moved by the fit (unless a fallback)
  SmoothSurface surface;
  uint32_t iterations = 0;  // of the fit handed back
  uint32_t refits = 0;      // fits again with more smoothing where the last one broke
  double distance_before = 0, distance_after = 0;  // CageFit's
  bool cancelled = false;
};

// The sampled limit surface of cage at its vertices x.
SmoothSurface sample_surface(const ControlCage& cage, const SurfaceSampler& sampler,
                             const std::vector<Eigen::Vector3d>& x);

// The control mesh itself as the surface (the stage skipped, or the last
// fallback): its own quads, vertex normals from them.
SmoothSurface control_mesh_surface(const SeatGrid& grid);

// Fits the cage of `grid` (settings.refine_cage) to the body, checks the
// surface (docs/subdivide.md, "Never a broken surface") and, where it
// breaks, raises the smoothing there and fits again; when that cannot clear
// it, the cage's own limit surface, and if even that breaks, the control mesh.
SmoothSeat smooth_seat(const SeatGrid& grid, const FitBody& body,
                       const SubdivideSettings& settings);

}  // namespace seat
