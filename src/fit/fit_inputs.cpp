// The fit's shared inputs: eq. 4.1's thresholds and the RANSAC controls (thesis 4.2.3).
#include "fit/fit_inputs.h"

#include <algorithm>

namespace seat {

FitInputs make_fit_inputs(const PosedBody& body, const std::vector<double>& importance,
                          const std::vector<double>& softness, const FitSettings& s) {
  FitInputs in;
  double largest = 0;
  for (double w : importance) {
    largest = std::max(largest, w);
    in.total_importance += w;
  }
  in.index.body = &body;
  in.index.importance = &importance;
  in.index.softness = &softness;
  in.index.importance_floor = s.importance_threshold * largest;
  in.index.skin_threshold = s.skin_threshold;
  in.controls.iterations = s.ransac_iterations;
  in.controls.supporting_distance = s.supporting_distance;
  in.controls.reference_penalty = s.reference_penalty;
  in.controls.angle_penalty = s.angle_penalty;
  in.controls.reference_angle = s.reference_angle;
  in.controls.parent_angle = s.parent_angle;
  return in;
}

}  // namespace seat
