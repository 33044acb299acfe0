// The stages in order (ARCHITECTURE.md): importance map (given) -> template
// fit -> refinement rings -> metrics. The one place the stages meet.
#pragma once

#include "body/posed_body.h"
#include "fit/fit_settings.h"
#include "fit/seat_grid.h"
#include "importance/importance_map.h"
#include "metrics/seat_metrics.h"

namespace seat {

struct GeneratedSeat {
  SeatGrid grid;
  SeatMetrics metrics;
  double fit_seconds = 0;
  double metrics_seconds = 0;
};

// Throws SEAT_ERR_UNSUPPORTED_POSE for a pose the template cannot seat,
// including a fitted seat that would cut into the body or be invalid.
GeneratedSeat generate_seat(const PosedBody& body, const ImportanceMap& map,
                            const FitSettings& settings);

}  // namespace seat
