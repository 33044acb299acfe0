// The opaque importance map behind seat_importance_t, shared by the shim
// files that make or read it. It remembers which body it was computed on, so
// seat_generate can refuse a map from another body.
#pragma once

#include <cstdint>

#include "core/frame.h"
#include "importance/importance_map.h"
#include "seat.h"

struct seat_importance {
  seat::ImportanceMap map;
  seat::Frame frame;
  uint64_t body_fingerprint = 0;
};
