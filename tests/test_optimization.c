/* The mesh optimisation inside seat_generate (thesis chapter 5; docs/optimize.md): the
   constraints of 5.5 on every returned grid, a valid seat stays valid and
   keeps its support, the factors do what 5.4.1 says, determinism, progress,
   cancel (callback and another thread) and every params error. Through
   seat.h only. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "support/expect.h"

typedef struct {
  uint32_t rows, cols;
  double* v; /* (rows + 1)(cols + 1) x 3 */
  seat_metrics_t m;
} grid;

static grid read_grid(const seat_result_t* r) {
  grid g;
  memset(&g, 0, sizeof g);
  assert_int_equal(seat_result_grid_dims(r, &g.rows, &g.cols), SEAT_OK);
  const uint64_t n = 3ull * (g.rows + 1) * (g.cols + 1);
  g.v = malloc(sizeof(double) * n);
  uint64_t written = 0;
  assert_int_equal(seat_result_copy_vertices(r, g.v, n, &written), SEAT_OK);
  g.m.struct_size = sizeof g.m;
  assert_int_equal(seat_result_metrics(r, &g.m), SEAT_OK);
  return g;
}

/* SEAT_OK and the grid, or another status and an empty grid. smooth: with
   the weighted fitting, which hands out its own control mesh; the
   optimisation's own tests read the optimised grid, so they skip it. */
static seat_status_t try_generate_with(seat_context_t* ctx, const seat_body_t* body,
                                       const seat_generate_params_t* p, int smooth, grid* out) {
  seat_generate_params_t own;
  if (p == NULL) seat_generate_params_init(&own);
  if (p != NULL) own = *p;
  if (!smooth) own.flags |= SEAT_GENERATE_NO_WEIGHTED_FITTING;
  seat_result_t* r = NULL;
  const seat_status_t st = seat_generate(ctx, body, NULL, &own, &r);
  memset(out, 0, sizeof *out);
  if (st == SEAT_OK) *out = read_grid(r);
  seat_result_destroy(r);
  return st;
}

static seat_status_t try_generate(seat_context_t* ctx, const seat_body_t* body,
                                  const seat_generate_params_t* p, grid* out) {
  return try_generate_with(ctx, body, p, 0, out);
}

static grid generate(seat_context_t* ctx, const seat_body_t* body,
                     const seat_generate_params_t* p) {
  grid g;
  expect_status(ctx, try_generate(ctx, body, p, &g), SEAT_OK, NULL);
  return g;
}

/* The seat as the fit left it: SEAT_GENERATE_NO_OPTIMIZE, defaults otherwise. */
static grid generate_fitted(seat_context_t* ctx, const seat_body_t* body) {
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.flags = SEAT_GENERATE_NO_OPTIMIZE;
  return generate(ctx, body, &p);
}

static const double* vtx(const grid* g, uint32_t r, uint32_t c) {
  return g->v + 3 * ((size_t)r * (g->cols + 1) + c);
}

static double edge(const double* a, const double* b) {
  return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
              (a[2] - b[2]) * (a[2] - b[2]));
}

/* One side of the floor rectangle, from corner a to corner b: every vertex
   on the side's line (x or y shared with the corners) and strictly between
   its neighbours along it. */
static void check_side(const double* const* side, int n, const char* what) {
  const int along = fabs(side[0][0] - side[n - 1][0]) > fabs(side[0][1] - side[n - 1][1]) ? 0 : 1;
  const int across = 1 - along;
  const double sign = side[n - 1][along] > side[0][along] ? 1.0 : -1.0;
  for (int i = 0; i < n; ++i) {
    if (fabs(side[i][across] - side[0][across]) > 1e-9) {
      fail_msg("%s: vertex %d is %.3g m off its side", what, i, side[i][across] - side[0][across]);
    }
    if (i > 0 && !(sign * (side[i][along] - side[i - 1][along]) > 0)) {
      fail_msg("%s: vertex %d is out of order along its side", what, i);
    }
  }
}

/* Thesis 5.5 on a returned grid with a ground ring: the outer vertex loop
   on the edges of one axis-aligned rectangle, in order, at one height
   between the floor and the lowest point of the rest; every grid edge at
   least min_edge_length long. The floor is where the fit put the base: the
   body's lowest point or, where the feet's plate sinks into the soles, just
   below it (floor_z). */
