// seat bench-manikin: generation time and peak memory of the manikin per
// resolution (docs/manikin.md, "Cost"; goal: 30 ms and 30 MB at 12k vertices on
// one core). Each resolution runs in a child process, so its peak resident
// memory is its own: the table reports the child's peak growth over its
// resident size before the first body.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "option_checks.h"
#include "seat.h"

namespace seat_app {
namespace {

struct BenchOptions {
  std::vector<int> resolutions = {3000, 6000, 12000, 24000, 50000};
  int repeat = 7;
  int pose = SEAT_POSE_UPRIGHT;
};

struct Measurement {
  double median_ms, min_ms;
  uint64_t vertices;
  double peak_growth_mb, peak_mb;
};

// VmHWM (peak resident set) of this process, in MB.
double peak_resident_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0;
}

Measurement measure(int vertices, int repeat, int pose) {
  Measurement m{};
  const double before = peak_resident_mb();
  std::vector<double> times;
  for (int r = 0; r < repeat; ++r) {
    seat_manikin_params_t p;
    seat_manikin_params_init(&p);
    p.target_vertices = vertices;
    p.pose = pose;
    seat_body_t* body = nullptr;
    const auto t0 = std::chrono::steady_clock::now();
    const seat_status_t status = seat_manikin_create(nullptr, &p, &body);
    times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (status != SEAT_OK) return m;
    seat_body_stats_t s;
    s.struct_size = sizeof s;
    seat_body_stats(body, &s);
    m.vertices = s.vertex_count;
    seat_body_destroy(body);
  }
  std::sort(times.begin(), times.end());
  m.median_ms = times[times.size() / 2];
  m.min_ms = times.front();
  m.peak_mb = peak_resident_mb();
  m.peak_growth_mb = m.peak_mb - before;
  return m;
}

// Runs one resolution in a child and reads its measurement through a pipe.
bool measure_in_child(int vertices, const BenchOptions& o, Measurement& m) {
  int fds[2];
  if (pipe(fds) != 0) return false;
  const pid_t child = fork();
  if (child < 0) return false;
  if (child == 0) {
    close(fds[0]);
    const Measurement result = measure(vertices, o.repeat, o.pose);
    const ssize_t written = write(fds[1], &result, sizeof result);
    _exit(written == sizeof result ? 0 : 1);
  }
  close(fds[1]);
  const ssize_t got = read(fds[0], &m, sizeof m);
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  return got == sizeof m && WIFEXITED(status) && WEXITSTATUS(status) == 0 && m.vertices > 0;
}

int run_bench(const BenchOptions& o) {
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  std::printf("seat %s manikin benchmark: pose %s, median of %d runs, one thread, host %s\n",
              seat_version_string(), seat_pose_name(o.pose), o.repeat, host);
  std::printf("%8s %9s %10s %10s %15s %12s\n", "target", "vertices", "median_ms", "min_ms",
              "peak_growth_MB", "peak_RSS_MB");
  int failures = 0;
  for (int vertices : o.resolutions) {
    Measurement m;
    if (!measure_in_child(vertices, o, m)) {
      std::printf("%8d failed\n", vertices);
      ++failures;
      continue;
    }
    std::printf("%8d %9llu %10.2f %10.2f %15.1f %12.1f\n", vertices, (unsigned long long)m.vertices,
                m.median_ms, m.min_ms, m.peak_growth_mb, m.peak_mb);
  }
  return failures ? 1 : 0;
}

}  // namespace

void add_bench_manikin_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* c =
      app.add_subcommand("bench-manikin", "time and memory of manikin generation per resolution");
  c->add_option("--resolutions", o->resolutions, "target vertex counts")
      ->check(whole_number(1, INT32_MAX));
  c->add_option("--repeat", o->repeat, "runs per resolution (median reported)")
      ->check(CLI::Range(1, 100));
  c->add_option("--pose", o->pose, "pose number")->check(whole_number(0, SEAT_POSE_COUNT - 1));
  c->callback([o] { throw CLI::RuntimeError(run_bench(*o)); });
}

}  // namespace seat_app
