// The stages in order (ARCHITECTURE.md): importance map (given) -> template
// fit -> refinement rings -> metrics -> mesh optimisation -> metrics. The one
// place the stages meet.
#pragma once

#include <cstdint>

#include "body/posed_body.h"
#include "core/progress.h"
#include "fit/fit_settings.h"
#include "grid/seat_grid.h"
#include "importance/importance_map.h"
#include "metrics/seat_metrics.h"
#include "optimize/refine_grid.h"

namespace seat {

// What became of the mesh optimisation (seat_metrics_t's 0.5.0 fields).
struct OptimizeReport {
  uint32_t status = SEAT_OPTIMIZE_OFF;  // SEAT_OPTIMIZE_*
  uint32_t iterations = 0;
  double visual_error_before = 0, visual_error_after = 0;
  double total_support_before = 0, supported_weight_share_before = 0;
  double kept_share = 0;
  ConstraintViolations violations;  // of the grid handed back
  double seconds = 0;
};

struct GeneratedSeat {
  SeatGrid grid;
  SeatMetrics metrics;
  OptimizeReport optimize;
  double fit_seconds = 0;
  double metrics_seconds = 0;
};

// Throws SEAT_ERR_UNSUPPORTED_POSE for a pose the template cannot seat,
// including a fitted seat that would cut into the body or be invalid, and
// SEAT_ERR_CANCELLED when progress says stop. optimize is used when
// fit.optimize is set.
GeneratedSeat generate_seat(const PosedBody& body, const ImportanceMap& map, const FitSettings& fit,
                            const OptimizeSettings& optimize, const Progress& progress);

}  // namespace seat
