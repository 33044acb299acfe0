// What every fitting step reads, made once from the settings: the body with
// its importance and softness (eq. 4.1's thresholds resolved against the
// largest importance) and the RANSAC controls.
#pragma once

#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "fit/fit_settings.h"
#include "fit/plane_fitting.h"
#include "fit/segment_vertices.h"

namespace seat {

struct FitInputs {
  BodyIndex index;
  FitControls controls;
  double total_importance = 0;  // of the weights (BodyIndex::importance_scale)
};

// The vectors and the progress are borrowed and must outlive the result; the
// index and the controls carry the progress to the loops' cancel points.
FitInputs make_fit_inputs(const PosedBody& body, const std::vector<double>& importance,
                          const std::vector<double>& softness, const FitSettings& settings,
                          const Progress& progress);

}  // namespace seat
