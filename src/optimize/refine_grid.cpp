// Thesis chapter 5 (5.2-5.7) and 6.2.5: the solve, its progress and cancel,
// and the checks after it.
#include "optimize/refine_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ceres/iteration_callback.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include "core/error.h"
#include "grid/grid_validity.h"
#include "optimize/grid_parameters.h"
#include "optimize/grid_problem.h"

namespace seat {
namespace {

// Grids beyond this many faces a side are not seats; the limit keeps every
// index product far from overflow.
constexpr uint32_t kMaxGridSide = 4096;
// A plane's normal must be unit to this tolerance (eq. 5.5 measures with it).
constexpr double kUnitTolerance = 1e-6;
// How often the displacement is halved before the input is kept (6 halvings
// keep 1/64 of it).
constexpr int kBackoffHalvings = 6;

void check_grid(const SeatGrid& g) {
  if (g.rows == 0 || g.cols == 0 || g.rows > kMaxGridSide || g.cols > kMaxGridSide) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "grid is %u x %u faces; each side must be in [1, %u]", g.rows,
         g.cols, kMaxGridSide);
  }
  const size_t vertices = static_cast<size_t>(g.rows + 1) * (g.cols + 1);
  if (g.vertices.size() != vertices || g.faces.size() != static_cast<size_t>(g.rows) * g.cols) {
    fail(SEAT_ERR_INVALID_ARGUMENT,
         "grid has %zu vertices and %zu faces; %u x %u needs %zu and %zu", g.vertices.size(),
         g.faces.size(), g.rows, g.cols, vertices, static_cast<size_t>(g.rows) * g.cols);
  }
  for (size_t v = 0; v < g.vertices.size(); ++v) {
    if (!g.vertices[v].allFinite())
      fail(SEAT_ERR_INVALID_ARGUMENT, "grid vertex %zu is not finite", v);
  }
  if (!std::isfinite(g.floor_z)) fail(SEAT_ERR_INVALID_ARGUMENT, "grid floor_z is not finite");
  for (size_t p = 0; p < g.planes.size(); ++p) {
    const FittedPlane& plane = g.planes[p];
    if (!plane.centre.allFinite() || !plane.normal.allFinite() ||
        !(std::abs(plane.normal.norm() - 1.0) < kUnitTolerance)) {
      fail(SEAT_ERR_INVALID_ARGUMENT, "grid plane %zu is not finite with a unit normal", p);
    }
  }
  for (size_t f = 0; f < g.faces.size(); ++f) {
    const int32_t plane = g.faces[f].plane;
    if (plane < -1 || (plane >= 0 && static_cast<size_t>(plane) >= g.planes.size())) {
      fail(SEAT_ERR_INVALID_ARGUMENT, "grid face %zu names plane %d of %zu", f, plane,
           g.planes.size());
    }
  }
}

class ProgressCallback final : public ceres::IterationCallback {
 public:
  explicit ProgressCallback(const OptimizeSettings& s) : settings_(s) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (!settings_.progress) return ceres::SOLVER_CONTINUE;
    const double fraction =
        std::min(1.0, static_cast<double>(summary.iteration) / settings_.max_iterations);
    return settings_.progress(fraction) ? ceres::SOLVER_CONTINUE : ceres::SOLVER_ABORT;
  }

 private:
  const OptimizeSettings& settings_;
};

ceres::Solver::Options solver_options(const OptimizeSettings& s, ceres::IterationCallback* cb) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // Conjugate gradients on the normal equations, Jacobi-preconditioned: the
  // floor parameterisation couples every side vertex to all of its side's
  // parameters, so a sparse Cholesky of these 200-450-variable systems fills
  // in and took 0.6-1.8 ms a step; CGNR's inexact steps reach the same VE to
  // 1e-4 in a third less time (docs/optimize.md, "Solver").
  o.linear_solver_type = ceres::CGNR;
  o.preconditioner_type = ceres::JACOBI;
  o.num_threads = 1;
  o.max_num_iterations = static_cast<int>(s.max_iterations);
  // The first full Gauss-Newton step through the angle terms overshoots by
  // orders of magnitude; starting small saves the rejected steps.
  o.initial_trust_region_radius = 1e-2;
  // CGNR's first, inexact step inside the small trust region can lower the
  // cost by less than 1e-5 of it; at 1e-5 Ceres then stopped after one step
  // (chaise_lying_back, f1.50/48: VE unchanged). 1e-6 costs no time on the
  // library (every solve ends on the iteration budget or converges sooner).
  o.function_tolerance = 1e-6;
  o.gradient_tolerance = 1e-10;
  o.parameter_tolerance = 1e-9;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.callbacks.push_back(cb);
  return o;
}

