// seat bench-generate: the template seat on many bodies, one table row each:
// the pose library (the default manikin), every fixture of a folder and every
// frame of the BVH clips of a folder, with the metrics and the time of each step.
//   seat bench-generate [--vertices N] [--fixtures DIR] [--bvh-dir DIR] [--data DIR]
//                       [--no-poses] [--sitting-set DIR] [--repeat N] [--json]
//                       [seat and optimisation options]
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_info.h"
#include "body_set.h"
#include "commands.h"
#include "pressure_map.h"
#include "seat.h"
#include "seat_run.h"

namespace seat_app {
namespace {

constexpr double kPaPerKpa = 1000, kMmPerM = 1000;
constexpr size_t kStatusWidth = 40;

struct BenchGenerateOptions {
  BodySetOptions bodies;
  std::string sitting_set;  // --sitting-set DIR: exactly the set of docs/template.md
  SeatOptions seat;
  int repeat = 3;
  bool json = false;
};

struct BenchRow {
  std::string name;
  bool made = false;     // the body itself was made (else `status` says why not)
  bool skipped = false;  // a clip's standing calibration frame, not a sitting one
  std::string status;    // "ok", "unsupported: REASON" (short), "error: STATUS: message"
  SeatRun run;
  bool ok() const { return made && !skipped && run.status == SEAT_OK; }
};

void bench_body(seat_context_t* ctx, const BodySpec& spec, const BenchGenerateOptions& o,
                const seat_importance_params_t& importance, std::vector<BenchRow>& rows) {
  BenchRow row;
  row.name = spec.name;
  MadeBody made;
  if (!make_listed_body(ctx, spec, &made)) {
    row.status = "error: the body was not made (above)";
    rows.push_back(std::move(row));
    return;
  }
  row.made = true;
  if (!spec.source.bvh.empty() && !o.sitting_set.empty() && standing_frame(made.body.get())) {
    row.skipped = true;
    row.status = "skipped: a standing calibration frame";
    rows.push_back(std::move(row));
    return;
  }
  run_seat(ctx, made.body.get(), importance, generate_params(o.seat), o.repeat, &row.run);
  keep_metrics_only(&row.run);  // the table needs the metrics only
  row.status = run_status_words(row.run);
  rows.push_back(std::move(row));
}

std::string short_status(const std::string& status) {
  if (status.size() <= kStatusWidth) return status;
  return status.substr(0, kStatusWidth - 3) + "...";
}

void print_header(const BenchGenerateOptions& o) {
  std::printf(
      "seat %s template-seat benchmark: %s model, seed %llu; median of %d runs of "
      "seat_importance_compute + seat_generate after one untimed, one thread\n",
      seat_version_string(), o.seat.model_variant.c_str(), (unsigned long long)o.seat.seed,
      o.repeat);
  std::printf("%s\n", machine_line().c_str());
  std::printf(
      "structure: chair/stool, +arms = armrests, +merged:fst = crossed legs, one plane for the "
      "feet/shins/thighs; validity: SI self-intersection, NC non-convex, SE short edge\n");
  std::printf(
      "step: the fallback ladder's step that gave the seat (docs/template.md); arms: the armrests' "
      "reasons, left/right\n");
  std::printf(
      "%-28s %-40s %4s %-21s %-13s %-21s %9s %6s %6s %6s %6s %6s %6s %-16s %8s %8s %8s %8s\n",
      "body", "status", "rows", "structure", "step", "arms", "TS", "suppfr", "wt%", "force%",
      "pen_mm", "mean", "peak", "validity", "imp_ms", "fit_ms", "metr_ms", "total_ms");
  std::printf(
      "%-28s %-40s %4s %-21s %-13s %-21s %9s %6s %6s %6s %6s %6s %6s %-16s %8s %8s %8s %8s\n", "",
      "", "", "", "", "", "", "", "", "", "", "kPa", "kPa", "", "", "", "", "");
}

void print_row(const BenchRow& row) {
  if (!row.ok()) {
    std::printf("%-28s %-40s", row.name.c_str(), short_status(row.status).c_str());
    if (row.made && !row.skipped) {
      std::printf(" %4s %-21s %-13s %-21s %9s %6s %6s %6s %6s %6s %6s %-16s %8.2f", "-", "-", "-",
                  "-", "-", "-", "-", "-", "-", "-", "-", "-", row.run.importance_ms);
    }
    std::printf("\n");
    return;
  }
  const SeatRun& r = row.run;
  const seat_metrics_t& m = r.metrics;
  const std::string arms = std::string(seat_armrest_reason_name(m.armrest_left)) + "/" +
                           seat_armrest_reason_name(m.armrest_right);
  std::printf(
      "%-28s %-40s %4u %-21s %-13s %-21s %9.4g %6.3f %6.1f %6.1f %6.1f %6.2f %6.2f %-16s %8.2f "
      "%8.2f %8.2f %8.2f\n",
      row.name.c_str(), "ok", m.rows, structure_code(m.structure).c_str(),
      seat_fit_step_name(m.fit_step), arms.c_str(), m.total_support, m.support_fraction,
      100 * m.supported_weight_share, 100 * m.supported_force_share, m.penetration_m * kMmPerM,
      m.contact_mean_pressure_pa / kPaPerKpa, m.contact_peak_pressure_pa / kPaPerKpa,
      validity_code(m.validity).c_str(), r.importance_ms, r.fit_ms, r.metrics_ms,
      r.importance_ms + r.generate_ms);
}

void print_summary(const std::vector<BenchRow>& rows) {
  std::vector<double> fit_ms, weight_share;
  for (const BenchRow& row : rows) {
    if (!row.ok() || row.skipped) continue;
    fit_ms.push_back(row.run.fit_ms);
    weight_share.push_back(100 * row.run.metrics.supported_weight_share);
  }
  if (fit_ms.empty()) {
    std::printf("summary: %zu bodies, none seated\n", rows.size());
    return;
  }
  std::printf(
      "summary: %zu bodies, %zu seated; fit ms median %.2f, max %.2f; supported weight share %% "
      "min %.1f, median %.1f\n",
      rows.size(), fit_ms.size(), median(fit_ms), *std::max_element(fit_ms.begin(), fit_ms.end()),
      *std::min_element(weight_share.begin(), weight_share.end()), median(weight_share));
}

// The set of docs/template.md, "Every real frame": every body a valid seat.
void print_set_summary(const std::vector<BenchRow>& rows) {
  size_t bodies = 0, valid = 0;
  std::vector<size_t> by_step(SEAT_FIT_STEP_SKELETON_ROWS + 1, 0);
  std::vector<std::string> refused;
  for (const BenchRow& row : rows) {
    if (row.skipped) continue;
    ++bodies;
    const seat_metrics_t& m = row.run.metrics;
    if (row.ok() && m.validity == 0 && m.penetrating_vertices == 0) {
      ++valid;
      if (m.fit_step < by_step.size()) ++by_step[m.fit_step];
    } else {
      refused.push_back(row.name);
    }
  }
  std::printf("sitting set: %zu bodies, %zu valid seats (%.1f %%); by step:", bodies, valid,
              bodies > 0 ? 100.0 * valid / bodies : 0.0);
  for (size_t k = 0; k < by_step.size(); ++k)
    std::printf(" %s %zu", seat_fit_step_name(static_cast<int32_t>(k)), by_step[k]);
  std::printf("; not seated: %zu", refused.size());
  for (const std::string& name : refused) std::printf(" %s", name.c_str());
  std::printf("\n");
}

nlohmann::json row_json(const BenchRow& row) {
  nlohmann::json j = {{"name", row.name}, {"status", row.status}, {"ok", row.ok()}};
  if (row.made && row.run.status != SEAT_OK) j["message"] = row.run.message;
  if (!row.made) return j;
  const SeatRun& r = row.run;
  const seat_metrics_t& m = r.metrics;
  j["importance_ms"] = r.importance_ms;
  if (!row.ok()) return j;
  j.update({{"rows", m.rows},
            {"grid", {r.rows, r.cols}},
            {"structure", structure_code(m.structure)},
            {"fit_step", seat_fit_step_name(m.fit_step)},
            {"armrest_left", seat_armrest_reason_name(m.armrest_left)},
            {"armrest_right", seat_armrest_reason_name(m.armrest_right)},
            {"max_planarity", m.max_planarity},
            {"max_support_planarity", m.max_support_planarity},
            {"total_support", m.total_support},
            {"support_fraction", m.support_fraction},
            {"supported_weight_share", m.supported_weight_share},
            {"supported_force_share", m.supported_force_share},
            {"penetration_mm", m.penetration_m * kMmPerM},
            {"penetrating_vertices", m.penetrating_vertices},
            {"contact_held", m.contact_held != 0},
            {"contact_mean_pressure_kpa", m.contact_mean_pressure_pa / kPaPerKpa},
            {"contact_peak_pressure_kpa", m.contact_peak_pressure_pa / kPaPerKpa},
            {"validity", validity_code(m.validity)},
            {"fit_ms", r.fit_ms},
            {"metrics_ms", r.metrics_ms},
            {"generate_ms", r.generate_ms},
            {"total_ms", r.importance_ms + r.generate_ms}});
  return j;
}

void print_json(const BenchGenerateOptions& o, const std::vector<BenchRow>& rows) {
  nlohmann::json out_rows = nlohmann::json::array();
  for (const BenchRow& row : rows) out_rows.push_back(row_json(row));
  const nlohmann::json out = {
      {"seat_version", seat_version_string()}, {"machine", machine_json()}, {"repeat", o.repeat},
      {"model", o.seat.model_variant},         {"seed", o.seat.seed},       {"rows", out_rows}};
  std::printf("%s\n", out.dump(2).c_str());
}

int run_bench_generate(const BenchGenerateOptions& o) {
  seat_importance_params_t importance;
  seat_importance_params_init(&importance);
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 1;
  std::vector<BenchRow> rows;
  const std::vector<BodySpec> specs = o.sitting_set.empty()
                                          ? list_bodies(o.bodies, {default_shape()})
                                          : list_sitting_set(o.sitting_set, o.bodies.vertices);
  for (const BodySpec& spec : specs) bench_body(ctx, spec, o, importance, rows);
  seat_context_destroy(ctx);
  if (o.json) {
    print_json(o, rows);
  } else {
    print_header(o);
    for (const BenchRow& row : rows) print_row(row);
    print_summary(rows);
    if (!o.sitting_set.empty()) print_set_summary(rows);
  }
  // Unsupported poses are results, not failures; a body or call that failed otherwise is.
  const bool failed = std::any_of(rows.begin(), rows.end(), [](const BenchRow& r) {
    if (r.skipped) return false;
    return !r.made || (r.run.status != SEAT_OK && r.run.status != SEAT_ERR_UNSUPPORTED_POSE);
  });
  return failed ? 1 : 0;
}

}  // namespace

void add_bench_generate_command(CLI::App& app) {
  auto o = std::make_shared<BenchGenerateOptions>();
  CLI::App* c = app.add_subcommand(
      "bench-generate", "the template seat's metrics and speed over poses, fixtures and clips");
  add_body_set_options(c, o->bodies);
  c->add_option("--sitting-set", o->sitting_set,
                "exactly the set every real sitting frame must seat (docs/template.md): DIR's "
                "posed fixtures, its clips' sitting frames and the library's sitting poses, in the "
                "five test shapes");
  c->add_option("--repeat", o->repeat, "runs per body (median reported)")
      ->check(CLI::Range(1, 1000));
  c->add_flag("--json", o->json, "print the rows as JSON");
  add_seat_options(c, o->seat);
  add_optimize_options(c, o->seat);
  add_weighted_fitting_options(c, o->seat);
  c->callback([o] { throw CLI::RuntimeError(run_bench_generate(*o)); });
}

}  // namespace seat_app
