// seat bench-generate: the template seat on many bodies, one table row each:
// the pose library (the default manikin), every fixture of a folder and every
// frame of the BVH clips of a folder, with the metrics and the time of each step.
//   seat bench-generate [--vertices N] [--fixtures DIR] [--bvh-dir DIR] [--no-poses]
//                       [--repeat N] [--json] [seat options]
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_info.h"
#include "body_source.h"
#include "bvh.h"
#include "commands.h"
#include "fixture_reader.h"
#include "pressure_map.h"
#include "seat.h"
#include "seat_run.h"

namespace seat_app {
namespace {

constexpr double kPaPerKpa = 1000, kMmPerM = 1000;
constexpr size_t kStatusWidth = 40;

struct BenchGenerateOptions {
  std::string fixtures_dir, bvh_dir;
  SeatOptions seat;
  int repeat = 3, vertices = 12000;
  bool json = false, no_poses = false;
};

struct BenchRow {
  std::string name;
  bool made = false;   // the body itself was made (else `status` says why not)
  std::string status;  // "ok", "unsupported: REASON" (short), "error: STATUS: message"
  SeatRun run;
  bool ok() const { return made && run.status == SEAT_OK; }
};

std::string status_of(const SeatRun& run) {
  if (run.status == SEAT_OK) return "ok";
  if (run.status == SEAT_ERR_UNSUPPORTED_POSE) return "unsupported: " + short_reason(run.message);
  return "error: " + std::string(seat_status_string(run.status)) + ": " + run.message;
}

void bench_body(seat_context_t* ctx, const MadeBody& made, const BenchGenerateOptions& o,
                const seat_importance_params_t& importance, std::vector<BenchRow>& rows) {
  BenchRow row;
  row.name = made.name;
  row.made = true;
  run_seat(ctx, made.body.get(), importance, generate_params(o.seat), o.repeat, &row.run);
  row.run.vertices.clear();  // the table needs the metrics only
  row.run.importance.clear();
  row.status = status_of(row.run);
  rows.push_back(std::move(row));
}

void unmade_row(const std::string& name, std::vector<BenchRow>& rows) {
  BenchRow row;
  row.name = name;
  row.status = "error: the body was not made (above)";
  rows.push_back(std::move(row));
}

void bench_poses(seat_context_t* ctx, const BenchGenerateOptions& o,
                 const seat_importance_params_t& importance, std::vector<BenchRow>& rows) {
  for (int32_t pose = 0; pose < SEAT_POSE_COUNT; ++pose) {
    BodySourceOptions source;
    source.pose = seat_pose_name(pose);
    source.vertices = o.vertices;
    MadeBody made;
    if (make_manikin_body(ctx, source, &made) == 0) {
      bench_body(ctx, made, o, importance, rows);
    } else {
      unmade_row(source.pose, rows);
    }
  }
}

void bench_fixtures(seat_context_t* ctx, const BenchGenerateOptions& o,
                    const seat_importance_params_t& importance, std::vector<BenchRow>& rows) {
  const BodySourceOptions source;  // fixture defaults: the OBJ's normals, mass from volume
  for (const std::string& path : fixtures_in(o.fixtures_dir, true)) {
    MadeBody made;
    if (make_fixture_body(ctx, source, path, 1, &made)) {
      bench_body(ctx, made, o, importance, rows);
    } else {
      unmade_row(read_fixture_stem(path), rows);
    }
  }
}

std::vector<std::string> clips_in(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error))
    if (entry.path().extension() == ".bvh") out.push_back(entry.path().string());
  if (error)
    std::fprintf(stderr, "seat: cannot list %s: %s\n", dir.c_str(), error.message().c_str());
  std::sort(out.begin(), out.end());
  return out;
}

// Every frame, the calibration T-poses included: they show how a standing
// body is turned away.
void bench_clips(seat_context_t* ctx, const BenchGenerateOptions& o,
                 const seat_importance_params_t& importance, std::vector<BenchRow>& rows) {
  for (const std::string& path : clips_in(o.bvh_dir)) {
    int frames = 0;
    try {
      frames = read_bvh(path).frame_count;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "seat: %s\n", e.what());
      unmade_row(path, rows);
      continue;
    }
    for (int frame = 0; frame < frames; ++frame) {
      BodySourceOptions source;
      source.bvh = path;
      source.frame = frame;
      source.vertices = o.vertices;
      MadeBody made;
      if (make_manikin_body(ctx, source, &made) == 0) {
        bench_body(ctx, made, o, importance, rows);
      } else {
        unmade_row(path + ":" + std::to_string(frame), rows);
      }
    }
  }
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
  std::printf("machine: %s, %u cores; build: %s\n", cpu_model().c_str(), cpu_cores(),
              build_type().c_str());
  std::printf(
      "structure: chair/stool, +arms = armrests, +merged:fst = crossed legs, one plane for the "
      "feet/shins/thighs; validity: SI self-intersection, NC non-convex, SE short edge\n");
  std::printf("%-28s %-40s %4s %-21s %9s %6s %6s %6s %6s %6s %6s %-16s %8s %8s %8s %8s\n", "body",
              "status", "rows", "structure", "TS", "suppfr", "wt%", "force%", "pen_mm", "mean",
              "peak", "validity", "imp_ms", "fit_ms", "metr_ms", "total_ms");
  std::printf("%-28s %-40s %4s %-21s %9s %6s %6s %6s %6s %6s %6s %-16s %8s %8s %8s %8s\n", "", "",
              "", "", "", "", "", "", "", "kPa", "kPa", "", "", "", "", "");
}

