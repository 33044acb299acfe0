// The seats seat::generate_seat fits to the built-in manikin in every pose of
// the library it can seat, with what the metrics need to judge them again.
// For the internal tests and benches (they link the core's objects).
#pragma once

#include <string>
#include <vector>

#include "body/posed_body.h"
#include "fit/fit_settings.h"
#include "importance/importance_map.h"
#include "metrics/seat_metrics.h"
#include "pipeline/generate_seat.h"

namespace seat_test {

struct PoseSeat {
  int pose = 0;
  std::string name;
  seat::PosedBody body;
  seat::ImportanceMap map;
  seat::FitSettings fit;
  seat::GeneratedSeat seat;
  seat::MetricsSettings metrics;
};

// Every library pose the pipeline seats with its defaults (the others throw
// SEAT_ERR_UNSUPPORTED_POSE and are left out).
std::vector<PoseSeat> library_seats();

}  // namespace seat_test