static void check_constraints(const grid* g, double floor_z, double min_edge, const char* what) {
  const uint32_t R = g->rows, C = g->cols;
  const double base = vtx(g, 0, 0)[2];
  double lowest_rest = INFINITY;
  for (uint32_t r = 0; r <= R; ++r) {
    for (uint32_t c = 0; c <= C; ++c) {
      const int outer = r == 0 || r == R || c == 0 || c == C;
      const double z = vtx(g, r, c)[2];
      if (outer && fabs(z - base) > 1e-9)
        fail_msg("%s: base vertex (%u, %u) off its height", what, r, c);
      if (!outer && z < lowest_rest) lowest_rest = z;
      if (r < R && edge(vtx(g, r, c), vtx(g, r + 1, c)) < min_edge - 1e-9) {
        fail_msg("%s: edge (%u, %u)-(%u, %u) shorter than %g", what, r, c, r + 1, c, min_edge);
      }
      if (c < C && edge(vtx(g, r, c), vtx(g, r, c + 1)) < min_edge - 1e-9) {
        fail_msg("%s: edge (%u, %u)-(%u, %u) shorter than %g", what, r, c, r, c + 1, min_edge);
      }
    }
  }
  if (base < floor_z - 1e-9) fail_msg("%s: base %.6f below the floor %.6f", what, base, floor_z);
  assert_true(base <= lowest_rest + 1e-9);
  const double** side = malloc(sizeof(double*) * (R > C ? R + 1 : C + 1));
  for (uint32_t c = 0; c <= C; ++c) side[c] = vtx(g, 0, c);
  check_side(side, (int)C + 1, what);
  for (uint32_t c = 0; c <= C; ++c) side[c] = vtx(g, R, c);
  check_side(side, (int)C + 1, what);
  for (uint32_t r = 0; r <= R; ++r) side[r] = vtx(g, r, 0);
  check_side(side, (int)R + 1, what);
  for (uint32_t r = 0; r <= R; ++r) side[r] = vtx(g, r, C);
  check_side(side, (int)R + 1, what);
  free(side);
  /* and the metrics say the same */
  assert_int_equal(g->m.order_violations, 0);
  assert_true(g->m.rectangle_deviation_m < 1e-9);
  assert_true(g->m.edge_shortfall_m == 0);
  assert_true(g->m.base_height_violation_m < 1e-6);
}

static void upright_seat_gets_smoother_and_keeps_its_support(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_UPRIGHT);
  grid fitted = generate_fitted(ctx, body);
  grid optimized = generate(ctx, body, NULL);
  assert_int_equal(fitted.m.optimize_status, SEAT_OPTIMIZE_OFF);
  assert_true(fitted.m.visual_error_before == 0 && fitted.m.optimize_iterations == 0);
  assert_true(fitted.m.total_support_before == fitted.m.total_support);
  const seat_metrics_t* m = &optimized.m;
  assert_int_equal(m->optimize_status, SEAT_OPTIMIZE_APPLIED);
  /* the same fit underneath, then a lower VE (at least 5 %, docs/optimize.md) */
  assert_true(m->total_support_before == fitted.m.total_support);
  assert_true(m->supported_weight_share_before == fitted.m.supported_weight_share);
  assert_true(m->visual_error_before > 0);
  assert_true(m->visual_error_after < 0.95 * m->visual_error_before);
  assert_true(m->supported_weight_share >= m->supported_weight_share_before - 0.01);
  assert_int_equal(m->penetrating_vertices, 0);
  assert_int_equal(m->validity, 0);
  assert_true(m->optimize_iterations >= 1 && m->optimize_iterations <= 15); /* the budget */
  assert_true(m->optimize_kept_share > 0 && m->optimize_kept_share <= 1);
  assert_true(m->optimize_seconds > 0);
  assert_int_equal(optimized.rows, fitted.rows);
  assert_int_equal(optimized.cols, fitted.cols);
  check_constraints(&optimized, fitted.v[2], 0.01, "upright");
  free(fitted.v);
  free(optimized.v);
  seat_body_destroy(body);
}

/* Every library pose (every 4th under SEAT_TEST_QUICK) that the fit seats:
   the optimized seat is valid, does not cut into the body, keeps the share
   within one point and meets 5.5 under both of the thesis's data factors;
   on average VE falls by at least 5 %. */
