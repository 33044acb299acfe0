// The pipeline (docs/architecture.md, "Data flow"): the stages in the
// thesis's order, the one place where they meet and where progress and
// cancel are reported.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "fit/fit_settings.h"
#include "grid/seat_grid.h"
#include "grid/smooth_surface.h"
#include "importance/importance_map.h"
#include "importance/importance_settings.h"
#include "metrics/seat_metrics.h"
#include "optimize/refine_grid.h"
#include "subdivide/subdivide_settings.h"

namespace seat {

// One settings struct per stage, each resolved and checked by the shim.
struct SeatSettings {
  ImportanceSettings importance;  // the default map's, used when the host gives none
  FitSettings fit;
  OptimizeSettings optimize;  // used when fit.optimize is set
  SubdivideSettings subdivide;
  MetricsSettings metrics;
};

// The metrics judge a cut by the softness the fit keeps clear of, and
// support by the fit's supporting distance (docs/metrics.md).
MetricsSettings metrics_settings_for(const PosedBody& body, const FitSettings& fit);

// What became of the mesh optimisation (seat_metrics_t's 0.5.0 fields).
struct OptimizeReport {
  uint32_t status = SEAT_OPTIMIZE_OFF;  // SEAT_OPTIMIZE_*
  uint32_t iterations = 0;
  double visual_error_before = 0, visual_error_after = 0;
  double total_support_before = 0, supported_weight_share_before = 0;
  double kept_share = 0;
  ConstraintViolations violations;  // of the grid handed back
  double seconds = 0;
};

// What became of the weighted fitting (seat_metrics_t's 0.7.0 and 0.8.0 fields).
struct SurfaceReport {
  uint32_t status = SEAT_SURFACE_OFF;  // SEAT_SURFACE_*
  uint32_t iterations = 0, refits = 0;
  double distance_before = 0, distance_after = 0;  // m, importance-weighted RMS
  SeatMetrics control_metrics;                     // of the control mesh before the fit
  double seconds = 0;
  // 0.8.0: the first fit's surface as the guard found it (0 where none ran)
  uint32_t first_validity = 0, first_triangle_pairs = 0;
  uint64_t first_penetrating_vertices = 0;
  double first_penetration = 0;  // m past the softness
};

struct GeneratedSeat {
  SeatGrid grid;                               // the control mesh (the cage the fit moved)
  std::vector<uint8_t> grid_locked;            // per grid vertex: kept in place by the fit
  SmoothSurface surface;                       // what hosts get: the fitted limit surface
  SeatMetrics metrics;                         // of the surface
  uint32_t fit_step = SEAT_FIT_STEP_TEMPLATE;  // the fallback ladder's step that gave it
  std::array<uint32_t, 2> armrests{};          // SEAT_ARMREST_* left, right
  OptimizeReport optimize;
  SurfaceReport smooth;
  double fit_seconds = 0;
  double metrics_seconds = 0;
};

// host_map: the host's importance map of this body, or nullptr for the
// default one (settings.importance). Throws SEAT_ERR_UNSUPPORTED_POSE for a
// pose the template cannot seat, including a fitted seat that would cut into
// the body or be invalid, and SEAT_ERR_CANCELLED when progress says stop.
GeneratedSeat generate_seat(const PosedBody& body, const ImportanceMap* host_map,
                            const SeatSettings& settings, const Progress& progress);

}  // namespace seat
