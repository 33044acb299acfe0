// The fit's shared inputs: eq. 4.1's thresholds and the RANSAC controls (thesis 4.2.3).
#include "fit/fit_inputs.h"

#include <algorithm>
#include <cmath>

namespace seat {

FitInputs make_fit_inputs(const PosedBody& body, const std::vector<double>& importance,
                          const std::vector<double>& softness, const FitSettings& s,
                          const Progress& progress) {
  FitInputs in;
  double largest = 0;
  for (size_t v = 0; v < importance.size(); ++v) {
    progress.check_every(v);
    const double w = importance[v];
    largest = std::max(largest, w);
    in.total_importance += w;
  }
  int exponent = 0;
  std::frexp(largest, &exponent);  // largest = m 2^exponent, m in [0.5, 1)
  const double scale = std::ldexp(1.0, -exponent);
  in.total_importance *= scale;
  in.index.body = &body;
  in.index.importance = &importance;
  in.index.softness = &softness;
  in.index.importance_scale = scale;
  in.index.importance_floor = s.importance_threshold * largest * scale;
  in.index.skin_threshold = s.skin_threshold;
  in.index.progress = &progress;
  in.controls.progress = &progress;
  in.controls.iterations = s.ransac_iterations;
  in.controls.supporting_distance = s.supporting_distance;
  in.controls.reference_penalty = s.reference_penalty;
  in.controls.angle_penalty = s.angle_penalty;
  in.controls.reference_angle = s.reference_angle;
  in.controls.parent_angle = s.parent_angle;
  return in;
}

}  // namespace seat