static void every_seat_stays_valid_and_constrained(void** state) {
  seat_context_t* ctx = *state;
  const int step = seat_test_quick() ? 4 : 1;
  const double data_factors[] = {5, 2};
  for (int k = 0; k < 2; ++k) {
    double ve_change = 0;
    int seated = 0, applied = 0;
    for (int32_t pose = 0; pose < SEAT_POSE_COUNT; pose += step) {
      seat_body_t* body = seat_test_manikin(ctx, pose);
      seat_generate_params_t p;
      seat_generate_params_init(&p);
      p.data_factor = data_factors[k];
      grid g, fitted;
      const seat_status_t st = try_generate(ctx, body, &p, &g);
      p.flags = SEAT_GENERATE_NO_OPTIMIZE;
      const seat_status_t fitted_st = try_generate(ctx, body, &p, &fitted);
      seat_body_destroy(body);
      assert_int_equal(st, fitted_st); /* the optimisation never refuses a seat */
      if (st == SEAT_ERR_UNSUPPORTED_POSE) continue;
      expect_status(ctx, st, SEAT_OK, NULL);
      const double floor_z = fitted.v[2];
      free(fitted.v);
      char what[64];
      snprintf(what, sizeof what, "%s fD %g", seat_pose_name(pose), data_factors[k]);
      assert_int_equal(g.m.validity, 0);
      assert_int_equal(g.m.penetrating_vertices, 0);
      assert_true(g.m.supported_weight_share >= g.m.supported_weight_share_before - 0.01);
      check_constraints(&g, floor_z, 0.01, what);
      ++seated;
      if (g.m.optimize_status == SEAT_OPTIMIZE_APPLIED) {
        ++applied;
        ve_change += g.m.visual_error_after / g.m.visual_error_before - 1;
      } else {
        assert_true(g.m.visual_error_after == g.m.visual_error_before);
      }
      free(g.v);
    }
    print_message("fD %g: %d seated, %d optimized, mean VE change %.1f %%\n", data_factors[k],
                  seated, applied, applied > 0 ? 100 * ve_change / applied : 0.0);
    assert_true(seated >= (seat_test_quick() ? 3 : 12));
    assert_true(applied >= seated - 1);
    if (!(ve_change / applied < -0.05)) {
      fail_msg("fD %g: mean VE change %.1f %%", data_factors[k], 100 * ve_change / applied);
    }
  }
}

static double largest_move(const grid* a, const grid* b) {
  double most = 0;
  const uint64_t n = (uint64_t)(a->rows + 1) * (a->cols + 1);
  for (uint64_t i = 0; i < n; ++i) {
    const double d = edge(a->v + 3 * i, b->v + 3 * i);
    if (d > most) most = d;
  }
  return most;
}

/* Whether the fitted seat was held, and the rule kept: a body held on the
   fitted grid is held on the grid handed back, and where the rule refused
   a solve the figures are the fitted grid's (its supporting faces then
   made planar, as after any refused solve). */
static void check_hold(seat_context_t* ctx, seat_body_t* body, const char* what, int* held,
                       int* refused) {
  grid fitted, optimized;
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.flags = SEAT_GENERATE_NO_OPTIMIZE;
  if (try_generate(ctx, body, &p, &fitted) == SEAT_OK) {
    optimized = generate(ctx, body, NULL);
    if (fitted.m.contact_held) {
      ++*held;
      if (!optimized.m.contact_held) fail_msg("%s: held fitted, not optimised", what);
    }
    if (optimized.m.optimize_status == SEAT_OPTIMIZE_REJECTED_UNHELD) {
      ++*refused;
      assert_true(optimized.m.visual_error_after == optimized.m.visual_error_before);
    }
    free(optimized.v);
  }
  free(fitted.v);
  seat_body_destroy(body);
}

/* A body the elastic bed holds on the fitted grid is held on the grid
   handed back (docs/optimize.md, "In the pipeline"): over the library poses
   (every 4th under SEAT_TEST_QUICK), and the sideways challenge pose in the
   1.95 m, 100 kg and 1.62 m, 62 kg female shapes, whose solves leave seats
   the body tips off (so the rule refuses them). */
static void a_held_body_stays_held(void** state) {
  seat_context_t* ctx = *state;
  const int step = getenv("SEAT_TEST_QUICK") ? 4 : 1;
  int held = 0, refused = 0;
  char what[64];
  for (int32_t pose = 0; pose < SEAT_POSE_STANDING; pose += step) {
    snprintf(what, sizeof what, "pose %d", pose);
    check_hold(ctx, seat_test_manikin(ctx, pose), what, &held, &refused);
  }
  const double shapes[2][3] = {{0, 1.95, 100}, {1, 1.62, 62}};
  for (int k = 0; k < 2; ++k) {
    seat_body_t* body =
        seat_test_manikin_shape(ctx, SEAT_POSE_SIDEWAYS, shapes[k][0], shapes[k][1], shapes[k][2]);
    snprintf(what, sizeof what, "sideways shape %d", k);
    check_hold(ctx, body, what, &held, &refused);
  }
  print_message("# %d fitted seats held, %d solves refused for losing the hold\n", held, refused);
  assert_true(refused >= 1);
}

