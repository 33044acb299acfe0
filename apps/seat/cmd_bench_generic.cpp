// seat bench-generic: the thesis's comparison (7.2.4; docs/subdivide.md,
// "Generic patch comparison"): the weighted fitting from the template's
// control mesh beside the same fit from a generic rectangular patch
// (SEAT_GENERATE_GENERIC_PATCH), same params, per body of the pose library
// (five shapes, or --one-shape), and of --fixtures / --bvh-dir / --data.
// One row a body, then a summary line per configuration.
//   seat bench-generic [--one-shape] [--vertices N] [--fixtures DIR] [--bvh-dir DIR]
//                      [--data DIR] [--no-poses] [seat options]
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench_info.h"
#include "body_set.h"
#include "commands.h"
#include "progress_bar.h"
#include "seat.h"
#include "seat_run.h"

namespace seat_app {
namespace {

constexpr double kMmPerM = 1000, kPaPerKpa = 1000, kPct = 100;

struct BenchGenericOptions {
  BodySetOptions bodies;
  SeatOptions seat;
  bool one_shape = false;
};

struct GenericRow {
  std::string name, shape;
  bool made = false;
  SeatRun runs[2];  // the template's control mesh, the generic patch
};

SeatRun run_one(seat_context_t* ctx, const MadeBody& made, const SeatOptions& seat) {
  seat_importance_params_t importance;
  seat_importance_params_init(&importance);
  SeatRun run;
  run_seat(ctx, made.body.get(), importance, generate_params(seat), 1, &run);
  keep_metrics_only(&run);
  return run;
}

GenericRow bench_body(seat_context_t* ctx, const BodySpec& spec, const SeatOptions& seat,
                      ProgressBar& bar, size_t index) {
  GenericRow row;
  row.name = spec.name;
  row.shape = spec.kind == BodySpec::Kind::kFixture ? "fixture" : spec.shape;
  bar.step(index, row.name + " " + row.shape);
  MadeBody made;
  if (!make_listed_body(ctx, spec, &made)) return row;
  row.made = true;
  SeatOptions generic = seat;
  generic.generic_patch = true;
  row.runs[0] = run_one(ctx, made, seat);
  row.runs[1] = run_one(ctx, made, generic);
  return row;
}

double pan_back(const seat_metrics_t& m) {
  return m.contact_load_share[SEAT_LOAD_SEAT_PAN] + m.contact_load_share[SEAT_LOAD_BACK];
}

// One configuration's cells: sink, peak, mean, feet, pan+back, supported
// share, the first fit's self-intersecting pairs and cut vertices, status, penetrating
// vertices, the weighted fitting's time.
void print_cells(const SeatRun& r) {
  if (r.status != SEAT_OK) {
    std::printf(" | %-68s", run_status_words(r).substr(0, 68).c_str());
    return;
  }
  const seat_metrics_t& m = r.metrics;
  std::printf(" | %5.1f %5.2f %4.2f %4.0f %4.0f %4.0f %5u %5llu %-12s %4llu %6.1f",
              m.contact_sink_m * kMmPerM, m.contact_peak_pressure_pa / kPaPerKpa,
              m.contact_mean_pressure_pa / kPaPerKpa, m.contact_load_share[SEAT_LOAD_FEET] * kPct,
              pan_back(m) * kPct, m.supported_weight_share * kPct,
              m.surface_first_self_intersecting_triangle_pairs,
              (unsigned long long)m.surface_first_penetrating_vertices,
              surface_status_name(m.surface_status), (unsigned long long)m.penetrating_vertices,
              m.surface_seconds * 1000);
}

void print_header(const BenchGenericOptions& o) {
  std::printf(
      "seat %s weighted fitting from the template's control mesh vs a generic rectangular "
      "patch (thesis 7.2.4): %s model, %d manikin vertices, one run each, one thread\n",
      seat_version_string(), o.seat.model_variant.c_str(), o.bodies.vertices);
  std::printf("%s\n", machine_line().c_str());
  std::printf(
      "sink mm, peak/mean kPa: the library's elastic bed; feet%%, p+b%% (seat pan + back): its "
      "load shares; sup%%: supported share of body weight;\nSI1: self-intersecting triangle "
      "pairs of the first fit (before the guard), cut1 its body vertices past the softness; "
      "status: fitted/refitted/limit/control_mesh; "
      "pen: penetrating vertices handed out; ms: the weighted fitting's wall time\n");
  const char* cols = " sink  peak mean feet  p+b sup%   SI1  cut1 status        pen     ms";
  std::printf("%-34s | %-68s | %s\n", "", "template control mesh", "generic rectangular patch");
  std::printf("%-34s |%s |%s\n", "body", cols, cols);
}

struct Summary {
  std::vector<double> sink, peak, mean, feet, pan_back, share, ms;
  int seated = 0, first_broken = 0, refitted = 0, fallback = 0, penetrating = 0;
  unsigned long long first_pairs = 0;
};

void add(Summary& s, const SeatRun& r) {
  if (r.status != SEAT_OK) return;
  const seat_metrics_t& m = r.metrics;
  ++s.seated;
  s.sink.push_back(m.contact_sink_m * kMmPerM);
  s.peak.push_back(m.contact_peak_pressure_pa / kPaPerKpa);
  s.mean.push_back(m.contact_mean_pressure_pa / kPaPerKpa);
  s.feet.push_back(m.contact_load_share[SEAT_LOAD_FEET] * kPct);
  s.pan_back.push_back(pan_back(m) * kPct);
  s.share.push_back(m.supported_weight_share * kPct);
  s.ms.push_back(m.surface_seconds * 1000);
  s.first_pairs += m.surface_first_self_intersecting_triangle_pairs;
  if (m.surface_first_validity != 0 || m.surface_first_penetrating_vertices > 0) ++s.first_broken;
  if (m.surface_status == SEAT_SURFACE_REFITTED) ++s.refitted;
  if (m.surface_status == SEAT_SURFACE_LIMIT || m.surface_status == SEAT_SURFACE_CONTROL_MESH)
    ++s.fallback;
  if (m.penetrating_vertices > 0 || m.validity != 0) ++s.penetrating;
}

void print_summary(const char* label, const Summary& s) {
  std::printf(
      "%s: %d seated; median sink %.1f mm, peak %.2f kPa (worst %.2f), mean %.2f kPa, feet %.0f "
      "%%, seat pan + back %.0f %%, supported %.0f %%; first fit broken on %d (%llu "
      "self-intersecting pairs in all), refitted %d, fell back %d, broken or cutting handed out "
      "%d; median fit %.1f ms\n",
      label, s.seated, median(s.sink), median(s.peak),
      s.peak.empty() ? 0.0 : *std::max_element(s.peak.begin(), s.peak.end()), median(s.mean),
      median(s.feet), median(s.pan_back), median(s.share), s.first_broken, s.first_pairs,
      s.refitted, s.fallback, s.penetrating, median(s.ms));
}

bool any_failure(const std::vector<GenericRow>& rows) {
  for (const GenericRow& row : rows) {
    if (!row.made) return true;
    for (const SeatRun& r : row.runs)
      if (r.status != SEAT_OK && r.status != SEAT_ERR_UNSUPPORTED_POSE) return true;
  }
  return false;
}

int run_bench_generic(const BenchGenericOptions& o) {
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 1;
  const std::vector<ManikinShape> shapes =
      o.one_shape ? std::vector<ManikinShape>{test_shapes().front()} : test_shapes();
  const std::vector<BodySpec> specs = list_bodies(o.bodies, shapes);
  std::vector<GenericRow> rows;
  {
    ProgressBar bar(ctx, specs.size());
    for (size_t i = 0; i < specs.size(); ++i)
      rows.push_back(bench_body(ctx, specs[i], o.seat, bar, i));
  }
  seat_context_destroy(ctx);
  print_header(o);
  Summary summary[2];
  for (const GenericRow& row : rows) {
    std::printf("%-34s", (row.name + " " + row.shape).substr(0, 34).c_str());
    for (int k = 0; k < 2; ++k) {
      print_cells(row.runs[k]);
      add(summary[k], row.runs[k]);
    }
    std::printf("\n");
  }
  print_summary("template control mesh", summary[0]);
  print_summary("generic patch", summary[1]);
  return any_failure(rows) ? 1 : 0;
}

}  // namespace

void add_bench_generic_command(CLI::App& app) {
  auto o = std::make_shared<BenchGenericOptions>();
  CLI::App* c = app.add_subcommand(
      "bench-generic",
      "the thesis's comparison (7.2.4): the weighted fitting from the template's control mesh "
      "vs from a generic rectangular patch, per body");
  add_body_set_options(c, o->bodies);
  c->add_flag("--one-shape", o->one_shape,
              "the manikin in one shape (male, 1.75 m, 75 kg), not the five of the tests");
  add_seat_options(c, o->seat);
  add_optimize_options(c, o->seat);
  add_weighted_fitting_options(c, o->seat);
  c->callback([o] { throw CLI::RuntimeError(run_bench_generic(*o)); });
}

}  // namespace seat_app
