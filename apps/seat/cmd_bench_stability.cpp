// seat bench-stability: how far the seat moves when the body moves a little
// (docs/stability.md). Each body of the pose library (in the five test
// shapes) and of a fixture folder is rebuilt from its own arrays, moved by
// translations of 1 nm, 1 um and 1 mm, rotations of 0.001 and 0.1 degrees
// about the pelvis and 1 um of noise on every vertex, and seated again; one
// row a body gives the largest seat-vertex move over the perturbation's size
// for each, the largest metric change and the decisions that flipped.
//   seat bench-stability [--vertices N] [--fixtures DIR] [--data DIR] [--no-poses]
//                        [--filter TEXT] [seat and optimisation options]
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench_info.h"
#include "body_set.h"
#include "commands.h"
#include "seat.h"
#include "seat_run.h"
#include "stability.h"

namespace seat_app {
namespace {

// The target: a seat vertex moves at most this many times the perturbation.
constexpr double kTargetRatio = 10;

struct BenchStabilityOptions {
  BodySetOptions bodies;
  SeatOptions seat;
  std::string filter;
};

struct StabilityRow {
  std::string name, shape, status = "ok";
  std::vector<SeatChange> changes;  // one a perturbation
  std::vector<double> ratios;       // move / size; negative where not compared
  double worst = 0;                 // over the perturbations where no decision flipped
  double metric = 0;
  std::string metric_name;
  std::vector<std::string> flips;
};

bool seat_of(seat_context_t* ctx, const BodyArrays& arrays, const seat_generate_params_t& params,
             SeatRun* out) {
  seat_body_t* raw = nullptr;
  if (create_body(ctx, arrays, &raw) != SEAT_OK) {
    out->status = SEAT_ERR_INVALID_ARGUMENT;
    out->message = seat_context_last_error(ctx);
    return false;
  }
  BodyHandle body(raw);
  seat_importance_params_t importance;
  seat_importance_params_init(&importance);
  return run_seat(ctx, body.get(), importance, params, 1, out);
}

void add_change(const Perturbation& p, const MovedBody& moved, const SeatChange& c,
                StabilityRow& row) {
  const double ratio = c.compared && moved.size > 0 ? c.move / moved.size : -1;
  row.ratios.push_back(ratio);
  if (c.flips.empty()) row.worst = std::max(row.worst, ratio);
  if (c.metric > row.metric) {
    row.metric = c.metric;
    row.metric_name = c.metric_name + "@" + p.label;
  }
  for (const std::string& f : c.flips) row.flips.push_back(p.label + ": " + f);
  row.changes.push_back(c);
}

StabilityRow bench_body(seat_context_t* ctx, const BodySpec& spec, const BenchStabilityOptions& o) {
  StabilityRow row;
  row.name = spec.name;
  row.shape = spec.shape;
  MadeBody made;
  if (!make_listed_body(ctx, spec, &made)) {
    row.status = "error: the body was not made";
    return row;
  }
  const StableBody body = stable_body(made.body.get());
  const seat_generate_params_t params = generate_params(o.seat);
  SeatRun base;
  seat_of(ctx, move_body(body, Perturbation{}).arrays, params, &base);
  if (base.status != SEAT_OK) row.status = run_status_words(base);
  for (const Perturbation& p : stability_perturbations()) {
    const MovedBody moved = move_body(body, p);
    SeatRun run;
    seat_of(ctx, moved.arrays, params, &run);
    add_change(p, moved, compare_seats(base, run, moved), row);
  }
  return row;
}

std::string ratio_cell(const StabilityRow& row, size_t i) {
  if (row.ratios[i] < 0) return row.changes[i].flips.empty() ? "-" : "flip";
  char cell[32];
  std::snprintf(cell, sizeof cell, "%.3g%s", row.ratios[i],
                row.changes[i].flips.empty() ? "" : "*");
  return cell;
}

void print_header(const BenchStabilityOptions& o) {
  std::printf(
      "seat %s stability benchmark: %s model, seed %llu; the largest seat-vertex move over the "
      "perturbation's size (target <= %g; * a decision flipped)\n",
      seat_version_string(), o.seat.model_variant.c_str(), (unsigned long long)o.seat.seed,
      kTargetRatio);
  std::printf("%s\n", machine_line().c_str());
  std::printf("%-26s %-10s", "body", "shape");
  for (const Perturbation& p : stability_perturbations()) std::printf(" %9s", p.label.c_str());
  std::printf(" %9s %-16s %s\n", "worst", "metric", "flipped");
}

void print_row(const StabilityRow& row) {
  std::printf("%-26s %-10s", row.name.c_str(), row.shape.c_str());
  if (row.status != "ok") {
    std::printf(" %s", row.status.c_str());
    for (const std::string& f : row.flips) std::printf("; %s", f.c_str());
    std::printf("\n");
    return;
  }
  for (size_t i = 0; i < row.ratios.size(); ++i) std::printf(" %9s", ratio_cell(row, i).c_str());
  char metric[48];
  std::snprintf(metric, sizeof metric, "%.2g %s", row.metric, row.metric_name.c_str());
  std::printf(" %9.3g %-16s", row.worst, row.metric > 0 ? metric : "0");
  for (size_t i = 0; i < row.flips.size(); ++i)
    std::printf("%s%s", i ? "; " : "", row.flips[i].c_str());
  std::printf("\n");
}

void print_summary(const std::vector<StabilityRow>& rows) {
  const std::vector<Perturbation> ps = stability_perturbations();
  std::vector<double> worst_of(ps.size(), 0);
  size_t seated = 0, within = 0, flipped = 0;
  double worst = 0;
  std::string over;
  for (const StabilityRow& row : rows) {
    if (row.status != "ok") continue;
    ++seated;
    within += row.worst <= kTargetRatio;
    flipped += !row.flips.empty();
    worst = std::max(worst, row.worst);
    if (row.worst > kTargetRatio) over += " " + row.name + "(" + row.shape + ")";
    for (size_t i = 0; i < ps.size(); ++i)
      if (row.changes[i].flips.empty()) worst_of[i] = std::max(worst_of[i], row.ratios[i]);
  }
  std::printf(
      "summary: %zu bodies, %zu seated; %zu within %gx, worst %.3g; %zu with a flipped "
      "decision\n",
      rows.size(), seated, within, kTargetRatio, worst, flipped);
  std::printf("worst per perturbation:");
  for (size_t i = 0; i < ps.size(); ++i) std::printf(" %s %.3g", ps[i].label.c_str(), worst_of[i]);
  std::printf("\n");
  if (!over.empty()) std::printf("over %gx:%s\n", kTargetRatio, over.c_str());
}

int run_bench_stability(const BenchStabilityOptions& o) {
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 1;
  print_header(o);
  std::vector<StabilityRow> rows;
  for (const BodySpec& spec : list_bodies(o.bodies, test_shapes())) {
    if (!o.filter.empty() && (spec.name + " " + spec.shape).find(o.filter) == std::string::npos)
      continue;
    rows.push_back(bench_body(ctx, spec, o));
    print_row(rows.back());
    std::fflush(stdout);
  }
  seat_context_destroy(ctx);
  print_summary(rows);
  return 0;
}

}  // namespace

void add_bench_stability_command(CLI::App& app) {
  auto o = std::make_shared<BenchStabilityOptions>();
  CLI::App* c = app.add_subcommand(
      "bench-stability",
      "how far the seat moves when the body moves by 1 nm to 1 mm (docs/stability.md)");
  add_body_set_options(c, o->bodies);
  c->add_option("--filter", o->filter, "only the bodies whose 'NAME SHAPE' contains this text");
  add_seat_options(c, o->seat);
  add_optimize_options(c, o->seat);
  c->callback([o] { throw CLI::RuntimeError(run_bench_stability(*o)); });
}

}  // namespace seat_app