/* The largest move of a vertex that is no corner of a supporting face. */
static double largest_move_off_support(seat_context_t* ctx, const seat_body_t* body, const grid* a,
                                       const grid* b) {
  seat_result_t* r = NULL;
  seat_generate_params_t p; /* the optimised grid's faces, as generate() reads it */
  seat_generate_params_init(&p);
  p.flags |= SEAT_GENERATE_NO_WEIGHTED_FITTING;
  assert_int_equal(seat_generate(ctx, body, NULL, &p, &r), SEAT_OK);
  const uint64_t faces = (uint64_t)b->rows * b->cols;
  seat_face_t* f = malloc(sizeof(seat_face_t) * faces);
  uint64_t written = 0;
  assert_int_equal(seat_result_copy_faces(r, f, faces, &written), SEAT_OK);
  seat_result_destroy(r);
  const uint32_t C = b->cols;
  char* corner = calloc((size_t)(b->rows + 1) * (C + 1), 1);
  for (uint32_t i = 0; i < b->rows; ++i)
    for (uint32_t j = 0; j < C; ++j)
      if (f[i * C + j].kind == SEAT_FACE_SUPPORT)
        corner[i * (C + 1) + j] = corner[(i + 1) * (C + 1) + j] =
            corner[(i + 1) * (C + 1) + j + 1] = corner[i * (C + 1) + j + 1] = 1;
  double most = 0;
  for (uint64_t i = 0; i < (uint64_t)(b->rows + 1) * (C + 1); ++i) {
    const double d = edge(a->v + 3 * i, b->v + 3 * i);
    if (!corner[i] && d > most) most = d;
  }
  free(corner);
  free(f);
  return most;
}

static void data_factor_holds_and_smoothing_factor_smooths(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_RECLINED_110);
  grid fitted = generate_fitted(ctx, body);
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.data_factor = 1e6; /* a huge data term: the solver moves nothing */
  grid held = generate(ctx, body, &p);
  assert_int_equal(held.m.optimize_status, SEAT_OPTIMIZE_APPLIED);
  /* and the planar step after it only the supporting faces' corners, which
     it makes planar within 1 % (docs/template.md, "Planar supporting faces") */
  assert_true(held.m.max_support_planarity <= 0.01);
  assert_true(fitted.m.max_support_planarity > 0.01);
  assert_true(largest_move_off_support(ctx, body, &fitted, &held) < 1e-4);
  assert_true(fabs(held.m.visual_error_after - held.m.visual_error_before) <
              1e-3 * held.m.visual_error_before);
  /* raising f_S lowers VE, solved to convergence so only f_S decides */
  const double smoothing[] = {0.5, 1, 2, 4};
  double previous = INFINITY, moved = 0;
  for (int k = 0; k < 4; ++k) {
    seat_generate_params_init(&p);
    p.smoothing_factor = smoothing[k];
    p.optimize_iterations = 200;
    grid g = generate(ctx, body, &p);
    assert_int_equal(g.m.optimize_status, SEAT_OPTIMIZE_APPLIED);
    if (!(g.m.visual_error_after <= previous * (1 + 1e-9))) {
      fail_msg("f_S %g: VE %.3f after %.3f", smoothing[k], g.m.visual_error_after, previous);
    }
    previous = g.m.visual_error_after;
    const double d = largest_move(&fitted, &g);
    assert_true(d >= moved - 1e-9); /* and moves the seat further */
    moved = d;
    free(g.v);
  }
  assert_true(moved > 1e-3);
  free(fitted.v);
  free(held.v);
  seat_body_destroy(body);
}

/* Two library seats whose supporting faces the projection after the solve
   cannot make planar within 1 % (1.57 % and 1.09 %: pinned corners), and the
   planar solve can, the optimisation's energy then holding the supporting
   faces' planarity (docs/optimize.md, "Planarity"); each keeps its supported
   share within the optimisation's point of the fitted seat's. */
