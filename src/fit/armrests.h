// Armrests (thesis 4.3.4, Algorithm 6.7): a plane fitted to each forearm by
// RANSAC, the minimal rectangle of the forearm vertices it supports, rejected
// when it would cut another part of the body or cannot be joined to the seat,
// otherwise integrated into the grid as an extra column on its side with a
// bridging column between it and the seat.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "fit/fit_settings.h"
#include "grid/seat_grid.h"

namespace seat {

struct ArmrestFit {
  bool accepted = false;
  uint32_t code = SEAT_ARMREST_NOT_TRIED;  // SEAT_ARMREST_*: accepted, or why not
  std::string reason;                      // why not, in words
  std::array<Eigen::Vector3d, 4> corners;  // front-inner, back-inner, back-outer, front-outer
  FittedPlane plane;
};

// side -1 left, +1 right. grid is the fitted grid (before the rings).
ArmrestFit fit_armrest(const PosedBody& body, const std::vector<double>& importance,
                       const std::vector<double>& softness, const FitSettings& settings,
                       const SeatGrid& grid, int side, const Progress& progress);

// seat_armrest_reason_name: "accepted", "cuts_body", ...; "unknown" otherwise.
const char* armrest_reason_name(int32_t reason) noexcept;

// Adds the armrest and bridge columns on the armrest's side of the grid.
SeatGrid add_armrest_columns(const SeatGrid& grid, const ArmrestFit& armrest, int side);

}  // namespace seat