SeatGrid blend(const SeatGrid& from, const SeatGrid& to, double t) {
  SeatGrid out = to;
  for (size_t v = 0; v < out.vertices.size(); ++v) {
    out.vertices[v] = from.vertices[v] + t * (to.vertices[v] - from.vertices[v]);
  }
  return out;
}

// The solver's grid, or as much of its displacement as adds no validity
// flag the input did not have (a blend keeps the rectangle and its order).
SeatGrid keep_validity(const SeatGrid& input, const SeatGrid& solved, uint32_t before,
                       double min_edge, double& kept, GridValidity& validity) {
  kept = 1.0;
  for (int halving = 0; halving <= kBackoffHalvings; ++halving) {
    SeatGrid candidate = halving == 0 ? solved : blend(input, solved, kept);
    validity = check_grid_validity(candidate, min_edge);
    if ((validity.validity & ~before) == 0) return candidate;
    kept *= 0.5;
  }
  kept = 0.0;
  validity = check_grid_validity(input, min_edge);
  return input;
}

// The base's limits are penalties during the solve (5.5); what they leave, a
// few micrometres, is closed here: the base is raised to its minimum, then
// every other vertex to the base. Returns the largest lift.
double lift_onto_base(SeatGrid& g, double minimum) {
  if (!has_ground_ring(g)) return 0.0;
  double lift = 0.0;
  for (uint32_t r = 0; r <= g.rows; ++r) {
    for (uint32_t c = 0; c <= g.cols; ++c) {
      if (r != 0 && c != 0 && r != g.rows && c != g.cols) continue;
      Eigen::Vector3d& v = g.vertices[g.vertex_index(r, c)];
      lift = std::max(lift, minimum - v.z());
      v.z() = std::max(v.z(), minimum);
    }
  }
  const double base = g.vertex(0, 0).z();
  for (uint32_t r = 1; r < g.rows; ++r) {
    for (uint32_t c = 1; c < g.cols; ++c) {
      Eigen::Vector3d& v = g.vertices[g.vertex_index(r, c)];
      lift = std::max(lift, base - v.z());
      v.z() = std::max(v.z(), base);
    }
  }
  return lift;
}

}  // namespace

ConstraintViolations constraint_violations(const SeatGrid& g, const OptimizeSettings& s) {
  return constraint_violations(g, s, check_grid_validity(g, s.min_edge_length));
}

ConstraintViolations constraint_violations(const SeatGrid& g, const OptimizeSettings& s,
                                           const GridValidity& validity) {
  ConstraintViolations out;
  out.short_edges = validity.short_edges;
  out.min_edge_shortfall = std::max(0.0, s.min_edge_length - validity.min_edge_length);
  if (!has_ground_ring(g)) return out;
  const uint32_t R = g.rows, C = g.cols;
  const Eigen::Vector3d& lo = g.vertex(0, 0);
  const Eigen::Vector3d& hi = g.vertex(R, C);
  double lowest = std::numeric_limits<double>::infinity();
  for (uint32_t r = 0; r <= R; ++r) {
    for (uint32_t c = 0; c <= C; ++c) {
      const Eigen::Vector3d& v = g.vertex(r, c);
      if (r != 0 && c != 0 && r != R && c != C) {
        lowest = std::min(lowest, v.z());
        continue;
      }
      double off = std::abs(v.z() - lo.z());
      if (r == 0) off = std::max(off, std::abs(v.x() - lo.x()));
      if (r == R) off = std::max(off, std::abs(v.x() - hi.x()));
      if (c == 0) off = std::max(off, std::abs(v.y() - lo.y()));
      if (c == C) off = std::max(off, std::abs(v.y() - hi.y()));
      out.rectangle_deviation = std::max(out.rectangle_deviation, off);
      const bool side_of_rows = (r == 0 || r == R) && c > 0 && c < C;
      const bool side_of_cols = (c == 0 || c == C) && r > 0 && r < R;
      if (side_of_rows && !(g.vertex(r, c - 1).y() < v.y() && v.y() < g.vertex(r, c + 1).y())) {
        ++out.order_violations;
      }
      if (side_of_cols && !(g.vertex(r - 1, c).x() < v.x() && v.x() < g.vertex(r + 1, c).x())) {
        ++out.order_violations;
      }
    }
  }
  const double floor_limit = g.floor_z + s.min_base_height;
  out.base_height_violation = std::max({0.0, lo.z() - lowest, floor_limit - lo.z()});
  return out;
}

