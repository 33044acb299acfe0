// The terms of the mesh optimisation's energy for a grid (thesis eq. 5.2-5.5)
// and the visual error of 7.1.1, VE = S_L + S_A, with the optimisation's
// weights and per-term factors but without the global factors.
#pragma once

#include "grid/seat_grid.h"
#include "optimize/optimize_settings.h"

namespace seat {

struct EnergyTerms {
  double laplacian = 0;        // S_L, eq. 5.2
  double regular_angle = 0;    // first part of S_A, eq. 5.3
  double max_angle = 0;        // second part of S_A, eq. 5.3
  double vertex_distance = 0;  // D_V, eq. 5.4
  double plane_distance = 0;   // D_P, eq. 5.5
  double planarity = 0;        // S_P, the supporting faces' planarity (docs/optimize.md)
  double visual_error() const { return laplacian + regular_angle + max_angle; }
  // Eq. 5.1 with S_P in the smoothing term.
  double energy(double f_s, double f_d) const {
    return (visual_error() + planarity) * f_s + (vertex_distance + plane_distance) * f_d;
  }
};

// grid and original have the same shape; original gives the positions D_V
// measures from. The weights are energy_weights(original).
EnergyTerms energy_terms(const SeatGrid& grid, const SeatGrid& original,
                         const OptimizeSettings& settings);

}  // namespace seat