static void the_planar_solve_flattens_what_the_projection_cannot(void** state) {
  seat_context_t* ctx = *state;
  const struct {
    int32_t pose;
    double stature, mass;
  } cases[] = {{SEAT_POSE_RECLINED_110, 1.95, 100}, {SEAT_POSE_RECLINED_120, 1.70, 110}};
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
    seat_body_t* body =
        seat_test_manikin_shape(ctx, cases[k].pose, 0, cases[k].stature, cases[k].mass);
    grid fitted = generate_fitted(ctx, body);
    grid g = generate(ctx, body, NULL);
    assert_true(fitted.m.max_support_planarity > 0.01);
    if (!(g.m.max_support_planarity <= 0.01)) {
      fail_msg("%s %.2f m: supporting faces %.2f %% out of plane", seat_pose_name(cases[k].pose),
               cases[k].stature, 100 * g.m.max_support_planarity);
    }
    assert_int_equal(g.m.optimize_status, SEAT_OPTIMIZE_APPLIED);
    assert_int_equal(g.m.validity, 0);
    assert_int_equal(g.m.penetrating_vertices, 0);
    assert_true(fitted.m.supported_weight_share - g.m.supported_weight_share <= 0.01);
    free(fitted.v);
    free(g.v);
    seat_body_destroy(body);
  }
}

static void same_input_same_bytes(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_SLOUCHED);
  grid a = generate(ctx, body, NULL), b = generate(ctx, body, NULL);
  assert_int_equal(a.m.optimize_status, SEAT_OPTIMIZE_APPLIED);
  assert_memory_equal(a.v, b.v, sizeof(double) * 3 * (a.rows + 1) * (a.cols + 1));
  assert_true(a.m.visual_error_after == b.m.visual_error_after);
  assert_int_equal(a.m.optimize_iterations, b.m.optimize_iterations);
  free(a.v);
  free(b.v);
  seat_body_destroy(body);
}

/* ---- progress and cancel ------------------------------------------------ */

typedef struct {
  int32_t stage[256];
  double fraction[256];
  int count;
  int cancel_at_stage; /* -1: never */
} report_log;

static int32_t log_report(void* user, int32_t stage, double fraction) {
  report_log* log = user;
  if (log->count < 256) {
    log->stage[log->count] = stage;
    log->fraction[log->count] = fraction;
    ++log->count;
  }
  return stage == log->cancel_at_stage && fraction > 0;
}

/* Every stage reported, in the order they run (the weighted fitting between
   the optimisation and the metrics), each from 0 to 1 without falling. */
static void check_reports_in_order(const report_log* log) {
  static const int order[5] = {0, 1, 2, 4, 3};
  int seen[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < log->count; ++i) {
    assert_true(log->stage[i] >= SEAT_STAGE_IMPORTANCE && log->stage[i] <= SEAT_STAGE_WEIGHTED_FIT);
    assert_true(log->fraction[i] >= 0 && log->fraction[i] <= 1);
    seen[log->stage[i]] = 1;
    if (i > 0) {
      assert_true(order[log->stage[i]] >= order[log->stage[i - 1]]); /* stages in order */
      if (log->stage[i] == log->stage[i - 1]) assert_true(log->fraction[i] >= log->fraction[i - 1]);
    }
  }
  assert_true(seen[0] && seen[1] && seen[2] && seen[3] && seen[4]);
  assert_int_equal(log->stage[0], SEAT_STAGE_IMPORTANCE);
  assert_true(log->fraction[0] == 0);
  assert_int_equal(log->stage[log->count - 1], SEAT_STAGE_METRICS);
  assert_true(log->fraction[log->count - 1] == 1);
}

/* seat_generate with the weighted fitting, every progress report logged and
   checked to come in order. */
static grid generate_logged(seat_context_t* ctx, const seat_body_t* body, report_log* log) {
  memset(log, 0, sizeof *log);
  log->cancel_at_stage = -1;
  assert_int_equal(seat_context_set_progress(ctx, log_report, log), SEAT_OK);
  grid g;
  expect_status(ctx, try_generate_with(ctx, body, NULL, 1, &g), SEAT_OK, NULL);
  assert_int_equal(seat_context_set_progress(ctx, NULL, NULL), SEAT_OK);
  assert_true(log->count > 8 && log->count < 256);
  check_reports_in_order(log);
  return g;
}

