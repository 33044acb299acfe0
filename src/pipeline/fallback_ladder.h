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

// out holds the finished seat (its surface scored) and control its control
// mesh, as optimised and made planar. Where a supporting face of that mesh
// is still over 1 %, the seat a host triangulates is broken too
// (docs/template.md, "The fallback ladder"): the ladder is climbed on from
// out's step, each valid step's seat finished as the template's was, and
// the first whose control mesh has its supporting faces within 1 %, which
// keeps the bed's hold and whose peak pressure stays within the rescued
// seats' bound replaces out; out stays as it is when none does. Its
// reports are held at the metrics stage's start.
void climb_for_planar_faces(const PosedBody& body, const ImportanceMap& map,
                            const SeatSettings& settings, const SeatGrid& fitted,
                            const SeatGrid& control, SeatJudge& judge, const Progress& progress,
                            GeneratedSeat& out);

// seat_fit_step_name: "template", "no_armrests", ...; "unknown" otherwise.
const char* fit_step_name(int32_t step) noexcept;

}  // namespace seat
