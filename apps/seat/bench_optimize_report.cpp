#include "bench_optimize_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace seat_app {
namespace {

constexpr double kMmPerM = 1000, kMsPerS = 1000;
constexpr size_t kResultWidth = 34;

bool optimization_ran(uint32_t status) {
  return status != SEAT_OPTIMIZE_OFF && status != SEAT_OPTIMIZE_SKIPPED_BROKEN;
}

bool differs(double a, double b) { return std::fabs(a - b) > 1e-9 * std::max(1.0, std::fabs(b)); }

// The figures of an optimized call that succeeded.
void seated_figures(const BodyBench& b, const SeatRun& run, RowFigures& f) {
  const seat_metrics_t& m = run.metrics;
  const seat_metrics_t& fitted = b.fitted.metrics;
  const double total = m.total_importance > 0 ? m.total_importance : 1;
  const bool ran = optimization_ran(m.optimize_status);
  f.ok = true;
  f.result = optimize_status_name(m.optimize_status);
  f.ts1 = m.total_support / total;
  f.ts0 = ran ? m.total_support_before / total : f.ts1;
  f.ve0 = m.visual_error_before;
  f.ve1 = m.visual_error_after;
  f.dve_pct = f.ve0 > 0 ? 100 * (f.ve1 - f.ve0) / f.ve0 : 0;
  f.wt1 = 100 * m.supported_weight_share;
  f.wt0 = ran ? 100 * m.supported_weight_share_before : f.wt1;
  f.fit_ms = b.fitted.importance_ms + b.fitted.generate_ms;
  f.optimize_ms = run.optimize_ms;
  f.total_ms = run.importance_ms + run.generate_ms;
  f.new_flags =
      m.penetrating_vertices > fitted.penetrating_vertices || (m.validity & ~fitted.validity) != 0;
  f.before_differs =
      ran && (differs(m.total_support_before, fitted.total_support) ||
              differs(m.supported_weight_share_before, fitted.supported_weight_share));
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0 : sum / static_cast<double>(v.size());
}

void count_status(std::vector<std::pair<std::string, int>>& counts, const std::string& name) {
  for (auto& c : counts) {
    if (c.first == name) {
      ++c.second;
      return;
    }
  }
  counts.emplace_back(name, 1);
}

// Sorted by name: "applied" first, then the rejections.
std::string joined_counts(std::vector<std::pair<std::string, int>> counts) {
  std::sort(counts.begin(), counts.end());
  std::string out;
  for (const auto& c : counts)
    out += (out.empty() ? "" : ", ") + c.first + " " + std::to_string(c.second);
  return out;
}

std::string cut(const std::string& text, size_t width) {
  return text.size() <= width ? text : text.substr(0, width - 3) + "...";
}

void print_table_head(double fs, double fd, size_t k) {
  std::printf("\n== table %zu: f_S = %g, f_D = %g%s ==\n", k + 1, fs, fd,
              fd == 5   ? " (the thesis's default)"
              : fd == 2 ? " (the thesis's alternative)"
                        : "");
  std::printf("%-28s %-9s %-34s %6s %8s %8s | %4s %4s %6s %8s %6s %7s %3s %8s | %5s %5s %6s %s\n",
              "body", "shape", "result", "TS0", "VE0", "fit_ms", "fS", "fD", "TS1", "VE1", "dVE%",
              "opt_ms", "it", "total_ms", "wt0%", "wt1%", "pen_mm", "validity");
}

void print_row(const BodyBench& b, size_t k, double fs, double fd) {
  const RowFigures f = row_figures(b, k);
  if (!f.ok) {
    std::printf("%-28s %-9s %s\n", b.name.c_str(), b.shape.c_str(), f.result.c_str());
    return;
  }
  std::printf("%-28s %-9s %-34s", b.name.c_str(), b.shape.c_str(),
              cut(f.result, kResultWidth).c_str());
  const seat_metrics_t& m = b.optimized[k].metrics;
  std::printf(
      " %6.3f %8.2f %8.1f | %4g %4g %6.3f %8.2f %6.1f %7.2f %3u %8.1f | %5.1f %5.1f %6.1f %s%s\n",
      f.ts0, f.ve0, f.fit_ms, fs, fd, f.ts1, f.ve1, f.dve_pct, f.optimize_ms, m.optimize_iterations,
      f.total_ms, f.wt0, f.wt1, m.penetration_m * kMmPerM, validity_code(m.validity).c_str(),
      f.new_flags ? " NEW" : "");
}

void print_summary(const std::string& label, const TableSummary& s) {
  if (s.seated == 0) {
    std::printf("%s: %zu bodies, none seated\n", label.c_str(), s.bodies);
    return;
  }
  std::printf(
      "%s: %zu bodies, %zu seated (%s); dVE %% mean %.1f over the seated, %.1f over the "
      "applied, lowest %.1f; worst share drop %+.2f pts (%s); new penetration/validity flags %zu; "
      "optimisation ms mean %.2f, max %.2f (x%.0f faster than the thesis's 12.1 s); fit ms mean "
      "%.1f (x%.0f faster than its 9.3 s)%s\n",
      label.c_str(), s.bodies, s.seated, s.statuses.c_str(), s.mean_dve, s.mean_dve_applied,
      s.min_dve, s.worst_drop, s.worst_name.c_str(), s.new_flags, s.mean_optimize_ms,
      s.max_optimize_ms, kThesisOptimizeMeanS * kMsPerS / std::max(s.mean_optimize_ms, 1e-9),
      s.mean_fit_ms, kThesisFitMeanS * kMsPerS / std::max(s.mean_fit_ms, 1e-9),
      s.before_differs ? "; BEFORE FIGURES DIFFER FROM THE --no-optimize RUN" : "");
}

}  // namespace

