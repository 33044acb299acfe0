#include "pipeline.h"

#include <array>
#include <chrono>

#include "body/body_stats.h"
#include "core/error.h"
#include "fit/advanced_template.h"
#include "fit/armrests.h"
#include "fit/border_rings.h"
#include "fit/detached_armrests.h"
#include "fit/initial_template.h"
#include "fit/penetration_repair.h"
#include "fit/pose_screening.h"

namespace seat {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Issue 5, point 9: a seat that cuts into the body or is not a valid grid is
// reported as a pose the template cannot seat, never handed back silently.
void refuse_broken_seat(const SeatMetrics& m) {
  if (m.penetrating_vertices > 0) {
    fail(SEAT_ERR_UNSUPPORTED_POSE,
         "the fitted seat cuts %.1f mm beyond the softness into the body at %llu vertices",
         1000.0 * m.penetration, static_cast<unsigned long long>(m.penetrating_vertices));
  }
  if (m.validity & SEAT_INVALID_SELF_INTERSECTION) {
    fail(SEAT_ERR_UNSUPPORTED_POSE, "the fitted seat intersects itself (%u faces)",
         m.self_intersecting_faces);
  }
  if (m.validity & SEAT_INVALID_NON_CONVEX) {
    fail(SEAT_ERR_UNSUPPORTED_POSE, "the fitted seat has %u non-convex faces", m.non_convex_faces);
  }
  if (m.validity & SEAT_INVALID_SHORT_EDGE) {
    fail(SEAT_ERR_UNSUPPORTED_POSE, "the fitted seat has %u edges shorter than min_edge_length",
         m.short_edges);
  }
}

}  // namespace

namespace {

// The template and its repair: the fitted grid, which the seat without
// armrests reuses when an armrest broke the seat.
SeatGrid build_fitted_grid(const PosedBody& body, const ImportanceMap& map,
                           const FitSettings& settings, const std::vector<double>& softness,
                           const Progress& progress) {
  SeatGrid grid = settings.model == SEAT_MODEL_INITIAL
                      ? build_initial_template(body, map.importance, softness, settings)
                      : build_advanced_template(body, map.importance, softness, settings);
  progress.report(SEAT_STAGE_FIT, 0.4);
  push_faces_out_of_body(body, softness, grid);
  progress.report(SEAT_STAGE_FIT, 0.5);
  return grid;
}

// Armrests and rings on the fitted grid: the geometry, before any scoring.
// The progress reports between the steps keep a cancel within 50 ms.
// The advanced model's armrests become grid columns (4.3.4); the initial
// model's stay apart and are joined last, to the finished seat face (4.2.4).
SeatGrid build_grid(const PosedBody& body, const ImportanceMap& map, const FitSettings& settings,
                    const std::vector<double>& softness, SeatGrid grid, bool armrests) {
  const bool detached = settings.model == SEAT_MODEL_INITIAL;
  std::array<ArmrestFit, 2> fits;
  if (armrests) {
    for (int side : {-1, +1}) {
      ArmrestFit& arm = fits[side < 0 ? 0 : 1];
      arm = fit_armrest(body, map.importance, softness, settings, grid, side);
      if (arm.accepted && !detached) grid = add_armrest_columns(grid, arm, side);
    }
  }
  if (settings.border) {
    grid = extrude_border_ring(grid, 0.5 * settings.border_width);
    grid = add_ground_ring(grid, 2.0 * settings.min_edge_length);
  }
  const std::vector<uint8_t> floor = settings.border ? outer_ring(grid) : std::vector<uint8_t>();
  make_faces_convex(grid, settings.border ? &floor : nullptr);
  if (armrests && detached) attach_detached_armrests(body, softness, fits, grid);
  return grid;
}

bool broken(const SeatMetrics& m) { return m.penetrating_vertices > 0 || m.validity != 0; }

// Issue 6: the optimised grid replaces the fitted one only when it keeps what
// the fit achieved: no cut, a valid grid, the supported share of body weight
// within one point (the bound, enforced rather than hoped for).
constexpr double kMaxShareLoss = 0.01;

uint32_t judge_optimised(const SeatMetrics& fitted, const SeatMetrics& optimised) {
  if (optimised.penetrating_vertices > 0) return SEAT_OPTIMIZE_REJECTED_CUT;
  if (optimised.validity != 0) return SEAT_OPTIMIZE_REJECTED_INVALID;
  if (fitted.supported_weight_share - optimised.supported_weight_share > kMaxShareLoss) {
    return SEAT_OPTIMIZE_REJECTED_SHARE;
  }
  return SEAT_OPTIMIZE_APPLIED;
}

template <typename Evaluate>
void optimise_seat(const OptimizeSettings& settings, const Progress& progress, Evaluate&& evaluate,
                   GeneratedSeat& out) {
  OptimizeReport& r = out.optimize;
  if (broken(out.metrics)) {
    r.status = SEAT_OPTIMIZE_SKIPPED_BROKEN;
    return;
  }
  OptimizeSettings run = settings;
  run.progress = [&progress](double f) { return progress.keep_going(SEAT_STAGE_OPTIMIZE, f); };
  const auto start = std::chrono::steady_clock::now();
  OptimizeResult solved = refine_grid(out.grid, run);
  r.seconds = seconds_since(start);
  if (solved.cancelled) progress.throw_cancelled();
  progress.report(SEAT_STAGE_OPTIMIZE, 1.0);
  r.iterations = solved.iterations;
  r.visual_error_before = solved.visual_error_before;
  r.visual_error_after = solved.visual_error_before;
  r.kept_share = solved.kept_share;
  if (solved.outcome == OptimizeOutcome::kSolverFailed) {
    r.status = SEAT_OPTIMIZE_SOLVER_FAILED;
    r.violations = constraint_violations(out.grid, settings);
    return;
  }
  progress.report(SEAT_STAGE_METRICS, 0.0);
  SeatMetrics m = evaluate(solved.grid);
  r.status = judge_optimised(out.metrics, m);
  if (r.status != SEAT_OPTIMIZE_APPLIED) {
    r.violations = constraint_violations(out.grid, settings);
    return;
  }
  r.visual_error_after = solved.visual_error_after;
  r.violations = solved.violations;
  out.grid = std::move(solved.grid);
  out.metrics = std::move(m);
}

}  // namespace

