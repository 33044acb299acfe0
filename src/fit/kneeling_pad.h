// The kneeling seat (docs/template.md, "Beyond the thesis"): with the feet
// tucked under the body the shins lie on the floor and the buttocks on the
// heels, so the leg rows cannot run from the feet forward to the seat as the
// template's do. The fitted grid's first rows become a pad under the shins
// and feet, from just in front of the knees back to behind the body; the
// seat row becomes a riser standing there, and the lower back row leans
// from its top to the fitted back, clear of the buttocks and the heels.
#pragma once

#include <vector>

#include "body/posed_body.h"
#include "grid/seat_grid.h"

namespace seat {

// grid: the advanced template's fitted grid (before the rings); softness:
// per body vertex (fit/fit_settings.h). Sets SEAT_STRUCTURE_KNEELING.
void lay_kneeling_pad(const PosedBody& body, const std::vector<double>& softness, SeatGrid& grid);

}  // namespace seat
