// The one check of the weighted fitting's settings (docs/subdivide.md).
#include "subdivide/subdivide_settings.h"

#include "core/error.h"
#include "core/param_checks.h"

namespace seat {

void validate_subdivide_settings(const SubdivideSettings& s) {
  if (s.levels < kMinSubdivisionLevels || s.levels > kMaxSubdivisionLevels)
    fail(SEAT_ERR_OUT_OF_RANGE, "subdivision_levels %u is outside [%u, %u]", s.levels,
         kMinSubdivisionLevels, kMaxSubdivisionLevels);
  if (s.iterations < 1 || s.iterations > kMaxFitIterations)
    fail(SEAT_ERR_OUT_OF_RANGE, "fit_iterations %u is outside [1, %u]", s.iterations,
         kMaxFitIterations);
  check_range("fit_smoothing", s.smoothing, 0.0, kMaxFitWeight, true);
  check_range("fit_point_weight", s.point_weight, 0.0, kMaxFitWeight, false);
  check_range("fit_plane_weight", s.plane_weight, 0.0, kMaxFitWeight, false);
  check_range("fit_penetration_weight", s.penetration_weight, 0.0, kMaxFitWeight, true);
  check_range("fit_pull_weight", s.pull_weight, 0.0, kMaxFitWeight, false);
  if (!(s.point_weight + s.plane_weight > 0))
    fail(SEAT_ERR_OUT_OF_RANGE, "fit_point_weight and fit_plane_weight are both 0");
  check_range("supporting_distance", s.supporting_distance, 0.0, 10.0, true);
  for (size_t v = 0; v < s.softness.size(); ++v)
    if (!(s.softness[v] >= 0)) fail(SEAT_ERR_INTERNAL, "softness[%zu] is negative", v);
}

}  // namespace seat
