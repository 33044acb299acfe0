// seat bench-cancel: how long seat_generate takes to return after
// seat_context_request_cancel, in each stage, on large bodies: the manikin
// subdivided (each level about four times the vertices) through seat.h. A
// first run records when each stage starts; then, for each stage and each of
// --samples points spread over it, a second thread asks to cancel at that
// point and the latency to the return is measured (docs/cancel_bench.md).
//   seat bench-cancel [--vertices N] [--levels L,...] [--pose NAME] [--samples N] [--json]
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "bench_info.h"
#include "body_source.h"
#include "commands.h"
#include "seat.h"
#include "subdivided_body.h"

namespace seat_app {
namespace {

using Clock = std::chrono::steady_clock;
// SEAT_STAGE_IMPORTANCE .. SEAT_STAGE_WEIGHTED_FIT (which runs before the metrics)
constexpr int kStages = 5;

struct BenchCancelOptions {
  int vertices = 13400;
  std::vector<int> levels = {0, 2, 3};
  std::string pose = "upright";
  int samples = 8;
  bool json = false;
};

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// What the progress callback sees: when each stage first reports, and when
// the stage a cancel waits for starts.
struct StageWatch {
  Clock::time_point call_start;
  std::array<double, kStages> first_ms{-1, -1, -1, -1, -1};
  int32_t awaited = -1;
  std::atomic<bool> reached{false};
  Clock::time_point reached_at;
};

int32_t watch_stages(void* user, int32_t stage, double) {
  auto* w = static_cast<StageWatch*>(user);
  if (stage < 0 || stage >= kStages) return 0;
  const Clock::time_point now = Clock::now();
  if (w->first_ms[stage] < 0) w->first_ms[stage] = ms(w->call_start, now);
  if (stage == w->awaited && !w->reached.load(std::memory_order_relaxed)) {
    w->reached_at = now;
    w->reached.store(true, std::memory_order_release);
  }
  return 0;
}

seat_status_t generate(seat_context_t* ctx, const seat_body_t* body, StageWatch& watch) {
  seat_generate_params_t gp;
  seat_generate_params_init(&gp);
  gp.flags = SEAT_GENERATE_ALLOW_INVALID;  // a refused seat would end the run early
  seat_context_set_progress(ctx, watch_stages, &watch);
  seat_result_t* result = nullptr;
  watch.call_start = Clock::now();
  const seat_status_t s = seat_generate(ctx, body, nullptr, &gp, &result);
  seat_result_destroy(result);
  seat_context_set_progress(ctx, nullptr, nullptr);
  return s;
}

// One cancelled call: `delay_ms` after `stage` starts, another thread asks
// to cancel. Returns the latency to the return, or -1 when the call ended
// (or never reached the stage) before the request.
double cancel_latency(seat_context_t* ctx, const seat_body_t* body, int32_t stage,
                      double delay_ms) {
  StageWatch watch;
  watch.awaited = stage;
  std::atomic<bool> done{false};
  Clock::time_point requested{};
  std::atomic<bool> sent{false};
  std::thread canceller([&] {
    while (!watch.reached.load(std::memory_order_acquire)) {
      if (done.load()) return;
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    std::this_thread::sleep_until(watch.reached_at +
                                  std::chrono::duration<double, std::milli>(delay_ms));
    if (done.load()) return;
    requested = Clock::now();
    sent.store(true);
    seat_context_request_cancel(ctx);
  });
  const seat_status_t s = generate(ctx, body, watch);
  const Clock::time_point returned = Clock::now();
  done.store(true);
  canceller.join();
  if (s != SEAT_ERR_CANCELLED || !sent.load()) return -1;
  return ms(requested, returned);
}

struct StageRow {
  uint64_t vertices = 0;
  int32_t stage = 0;
  double window_ms = 0;  // from the stage's first report to the next stage's
  std::vector<double> latencies;
  int missed = 0;  // requests that came after the call had ended
};

// Each stage's window in an uncancelled run: its first report to the first
// report of the stage that runs after it (or the return). Later in time, not
// in number: the weighted fitting (4) runs before the metrics (3).
std::array<double, kStages> stage_windows(seat_context_t* ctx, const seat_body_t* body,
                                          std::array<double, kStages>* starts) {
  StageWatch watch;
  generate(ctx, body, watch);
  const double total = ms(watch.call_start, Clock::now());
  std::array<double, kStages> windows{};
  for (int s = 0; s < kStages; ++s) {
    (*starts)[s] = watch.first_ms[s];
    if (watch.first_ms[s] < 0) continue;
    double end = total;
    for (int t = 0; t < kStages; ++t) {
      if (t != s && watch.first_ms[t] > watch.first_ms[s]) end = std::min(end, watch.first_ms[t]);
    }
    windows[s] = end - watch.first_ms[s];
  }
  return windows;
}

void measure_body(seat_context_t* ctx, const seat_body_t* body, uint64_t vertices, int samples,
                  std::vector<StageRow>& rows) {
  std::array<double, kStages> starts{};
  const std::array<double, kStages> windows = stage_windows(ctx, body, &starts);
  for (int32_t stage = 0; stage < kStages; ++stage) {
    if (starts[stage] < 0) continue;
    StageRow row;
    row.vertices = vertices;
    row.stage = stage;
    row.window_ms = windows[stage];
    for (int i = 0; i < samples; ++i) {
      const double delay = windows[stage] * (i + 0.5) / samples;
      const double latency = cancel_latency(ctx, body, stage, delay);
      if (latency < 0) {
        ++row.missed;
      } else {
        row.latencies.push_back(latency);
      }
    }
    rows.push_back(std::move(row));
  }
}

// The manikin at --vertices, subdivided `levels` times.
int make_body(seat_context_t* ctx, const BenchCancelOptions& o, int levels, BodyHandle* out) {
  BodySourceOptions source;
  source.pose = o.pose;
  source.vertices = o.vertices;
  MadeBody manikin;
  const int status = make_manikin_body(ctx, source, &manikin);
  if (status != 0) return status;
  if (levels == 0) {
    *out = std::move(manikin.body);
    return 0;
  }
  BodyArrays arrays = read_body(manikin.body.get());
  subdivide_body(arrays, levels);
  seat_body_t* body = nullptr;
  if (!check(create_body_from_arrays(ctx, arrays, &body), ctx, "the subdivided manikin")) return 1;
  out->reset(body);
  return 0;
}

void print_table(const BenchCancelOptions& o, const std::vector<StageRow>& rows) {
  std::printf(
      "seat %s cancel latency: manikin (%s, %d vertices) subdivided; seat_generate with its own "
      "importance map; %d requests spread over each stage, from another thread\n",
      seat_version_string(), o.pose.c_str(), o.vertices, o.samples);
  std::printf("%s\n", machine_line().c_str());
  std::printf("%9s %-10s %10s %9s %9s %9s %6s\n", "vertices", "stage", "stage_ms", "median_ms",
              "max_ms", "target_ms", "missed");
  for (const StageRow& r : rows) {
    const double target = r.vertices > 400000 ? 50 : 20;
    const double max =
        r.latencies.empty() ? 0 : *std::max_element(r.latencies.begin(), r.latencies.end());
    std::printf("%9llu %-10s %10.1f %9.2f %9.2f %9.0f %6d\n",
                static_cast<unsigned long long>(r.vertices), seat_stage_name(r.stage), r.window_ms,
                median(r.latencies), max, target, r.missed);
  }
}

void print_json(const std::vector<StageRow>& rows) {
  nlohmann::json out = {{"seat_version", seat_version_string()}, {"machine", machine_json()}};
  nlohmann::json list = nlohmann::json::array();
  for (const StageRow& r : rows) {
    list.push_back({{"vertices", r.vertices},
                    {"stage", seat_stage_name(r.stage)},
                    {"stage_ms", r.window_ms},
                    {"latencies_ms", r.latencies},
                    {"missed", r.missed}});
  }
  out["rows"] = list;
  std::printf("%s\n", out.dump(2).c_str());
}

int run_bench_cancel(const BenchCancelOptions& o) {
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 1;
  std::vector<StageRow> rows;
  int status = 0;
  for (int levels : o.levels) {
    BodyHandle body;
    status = make_body(ctx, o, levels, &body);
    if (status != 0) break;
    seat_body_stats_t stats;
    stats.struct_size = sizeof stats;
    seat_body_stats(body.get(), &stats);
    measure_body(ctx, body.get(), stats.vertex_count, o.samples, rows);
  }
  seat_context_destroy(ctx);
  if (status != 0) return status;
  if (o.json) {
    print_json(rows);
  } else {
    print_table(o, rows);
  }
  return 0;
}

}  // namespace

void add_bench_cancel_command(CLI::App& app) {
  auto o = std::make_shared<BenchCancelOptions>();
  CLI::App* c = app.add_subcommand(
      "bench-cancel", "latency of seat_context_request_cancel in each stage on large bodies");
  c->add_option("--vertices", o->vertices, "the manikin's vertices before subdivision")
      ->check(CLI::Range(3000, 50000));
  c->add_option("--levels", o->levels, "subdivision levels, one body each (each ~4x vertices)")
      ->check(CLI::Range(0, 3))
      ->delimiter(',');
  c->add_option("--pose", o->pose, "the manikin's pose (name or number)");
  c->add_option("--samples", o->samples, "cancel requests per stage")->check(CLI::Range(1, 100));
  c->add_flag("--json", o->json, "print the rows as JSON");
  c->callback([o] { throw CLI::RuntimeError(run_bench_cancel(*o)); });
}

}  // namespace seat_app
