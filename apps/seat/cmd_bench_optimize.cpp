// seat bench: the thesis's Tables 7.1/7.2 (docs/optimize_bench.md): TS and VE before and
// after the mesh optimisation, with the time of each step, one table per data
// factor f_D (default 5, the thesis's default, and 2, its alternative), one row
// a body: the pose library in the five shapes of the tests, and (--fixtures,
// --bvh-dir or --data) real bodies and BVH clips. Each body is fitted once
// with the optimisation off (the "before" columns, penetration and validity
// and the fit time) and once per f_D.
//   seat bench [--vertices N] [--fixtures DIR] [--bvh-dir DIR] [--data DIR] [--no-poses]
//              [--one-shape] [--fs F] [--fd LIST] [--repeat N] [--json] [seat options]
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_info.h"
#include "bench_optimize_report.h"
#include "body_set.h"
#include "commands.h"
#include "option_checks.h"
#include "progress_bar.h"
#include "seat.h"
#include "seat_run.h"

namespace seat_app {
namespace {

constexpr double kMmPerM = 1000;

struct BenchOptimizeOptions {
  BodySetOptions bodies;
  SeatOptions seat;
  double fs = 1;
  std::vector<double> fds = {5, 2};
  int repeat = 3;
  bool json = false, one_shape = false;
};

// One seat_generate configuration on a made body, its arrays dropped.
SeatRun run_config(seat_context_t* ctx, const MadeBody& made, const BenchOptimizeOptions& o,
                   const seat_importance_params_t& importance, const SeatOptions& seat) {
  SeatRun run;
  run_seat(ctx, made.body.get(), importance, generate_params(seat), o.repeat, &run);
  keep_metrics_only(&run);
  return run;
}

BodyBench bench_body(seat_context_t* ctx, const BodySpec& spec, const BenchOptimizeOptions& o,
                     const seat_importance_params_t& importance, ProgressBar& bar, size_t index) {
  BodyBench b;
  b.name = spec.name;
  b.shape = spec.kind == BodySpec::Kind::kFixture ? "fixture" : spec.shape;
  const std::string label = b.name + " " + b.shape;
  bar.step(index, label + " (fitted)");
  MadeBody made;
  if (!make_listed_body(ctx, spec, &made)) return b;
  b.made = true;
  SeatOptions fitted = o.seat;
  fitted.no_optimize = true;
  b.fitted = run_config(ctx, made, o, importance, fitted);
  if (b.fitted.status != SEAT_OK) return b;
  for (double fd : o.fds) {
    char step[32];
    std::snprintf(step, sizeof step, " (f_D %g)", fd);
    bar.step(index, label + step);
    SeatOptions optimized = o.seat;
    optimized.smoothing_factor = o.fs;
    optimized.data_factor = fd;
    b.optimized.push_back(run_config(ctx, made, o, importance, optimized));
  }
  return b;
}

void print_header(const BenchOptimizeOptions& o) {
  std::printf(
      "seat %s mesh-optimisation benchmark (thesis Tables 7.1/7.2): %s model, seed %llu, %d "
      "manikin vertices; median of %d run(s)%s, one thread\n",
      seat_version_string(), o.seat.model_variant.c_str(), (unsigned long long)o.seat.seed,
      o.bodies.vertices, o.repeat, o.repeat > 1 ? " after one untimed" : "");
  std::printf("%s\n", machine_line().c_str());
  std::printf(
      "TS0/TS1 = total support before/after as a share of the total importance; VE = S_L + S_A "
      "(7.1.1); dVE%% = VE1/VE0 - 1;\nfit_ms = wall time of seat_importance_compute + "
      "seat_generate with SEAT_GENERATE_NO_OPTIMIZE (importance map, fit, metrics); opt_ms = "
      "the library's optimize_seconds (the solve); it = solver iterations;\ntotal_ms = wall time "
      "of importance + seat_generate with the optimisation; wt0%%/wt1%% = supported share of "
      "body weight before/after; pen_mm = deepest cut after; NEW = a cut or validity bit the "
      "fitted seat had not\n");
}

nlohmann::json row_json(const BodyBench& b, size_t k) {
  const RowFigures f = row_figures(b, k);
  nlohmann::json j = {{"name", b.name}, {"shape", b.shape}, {"result", f.result}, {"ok", f.ok}};
  if (!f.ok) return j;
  const seat_metrics_t& m = b.optimized[k].metrics;
  const seat_metrics_t& m0 = b.fitted.metrics;
  j.update({{"optimize_status", optimize_status_name(m.optimize_status)},
            {"total_importance", m.total_importance},
            {"total_support_before", m.total_support_before},
            {"total_support_after", m.total_support},
            {"ts_share_before", f.ts0},
            {"ts_share_after", f.ts1},
            {"visual_error_before", f.ve0},
            {"visual_error_after", f.ve1},
            {"dve_pct", f.dve_pct},
            {"weight_share_before_pct", f.wt0},
            {"weight_share_after_pct", f.wt1},
            {"penetration_mm_before", m0.penetration_m * kMmPerM},
            {"penetration_mm", m.penetration_m * kMmPerM},
            {"penetrating_vertices_before", m0.penetrating_vertices},
            {"penetrating_vertices", m.penetrating_vertices},
            {"validity_before", validity_code(m0.validity)},
            {"validity", validity_code(m.validity)},
            {"new_flags", f.new_flags},
            {"before_differs", f.before_differs},
            {"structure", structure_code(m.structure)},
            {"iterations", m.optimize_iterations},
            {"kept_share", m.optimize_kept_share},
            {"edge_shortfall_mm", m.edge_shortfall_m * kMmPerM},
            {"base_height_violation_mm", m.base_height_violation_m * kMmPerM},
            {"base_lift_mm", m.base_lift_m * kMmPerM},
            {"rectangle_deviation_mm", m.rectangle_deviation_m * kMmPerM},
            {"order_violations", m.order_violations},
            {"fit_ms", f.fit_ms},
            {"optimize_ms", f.optimize_ms},
            {"total_ms", f.total_ms},
            {"library_fit_ms", b.optimized[k].fit_ms},
            {"library_metrics_ms", b.optimized[k].metrics_ms}});
  return j;
}

nlohmann::json summary_json(const TableSummary& s) {
  return {{"bodies", s.bodies},
          {"seated", s.seated},
          {"statuses", s.statuses},
          {"mean_dve_pct", s.mean_dve},
          {"mean_dve_pct_applied", s.mean_dve_applied},
          {"min_dve_pct", s.min_dve},
          {"worst_share_drop_pts", s.worst_drop},
          {"worst_share_drop_body", s.worst_name},
          {"new_flags", s.new_flags},
          {"before_differs", s.before_differs},
          {"mean_fit_ms", s.mean_fit_ms},
          {"mean_optimize_ms", s.mean_optimize_ms},
          {"max_optimize_ms", s.max_optimize_ms},
          {"optimize_speedup_vs_thesis",
           kThesisOptimizeMeanS * 1000 / std::max(s.mean_optimize_ms, 1e-9)}};
}

nlohmann::json table_json(const std::vector<BodyBench>& bodies, const BenchOptimizeOptions& o,
                          size_t k) {
  nlohmann::json rows = nlohmann::json::array();
  for (const BodyBench& b : bodies) rows.push_back(row_json(b, k));
  nlohmann::json by_shape = nlohmann::json::object();
  for (const std::string& shape : shapes_of(bodies))
    by_shape[shape] = summary_json(summarise(bodies, k, shape));
  return {{"smoothing_factor", o.fs},
          {"data_factor", o.fds[k]},
          {"summary", summary_json(summarise(bodies, k, ""))},
          {"summary_by_shape", by_shape},
          {"rows", rows}};
}

void print_json(const BenchOptimizeOptions& o, const std::vector<BodyBench>& bodies) {
  nlohmann::json tables = nlohmann::json::array();
  for (size_t k = 0; k < o.fds.size(); ++k) tables.push_back(table_json(bodies, o, k));
  const nlohmann::json out = {{"seat_version", seat_version_string()},
                              {"machine", machine_json()},
                              {"repeat", o.repeat},
                              {"model", o.seat.model_variant},
                              {"seed", o.seat.seed},
                              {"vertices", o.bodies.vertices},
                              {"tables", tables}};
  std::printf("%s\n", out.dump(2).c_str());
}

// Unsupported poses are results, not failures; a body or call that failed otherwise is.
bool any_failure(const std::vector<BodyBench>& bodies) {
  auto failed = [](const SeatRun& r) {
    return r.status != SEAT_OK && r.status != SEAT_ERR_UNSUPPORTED_POSE;
  };
  return std::any_of(bodies.begin(), bodies.end(), [&](const BodyBench& b) {
    return !b.made || failed(b.fitted) ||
           std::any_of(b.optimized.begin(), b.optimized.end(), failed);
  });
}

std::vector<BodyBench> bench_all(seat_context_t* ctx, const BenchOptimizeOptions& o) {
  seat_importance_params_t importance;
  seat_importance_params_init(&importance);
  const std::vector<ManikinShape> shapes =
      o.one_shape ? std::vector<ManikinShape>{test_shapes().front()} : test_shapes();
  const std::vector<BodySpec> specs = list_bodies(o.bodies, shapes);
  ProgressBar bar(ctx, specs.size());
  std::vector<BodyBench> bodies;
  for (size_t i = 0; i < specs.size(); ++i)
    bodies.push_back(bench_body(ctx, specs[i], o, importance, bar, i));
  return bodies;
}

int run_bench_optimize(const BenchOptimizeOptions& o) {
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 1;
  const std::vector<BodyBench> bodies = bench_all(ctx, o);
  seat_context_destroy(ctx);
  if (o.json) {
    print_json(o, bodies);
  } else {
    print_header(o);
    print_tables(bodies, o.fs, o.fds);
  }
  return any_failure(bodies) ? 1 : 0;
}

}  // namespace

void add_bench_optimize_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptimizeOptions>();
  CLI::App* c = app.add_subcommand(
      "bench", "the thesis's Tables 7.1/7.2: TS and VE before and after the mesh optimisation");
  add_body_set_options(c, o->bodies);
  c->add_flag("--one-shape", o->one_shape,
              "the manikin in one shape (male, 1.75 m, 75 kg), not the five of the tests");
  c->add_option("--fs", o->fs, "f_S, the smoothing factor of every table")
      ->check(finite_number(1e-3, 1e3))
      ->capture_default_str();
  c->add_option("--fd", o->fds, "f_D, one table each (comma-separated)")
      ->delimiter(',')
      ->check(finite_number(1e-3, 1e3))
      ->capture_default_str();
  c->add_option("--repeat", o->repeat, "runs per body and configuration (median reported)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  c->add_flag("--json", o->json, "print every row and summary as JSON");
  add_seat_options(c, o->seat);
  c->callback([o] { throw CLI::RuntimeError(run_bench_optimize(*o)); });
}

}  // namespace seat_app
