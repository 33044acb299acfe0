// The mesh optimisation stage (docs/optimize.md, "Checked"): derivatives against central
// differences, the constraints after every solve on the library's seats,
// fD and fS at their extremes, determinism, validity, cancel and the
// settings' errors; then the per-pose figures (point 7) as a table.
// Internal: links the core's objects, not just seat.h.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <ceres/crs_matrix.h>
#include <ceres/problem.h>

#include "core/error.h"
#include "grid/grid_validity.h"
#include "grid/planar_faces.h"
#include "optimize/grid_problem.h"
#include "optimize/refine_grid.h"
#include "pose_seats.h"

// Last: cmocka defines a macro named fail(), which seat::fail and the
// standard streams also use. Its header has no C++ linkage guard.
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
extern "C" {
#include <cmocka.h>
}

using seat::OptimizeResult;
using seat::OptimizeSettings;
using seat::SeatGrid;

namespace {

const std::vector<seat_test::PoseSeat>* g_seats = nullptr;
double g_worst_lift = 0;

int build_seats(void**) {
  static const std::vector<seat_test::PoseSeat> seats = seat_test::library_seats();
  g_seats = &seats;
  return seats.empty() ? -1 : 0;
}

const seat_test::PoseSeat& upright() { return g_seats->front(); }

// A grid shaped like the pipeline's: a ground ring on a rectangle at z = 0,
// a border ring, and inside it supporting faces on random planes and
// connectors, every vertex jittered.
SeatGrid random_grid(std::mt19937_64& rng, uint32_t rows, uint32_t cols) {
  std::uniform_real_distribution<double> jitter(-0.02, 0.02), unit(-1.0, 1.0);
  SeatGrid g;
  g.rows = rows;
  g.cols = cols;
  g.floor_z = -0.05;
  const double step = 0.1;
  for (uint32_t r = 0; r <= rows; ++r) {
    for (uint32_t c = 0; c <= cols; ++c) {
      const bool loop = r == 0 || c == 0 || r == rows || c == cols;
      Eigen::Vector3d v(r * step, c * step, loop ? 0.0 : 0.3 + 0.05 * unit(rng));
      if (!loop) v += Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
      // The loop's sides keep their line; only their spacing is jittered.
      if (loop && r != 0 && r != rows) v.x() += jitter(rng);
      if (loop && c != 0 && c != cols) v.y() += jitter(rng);
      g.vertices.push_back(v);
    }
  }
  for (uint32_t r = 0; r < rows; ++r) {
    for (uint32_t c = 0; c < cols; ++c) {
      seat::GridFace f;
      const uint32_t ring = std::min({r, c, rows - 1 - r, cols - 1 - c});
      f.kind = ring == 0          ? SEAT_FACE_GROUND
               : ring == 1        ? SEAT_FACE_BORDER
               : (r + c) % 3 == 0 ? SEAT_FACE_CONNECTOR
                                  : SEAT_FACE_SUPPORT;
      if (f.kind == SEAT_FACE_SUPPORT) {
        seat::FittedPlane p;
        p.centre = g.vertex(r, c) + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
        p.normal = Eigen::Vector3d(0.3 * unit(rng), 0.3 * unit(rng), 1.0).normalized();
        f.plane = static_cast<int32_t>(g.planes.size());
        g.planes.push_back(p);
      }
      g.faces.push_back(f);
    }
  }
  return g;
}

// max |analytic - central difference| / max |central difference| over every
// variable of the problem, at its start.
double gradient_error(const SeatGrid& grid, const OptimizeSettings& s, seat::Derivatives d) {
  seat::GridProblem problem(grid, s, d);
  std::vector<double> gradient;
  problem.energy(&gradient);
  std::vector<double>& x = problem.parameters().values();
  const double h = 1e-6;
  double worst = 0, scale = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double keep = x[i];
    x[i] = keep + h;
    const double up = problem.energy();
    x[i] = keep - h;
    const double down = problem.energy();
    x[i] = keep;
    const double numeric = (up - down) / (2 * h);
    worst = std::max(worst, std::abs(gradient[i] - numeric));
    scale = std::max(scale, std::abs(numeric));
  }
  return worst / scale;
}

