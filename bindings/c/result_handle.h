// The opaque result behind seat_result_t, shared by the shim files that make
// or read results (seat_generate, the solid).
#pragma once

#include "core/frame.h"
#include "grid/extra_faces.h"
#include "pipeline/generate_seat.h"
#include "seat.h"

struct seat_result {
  seat::GeneratedSeat seat;
  seat::Frame frame;
  // the faces outside the grid, flattened once (no allocation in a copy-out)
  seat::ExtraFaces extra;
};