static void progress_reports_every_stage_in_order(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_UPRIGHT);
  report_log log;
  grid g = generate_logged(ctx, body, &log);
  /* one report per solver iteration at least */
  int optimize_reports = 0;
  for (int i = 0; i < log.count; ++i) optimize_reports += log.stage[i] == SEAT_STAGE_OPTIMIZE;
  assert_true(optimize_reports >= (int)g.m.optimize_iterations);
  assert_string_equal(seat_stage_name(SEAT_STAGE_OPTIMIZE), "optimize");
  assert_string_equal(seat_stage_name(SEAT_STAGE_IMPORTANCE), "importance");
  assert_string_equal(seat_stage_name(SEAT_STAGE_WEIGHTED_FIT), "weighted_fit");
  assert_string_equal(seat_stage_name(99), "unknown");
  free(g.v);
  seat_body_destroy(body);
}

/* ankle_on_knee: the crossed shin's supporting face is 25.6 % out of plane
   as solved, and a full projection step flattening it folds the border
   face beside it; pinning that face's corners froze the shin's, and the
   planar solve's full step was invalid too (1/8 of it kept: 22.8 %). With
   the projection's steps shortened until they fold nothing
   (docs/template.md, "Planar supporting faces") the faces end within 1 %,
   the seat valid, uncut and within a point of the fitted seat's share;
   the seat handed out (weighted fitting on) reports it as its control
   mesh's planarity. */
static void shortened_steps_flatten_the_crossed_shin(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_ANKLE_ON_KNEE);
  grid fitted = generate_fitted(ctx, body);
  grid g = generate(ctx, body, NULL);
  assert_true(fitted.m.max_support_planarity > 0.01);
  if (!(g.m.max_support_planarity <= 0.01))
    fail_msg("supporting faces %.2f %% out of plane", 100 * g.m.max_support_planarity);
  assert_int_equal(g.m.optimize_status, SEAT_OPTIMIZE_APPLIED);
  assert_int_equal(g.m.validity, 0);
  assert_int_equal(g.m.penetrating_vertices, 0);
  assert_true(fitted.m.supported_weight_share - g.m.supported_weight_share <= 0.01);
  grid smooth;
  expect_status(ctx, try_generate_with(ctx, body, NULL, 1, &smooth), SEAT_OK, NULL);
  assert_int_equal(smooth.m.validity, 0);
  assert_true(smooth.m.control_max_support_planarity <= 0.01);
  assert_true(smooth.m.contact_held);
  free(smooth.v);
  free(fitted.v);
  free(g.v);
  seat_body_destroy(body);
}

/* The planar solve (docs/optimize.md, "Planarity") runs after the first
   solve's bar is full: it holds that bar, and the weighted fitting and the
   metrics follow in order. reclined_110 m1.95/100 takes it. */
static void planar_solve_keeps_the_stages_in_order(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin_shape(ctx, SEAT_POSE_RECLINED_110, 0, 1.95, 100);
  report_log log;
  grid g = generate_logged(ctx, body, &log);
  free(g.v);
  /* the planar solve gave its control mesh (the seat before the weighted
     fitting, whose own faces are the smooth surface's) */
  grid control = generate(ctx, body, NULL);
  assert_true(control.m.max_support_planarity <= 0.01);
  free(control.v);
  seat_body_destroy(body);
}

static void callback_cancels_any_stage(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_UPRIGHT);
  static const char* const expected[] = {
      "cancelled by the progress callback during the importance stage",
      "cancelled by the progress callback during the fit stage",
      "cancelled by the progress callback during the optimize stage",
      "cancelled by the progress callback during the metrics stage"};
  for (int32_t stage = SEAT_STAGE_IMPORTANCE; stage <= SEAT_STAGE_METRICS; ++stage) {
    report_log log;
    memset(&log, 0, sizeof log);
    log.cancel_at_stage = stage;
    assert_int_equal(seat_context_set_progress(ctx, log_report, &log), SEAT_OK);
    seat_result_t* r = (seat_result_t*)(uintptr_t)1;
    const seat_status_t st = seat_generate(ctx, body, NULL, NULL, &r);
    if (st != SEAT_ERR_CANCELLED) fail_msg("stage %d: %s", stage, seat_status_string(st));
    expect_status(ctx, st, SEAT_ERR_CANCELLED, expected[stage]);
    assert_null(r);
    assert_int_equal(log.stage[log.count - 1], stage); /* nothing ran after the cancel */
  }
  /* the importance map alone honours it too */
  report_log log;
  memset(&log, 0, sizeof log);
  log.cancel_at_stage = SEAT_STAGE_IMPORTANCE;
  assert_int_equal(seat_context_set_progress(ctx, log_report, &log), SEAT_OK);
  seat_importance_t* map = (seat_importance_t*)(uintptr_t)1;
  expect_status(ctx, seat_importance_compute(ctx, body, NULL, &map), SEAT_ERR_CANCELLED,
                expected[0]);
  assert_null(map);
  assert_int_equal(seat_context_set_progress(ctx, NULL, NULL), SEAT_OK);
  assert_int_equal(seat_context_set_progress(NULL, log_report, NULL), SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_context_request_cancel(NULL), SEAT_ERR_INVALID_ARGUMENT);
  seat_body_destroy(body);
}