void print_row(const BenchRow& row) {
  if (!row.ok()) {
    std::printf("%-28s %-40s", row.name.c_str(), short_status(row.status).c_str());
    if (row.made) {
      std::printf(" %4s %-21s %9s %6s %6s %6s %6s %6s %6s %-16s %8.2f", "-", "-", "-", "-", "-",
                  "-", "-", "-", "-", "-", row.run.importance_ms);
    }
    std::printf("\n");
    return;
  }
  const SeatRun& r = row.run;
  const seat_metrics_t& m = r.metrics;
  std::printf(
      "%-28s %-40s %4u %-21s %9.4g %6.3f %6.1f %6.1f %6.1f %6.2f %6.2f %-16s %8.2f %8.2f %8.2f "
      "%8.2f\n",
      row.name.c_str(), "ok", m.rows, structure_code(m.structure).c_str(), m.total_support,
      m.support_fraction, 100 * m.supported_weight_share, 100 * m.supported_force_share,
      m.penetration_m * kMmPerM, m.contact_mean_pressure_pa / kPaPerKpa,
      m.contact_peak_pressure_pa / kPaPerKpa, validity_code(m.validity).c_str(), r.importance_ms,
      r.fit_ms, r.metrics_ms, r.importance_ms + r.generate_ms);
}

void print_summary(const std::vector<BenchRow>& rows) {
  std::vector<double> fit_ms, weight_share;
  for (const BenchRow& row : rows) {
    if (!row.ok()) continue;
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
            {"total_support", m.total_support},
            {"support_fraction", m.support_fraction},
            {"supported_weight_share", m.supported_weight_share},
            {"supported_force_share", m.supported_force_share},
            {"penetration_mm", m.penetration_m * kMmPerM},
            {"penetrating_vertices", m.penetrating_vertices},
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
      {"seat_version", seat_version_string()},
      {"machine",
       {{"cpu", cpu_model()}, {"cores", cpu_cores()}, {"build", build_type()}, {"threads", 1}}},
      {"repeat", o.repeat},
      {"model", o.seat.model_variant},
      {"seed", o.seat.seed},
      {"rows", out_rows}};
  std::printf("%s\n", out.dump(2).c_str());
}

int run_bench_generate(const BenchGenerateOptions& o) {
  seat_importance_params_t importance;
  seat_importance_params_init(&importance);
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 1;
  std::vector<BenchRow> rows;
  if (!o.no_poses) bench_poses(ctx, o, importance, rows);
  if (!o.fixtures_dir.empty()) bench_fixtures(ctx, o, importance, rows);
  if (!o.bvh_dir.empty()) bench_clips(ctx, o, importance, rows);
  seat_context_destroy(ctx);
  if (o.json) {
    print_json(o, rows);
  } else {
    print_header(o);
    for (const BenchRow& row : rows) print_row(row);
    print_summary(rows);
  }
  // Unsupported poses are results, not failures; a body or call that failed otherwise is.
  const bool failed = std::any_of(rows.begin(), rows.end(), [](const BenchRow& r) {
    return !r.made || (r.run.status != SEAT_OK && r.run.status != SEAT_ERR_UNSUPPORTED_POSE);
  });
  return failed ? 1 : 0;
}

}  // namespace

void add_bench_generate_command(CLI::App& app) {
  auto o = std::make_shared<BenchGenerateOptions>();
  CLI::App* c = app.add_subcommand(
      "bench-generate", "the template seat's metrics and speed over poses, fixtures and clips");
  c->add_option("--fixtures", o->fixtures_dir, "every fixture (NAME.obj) of this folder");
  c->add_option("--bvh-dir", o->bvh_dir, "every frame of every BVH clip of this folder");
  c->add_flag("--no-poses", o->no_poses, "leave out the pose library");
  c->add_option("--vertices", o->vertices, "manikin resolution (3000-50000)");
  c->add_option("--repeat", o->repeat, "runs per body (median reported)")
      ->check(CLI::Range(1, 1000));
  c->add_flag("--json", o->json, "print the rows as JSON");
  add_seat_options(c, o->seat);
  c->callback([o] { throw CLI::RuntimeError(run_bench_generate(*o)); });
}

}  // namespace seat_app
