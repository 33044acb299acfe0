// Range checks for params fields, shared by every stage's settings module so
// each error reads the same: "<field> <value> is outside (lo, hi]".
#pragma once

#include <cmath>

#include "core/error.h"

namespace seat {

inline void check_finite_value(const char* field, double value) {
  if (!std::isfinite(value)) fail(SEAT_ERR_NOT_FINITE, "%s is not finite", field);
}

inline void check_range(const char* field, double value, double lo, double hi, bool lo_open,
                        bool hi_open = false) {
  check_finite_value(field, value);
  const bool above = lo_open ? value > lo : value >= lo;
  const bool below = hi_open ? value < hi : value <= hi;
  if (!above || !below) {
    fail(SEAT_ERR_OUT_OF_RANGE, "%s %g is outside %s%g, %g%s", field, value, lo_open ? "(" : "[",
         lo, hi, hi_open ? ")" : "]");
  }
}

// A params field with a range: finite, 0 takes default_value, otherwise in
// the range (returned as it is).
inline double resolve_in_range(const char* field, double value, double default_value, double lo,
                               double hi, bool lo_open, bool hi_open) {
  check_finite_value(field, value);
  if (value == 0) return default_value;
  check_range(field, value, lo, hi, lo_open, hi_open);
  return value;
}

}  // namespace seat
