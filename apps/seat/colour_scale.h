// Pressure colours (docs/viewer.md, "Colour scale"): the viridis ramp, and
// the one scale `seat generate` colours its picture, its glTF and the viewer
// with, the seat's contact pressure and the body's importance alike.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

namespace seat_app {

// Viridis (matplotlib's perceptually uniform map) at t in [0, 1] (clamped).
void viridis(double t, uint8_t rgb[3]);

// The scale: viridis along log2 of the pressure, from kScaleLowKpa (dark
// purple, and below it) to kScaleHighKpa (yellow, and above it): each
// doubling one sixth of the ramp. A vertex that carries nothing (p <= 0)
// keeps its mesh's neutral colour.
constexpr double kScaleLowKpa = 0.5, kScaleHighKpa = 32;
void pressure_rgb(double pa, const uint8_t neutral[3], uint8_t rgb[3]);

// The neutral colours: skin for the body, a pale blue-grey for the seat.
constexpr uint8_t kBodyNeutral[3] = {200, 170, 140};
constexpr uint8_t kSeatNeutral[3] = {182, 190, 204};

// The scale as the glTF's extras carry it for the viewer (sRGB stops, the
// mapping and its range, the legend's ticks, the neutral colours).
nlohmann::json colour_scale_json();

}  // namespace seat_app
