/* SEAT_GENERATE_GENERIC_PATCH (seat.h since 0.8.0; docs/subdivide.md,
   "Generic patch comparison"): the weighted fitting from a generic
   rectangular patch instead of the template's control mesh hands back a
   surface as whole as the default one (valid, uncut, above the floor), a
   different one, of the same resolution; the first fit's guard verdict is
   reported; the flag without the fitting is refused. Through seat.h only,
   on the built-in manikin. */
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "support/expect.h"
#include "support/seat_copy.h"

typedef struct {
  seat_metrics_t m;
  uint32_t rows, cols, grid_rows, grid_cols;
  uint64_t n; /* surface vertices */
  double* v;
} surface_copy;

static surface_copy generate(seat_context_t* ctx, const seat_body_t* body, uint32_t flags) {
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.flags = flags;
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, &p, &r), SEAT_OK, NULL);
  surface_copy c;
  memset(&c, 0, sizeof c);
  c.m.struct_size = sizeof c.m;
  assert_int_equal(seat_result_metrics(r, &c.m), SEAT_OK);
  assert_int_equal(seat_result_surface_dims(r, &c.rows, &c.cols), SEAT_OK);
  assert_int_equal(seat_result_grid_dims(r, &c.grid_rows, &c.grid_cols), SEAT_OK);
  assert_int_equal(seat_result_copy_surface_vertices(r, NULL, 0, &c.n), SEAT_OK);
  c.v = seat_copy_block(sizeof(double) * c.n);
  assert_int_equal(seat_result_copy_surface_vertices(r, c.v, c.n, &c.n), SEAT_OK);
  c.n /= 3;
  seat_result_destroy(r);
  return c;
}

/* The surface's lowest point (Z up): the default seat's is its floor
   rectangle, which no surface vertex may go below. */
static double lowest_point(const surface_copy* c) {
  double low = DBL_MAX;
  for (uint64_t i = 0; i < c->n; ++i) low = fmin(low, c->v[3 * i + 2]);
  return low;
}

static void assert_whole(const surface_copy* c, double floor_z) {
  assert_int_equal(c->m.validity, 0);
  assert_int_equal(c->m.self_intersecting_triangle_pairs, 0);
  assert_int_equal(c->m.penetrating_vertices, 0);
  assert_true(c->m.surface_status == SEAT_SURFACE_FITTED ||
              c->m.surface_status == SEAT_SURFACE_REFITTED ||
              c->m.surface_status == SEAT_SURFACE_LIMIT ||
              c->m.surface_status == SEAT_SURFACE_CONTROL_MESH);
  for (uint64_t i = 0; i < c->n; ++i) assert_true(c->v[3 * i + 2] >= floor_z - 1e-9);
}

/* The upright manikin: fitted at the first try from either start, the same
   resolution, a different surface (it starts from a flat board, not the
   template's seat, and carries the body differently). */
static void the_generic_patch_gives_a_whole_different_surface(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_UPRIGHT);
  surface_copy own = generate(ctx, body, 0);
  const double floor_z = lowest_point(&own);
  surface_copy generic = generate(ctx, body, SEAT_GENERATE_GENERIC_PATCH);
  assert_whole(&own, floor_z);
  assert_whole(&generic, floor_z);
  assert_int_equal(generic.m.surface_status, SEAT_SURFACE_FITTED);
  assert_int_equal(generic.rows, own.rows);
  assert_int_equal(generic.cols, own.cols);
  assert_int_equal(generic.grid_rows, own.grid_rows);
  assert_int_equal(generic.grid_cols, own.grid_cols);
  assert_int_equal(generic.n, own.n);
  double moved = 0;
  for (uint64_t i = 0; i < own.n; ++i) {
    const double dx = generic.v[3 * i] - own.v[3 * i], dy = generic.v[3 * i + 1] - own.v[3 * i + 1],
                 dz = generic.v[3 * i + 2] - own.v[3 * i + 2];
    moved = fmax(moved, sqrt(dx * dx + dy * dy + dz * dz));
  }
  assert_true(moved > 0.05);
  /* the template's control mesh is what the metrics compare against */
  assert_true(generic.m.control_total_support == own.m.control_total_support);
  assert_true(generic.m.contact_held == 1);
  free(own.v);
  free(generic.v);
  seat_body_destroy(body);
}

/* reclined_110: the fit from the generic patch cuts into the body at first;
   the guard refuses it, reports what it found, and hands back a surface
   that cuts nowhere. The default seat's first fit is the one handed out. */
static void the_first_fit_of_the_generic_patch_is_reported(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_RECLINED_110);
  surface_copy own = generate(ctx, body, 0);
  const double floor_z = lowest_point(&own);
  surface_copy generic = generate(ctx, body, SEAT_GENERATE_GENERIC_PATCH);
  assert_whole(&own, floor_z);
  assert_int_equal(own.m.surface_status, SEAT_SURFACE_FITTED);
  assert_int_equal(own.m.surface_first_validity, 0);
  assert_int_equal(own.m.surface_first_penetrating_vertices, 0);
  assert_true(own.m.surface_first_penetration_m == 0);
  assert_whole(&generic, floor_z);
  assert_true(generic.m.surface_status != SEAT_SURFACE_FITTED);
  assert_true(generic.m.surface_first_penetrating_vertices > 0);
  assert_true(generic.m.surface_first_penetration_m > 0);
  free(own.v);
  free(generic.v);
  seat_body_destroy(body);
}

/* Without the weighted fitting no fit runs: the first fit's fields are 0,
   and the generic patch has nothing to act on. */
static void the_flag_needs_the_weighted_fitting(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_UPRIGHT);
  surface_copy off = generate(ctx, body, SEAT_GENERATE_NO_WEIGHTED_FITTING);
  assert_int_equal(off.m.surface_status, SEAT_SURFACE_OFF);
  assert_int_equal(off.m.surface_first_self_intersecting_triangle_pairs, 0);
  assert_int_equal(off.m.surface_first_penetrating_vertices, 0);
  free(off.v);
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.flags = SEAT_GENERATE_GENERIC_PATCH | SEAT_GENERATE_NO_WEIGHTED_FITTING;
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, &p, &r), SEAT_ERR_INVALID_ARGUMENT,
                "SEAT_GENERATE_NO_WEIGHTED_FITTING");
  assert_null(r);
  seat_body_destroy(body);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(the_generic_patch_gives_a_whole_different_surface),
      cmocka_unit_test(the_first_fit_of_the_generic_patch_is_reported),
      cmocka_unit_test(the_flag_needs_the_weighted_fitting),
  };
  return cmocka_run_group_tests(tests, seat_test_setup_ctx, seat_test_teardown_ctx);
}
