// The mesh optimisation stage (thesis chapter 5; docs/optimize.md): the fitted seat's
// vertices moved to minimise eq. 5.1 under the constraints of 5.5, with
// Ceres (Levenberg-Marquardt, one thread). A pure function of the grid and
// the settings: no printing, no global state.
#pragma once

#include <cstdint>

#include "grid/grid_validity.h"
#include "grid/seat_grid.h"
#include "optimize/energy_report.h"
#include "optimize/optimize_settings.h"

namespace seat {

// What the constraints of 5.5 look like after the solve. The rectangle,
// the order along its sides and the one height are built in, so their
// figures are checks that read 0; the minimal edge length and the base's top
// are penalties, so theirs are what the penalties left.
struct ConstraintViolations {
  double min_edge_shortfall = 0;     // m: min_edge_length minus the shortest edge, when positive
  uint32_t short_edges = 0;          // grid edges shorter than min_edge_length
  uint32_t order_violations = 0;     // floor-side vertices not strictly between their neighbours
  double rectangle_deviation = 0;    // m: farthest a floor-loop vertex is off its side or height
  double base_height_violation = 0;  // m: base above the rest's lowest point or below its minimum
  // m: the most a vertex was lifted after the solve to close what the base's
  // penalties left (the base below its minimum, a vertex below the base).
  double base_lift = 0;
};

enum class OptimizeOutcome { kConverged, kIterationLimit, kCancelled, kSolverFailed };

struct OptimizeResult {
  SeatGrid grid;  // the input itself when cancelled or when the solver failed
  OptimizeOutcome outcome = OptimizeOutcome::kConverged;
  bool cancelled = false;
  bool has_base = false;  // the grid had a ground ring, held to its rectangle
  uint32_t iterations = 0;
  EnergyTerms before, after;
  double visual_error_before = 0, visual_error_after = 0;  // VE, thesis 7.1.1
  // The share of the solver's displacement kept: below 1 when the full one
  // would have given the grid a validity flag (SEAT_INVALID_*) it did not have.
  double kept_share = 1.0;
  uint32_t validity_before = 0, validity_after = 0;  // SEAT_INVALID_* bits
  // grid's validity at the settings' min_edge_length, in full: the metrics
  // of the grid need not check it again.
  GridValidity grid_validity;
  ConstraintViolations violations;
};

// Throws SEAT_ERR_INVALID_ARGUMENT for bad settings and for a grid that is
// not one (sizes, non-finite vertices or planes, a plane index out of range,
// a ground ring off its rectangle), before anything is built.
OptimizeResult refine_grid(const SeatGrid& grid, const OptimizeSettings& settings);

// The figures of ConstraintViolations for any grid: the base is judged
// against floor_z + min_base_height and the lowest of the other vertices.
ConstraintViolations constraint_violations(const SeatGrid& grid, const OptimizeSettings& settings);
// The same with the grid's validity already checked at min_edge_length.
ConstraintViolations constraint_violations(const SeatGrid& grid, const OptimizeSettings& settings,
                                           const GridValidity& validity);

}  // namespace seat
