// The fallback ladder (docs/template.md, "The fallback ladder"): when the
// seat the template builds cuts into the body or is not a valid grid, the
// changes a designer would make are tried in order, each on top of the ones
// before it, each a construction of its own (fit/fit_settings.h,
// TemplateVariant), and the first valid seat is kept. The steps are seat.h's
// SEAT_FIT_STEP_*.
#pragma once

#include <cstdint>

#include "body/posed_body.h"
#include "core/progress.h"
#include "grid/seat_grid.h"
#include "importance/importance_map.h"
#include "pipeline/generate_seat.h"
#include "pipeline/stages.h"

namespace seat {

// A seat that cuts into the body beyond the softness or is not a valid grid.
bool seat_is_broken(const SeatMetrics& metrics);

// out holds the template's own seat (SEAT_FIT_STEP_TEMPLATE), scored. When
// it is broken, climbs the ladder from the fitted grid: out becomes the
// first valid step's seat, or stays the template's when none is valid
// (refuse_broken_seat then says what is wrong with it).
void climb_fallback_ladder(const PosedBody& body, const ImportanceMap& map,
                           const SeatSettings& settings, const SeatGrid& fitted, SeatJudge& judge,
                           const Progress& progress, GeneratedSeat& out);

// seat_fit_step_name: "template", "no_armrests", ...; "unknown" otherwise.
const char* fit_step_name(int32_t step) noexcept;

}  // namespace seat
