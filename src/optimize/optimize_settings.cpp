// The mesh optimisation's controls and their defaults (thesis 5.4.1, 5.5, 7.2.1).
#include "optimize/optimize_settings.h"

#include <cmath>

#include "core/error.h"

namespace seat {
namespace {

void check_non_negative(const char* field, double value) {
  if (!std::isfinite(value)) fail(SEAT_ERR_INVALID_ARGUMENT, "optimize.%s is not finite", field);
  if (value < 0) fail(SEAT_ERR_INVALID_ARGUMENT, "optimize.%s is negative", field);
}

}  // namespace

void validate_optimize_settings(const OptimizeSettings& s) {
  check_non_negative("f_s", s.f_s);
  check_non_negative("f_d", s.f_d);
  check_non_negative("laplacian", s.laplacian);
  check_non_negative("regular_angle", s.regular_angle);
  check_non_negative("max_angle", s.max_angle);
  check_non_negative("vertex_distance", s.vertex_distance);
  check_non_negative("plane_distance", s.plane_distance);
  check_non_negative("min_edge_length", s.min_edge_length);
  // A base below the floor is a caller's choice (a plinth sunk into it), so
  // only finiteness is asked of it.
  if (!std::isfinite(s.min_base_height)) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "optimize.min_base_height is not finite");
  }
  if (s.max_iterations == 0) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "optimize.max_iterations is 0; it must be at least 1");
  }
  if (s.max_iterations > 100000) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "optimize.max_iterations %u is above 100000", s.max_iterations);
  }
}

}  // namespace seat
