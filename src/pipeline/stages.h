// The steps of generate_seat (pipeline/generate_seat.h), each with its
// progress reports: the fit's, the repair's and the optimisation's own
// order of events lives here, so generate_seat reads as the list of stages.
#pragma once

#include <memory>

#include "body/posed_body.h"
#include "core/progress.h"
#include "grid/seat_grid.h"
#include "importance/importance_map.h"
#include "metrics/seat_metrics.h"
#include "pipeline/generate_seat.h"

namespace seat {

// The metrics stage as the others call it (thesis 7.1.1): scores a grid and
// keeps the time spent scoring, which the fit's time leaves out.
class SeatJudge {
 public:
  SeatJudge(const PosedBody& body, const ImportanceMap& map, const MetricsSettings& settings,
            const Progress& progress)
      : body_(body), map_(map), settings_(settings), progress_(progress) {}
  // validity (optional): the grid's, as the optimisation checked it.
  SeatMetrics score(const SeatGrid& grid, const GridValidity* validity = nullptr);
  // The smooth surface; control: its control mesh (its faces outside the
  // grid); guarded (optional): guard()'s metrics of the same surface.
  // scene (optional): the one guard() measured the same surface on.
  SeatMetrics score(const SmoothSurface& surface, const SeatGrid& control,
                    const SeatMetrics* guarded = nullptr, const SurfaceScene* scene = nullptr);
  // The weighted fitting's guard: validity and penetration only; keep
  // (optional) receives the scene for score().
  SeatMetrics guard(const SmoothSurface& surface, const SeatGrid& control,
                    std::unique_ptr<SurfaceScene>* keep = nullptr);
  double seconds() const { return seconds_; }
  const PosedBody& body() const { return body_; }

 private:
  const PosedBody& body_;
  const ImportanceMap& map_;
  const MetricsSettings& settings_;
  const Progress& progress_;
  double seconds_ = 0;
};

// The host's map, or the default one computed into `own` (thesis 3.5).
const ImportanceMap& importance_stage(const PosedBody& body, const ImportanceMap* host_map,
                                      const ImportanceSettings& settings, const Progress& progress,
                                      ImportanceMap& own);

// The template model's grid (thesis 4.2, 4.3.1-4.3.3) as settings.fit.variant
// builds it, pushed out of the body face by face: what the fallback ladder's
// seat without armrests reuses.
SeatGrid fit_template(const PosedBody& body, const ImportanceMap& map, const SeatSettings& settings,
                      const Progress& progress);

// Armrests (or none), rings and convex faces on the fitted grid (4.3.4),
// scored; where the metrics found a cut, the last repair and a new score.
// out.armrests gets what became of each armrest (SEAT_ARMREST_*).
void finish_seat(const PosedBody& body, const ImportanceMap& map, const SeatSettings& settings,
                 const SeatGrid& fitted, bool armrests, SeatJudge& judge, const Progress& progress,
                 GeneratedSeat& out);

// Throws SEAT_ERR_UNSUPPORTED_POSE for a seat that cuts into the body or is
// not a valid grid: never handed back silently (docs/architecture.md, "Refusals").
void refuse_broken_seat(const SeatMetrics& metrics);

// The mesh optimisation (thesis chapter 5) when the settings ask for it; the
// optimised grid replaces the fitted one only when it keeps what the fit
// achieved (docs/optimize.md, "In the pipeline").
void optimize_stage(const SeatSettings& settings, SeatJudge& judge, const Progress& progress,
                    GeneratedSeat& out);

// The weighted fitting (thesis 3.2, 6.2.6; docs/subdivide.md) when the
// settings ask for it: the grid becomes the fitted cage and the surface its
// sampled limit surface, each candidate guarded (validity, penetration);
// otherwise the surface is the grid itself. Then the metrics stage: the
// surface handed out scored in full, once.
void weighted_fitting_stage(const PosedBody& body, const ImportanceMap& map,
                            const SeatSettings& settings, SeatJudge& judge,
                            const Progress& progress, GeneratedSeat& out);

// With the optimisation on, its last step: the supporting faces of a seat
// that is not broken made planar within 1 % (fit/planar_seat.h) where that
// keeps it sound, its supported share within a point and the share the
// elastic bed carries within a tenth (docs/template.md, "Planar supporting
// faces"); where the projection cannot, the fitted seat (fitted: as it was
// before optimize_stage) solved again with the planarity term
// (docs/optimize.md, "Planarity").
void planar_stage(const SeatSettings& settings, SeatJudge& judge, const Progress& progress,
                  const GeneratedSeat& fitted, GeneratedSeat& out);

// The supporting faces' planarity the seat must keep (docs/metrics.md).
constexpr double kMaxSupportPlanarity = 0.01;

}  // namespace seat