GeneratedSeat generate_seat(const PosedBody& body, const ImportanceMap& map,
                            const FitSettings& settings, const OptimizeSettings& optimize,
                            const Progress& progress) {
  GeneratedSeat out;
  const auto start = std::chrono::steady_clock::now();
  progress.report(SEAT_STAGE_FIT, 0.0);
  screen_pose(body, map);
  const std::vector<double> softness = vertex_softness(body, settings);
  MetricsSettings ms;
  ms.supporting_distance = settings.supporting_distance;
  ms.softness = softness;
  ms.min_edge_length = settings.min_edge_length;
  double metrics_seconds = 0;
  auto evaluate = [&](const SeatGrid& grid) {
    const auto t = std::chrono::steady_clock::now();
    SeatMetrics m = evaluate_seat(body, map, grid, ms);
    metrics_seconds += seconds_since(t);
    return m;
  };
  const SeatGrid fitted = build_fitted_grid(body, map, settings, softness, progress);
  // The last repair runs only where the metrics found a cut: it asks the
  // metrics' own question (geometry/body_proximity.h), so a seat they call
  // clear needs none, and most seats pay nothing for it.
  auto build_and_score = [&](bool armrests) {
    out.grid = build_grid(body, map, settings, softness, fitted, armrests);
    progress.report(SEAT_STAGE_FIT, 0.8);
    out.metrics = evaluate(out.grid);
    progress.report(SEAT_STAGE_FIT, 0.9);
    if (out.metrics.penetrating_vertices == 0) return;
    const std::vector<uint8_t> floor =
        settings.border ? outer_ring(out.grid) : std::vector<uint8_t>();
    const bool moved = clear_cuts(body, softness, out.grid, settings.border ? &floor : nullptr,
                                  &out.metrics.face_cuts);
    if (moved) out.metrics = evaluate(out.grid);
  };
  build_and_score(settings.armrests);
  // An armrest that breaks the seat is rejected as one that cannot be joined
  // (thesis 4.3.4): the seat is built again without armrests.
  const uint32_t armrest_bits = SEAT_STRUCTURE_ARMREST_LEFT | SEAT_STRUCTURE_ARMREST_RIGHT;
  if (broken(out.metrics) && (out.grid.structure & armrest_bits)) build_and_score(false);
  out.fit_seconds = seconds_since(start) - metrics_seconds;
  if (!settings.allow_invalid) refuse_broken_seat(out.metrics);
  progress.report(SEAT_STAGE_FIT, 1.0);
  out.optimize.total_support_before = out.metrics.total_support;
  out.optimize.supported_weight_share_before = out.metrics.supported_weight_share;
  if (settings.optimize) {
    progress.report(SEAT_STAGE_OPTIMIZE, 0.0);
    optimise_seat(optimize, progress, evaluate, out);
  } else {
    progress.report(SEAT_STAGE_METRICS, 0.0);
  }
  progress.report(SEAT_STAGE_METRICS, 1.0);
  out.metrics_seconds = metrics_seconds;
  return out;
}

}  // namespace seat
