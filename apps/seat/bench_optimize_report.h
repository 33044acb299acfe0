// What `seat bench` measures per body and how it sums it up: the fitted seat
// (the optimisation off) and one optimized seat per data factor f_D, the
// columns of the thesis's Tables 7.1/7.2 derived from them, and a summary per
// table. cmd_bench_optimize.cpp runs the bodies and prints text or JSON.
#pragma once

#include <string>
#include <vector>

#include "seat_run.h"

namespace seat_app {

// The thesis's times (Tables 7.1/7.2, MATLAB on an i7-4770K, 70 rows): the
// fit 6.2-11.3 s (mean 9.35 s), the optimisation 11.2-13.7 s (mean 12.14 s).
constexpr double kThesisFitMeanS = 9.35, kThesisOptimizeMeanS = 12.14;

struct BodyBench {
  std::string name, shape;         // shape: the manikin's label, "fixture" for a fixture
  bool made = false;               // the body itself was made
  SeatRun fitted;                  // SEAT_GENERATE_NO_OPTIMIZE
  std::vector<SeatRun> optimized;  // one per f_D; empty when the fit failed
  bool seated() const { return made && fitted.status == SEAT_OK; }
};

// One row: a body under the k-th f_D.
struct RowFigures {
  bool ok = false;          // seated, and the optimized call succeeded
  std::string result;       // optimize_status_name, or why there is no seat
  double ts0 = 0, ts1 = 0;  // TS before / after as a share of the total importance
  double ve0 = 0, ve1 = 0, dve_pct = 0;
  double wt0 = 0, wt1 = 0;      // supported share of body weight, %
  double fit_ms = 0;            // wall: importance + seat_generate without the optimisation
  double optimize_ms = 0;       // the library's optimize_seconds
  double total_ms = 0;          // wall: importance + seat_generate with it
  bool new_flags = false;       // more cutting vertices or a validity bit the fit had not
  bool before_differs = false;  // *_before differ from the --no-optimize run's figures
};

RowFigures row_figures(const BodyBench& body, size_t k);

struct TableSummary {
  size_t bodies = 0, seated = 0, applied = 0, new_flags = 0, before_differs = 0;
  std::string statuses;  // "applied 78, rejected_share 2"
  double mean_dve = 0, mean_dve_applied = 0, min_dve = 0;
  double worst_drop = 0;  // the largest fall of the weight share, points (< 0: all rose)
  std::string worst_name;
  double mean_fit_ms = 0, mean_optimize_ms = 0, max_optimize_ms = 0;
};

// Over the bodies whose shape is `shape` ("" for all).
TableSummary summarise(const std::vector<BodyBench>& bodies, size_t k, const std::string& shape);

// The shape labels in the order they first appear.
std::vector<std::string> shapes_of(const std::vector<BodyBench>& bodies);

// The text tables, one per f_D, with a summary each (and one a shape).
void print_tables(const std::vector<BodyBench>& bodies, double fs, const std::vector<double>& fds);

}  // namespace seat_app
