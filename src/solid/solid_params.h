// seat_solid_params_t checked in one place (seat.h, "the printable solid").
#pragma once

#include "core/frame.h"
#include "seat.h"

namespace seat {

// The thickness in metres: finite (SEAT_ERR_NOT_FINITE), not negative
// (SEAT_ERR_OUT_OF_RANGE), 0 for the default. (The shim checks the struct's
// size, flags and reserved bytes, as for every struct.)
double validate_solid_params(const seat_solid_params_t& p, const Frame& frame);

}  // namespace seat
