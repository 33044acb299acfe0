// The pipeline as a table of contents (docs/architecture.md, "Data flow"):
// one line a stage, in the order of the thesis.
#include "pipeline/generate_seat.h"

#include <chrono>

#include "fit/pose_screening.h"
#include "pipeline/fallback_ladder.h"
#include "pipeline/stages.h"

namespace seat {

MetricsSettings metrics_settings_for(const PosedBody& body, const FitSettings& fit) {
  MetricsSettings m;
  m.supporting_distance = fit.supporting_distance;
  m.softness = vertex_softness(body, fit);
  m.min_edge_length = fit.min_edge_length;
  return m;
}

GeneratedSeat generate_seat(const PosedBody& body, const ImportanceMap* host_map,
                            const SeatSettings& s, const Progress& progress) {
  ImportanceMap own;
  const ImportanceMap& map = importance_stage(body, host_map, s.importance, progress, own);  // 3.5
  const auto start = std::chrono::steady_clock::now();
  progress.report(SEAT_STAGE_FIT, 0.0);
  screen_pose(body, map);                           // 4.3.1: a pose the template can seat
  SeatJudge judge(body, map, s.metrics, progress);  // 7.1.1: every grid scored the same way
  GeneratedSeat out;
  const SeatGrid fitted = fit_template(body, map, s, progress);             // 4.2-4.3.3
  finish_seat(body, map, s, fitted, s.fit.armrests, judge, progress, out);  // 4.3.4, repair
  climb_fallback_ladder(body, map, s, fitted, judge, progress, out);        // docs/template.md
  out.fit_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() -
      judge.seconds();
  if (!s.fit.allow_invalid) refuse_broken_seat(out.metrics);
  progress.report(SEAT_STAGE_FIT, 1.0);
  const GeneratedSeat fitted_seat = out;
  optimize_stage(s, judge, progress, out);             // chapter 5
  planar_stage(s, judge, progress, fitted_seat, out);  // docs/template.md, planar faces
  // 3.2, 6.2.6: once, on the seat the ladder kept, optimised and made planar
  const SeatGrid control = out.grid;
  weighted_fitting_stage(body, map, s, judge, progress, out);
  climb_for_planar_faces(body, map, s, fitted, control, judge, progress, out);  // docs/template.md
  progress.report(SEAT_STAGE_METRICS, 1.0);  // 7.1.1: the last surface's score is the seat's
  out.metrics_seconds = judge.seconds();
  return out;
}

}  // namespace seat