void test_gradient_matches_central_differences(void**) {
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 4; ++trial) {
    const SeatGrid g = random_grid(rng, 6 + trial % 2, 5 + trial);
    OptimizeSettings s;
    OptimizeSettings tight = s;  // many edges on the penalty's active side
    tight.min_edge_length = 0.08;
    OptimizeSettings flat = s;  // the planar solve's energy (docs/optimize.md, "Planarity")
    flat.planarity = seat::kPlanarSolveFactor;
    for (const OptimizeSettings* settings : {&s, &tight, &flat}) {
      for (seat::Derivatives d : {seat::Derivatives::kAnalytic, seat::Derivatives::kAutomatic}) {
        const double error = gradient_error(g, *settings, d);
        std::printf("gradient check: trial %d, %s, %s: relative error %.2e\n", trial,
                    settings == &s       ? "defaults"
                    : settings == &tight ? "edge penalties active"
                                         : "planarity on",
                    d == seat::Derivatives::kAnalytic ? "analytic" : "autodiff", error);
        assert_true(error < 1e-6);
      }
      // The two derivatives agree far closer than differences can show.
      seat::GridProblem a(g, *settings, seat::Derivatives::kAnalytic);
      seat::GridProblem b(g, *settings, seat::Derivatives::kAutomatic);
      std::vector<double> ga, gb;
      a.energy(&ga);
      b.energy(&gb);
      double worst = 0, scale = 0;
      for (size_t i = 0; i < ga.size(); ++i) {
        worst = std::max(worst, std::abs(ga[i] - gb[i]));
        scale = std::max(scale, std::abs(ga[i]));
      }
      assert_true(worst <= 1e-10 * scale);
    }
  }
}

// Residuals and Jacobian as the solver evaluates them, both derivatives,
// timed; printed for docs/optimize.md, not asserted.
void test_derivative_timing(void**) {
  const SeatGrid& grid = upright().seat.grid;
  for (seat::Derivatives d : {seat::Derivatives::kAnalytic, seat::Derivatives::kAutomatic}) {
    seat::GridProblem problem(grid, OptimizeSettings{}, d);
    ceres::CRSMatrix jacobian;
    double cost = 0;
    const int repeats = 200;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < repeats; ++i) {
      problem.problem().Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr,
                                 &jacobian);
    }
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count() /
        repeats;
    std::printf("%s: residuals + Jacobian (%d x %d, %zu non-zeros) in %.1f us\n",
                d == seat::Derivatives::kAnalytic ? "analytic" : "autodiff", jacobian.num_rows,
                jacobian.num_cols, jacobian.values.size(), us);
    assert_true(cost > 0);
  }
}

void test_energy_matches_its_report(void**) {
  // The problem's energy without penalties is eq. 5.1 as energy_terms() adds it.
  std::mt19937_64 rng(7);
  const SeatGrid g = random_grid(rng, 7, 6);
  OptimizeSettings s;
  s.min_edge_length = 0;
  s.planarity = seat::kPlanarSolveFactor;
  seat::GridProblem problem(g, s, seat::Derivatives::kAnalytic);
  const double expected = seat::energy_terms(g, g, s).energy(s.f_s, s.f_d);
  assert_true(std::abs(problem.energy() - expected) <= 1e-9 * expected);
}

void check_constraints(const OptimizeResult& r, const OptimizeSettings& s) {
  assert_true(r.has_base);
  assert_int_equal(r.violations.order_violations, 0);
  assert_true(r.violations.rectangle_deviation <= 1e-12);
  assert_int_equal(r.violations.short_edges, 0);
  assert_true(r.violations.min_edge_shortfall == 0.0);
  // The base's top was a penalty; its leftover is lifted onto the base and
  // reported (docs/optimize.md).
  assert_true(r.violations.base_height_violation <= 1e-12);
  assert_true(r.violations.base_lift <= 1e-3);
  g_worst_lift = std::max(g_worst_lift, r.violations.base_lift);
  // No validity flag the input did not have.
  assert_int_equal(r.validity_after & ~r.validity_before, 0);
  assert_int_equal(seat::check_grid_validity(r.grid, s.min_edge_length).validity, r.validity_after);
}

