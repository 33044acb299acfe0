// The mesh optimisation's fields of seat_generate_params_t (seat.h, since
// 0.5.0) resolved into OptimizeSettings: zero takes the default, the
// per-term factors scale the defaults of optimize_settings.h, lengths are
// converted to metres. The one place these fields are checked; it throws
// seat::Error naming the field.
#pragma once

#include "body/posed_body.h"
#include "optimize/optimize_settings.h"
#include "seat.h"

namespace seat {

constexpr double kMaxOptimizeFactor = 1e6;
constexpr uint32_t kMaxOptimizeIterations = 1000;

// The shim has already gated struct_size and the reserved bytes.
// min_edge_length is the fit's, in metres (the optimisation keeps the edge
// length the fit's validity check asks for).
OptimizeSettings validate_optimize_params(const seat_generate_params_t& params,
                                          const PosedBody& body, double min_edge_length);

}  // namespace seat
