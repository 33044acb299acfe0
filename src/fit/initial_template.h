// The initial template model (thesis 4.2, figure 4.3): one strip of free
// faces for the feet, legs, hips and thighs, lower back and upper back, each
// on a plane fitted to its parts in a fixed hierarchy from the hips outwards
// with the parent-angle penalty (eq. 4.8), joined on the planes' intersection
// lines (4.2.4); optionally a headrest fitted on its own and joined by a
// connector face. Kept as a selectable variant so the thesis's figure 7.9
// comparison can be rerun.
#pragma once

#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "fit/fit_settings.h"
#include "grid/seat_grid.h"

namespace seat {

SeatGrid build_initial_template(const PosedBody& body, const std::vector<double>& importance,
                                const std::vector<double>& softness, const FitSettings& settings,
                                const Progress& progress);

}  // namespace seat
