// Checks for the command line's numbers (docs/cli.md, "Options"): no silent
// default, no wrapping. CLI11's own Range lets NaN through (every comparison
// with it is false) and reads "-1" into an unsigned option as 2^64 - 1; and
// a 0 the library reads as "the default" must not come from the user.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>

namespace seat_app {

// A finite number within [lo, hi]; above_lo: strictly above lo (for the
// options whose 0 would mean the library's default).
CLI::Validator finite_number(double lo, double hi, bool above_lo = false);

// A whole number within [lo, hi] written in digits (no sign, no fraction).
CLI::Validator whole_number(uint64_t lo, uint64_t hi);

}  // namespace seat_app
