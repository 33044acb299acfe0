#include "subdivide/subdivide_params.h"

#include "core/error.h"
#include "core/param_checks.h"

namespace seat {
namespace {

double resolve_weight(const char* field, double value, double default_value) {
  return resolve_in_range(field, value, default_value, 0.0, kMaxFitWeight, true, false);
}

uint32_t resolve_count(const char* field, uint32_t value, uint32_t default_value, uint32_t lo,
                       uint32_t hi) {
  if (value == 0) return default_value;
  if (value < lo || value > hi)
    fail(SEAT_ERR_OUT_OF_RANGE, "%s %u is outside [%u, %u]", field, value, lo, hi);
  return value;
}

}  // namespace

SubdivideSettings validate_subdivide_params(const seat_generate_params_t& p,
                                            double supporting_distance,
                                            const std::vector<double>& softness) {
  SubdivideSettings s;
  s.enabled = (p.flags & SEAT_GENERATE_NO_WEIGHTED_FITTING) == 0;
  s.refine_cage = (p.flags & SEAT_GENERATE_GRID_CAGE) == 0;
  s.generic_patch = (p.flags & SEAT_GENERATE_GENERIC_PATCH) != 0;
  if (s.generic_patch && !s.enabled)
    fail(SEAT_ERR_INVALID_ARGUMENT,
         "flags: SEAT_GENERATE_GENERIC_PATCH replaces the weighted fitting's control mesh, which "
         "SEAT_GENERATE_NO_WEIGHTED_FITTING skips: it has nothing to act on");
  s.levels = resolve_count("subdivision_levels", p.subdivision_levels, kDefaultSubdivisionLevels,
                           kMinSubdivisionLevels, kMaxSubdivisionLevels);
  s.iterations = resolve_count("fit_iterations", p.fit_iterations, kDefaultFitIterations, 1,
                               kMaxFitIterations);
  s.smoothing = resolve_weight("fit_smoothing", p.fit_smoothing, kDefaultFitSmoothing);
  s.point_weight = resolve_weight("fit_point_weight", p.fit_point_weight, kDefaultPointWeight);
  s.plane_weight = resolve_weight("fit_plane_weight", p.fit_plane_weight, kDefaultPlaneWeight);
  s.penetration_weight =
      resolve_weight("fit_penetration_weight", p.fit_penetration_weight, kDefaultPenetrationWeight);
  s.pull_weight = resolve_weight("fit_pull_weight", p.fit_pull_weight, kDefaultPullWeight);
  s.supporting_distance = supporting_distance;
  s.softness = softness;
  validate_subdivide_settings(s);
  return s;
}

}  // namespace seat