void test_constraints_hold_and_valid_stays_valid(void**) {
  const std::vector<OptimizeSettings> variants = [] {
    std::vector<OptimizeSettings> v(4);
    v[1].f_d = 2.0;  // the thesis's alternative, 7.2.1
    v[2].f_s = 20.0;
    v[3].max_iterations = 100;
    v.push_back(OptimizeSettings{});
    v[4].planarity = seat::kPlanarSolveFactor;  // the planar solve's energy
    return v;
  }();
  for (const auto& p : *g_seats) {
    for (const OptimizeSettings& s : variants) {
      const OptimizeResult r = seat::refine_grid(p.seat.grid, s);
      assert_false(r.cancelled);
      assert_int_equal(r.validity_before, 0);
      check_constraints(r, s);
      assert_int_equal(r.validity_after, 0);
    }
  }
  std::printf("largest lift onto the base after a solve: %.2g m\n", g_worst_lift);
}

// The planarity term flattens the supporting faces: on every library seat
// the planar solve leaves its least planar supporting face flatter than the
// thesis's energy does (docs/optimize.md, "Planarity").
void test_planarity_term_flattens_support_faces(void**) {
  OptimizeSettings flat;
  flat.planarity = seat::kPlanarSolveFactor;
  for (const auto& p : *g_seats) {
    const OptimizeResult plain = seat::refine_grid(p.seat.grid, OptimizeSettings{});
    const OptimizeResult flattened = seat::refine_grid(p.seat.grid, flat);
    const double before = seat::check_grid_validity(plain.grid, 0.01).max_support_planarity;
    const double after = seat::check_grid_validity(flattened.grid, 0.01).max_support_planarity;
    std::printf("%-28s supporting faces' planarity %.4f plain, %.4f with the term\n",
                p.name.c_str(), before, after);
    assert_true(after <= before);
  }
}

// The largest part of any vertex's move off its allowed line (zero: held).
double largest_move_off_line(const SeatGrid& from, const SeatGrid& to,
                             const std::vector<Eigen::Vector3d>& lines) {
  double worst = 0;
  for (size_t v = 0; v < from.vertices.size(); ++v) {
    const Eigen::Vector3d d = to.vertices[v] - from.vertices[v];
    worst = std::max(worst, (d - lines[v].dot(d) * lines[v]).norm());
  }
  return worst;
}

// Along the supporting normals (docs/template.md, "Planar supporting
// faces"), the projection moves each corner only along the mean fitted
// normal of the supporting faces at it, and nothing else; the free
// projection of the same library seats moves corners off those lines, so
// the directions are what holds them. It never leaves the worst face less
// planar (on ankle_on_knee and sideways its pin rounds keep it as it was).
void test_projection_along_normals_keeps_to_them(void**) {
  double free_off = 0;
  for (const auto& p : *g_seats) {
    const SeatGrid& start = p.seat.grid;
    const std::vector<uint8_t> ring = seat::outer_ring(start);
    const std::vector<Eigen::Vector3d> normals = seat::support_normals(start);
    seat::PlanarizeOptions along;
    along.directions = &normals;
    along.shorten_steps = true;
    SeatGrid directed = start, plain = start;
    const seat::PlanarizeReport a = seat::planarize_support_faces(directed, &ring, nullptr, along);
    const seat::PlanarizeReport f = seat::planarize_support_faces(plain, &ring);
    std::printf("%-28s planarity %.4f -> %.4f along the normals, %.4f free\n", p.name.c_str(),
                a.before, a.after, f.after);
    if (!(largest_move_off_line(start, directed, normals) <= 1e-12))
      fail_msg("%s: a vertex left its normal by %g m", p.name.c_str(),
               largest_move_off_line(start, directed, normals));
    assert_true(a.after <= a.before);
    free_off = std::max(free_off, largest_move_off_line(start, plain, normals));
  }
  assert_true(free_off > 1e-4);
}