typedef struct {
  seat_context_t* ctx;
  const seat_body_t* body;
  seat_status_t status;
  seat_result_t* result;
  struct timespec returned;
  volatile int fitting; /* set by the callback once the fit has started */
  volatile int asked;   /* set once the cancel has been requested */
} cancel_job;

static int32_t note_fit(void* user, int32_t stage, double fraction) {
  (void)fraction;
  cancel_job* job = user;
  if (stage >= SEAT_STAGE_FIT && !__atomic_load_n(&job->fitting, __ATOMIC_ACQUIRE)) {
    __atomic_store_n(&job->fitting, 1, __ATOMIC_RELEASE);
    /* The fit waits (at most 10 s) for the request, so it lands inside the
       call: under Valgrind, which runs one thread at a time, the requesting
       thread could otherwise be left waiting until the call had returned. */
    for (int i = 0; i < 100000 && !__atomic_load_n(&job->asked, __ATOMIC_ACQUIRE); ++i) {
      const struct timespec pause = {0, 100000};
      nanosleep(&pause, NULL);
    }
  }
  return 0;
}

static void* generate_job(void* arg) {
  cancel_job* job = arg;
  job->status = seat_generate(job->ctx, job->body, NULL, NULL, &job->result);
  clock_gettime(CLOCK_MONOTONIC, &job->returned);
  return NULL;
}

static double seconds_between(struct timespec a, struct timespec b) {
  return (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
}

/* seat_context_request_cancel from another thread stops the call within
   50 ms (2 s under Valgrind and the sanitizers, SEAT_TEST_QUICK), and a
   request made between calls does not cancel the next one. */
static void cancel_from_another_thread(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_RECLINED_110);
  cancel_job job;
  memset(&job, 0, sizeof job);
  job.ctx = ctx;
  job.body = body;
  assert_int_equal(seat_context_set_progress(ctx, note_fit, &job), SEAT_OK);
  pthread_t t;
  assert_int_equal(pthread_create(&t, NULL, generate_job, &job), 0);
  while (!__atomic_load_n(&job.fitting, __ATOMIC_ACQUIRE)) {
    const struct timespec pause = {0, 100000};
    nanosleep(&pause, NULL);
  }
  struct timespec asked;
  clock_gettime(CLOCK_MONOTONIC, &asked);
  assert_int_equal(seat_context_request_cancel(ctx), SEAT_OK);
  __atomic_store_n(&job.asked, 1, __ATOMIC_RELEASE);
  assert_int_equal(pthread_join(t, NULL), 0);
  assert_int_equal(job.status, SEAT_ERR_CANCELLED);
  assert_null(job.result);
  const double latency = seconds_between(asked, job.returned);
  if (latency > (seat_test_quick() ? 2.0 : 0.05)) fail_msg("cancel took %.1f ms", 1e3 * latency);
  assert_non_null(strstr(seat_context_last_error(ctx), "seat_context_request_cancel"));
  assert_int_equal(seat_context_set_progress(ctx, NULL, NULL), SEAT_OK);
  /* a request while nothing runs is dropped when the next call starts */
  assert_int_equal(seat_context_request_cancel(ctx), SEAT_OK);
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, NULL, &r), SEAT_OK, NULL);
  seat_result_destroy(r);
  seat_body_destroy(body);
}

/* ---- params --------------------------------------------------------------- */

static void every_optimize_params_error_has_its_message(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_UPRIGHT);
  seat_generate_params_t p;
  seat_result_t* r = NULL;
