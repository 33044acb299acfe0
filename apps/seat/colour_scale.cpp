#include "colour_scale.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace seat_app {
namespace {

// Viridis sampled at 9 even stops.
constexpr std::array<std::array<double, 3>, 9> kViridis = {{{68, 1, 84},
                                                            {71, 44, 122},
                                                            {59, 81, 139},
                                                            {44, 113, 142},
                                                            {33, 144, 141},
                                                            {39, 173, 129},
                                                            {92, 200, 99},
                                                            {170, 220, 50},
                                                            {253, 231, 37}}};

double scale_position(double pa) {
  const double kpa = pa / 1000;
  return std::log2(kpa / kScaleLowKpa) / std::log2(kScaleHighKpa / kScaleLowKpa);
}

nlohmann::json rgb_json(const uint8_t rgb[3]) { return {rgb[0], rgb[1], rgb[2]}; }

}  // namespace

void viridis(double t, uint8_t rgb[3]) {
  const double x = std::clamp(t, 0.0, 1.0) * (kViridis.size() - 1);
  const size_t i = std::min(static_cast<size_t>(x), kViridis.size() - 2);
  const double f = x - i;
  for (int c = 0; c < 3; ++c) {
    rgb[c] = static_cast<uint8_t>(
        std::lround(kViridis[i][c] + f * (kViridis[i + 1][c] - kViridis[i][c])));
  }
}

void pressure_rgb(double pa, const uint8_t neutral[3], uint8_t rgb[3]) {
  if (!(pa > 0)) {
    std::copy(neutral, neutral + 3, rgb);
    return;
  }
  viridis(scale_position(pa), rgb);
}

nlohmann::json colour_scale_json() {
  nlohmann::json stops = nlohmann::json::array();
  for (size_t i = 0; i < kViridis.size(); ++i) {
    const double t = static_cast<double>(i) / (kViridis.size() - 1);
    stops.push_back({t, kViridis[i][0], kViridis[i][1], kViridis[i][2]});
  }
  nlohmann::json ticks = nlohmann::json::array();
  for (double kpa = kScaleLowKpa; kpa <= kScaleHighKpa; kpa *= 2) ticks.push_back(kpa);
  return {{"quantity", "pressure"},
          {"unit", "kPa"},
          {"mapping", "log2"},
          {"low_kpa", kScaleLowKpa},
          {"high_kpa", kScaleHighKpa},
          {"description",
           "viridis along log2 of the pressure from low_kpa (position 0, and below) to high_kpa "
           "(position 1, and above); stops are [position, r, g, b] in sRGB 0-255, linear between "
           "them; a vertex with no pressure keeps its mesh's neutral colour"},
          {"stops", stops},
          {"ticks_kpa", ticks},
          {"neutral", {{"body", rgb_json(kBodyNeutral)}, {"seat", rgb_json(kSeatNeutral)}}},
          {"body", "importance map: the support pressure of a perfectly conforming seat, Pa"},
          {"seat", "elastic bed: the contact pressure of this seat, Pa"}};
}

}  // namespace seat_app