void test_huge_data_factor_keeps_vertices(void**) {
  OptimizeSettings s;
  s.f_d = 1e9;
  for (const auto& p : *g_seats) {
    const OptimizeResult r = seat::refine_grid(p.seat.grid, s);
    double moved = 0;
    for (size_t v = 0; v < r.grid.vertices.size(); ++v) {
      moved = std::max(moved, (r.grid.vertices[v] - p.seat.grid.vertices[v]).norm());
    }
    assert_true(moved < 1e-4);
  }
}

// Among solves the validity guard left alone: a result it pulled back
// towards the input (kept_share < 1) is the price of staying valid, not the
// energy's minimum, and is skipped.
void test_raising_smoothing_lowers_visual_error(void**) {
  int compared = 0;
  for (size_t k = 0; k < std::min<size_t>(3, g_seats->size()); ++k) {
    const SeatGrid& grid = (*g_seats)[k].seat.grid;
    double previous = std::numeric_limits<double>::infinity();
    for (double f_s : {0.25, 0.5, 1.0, 2.0, 4.0, 16.0}) {
      OptimizeSettings s;
      s.f_s = f_s;
      s.max_iterations = 200;  // converged, so that only fS decides
      const OptimizeResult r = seat::refine_grid(grid, s);
      std::printf("%s: fS %5.2f VE %8.3f (%u iterations, kept %.3f)\n", (*g_seats)[k].name.c_str(),
                  f_s, r.visual_error_after, r.iterations, r.kept_share);
      if (r.kept_share < 1.0) continue;
      assert_true(r.visual_error_after <= previous * (1 + 1e-6));
      previous = r.visual_error_after;
      ++compared;
    }
  }
  assert_true(compared >= 12);
}

void test_same_input_same_bytes(void**) {
  const SeatGrid& grid = upright().seat.grid;
  const OptimizeResult a = seat::refine_grid(grid, OptimizeSettings{});
  const OptimizeResult b = seat::refine_grid(grid, OptimizeSettings{});
  assert_int_equal(a.grid.vertices.size(), b.grid.vertices.size());
  assert_memory_equal(a.grid.vertices.data(), b.grid.vertices.data(),
                      a.grid.vertices.size() * sizeof(Eigen::Vector3d));
  assert_int_equal(a.iterations, b.iterations);
}

bool same_vertices(const SeatGrid& a, const SeatGrid& b) {
  return a.vertices.size() == b.vertices.size() &&
         std::memcmp(a.vertices.data(), b.vertices.data(),
                     a.vertices.size() * sizeof(Eigen::Vector3d)) == 0;
}

void test_cancel_returns_the_input(void**) {
  const SeatGrid& grid = upright().seat.grid;
  for (int cancel_at : {0, 1, 4}) {
    int calls = 0;
    std::chrono::steady_clock::time_point asked;
    OptimizeSettings s;
    s.progress = [&](double fraction) {
      assert_true(fraction >= 0.0 && fraction <= 1.0);
      if (calls++ < cancel_at) return true;
      asked = std::chrono::steady_clock::now();
      return false;
    };
    const OptimizeResult r = seat::refine_grid(grid, s);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - asked).count();
    assert_true(r.cancelled);
    assert_true(r.outcome == seat::OptimizeOutcome::kCancelled);
    assert_true(same_vertices(r.grid, grid));
    // Natively within 50 ms; under SEAT_TEST_QUICK (memcheck, the
    // sanitizers: .ci/run) the path runs for its memory checks and the
    // latency, 30-50 times longer there, is printed (docs/cancel.md).
    if (std::getenv("SEAT_TEST_QUICK") == nullptr) {
      assert_true(ms < 50.0);
    } else {
      print_message("# cancel after %d calls: %.1f ms\n", cancel_at, ms);
    }
  }
  // A progress callback that never cancels sees the fraction rise.
  std::vector<double> seen;
  OptimizeSettings s;
  s.progress = [&](double f) {
    seen.push_back(f);
    return true;
  };
  assert_false(seat::refine_grid(grid, s).cancelled);
  assert_true(seen.size() >= 2);
  assert_true(std::is_sorted(seen.begin(), seen.end()));
}

