// The weighted fitting's controls (thesis 3.2 and 6.2.6: the `weightedFitting`
// call's iterations, smoothing and subdivision steps, plus each term's
// weight). validate_subdivide_settings() is the one place they are checked;
// docs/subdivide.md gives the reason for every default.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/progress.h"

namespace seat {

class FitCache;

constexpr uint32_t kDefaultSubdivisionLevels = 2;  // thesis 6.3.1 "subdiv"
constexpr uint32_t kMinSubdivisionLevels = 1, kMaxSubdivisionLevels = 4;
constexpr uint32_t kDefaultFitIterations = 8;  // closest-point updates
constexpr uint32_t kMaxFitIterations = 100;
constexpr double kDefaultFitSmoothing = 1.0;          // the thin-plate term's weight
constexpr double kDefaultPointWeight = 1.0;           // point-to-point distances
constexpr double kDefaultPlaneWeight = 1.0;           // point-to-tangent-plane distances
constexpr double kDefaultPenetrationWeight = 1000.0;  // one-sided, past the softness
constexpr double kDefaultPullWeight = 1.0;            // beyond the supporting distance
constexpr double kMaxFitWeight = 1e6;

struct SubdivideSettings {
  bool enabled = true;
  // Subdivision steps from the seat grid to the surface handed out (1-4).
  uint32_t levels = kDefaultSubdivisionLevels;
  // The control cage: the seat grid refined once (true), or the grid itself,
  // the thesis's variant (false). docs/subdivide.md, "The cage".
  bool refine_cage = true;
  // Fit from a generic rectangular patch of the cage's resolution instead
  // of the cage (thesis 7.2.4's comparison; docs/subdivide.md, "Generic
  // patch comparison").
  bool generic_patch = false;
  uint32_t iterations = kDefaultFitIterations;
  double smoothing = kDefaultFitSmoothing;
  double point_weight = kDefaultPointWeight;
  double plane_weight = kDefaultPlaneWeight;
  double penetration_weight = kDefaultPenetrationWeight;
  double pull_weight = kDefaultPullWeight;
  // From the fit stage: t^u (metres) and t^s per body vertex (metres).
  double supporting_distance = 0.02;
  std::vector<double> softness;
  // Called between iterations with the share of the work done; returning
  // false cancels the fit.
  std::function<bool(double fraction)> progress;
  // Optional: cancel points inside an iteration (the body's vertices, a
  // chunk at a time; docs/cancel.md). Throws SEAT_ERR_CANCELLED.
  const Progress* cancel = nullptr;
  // Optional: the calling context's cache of what the cage's topology alone
  // decides (subdivide/fit_cache.h); without it each fit builds its own.
  FitCache* cache = nullptr;
};

// Throws SEAT_ERR_OUT_OF_RANGE (or SEAT_ERR_NOT_FINITE) naming the field.
void validate_subdivide_settings(const SubdivideSettings& settings);

}  // namespace seat
