// The steps of the pipeline (docs/architecture.md, "Data flow"): the fit
// and its repair (thesis 4.3, 6.2), the mesh optimisation (chapter 5) and
// their scores (7.1.1), with the progress reports that keep a cancel prompt.
#include "pipeline/stages.h"

#include <algorithm>
#include <array>
#include <chrono>

#include "core/error.h"
#include "fit/advanced_template.h"
#include "fit/armrests.h"
#include "fit/border_rings.h"
#include "fit/detached_armrests.h"
#include "fit/initial_template.h"
#include "fit/kneeling_pad.h"
#include "fit/penetration_repair.h"
#include "fit/planar_seat.h"
#include "fit/pose_screening.h"
#include "pipeline/fallback_ladder.h"
#include "subdivide/smooth_seat.h"

namespace seat {
namespace {

// Where the fit stage's bar stands after each step: a report between steps
// keeps a cancel within 50 ms (docs/architecture.md, "Progress and cancel").
constexpr double kFitTemplateBuilt = 0.4;
constexpr double kFitPushedOut = 0.5;
constexpr double kFitRingsBuilt = 0.8;
constexpr double kFitScored = 0.9;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Armrests and rings on the fitted grid: the geometry, before any scoring.
// The advanced model's armrests become grid columns (4.3.4); the initial
// model's stay apart and are joined last, to the finished seat face (4.2.4).
SeatGrid build_grid(const PosedBody& body, const ImportanceMap& map, const FitSettings& settings,
                    const std::vector<double>& softness, SeatGrid grid, bool armrests,
                    std::array<uint32_t, 2>& codes, const Progress& progress) {
  const bool detached = settings.model == SEAT_MODEL_INITIAL;
  std::array<ArmrestFit, 2> fits;
  if (armrests) {
    for (int side : {-1, +1}) {
      ArmrestFit& arm = fits[side < 0 ? 0 : 1];
      arm = fit_armrest(body, map.importance, softness, settings, grid, side, progress);
      if (arm.accepted && !detached) grid = add_armrest_columns(grid, arm, side);
    }
  }
  if (settings.border) {
    grid = extrude_border_ring(grid, 0.5 * settings.border_width);
    grid = add_ground_ring(grid, 2.0 * settings.min_edge_length);
  }
  const std::vector<uint8_t> floor = settings.border ? outer_ring(grid) : std::vector<uint8_t>();
  make_faces_convex(grid, settings.border ? &floor : nullptr);
  if (armrests && detached) attach_detached_armrests(body, softness, fits, grid, progress);
  codes = {fits[0].code, fits[1].code};
  return grid;
}

// The optimised grid replaces the fitted one only when it keeps what the
// fit achieved: no cut, a valid grid, the supported share of body weight
// within one point, and a body the elastic bed held still held
// (docs/optimize.md, "In the pipeline").
constexpr double kMaxShareLoss = 0.01;

// The planar candidates' contact costs (fit/planar_seat.h), tried in turn:
// the corners that carry the body held hardest first, then softer, then
// the plain least change; the first seat that is sound is kept.
constexpr std::array<double, 3> kContactCosts = {99.0, 9.0, 0.0};

// A planar seat keeps what the seat it came from achieved: the supported
// share within a point, of that seat and of the fitted seat the
// optimisation started from (the optimised seat may already have spent
// most of its point), and the share the elastic bed carries (up to all
// the weight: where it settled carrying more, carrying all of it keeps
// that) within a tenth of the weight, and a body it held still held. The
// bed's share moves by points when the seat moves by millimetres
// (docs/template.md, "Planar supporting faces"); the bound keeps a planar
// seat from making it collapse.
constexpr double kMaxBedLoss = 0.1;

// A seat the elastic bed held the body on is not given up for one it does
// not (docs/optimize.md, "In the pipeline").
bool loses_hold(const SeatMetrics& before, const SeatMetrics& after) {
  return before.contact_held && !after.contact_held;
}

bool keeps_achievement(const SeatMetrics& before, double fitted_share, const SeatMetrics& planar) {
  const double reference = std::max(before.supported_weight_share, fitted_share);
  return reference - planar.supported_weight_share <= kMaxShareLoss &&
         std::min(before.contact_weight_share, 1.0) - planar.contact_weight_share <= kMaxBedLoss &&
         !loses_hold(before, planar);
}

uint32_t judge_optimized(const SeatMetrics& fitted, const SeatMetrics& optimized) {
  if (optimized.penetrating_vertices > 0) return SEAT_OPTIMIZE_REJECTED_CUT;
  if (optimized.validity != 0) return SEAT_OPTIMIZE_REJECTED_INVALID;
  if (fitted.supported_weight_share - optimized.supported_weight_share > kMaxShareLoss) {
    return SEAT_OPTIMIZE_REJECTED_SHARE;
  }
  if (loses_hold(fitted, optimized)) return SEAT_OPTIMIZE_REJECTED_UNHELD;
  return SEAT_OPTIMIZE_APPLIED;
}

// refine_grid with progress and cancel; throws SEAT_ERR_CANCELLED when asked
// to stop. The first solve's bar is the solve's; the planar solve, after it,
// holds the optimisation's bar full, so the stages still come in order.
OptimizeResult solve_grid(const SeatGrid& grid, const OptimizeSettings& settings,
                          const Progress& progress, bool first_solve, OptimizeReport& r) {
  OptimizeSettings run = settings;
  run.progress = [&progress, first_solve](double f) {
    return progress.keep_going(SEAT_STAGE_OPTIMIZE, first_solve ? f : 1.0);
  };
  run.cancel = &progress;
  const auto start = std::chrono::steady_clock::now();
  OptimizeResult solved = refine_grid(grid, run);
  r.seconds += seconds_since(start);
  if (solved.cancelled) progress.throw_cancelled();
  return solved;
}

// The report of the solve whose grid the seat now is.
void take_solve(OptimizeResult& solved, SeatMetrics& m, GeneratedSeat& out) {
  OptimizeReport& r = out.optimize;
  r.status = SEAT_OPTIMIZE_APPLIED;
  r.iterations = solved.iterations;
  r.kept_share = solved.kept_share;
  r.visual_error_after = solved.visual_error_after;
  r.violations = solved.violations;
  out.grid = std::move(solved.grid);
  out.metrics = std::move(m);
}

void optimize_seat(const OptimizeSettings& settings, const Progress& progress, SeatJudge& judge,
                   GeneratedSeat& out) {
  OptimizeReport& r = out.optimize;
  if (seat_is_broken(out.metrics)) {
    r.status = SEAT_OPTIMIZE_SKIPPED_BROKEN;
    return;
  }
  OptimizeResult solved = solve_grid(out.grid, settings, progress, true, r);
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
  SeatMetrics m = judge.score(solved.grid, &solved.grid_validity);
  r.status = judge_optimized(out.metrics, m);
  if (r.status != SEAT_OPTIMIZE_APPLIED) {
    r.violations = constraint_violations(out.grid, settings);
    return;
  }
  take_solve(solved, m, out);
}

// The fit's view of the body: the map's weights where it supports.
FitBody fit_body(const PosedBody& body, const ImportanceMap& map) {
  FitBody b;
  b.positions = &body.positions;
  b.normals = &body.normals;
  b.importance = &map.importance;
  b.area = &map.vertex_area;
  return b;
}

// Fits after the first, each with more smoothing where the last one broke
// (docs/subdivide.md, "Never a broken surface").
constexpr uint32_t kMaxRefits = 3;

bool whole(const SeatMetrics& m) { return m.penetrating_vertices == 0 && m.validity == 0; }

// A seat with a ground ring stands on the floor: no surface vertex below it
// (by more than rounding: the stencils reproduce the locked ring's height).
constexpr double kFloorTolerance = 1e-9;
bool above_floor(const SmoothSurface& surface, double floor_z) {
  for (const Eigen::Vector3d& p : surface.mesh.vertices)
    if (p.z() < floor_z - kFloorTolerance) return false;
  return true;
}

// Where a scored surface breaks: its quads that intersect, fold or turn
// non-convex. A cut is answered by the penalty on the cut vertices alone:
// more smoothing there would hold the surface nearer the start, whose limit
// surface is often what cuts (it rounds the corner between seat and back).
std::vector<uint32_t> broken_quads(const SeatMetrics& m) { return m.broken_faces; }

void take(SurfaceReport& r, const CageFit& fit, uint32_t round) {
  r.status = round == 0 ? SEAT_SURFACE_FITTED : SEAT_SURFACE_REFITTED;
  r.iterations = fit.iterations;
  r.refits = round;
  r.distance_before = fit.distance_before;
  r.distance_after = fit.distance_after;
}

// What the guard found on the first fit, before any refit: for the
// comparison with a generic patch (docs/subdivide.md, "Generic patch
// comparison").
void take_first(SurfaceReport& r, const SeatMetrics& m) {
  r.first_validity = m.validity;
  r.first_triangle_pairs = m.self_intersecting_triangle_pairs;
  r.first_penetrating_vertices = m.penetrating_vertices;
  r.first_penetration = m.penetration;
}

// The fit and its guard: each surface scored by the judge, whose verdict a
// refit answers; when no fit stays whole, the cage's own limit surface, and
// if even that breaks, the control mesh itself. scene: the one the guard
// measured the surface handed out on.
void smooth_seat_stage(const PosedBody& body, const ImportanceMap& map, const SeatSettings& s,
                       SeatJudge& judge, const Progress& progress, GeneratedSeat& out,
                       std::unique_ptr<SurfaceScene>& scene) {
  SubdivideSettings run = s.subdivide;
  run.progress = [&progress](double f) { return progress.keep_going(SEAT_STAGE_WEIGHTED_FIT, f); };
  run.cancel = &progress;
  SmoothSeatFitter fitter(out.grid, fit_body(body, map), run);
  for (uint32_t round = 0; round <= kMaxRefits; ++round) {
    const CageFit fit = fitter.fit();
    if (fit.cancelled) progress.throw_cancelled();
    if (fit.solver_failed) break;
    SmoothSurface surface = fitter.surface(fit.vertices);
    SeatGrid cage = fitter.cage_at(fit.vertices);
    SeatMetrics m = judge.guard(surface, cage, &scene);
    if (round == 0) take_first(out.smooth, m);
    if (whole(m) && above_floor(surface, fitter.cage().floor_z)) {
      take(out.smooth, fit, round);
      out.grid = std::move(cage);
      out.grid_locked = fitter.cage().locked;
      out.surface = std::move(surface);
      out.metrics = std::move(m);
      return;
    }
    fitter.raise(broken_quads(m), m.cut_vertices, m.penetration);
  }
  out.smooth.refits = kMaxRefits;
  SmoothSurface limit = fitter.surface(fitter.cage().grid.vertices);
  SeatMetrics m = judge.guard(limit, fitter.cage().grid, &scene);
  if (whole(m) && above_floor(limit, fitter.cage().floor_z)) {
    out.smooth.status = SEAT_SURFACE_LIMIT;
    out.grid = fitter.cage().grid;
    out.grid_locked = fitter.cage().locked;
    out.surface = std::move(limit);
    out.metrics = std::move(m);
    return;
  }
  out.smooth.status = SEAT_SURFACE_CONTROL_MESH;
  out.surface = control_mesh_surface(out.grid);
  out.grid_locked = out.surface.locked;
  out.metrics = judge.guard(out.surface, out.grid, &scene);
}

// One planar candidate of the seat (docs/template.md, "Planar supporting
// faces"): the supporting faces projected with the corners near the body
// costing contact_cost more to move, the cuts that left cleared and the
// faces projected again; true when it is not broken.
bool planar_candidate(const PosedBody& body, const std::vector<double>& softness, bool border,
                      double contact_cost, PlanarMove move, const Progress& progress,
                      SeatJudge& judge, SeatGrid& planar, SeatMetrics& m) {
  const std::vector<uint8_t> floor = border ? outer_ring(planar) : std::vector<uint8_t>();
  planarize_seat(body, planar, border, contact_cost, progress, move);
  m = judge.score(planar);
  if (m.penetrating_vertices > 0 && m.validity == 0 &&
      clear_cuts(body, softness, planar, border ? &floor : nullptr, progress, &m.face_cuts)) {
    planarize_seat(body, planar, border, contact_cost, progress, move);
    m = judge.score(planar);
  }
  return !seat_is_broken(m);
}

}  // namespace

SeatMetrics SeatJudge::score(const SmoothSurface& surface, const SeatGrid& control,
                             const SeatMetrics* guarded, const SurfaceScene* scene) {
  const auto start = std::chrono::steady_clock::now();
  SeatMetrics m =
      evaluate_surface(body_, map_, surface, control, settings_, progress_, guarded, scene);
  seconds_ += seconds_since(start);
  return m;
}

SeatMetrics SeatJudge::guard(const SmoothSurface& surface, const SeatGrid& control,
                             std::unique_ptr<SurfaceScene>* keep) {
  const auto start = std::chrono::steady_clock::now();
  SeatMetrics m = guard_surface(body_, map_, surface, control, settings_, progress_, keep);
  seconds_ += seconds_since(start);
  return m;
}

SeatMetrics SeatJudge::score(const SeatGrid& grid, const GridValidity* validity) {
  const auto start = std::chrono::steady_clock::now();
  SeatMetrics m = evaluate_seat(body_, map_, grid, settings_, progress_, validity);
  seconds_ += seconds_since(start);
  return m;
}

const ImportanceMap& importance_stage(const PosedBody& body, const ImportanceMap* host_map,
                                      const ImportanceSettings& settings, const Progress& progress,
                                      ImportanceMap& own) {
  if (host_map != nullptr) return *host_map;
  progress.report(SEAT_STAGE_IMPORTANCE, 0.0);
  own = compute_importance_map(body, settings, progress);
  progress.report(SEAT_STAGE_IMPORTANCE, 1.0);
  return own;
}

SeatGrid fit_template(const PosedBody& body, const ImportanceMap& map, const SeatSettings& s,
                      const Progress& progress) {
  const std::vector<double>& softness = s.metrics.softness;
  SeatGrid grid = s.fit.model == SEAT_MODEL_INITIAL
                      ? build_initial_template(body, map.importance, softness, s.fit, progress)
                      : build_advanced_template(body, map.importance, softness, s.fit, progress);
  // Feet tucked under: a kneeling seat (docs/template.md, "Beyond the thesis").
  if (s.fit.model == SEAT_MODEL_ADVANCED && feet_under_body(body))
    lay_kneeling_pad(body, softness, grid);
  progress.report(SEAT_STAGE_FIT, kFitTemplateBuilt);
  push_faces_out_of_body(body, softness, grid, progress);
  progress.report(SEAT_STAGE_FIT, kFitPushedOut);
  return grid;
}

// The last repair runs only where the metrics found a cut: it asks the
// metrics' own question (geometry/body_proximity.h), so a seat they call
// clear needs none, and most seats pay nothing for it.
void finish_seat(const PosedBody& body, const ImportanceMap& map, const SeatSettings& s,
                 const SeatGrid& fitted, bool armrests, SeatJudge& judge, const Progress& progress,
                 GeneratedSeat& out) {
  const std::vector<double>& softness = s.metrics.softness;
  out.grid = build_grid(body, map, s.fit, softness, fitted, armrests, out.armrests, progress);
  progress.report(SEAT_STAGE_FIT, kFitRingsBuilt);
  out.metrics = judge.score(out.grid);
  progress.report(SEAT_STAGE_FIT, kFitScored);
  if (out.metrics.penetrating_vertices == 0) return;
  const std::vector<uint8_t> floor = s.fit.border ? outer_ring(out.grid) : std::vector<uint8_t>();
  const bool moved = clear_cuts(body, softness, out.grid, s.fit.border ? &floor : nullptr, progress,
                                &out.metrics.face_cuts);
  if (moved) out.metrics = judge.score(out.grid);
}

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

void optimize_stage(const SeatSettings& s, SeatJudge& judge, const Progress& progress,
                    GeneratedSeat& out) {
  out.optimize.total_support_before = out.metrics.total_support;
  out.optimize.supported_weight_share_before = out.metrics.supported_weight_share;
  if (s.fit.optimize) {
    progress.report(SEAT_STAGE_OPTIMIZE, 0.0);
    optimize_seat(s.optimize, progress, judge, out);
  }
}

void weighted_fitting_stage(const PosedBody& body, const ImportanceMap& map, const SeatSettings& s,
                            SeatJudge& judge, const Progress& progress, GeneratedSeat& out) {
  out.smooth.control_metrics = out.metrics;
  if (!s.subdivide.enabled || seat_is_broken(out.metrics)) {
    out.smooth.status = s.subdivide.enabled ? SEAT_SURFACE_SKIPPED_BROKEN : SEAT_SURFACE_OFF;
    out.surface = control_mesh_surface(out.grid);
    out.grid_locked = out.surface.locked;
    progress.report(SEAT_STAGE_METRICS, 0.0);
    return;
  }
  progress.report(SEAT_STAGE_WEIGHTED_FIT, 0.0);
  const auto start = std::chrono::steady_clock::now();
  const double judged = judge.seconds();
  std::unique_ptr<SurfaceScene> scene;
  smooth_seat_stage(body, map, s, judge, progress, out, scene);
  out.smooth.seconds = seconds_since(start) - (judge.seconds() - judged);
  progress.report(SEAT_STAGE_WEIGHTED_FIT, 1.0);
  progress.report(SEAT_STAGE_METRICS, 0.0);
  // 7.1.1: the guard's validity stands; support, penetration and the bed
  // measured on the surface handed out
  const SeatMetrics guarded = std::move(out.metrics);
  out.metrics = judge.score(out.surface, out.grid, &guarded, scene.get());
}

namespace {

// The first planar candidate of grid that is sound and keeps what the seat
// as it stands (out) achieved, into out; false where none does. Moved other
// than freely, a candidate counts only with its supporting faces within
// 1 %. Its reports (cancel points) are the optimisation's, its bar full:
// the weighted fitting and the metrics follow.
bool project_planar(const SeatSettings& s, SeatJudge& judge, const Progress& progress,
                    const SeatGrid& grid, GeneratedSeat& out, SeatMetrics& m,
                    PlanarMove move = PlanarMove::kFree) {
  for (size_t k = 0; k < kContactCosts.size(); ++k) {
    progress.report(SEAT_STAGE_OPTIMIZE, 1.0);
    SeatGrid planar = grid;
    if (planar_candidate(judge.body(), s.metrics.softness, s.fit.border, kContactCosts[k], move,
                         progress, judge, planar, m) &&
        (move == PlanarMove::kFree || m.max_support_planarity <= kMaxSupportPlanarity) &&
        keeps_achievement(out.metrics, out.optimize.supported_weight_share_before, m)) {
      out.grid = std::move(planar);
      return true;
    }
  }
  return false;
}

// The planar solve (docs/optimize.md, "Planarity"): where the projection
// left a supporting face over the 1 % the metrics allow, the fitted seat is
// solved again with the planarity term in the energy, judged as the first
// solve was, and projected; the result replaces the seat only when its
// supporting faces end within 1 % and it keeps what the seat achieved.
void planar_solve(const SeatSettings& s, SeatJudge& judge, const Progress& progress,
                  const GeneratedSeat& fitted, GeneratedSeat& out) {
  if (out.metrics.max_support_planarity <= kMaxSupportPlanarity) return;
  if (seat_is_broken(fitted.metrics)) return;
  OptimizeSettings flat = s.optimize;
  flat.planarity = kPlanarSolveFactor;
  OptimizeResult solved = solve_grid(fitted.grid, flat, progress, false, out.optimize);
  if (solved.outcome == OptimizeOutcome::kSolverFailed) return;
  SeatMetrics m = judge.score(solved.grid, &solved.grid_validity);
  if (judge_optimized(fitted.metrics, m) != SEAT_OPTIMIZE_APPLIED) return;
  GeneratedSeat planar = out;
  SeatMetrics pm;
  if (!project_planar(s, judge, progress, solved.grid, planar, pm) ||
      pm.max_support_planarity > kMaxSupportPlanarity)
    return;
  take_solve(solved, m, out);
  out.grid = std::move(planar.grid);
  out.metrics = std::move(pm);
}

}  // namespace

// The seat's supporting faces made planar, the optimisation stage's last
// step (docs/template.md, "Planar supporting faces"): the first candidate
// that is sound and keeps what the seat achieved is the seat; where none
// does, or none is within 1 %, the planar solve is tried; where that does
// not hold either, the seat as solved is projected again with shortened
// steps, then along the supporting normals, and the first candidate within
// 1 % that keeps what the solved seat achieved is the seat. Where none is,
// the seat stays as it is.
void planar_stage(const SeatSettings& s, SeatJudge& judge, const Progress& progress,
                  const GeneratedSeat& fitted, GeneratedSeat& out) {
  if (!s.fit.optimize || seat_is_broken(out.metrics)) return;
  const SeatGrid solved_grid = out.grid;
  const SeatMetrics solved_metrics = out.metrics;
  SeatMetrics m;
  if (project_planar(s, judge, progress, out.grid, out, m)) out.metrics = std::move(m);
  planar_solve(s, judge, progress, fitted, out);
  for (PlanarMove move : {PlanarMove::kShortSteps, PlanarMove::kAlongNormals}) {
    if (out.metrics.max_support_planarity <= kMaxSupportPlanarity) return;
    GeneratedSeat solved = out;
    solved.grid = solved_grid;
    solved.metrics = solved_metrics;
    if (project_planar(s, judge, progress, solved_grid, solved, m, move)) {
      out.grid = std::move(solved.grid);
      out.metrics = std::move(m);
    }
  }
}

}  // namespace seat