void expect_error(const SeatGrid& grid, const OptimizeSettings& s, const char* message) {
  try {
    seat::refine_grid(grid, s);
  } catch (const seat::Error& e) {
    assert_int_equal(e.status(), SEAT_ERR_INVALID_ARGUMENT);
    assert_string_equal(e.what(), message);
    return;
  }
  fail_msg("no error; expected \"%s\"", message);
}

void test_settings_errors(void**) {
  const SeatGrid& grid = upright().seat.grid;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    double OptimizeSettings::*field;
    double value;
    const char* message;
  };
  const Case cases[] = {
      {&OptimizeSettings::f_s, -1.0, "optimize.f_s is negative"},
      {&OptimizeSettings::f_s, nan, "optimize.f_s is not finite"},
      {&OptimizeSettings::f_d, inf, "optimize.f_d is not finite"},
      {&OptimizeSettings::f_d, -0.5, "optimize.f_d is negative"},
      {&OptimizeSettings::laplacian, -1.0, "optimize.laplacian is negative"},
      {&OptimizeSettings::regular_angle, nan, "optimize.regular_angle is not finite"},
      {&OptimizeSettings::max_angle, -1.0, "optimize.max_angle is negative"},
      {&OptimizeSettings::vertex_distance, -inf, "optimize.vertex_distance is not finite"},
      {&OptimizeSettings::plane_distance, -2.0, "optimize.plane_distance is negative"},
      {&OptimizeSettings::min_edge_length, -0.01, "optimize.min_edge_length is negative"},
      {&OptimizeSettings::min_base_height, nan, "optimize.min_base_height is not finite"},
  };
  for (const Case& c : cases) {
    OptimizeSettings s;
    s.*c.field = c.value;
    expect_error(grid, s, c.message);
  }
  OptimizeSettings s;
  s.max_iterations = 0;
  expect_error(grid, s, "optimize.max_iterations is 0; it must be at least 1");
  // Every factor and limit 0 is not an error: nothing moves.
  OptimizeSettings nothing;
  nothing.f_s = nothing.f_d = nothing.min_edge_length = 0;
  nothing.min_base_height = -1;  // the base at its minimum would still be held
  const OptimizeResult same = seat::refine_grid(grid, nothing);
  assert_false(same.cancelled);
  // The floor loop comes back through exp(log(width)) * share: rounding.
  for (size_t v = 0; v < grid.vertices.size(); ++v)
    assert_true((same.grid.vertices[v] - grid.vertices[v]).norm() <= 1e-12);
  SeatGrid broken = grid;
  broken.vertices[5].y() = nan;
  expect_error(broken, OptimizeSettings{}, "grid vertex 5 is not finite");
  broken = grid;
  broken.vertices.pop_back();
  expect_error(broken, OptimizeSettings{},
               seat::format("grid has %zu vertices and %zu faces; %u x %u needs %zu and %zu",
                            grid.vertices.size() - 1, grid.faces.size(), grid.rows, grid.cols,
                            grid.vertices.size(), grid.faces.size())
                   .c_str());
  broken = grid;
  broken.faces[3].plane = 999;
  expect_error(broken, OptimizeSettings{},
               seat::format("grid face 3 names plane 999 of %zu", grid.planes.size()).c_str());
  broken = grid;
  broken.vertices[0].z() += 0.01;  // a corner off the base's height
  expect_error(broken, OptimizeSettings{}, "the grid's ground ring is not at one height");
}

