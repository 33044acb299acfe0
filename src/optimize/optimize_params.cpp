// The mesh optimisation's params checked and resolved (docs/validation.md, docs/optimize.md).
#include "optimize/optimize_params.h"

#include "core/error.h"
#include "core/param_checks.h"

namespace seat {
namespace {

// A factor: finite, in [0, kMaxOptimizeFactor]; 0 takes the default.
double resolve_factor(const char* field, double value, double default_value) {
  return resolve_in_range(field, value, default_value, 0.0, kMaxOptimizeFactor, false, false);
}

}  // namespace

OptimizeSettings validate_optimize_params(const seat_generate_params_t& p, const PosedBody& body,
                                          double min_edge_length) {
  OptimizeSettings s;
  s.f_s = resolve_factor("smoothing_factor", p.smoothing_factor, kDefaultSmoothingFactor);
  s.f_d = resolve_factor("data_factor", p.data_factor, kDefaultDataFactor);
  s.laplacian = kDefaultLaplacianFactor * resolve_factor("laplacian_factor", p.laplacian_factor, 1);
  s.regular_angle = kDefaultRegularAngleFactor *
                    resolve_factor("regular_angle_factor", p.regular_angle_factor, 1);
  s.max_angle = kDefaultMaxAngleFactor * resolve_factor("max_angle_factor", p.max_angle_factor, 1);
  s.vertex_distance = kDefaultVertexDistanceFactor *
                      resolve_factor("vertex_distance_factor", p.vertex_distance_factor, 1);
  s.plane_distance = kDefaultPlaneDistanceFactor *
                     resolve_factor("plane_distance_factor", p.plane_distance_factor, 1);
  check_finite_value("min_base_height", p.min_base_height);
  if (p.min_base_height != 0) {
    check_range("min_base_height", p.min_base_height, 0.0, body.frame.length_out(body.stats.size),
                false);
    s.min_base_height = p.min_base_height / body.frame.units_per_metre();
  }
  if (p.optimize_iterations != 0) {
    if (p.optimize_iterations > kMaxOptimizeIterations) {
      fail(SEAT_ERR_OUT_OF_RANGE, "optimize_iterations %u is outside [1, %u]",
           p.optimize_iterations, kMaxOptimizeIterations);
    }
    s.max_iterations = p.optimize_iterations;
  }
  s.min_edge_length = min_edge_length;
  validate_optimize_settings(s);
  return s;
}

}  // namespace seat
