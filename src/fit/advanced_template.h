// The advanced template model (thesis 4.3.1-4.3.3, Algorithms 6.2-6.6): the
// 3 x 7 grid of faces fitted to the body. Rows run from the feet to the upper
// back; the legs own the outer columns of the first three rows; the rows from
// the seat up are fitted centre column first, then the outer columns with the
// fixed RANSAC. Forward-leaning poses drop back rows (a stool), crossed legs
// share one plane per row.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "fit/body_directions.h"
#include "fit/fit_settings.h"
#include "grid/seat_grid.h"

namespace seat {

// Builds the fitted grid (7 rows or fewer, 3 columns). importance is what the
// fitting weighs by; softness is t^s per vertex. Throws
// SEAT_ERR_UNSUPPORTED_POSE when a row the seat needs has nothing to fit.
SeatGrid build_advanced_template(const PosedBody& body, const std::vector<double>& importance,
                                 const std::vector<double>& softness, const FitSettings& settings,
                                 const Progress& progress);

}  // namespace seat