// The median of three timed solves.
double solve_ms(const SeatGrid& grid, const OptimizeSettings& s, OptimizeResult& out) {
  std::vector<double> ms;
  for (int rep = 0; rep < 3; ++rep) {
    const auto start = std::chrono::steady_clock::now();
    out = seat::refine_grid(grid, s);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[1];
}

// docs/optimize.md, "Checked": VE falls by at least 5 % on average, the supported
// share of the body weight by at most 1 point, nothing new cuts into the body
// or turns the grid invalid. The times are printed, not asserted: the
// machine may be shared.
void test_pose_library_figures(void**) {
  std::printf("\n%-22s %5s %4s %8s %8s %7s %6s %6s %4s %4s %7s %7s %8s %8s\n", "pose", "grid", "it",
              "VE0", "VE1", "dVE%", "wt0%", "wt1%", "pen0", "pen1", "fit_mm", "all_mm", "ms",
              "ms_ad");
  double ratio_sum = 0, ms_sum = 0, ms_ad_sum = 0, ms_max = 0, worst_drop = 0;
  for (const auto& p : *g_seats) {
    OptimizeSettings s;
    OptimizeResult r, r_ad;
    const double ms = solve_ms(p.seat.grid, s, r);
    s.automatic_derivatives = true;
    const double ms_ad = solve_ms(p.seat.grid, s, r_ad);
    const seat::SeatMetrics& m0 = p.seat.metrics;
    const seat::SeatMetrics m1 =
        seat::evaluate_seat(p.body, p.map, r.grid, p.metrics, seat::Progress());
    const double drop = 100 * (m0.supported_weight_share - m1.supported_weight_share);
    ratio_sum += r.visual_error_after / r.visual_error_before;
    worst_drop = std::max(worst_drop, drop);
    ms_sum += ms;
    ms_ad_sum += ms_ad;
    ms_max = std::max(ms_max, ms);
    // How far the fitted faces' vertices and all vertices moved (mm).
    double fitted_moved = 0, all_moved = 0;
    for (uint32_t row = 0; row <= r.grid.rows; ++row) {
      for (uint32_t col = 0; col <= r.grid.cols; ++col) {
        const uint32_t v = r.grid.vertex_index(row, col);
        const double d = (r.grid.vertices[v] - p.seat.grid.vertices[v]).norm();
        all_moved = std::max(all_moved, d);
        const bool ring = std::min({row, col, r.grid.rows - row, r.grid.cols - col}) < 2;
        if (!ring) fitted_moved = std::max(fitted_moved, d);
      }
    }
    std::printf(
        "%-22s %2ux%-2u %4u %8.2f %8.2f %7.1f %6.1f %6.1f %4llu %4llu %7.1f %7.1f %8.2f %8.2f\n",
        p.name.c_str(), r.grid.rows, r.grid.cols, r.iterations, r.visual_error_before,
        r.visual_error_after, 100 * (r.visual_error_after / r.visual_error_before - 1),
        100 * m0.supported_weight_share, 100 * m1.supported_weight_share,
        static_cast<unsigned long long>(m0.penetrating_vertices),
        static_cast<unsigned long long>(m1.penetrating_vertices), 1000 * fitted_moved,
        1000 * all_moved, ms, ms_ad);
    assert_true(drop <= 1.0);
    assert_true(m1.penetrating_vertices <= m0.penetrating_vertices);
    assert_int_equal(m1.validity & ~m0.validity, 0);
    // Both derivatives lead the solver to the same grid.
    double apart = 0;
    for (size_t v = 0; v < r.grid.vertices.size(); ++v)
      apart = std::max(apart, (r.grid.vertices[v] - r_ad.grid.vertices[v]).norm());
    assert_true(apart < 1e-6);
  }
  const double n = static_cast<double>(g_seats->size());
  std::printf(
      "%zu poses: mean VE change %.1f%%, worst weight-share drop %.2f points, solve ms "
      "mean %.2f, max %.2f (autodiff mean %.2f)\n",
      g_seats->size(), 100 * (ratio_sum / n - 1), worst_drop, ms_sum / n, ms_max, ms_ad_sum / n);
  assert_true(ratio_sum / n <= 0.95);
}

}  // namespace

int main() {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_gradient_matches_central_differences),
      cmocka_unit_test(test_energy_matches_its_report),
      cmocka_unit_test(test_derivative_timing),
      cmocka_unit_test(test_settings_errors),
      cmocka_unit_test(test_constraints_hold_and_valid_stays_valid),
      cmocka_unit_test(test_planarity_term_flattens_support_faces),
      cmocka_unit_test(test_projection_along_normals_keeps_to_them),
      cmocka_unit_test(test_huge_data_factor_keeps_vertices),
      cmocka_unit_test(test_raising_smoothing_lowers_visual_error),
      cmocka_unit_test(test_same_input_same_bytes),
      cmocka_unit_test(test_cancel_returns_the_input),
      cmocka_unit_test(test_pose_library_figures),
  };
  return cmocka_run_group_tests(tests, build_seats, nullptr);
}
