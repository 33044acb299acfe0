// The library's one home for numbers (docs/architecture.md, "Style"): pi,
// degree conversion, and the tolerances several stages share. Stage-specific
// constants stay beside the code they tune, with their source.
#pragma once

namespace seat {

constexpr double kPi = 3.14159265358979323846;

constexpr double radians(double degrees) { return degrees * kPi / 180.0; }
constexpr double degrees(double radians) { return radians * 180.0 / kPi; }

// A direction from a difference or cross product of unit-scale vectors
// shorter than this has no direction (a fallback is used).
constexpr double kNoDirection = 1e-12;
// A length below this (metres: a nanometre) is zero for the geometry: a
// bone, a side or an axis that short is not there.
constexpr double kZeroLength = 1e-9;
// A triangle or quad whose doubled area is below this share of its longest
// edge squared (or of its diagonals' product) is degenerate.
constexpr double kDegenerateArea = 1e-12;

}  // namespace seat
