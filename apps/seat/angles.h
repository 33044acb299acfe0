// Pi and degrees for the command-line tool, which sees only seat.h of the
// library (the library's own are in src/core/numeric.h).
#pragma once

namespace seat_app {

constexpr double kPi = 3.14159265358979323846;

constexpr double to_radians(double degrees) { return degrees * kPi / 180.0; }
constexpr double to_degrees(double radians) { return radians * 180.0 / kPi; }

}  // namespace seat_app