RowFigures row_figures(const BodyBench& b, size_t k) {
  RowFigures f;
  if (!b.made) {
    f.result = "error: the body was not made";
  } else if (b.fitted.status != SEAT_OK) {
    f.result = run_status_words(b.fitted);
  } else if (b.optimized[k].status != SEAT_OK) {
    f.result = run_status_words(b.optimized[k]);
  } else {
    seated_figures(b, b.optimized[k], f);
  }
  return f;
}

TableSummary summarise(const std::vector<BodyBench>& bodies, size_t k, const std::string& shape) {
  TableSummary s;
  std::vector<std::pair<std::string, int>> counts;
  std::vector<double> dve, dve_applied, fit_ms, optimize_ms;
  for (const BodyBench& b : bodies) {
    if (!shape.empty() && b.shape != shape) continue;
    ++s.bodies;
    const RowFigures f = row_figures(b, k);
    if (!f.ok) continue;
    ++s.seated;
    count_status(counts, f.result);
    dve.push_back(f.dve_pct);
    fit_ms.push_back(f.fit_ms);
    if (f.result == optimize_status_name(SEAT_OPTIMIZE_APPLIED)) dve_applied.push_back(f.dve_pct);
    if (optimization_ran(b.optimized[k].metrics.optimize_status))
      optimize_ms.push_back(f.optimize_ms);
    if (s.worst_name.empty() || f.wt0 - f.wt1 > s.worst_drop) {
      s.worst_drop = f.wt0 - f.wt1;
      s.worst_name = b.name + " " + b.shape;
    }
    s.new_flags += f.new_flags ? 1 : 0;
    s.before_differs += f.before_differs ? 1 : 0;
  }
  s.applied = dve_applied.size();
  s.statuses = joined_counts(counts);
  s.mean_dve = mean(dve);
  s.mean_dve_applied = mean(dve_applied);
  s.min_dve = dve.empty() ? 0 : *std::min_element(dve.begin(), dve.end());
  s.mean_fit_ms = mean(fit_ms);
  s.mean_optimize_ms = mean(optimize_ms);
  s.max_optimize_ms =
      optimize_ms.empty() ? 0 : *std::max_element(optimize_ms.begin(), optimize_ms.end());
  return s;
}

std::vector<std::string> shapes_of(const std::vector<BodyBench>& bodies) {
  std::vector<std::string> out;
  for (const BodyBench& b : bodies)
    if (std::find(out.begin(), out.end(), b.shape) == out.end()) out.push_back(b.shape);
  return out;
}

void print_tables(const std::vector<BodyBench>& bodies, double fs, const std::vector<double>& fds) {
  const std::vector<std::string> shapes = shapes_of(bodies);
  for (size_t k = 0; k < fds.size(); ++k) {
    print_table_head(fs, fds[k], k);
    for (const BodyBench& b : bodies) print_row(b, k, fs, fds[k]);
    char label[64];
    std::snprintf(label, sizeof label, "summary f_D %g", fds[k]);
    print_summary(label, summarise(bodies, k, ""));
    if (shapes.size() < 2) continue;
    for (const std::string& shape : shapes)
      print_summary("  " + shape, summarise(bodies, k, shape));
  }
}

}  // namespace seat_app