OptimizeResult refine_grid(const SeatGrid& grid, const OptimizeSettings& s) {
  validate_optimize_settings(s);
  check_grid(grid);
  OptimizeResult out;
  out.grid = grid;
  // A cancel asked for as the stage starts stops before the validity test
  // (every face pair, exactly: milliseconds; docs/cancel.md).
  if (s.progress && !s.progress(0.0)) {
    out.outcome = OptimizeOutcome::kCancelled;
    out.cancelled = true;
    return out;
  }
  out.before = energy_terms(grid, grid, s);
  out.visual_error_before = out.before.visual_error();
  const GridValidity validity_before = check_grid_validity(grid, s.min_edge_length, s.cancel);
  out.validity_before = validity_before.validity;
  auto keep_input = [&](OptimizeOutcome outcome) {
    out.grid = grid;
    out.outcome = outcome;
    out.cancelled = outcome == OptimizeOutcome::kCancelled;
    out.kept_share = 0.0;
    out.after = out.before;
    out.visual_error_after = out.visual_error_before;
    out.validity_after = out.validity_before;
    out.violations = constraint_violations(grid, s, validity_before);
    out.grid_validity = validity_before;
    return out;
  };
  if (s.progress && !s.progress(0.0)) return keep_input(OptimizeOutcome::kCancelled);
  GridProblem problem(grid, s,
                      s.automatic_derivatives ? Derivatives::kAutomatic : Derivatives::kAnalytic);
  out.has_base = problem.parameters().has_base();
  // Nothing to minimise (every factor and limit 0): Ceres is not asked.
  if (problem.problem().NumResidualBlocks() == 0) {
    OptimizeResult same = keep_input(OptimizeOutcome::kConverged);
    same.kept_share = 1.0;
    same.has_base = out.has_base;
    return same;
  }
  ProgressCallback callback(s);
  const ceres::Solver::Options options = solver_options(s, &callback);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem.problem(), &summary);
  // summary.iterations starts with iteration 0, the start, which Ceres also
  // counts as a successful step: the iterations run are one fewer.
  out.iterations =
      summary.iterations.empty() ? 0 : static_cast<uint32_t>(summary.iterations.size() - 1);
  if (summary.termination_type == ceres::USER_FAILURE)
    return keep_input(OptimizeOutcome::kCancelled);
  if (summary.termination_type == ceres::FAILURE) return keep_input(OptimizeOutcome::kSolverFailed);
  out.outcome = summary.termination_type == ceres::NO_CONVERGENCE ? OptimizeOutcome::kIterationLimit
                                                                  : OptimizeOutcome::kConverged;
  SeatGrid solved = problem.grid();
  // As the solve's penalty had it: a start below the minimum lowers it.
  const double minimum = std::min(grid.floor_z + s.min_base_height, grid.vertex(0, 0).z());
  const double lift = lift_onto_base(solved, minimum);
  GridValidity validity_after;
  out.grid = keep_validity(grid, solved, out.validity_before, s.min_edge_length, out.kept_share,
                           validity_after);
  out.after = energy_terms(out.grid, grid, s);
  out.visual_error_after = out.after.visual_error();
  out.validity_after = validity_after.validity;
  out.violations = constraint_violations(out.grid, s, validity_after);
  out.violations.base_lift = lift;
  out.grid_validity = std::move(validity_after);
  return out;
}

}  // namespace seat