#define REJECT(assign, status, fragment)                                          \
  do {                                                                            \
    seat_generate_params_init(&p);                                                \
    assign;                                                                       \
    expect_status(ctx, seat_generate(ctx, body, NULL, &p, &r), status, fragment); \
    assert_null(r);                                                               \
  } while (0)
  REJECT(p.smoothing_factor = -1, SEAT_ERR_OUT_OF_RANGE,
         "smoothing_factor -1 is outside [0, 1e+06]");
  REJECT(p.smoothing_factor = NAN, SEAT_ERR_NOT_FINITE, "smoothing_factor is not finite");
  REJECT(p.data_factor = -0.5, SEAT_ERR_OUT_OF_RANGE, "data_factor -0.5 is outside [0, 1e+06]");
  REJECT(p.data_factor = INFINITY, SEAT_ERR_NOT_FINITE, "data_factor is not finite");
  REJECT(p.laplacian_factor = -2, SEAT_ERR_OUT_OF_RANGE, "laplacian_factor -2 is outside");
  REJECT(p.regular_angle_factor = NAN, SEAT_ERR_NOT_FINITE, "regular_angle_factor is not finite");
  REJECT(p.max_angle_factor = 2e6, SEAT_ERR_OUT_OF_RANGE, "max_angle_factor 2e+06 is outside");
  REJECT(p.vertex_distance_factor = -1e-3, SEAT_ERR_OUT_OF_RANGE,
         "vertex_distance_factor -0.001 is outside");
  REJECT(p.plane_distance_factor = -INFINITY, SEAT_ERR_NOT_FINITE,
         "plane_distance_factor is not finite");
  REJECT(p.min_base_height = -0.1, SEAT_ERR_OUT_OF_RANGE, "min_base_height -0.1 is outside [0, ");
  REJECT(p.min_base_height = 9, SEAT_ERR_OUT_OF_RANGE, "min_base_height 9 is outside [0, ");
  REJECT(p.min_base_height = NAN, SEAT_ERR_NOT_FINITE, "min_base_height is not finite");
  REJECT(p.optimize_iterations = 1001, SEAT_ERR_OUT_OF_RANGE,
         "optimize_iterations 1001 is outside [1, 1000]");
  REJECT(p.reserved_0_5 = 3, SEAT_ERR_INVALID_ARGUMENT,
         "seat_generate_params_t.reserved_0_5 is not zero");
#undef REJECT
  /* a 0.4.0 caller's struct ends before the optimisation's fields: defaults */
  seat_generate_params_init(&p);
  p.struct_size = (uint32_t)offsetof(seat_generate_params_t, smoothing_factor);
  p.smoothing_factor = -1; /* beyond the caller's struct: never read */
  grid old = generate(ctx, body, &p);
  grid now = generate(ctx, body, NULL);
  assert_int_equal(old.m.optimize_status, SEAT_OPTIMIZE_APPLIED);
  assert_memory_equal(old.v, now.v, sizeof(double) * 3 * (now.rows + 1) * (now.cols + 1));
  /* and a 0.4.0 caller's metrics struct gets its prefix, nothing past it */
  seat_result_t* res = NULL;
  seat_generate_params_init(&p);
  p.flags = SEAT_GENERATE_NO_WEIGHTED_FITTING; /* as `now` */
  expect_status(ctx, seat_generate(ctx, body, NULL, &p, &res), SEAT_OK, NULL);
  seat_metrics_t m;
  memset(&m, 0xAB, sizeof m);
  m.struct_size = (uint32_t)offsetof(seat_metrics_t, optimize_status);
  assert_int_equal(seat_result_metrics(res, &m), SEAT_OK);
  assert_int_equal(m.optimize_status, 0xABABABABu);
  assert_true(m.total_support == now.m.total_support);
  seat_result_destroy(res);
  free(old.v);
  free(now.v);
  seat_body_destroy(body);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(upright_seat_gets_smoother_and_keeps_its_support),
      cmocka_unit_test(every_seat_stays_valid_and_constrained),
      cmocka_unit_test(a_held_body_stays_held),
      cmocka_unit_test(data_factor_holds_and_smoothing_factor_smooths),
      cmocka_unit_test(the_planar_solve_flattens_what_the_projection_cannot),
      cmocka_unit_test(shortened_steps_flatten_the_crossed_shin),
      cmocka_unit_test(same_input_same_bytes),
      cmocka_unit_test(progress_reports_every_stage_in_order),
      cmocka_unit_test(planar_solve_keeps_the_stages_in_order),
      cmocka_unit_test(callback_cancels_any_stage),
      cmocka_unit_test(cancel_from_another_thread),
      cmocka_unit_test(every_optimize_params_error_has_its_message),
  };
  return cmocka_run_group_tests(tests, seat_test_setup_ctx, seat_test_teardown_ctx);
}
