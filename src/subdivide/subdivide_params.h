// The weighted fitting's fields of seat_generate_params_t (seat.h, since
// 0.7.0) resolved into SubdivideSettings: zero takes the default. The one
// place these fields are checked; it throws seat::Error naming the field.
#pragma once

#include <vector>

#include "seat.h"
#include "subdivide/subdivide_settings.h"

namespace seat {

// supporting_distance and softness: the fit stage's, in metres.
SubdivideSettings validate_subdivide_params(const seat_generate_params_t& params,
                                            double supporting_distance,
                                            const std::vector<double>& softness);

}  // namespace seat
