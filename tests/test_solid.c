/* The printable solid (seat.h, "the printable solid", since 0.7.0): closed,
   oriented and 2-manifold, the seat surface itself on the body's side, its
   volume and box as the stats say, the thicknesses it refuses with the
   largest that works, and its params checked. Through seat.h only (the
   exact self-intersection check: tests/internal/test_solid.cpp). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "support/expect.h"
#include "support/seat_copy.h"

typedef struct {
  seat_solid_stats_t s;
  double* v;
  uint32_t* t;
} solid_copy;

static solid_copy read_solid(const seat_solid_t* solid) {
  solid_copy c;
  memset(&c, 0, sizeof c);
  c.s.struct_size = sizeof c.s;
  assert_int_equal(seat_solid_stats(solid, &c.s), SEAT_OK);
  uint64_t n = 0;
  assert_int_equal(seat_solid_copy_vertices(solid, NULL, 0, &n), SEAT_OK);
  assert_int_equal(n, 3 * c.s.vertex_count);
  c.v = seat_copy_block(sizeof(double) * n);
  assert_int_equal(seat_solid_copy_vertices(solid, c.v, n, &n), SEAT_OK);
  assert_int_equal(seat_solid_copy_triangles(solid, NULL, 0, &n), SEAT_OK);
  assert_int_equal(n, 3 * c.s.triangle_count);
  c.t = seat_copy_block(sizeof(uint32_t) * n);
  assert_int_equal(seat_solid_copy_triangles(solid, c.t, n, &n), SEAT_OK);
  return c;
}

static int compare_edges(const void* a, const void* b) {
  const uint64_t x = *(const uint64_t*)a, y = *(const uint64_t*)b;
  return (x > y) - (x < y);
}

/* Every directed edge once and its reverse once: closed and oriented. */
static void check_closed(const solid_copy* c) {
  const uint64_t m = 3 * c->s.triangle_count;
  uint64_t* e = malloc(sizeof(uint64_t) * m);
  for (uint64_t i = 0; i < m; i += 3)
    for (int k = 0; k < 3; ++k) {
      const uint64_t a = c->t[i + k], b = c->t[i + (k + 1) % 3];
      assert_true(a < c->s.vertex_count && a != b);
      e[i + k] = a << 32 | b;
    }
  qsort(e, m, sizeof *e, compare_edges);
  for (uint64_t i = 0; i < m; ++i) {
    if (i > 0) assert_true(e[i] != e[i - 1]);
    const uint64_t reverse = (e[i] & 0xffffffffu) << 32 | e[i] >> 32;
    assert_non_null(bsearch(&reverse, e, m, sizeof *e, compare_edges));
  }
  free(e);
}

static double enclosed_volume(const solid_copy* c) {
  double six = 0;
  for (uint64_t i = 0; i < 3 * c->s.triangle_count; i += 3) {
    const double *a = c->v + 3 * c->t[i], *b = c->v + 3 * c->t[i + 1], *d = c->v + 3 * c->t[i + 2];
    six += a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) +
           a[2] * (b[0] * d[1] - b[1] * d[0]);
  }
  return six / 6;
}

static double surface_area(const seat_copy* c) {
  double area = 0;
  for (uint32_t f = 0; f < c->rows * c->cols; ++f) {
    const uint32_t* q = c->quads + 4 * f;
    for (int half = 0; half < 2; ++half) {
      const double* a = c->vertices + 3 * q[0];
      const double* b = c->vertices + 3 * q[1 + half];
      const double* d = c->vertices + 3 * q[2 + half];
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
      area += 0.5 * hypot(hypot(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2]),
                          u[0] * w[1] - u[1] * w[0]);
    }
  }
  return area;
}

static void free_solid(solid_copy* c) {
  free(c->v);
  free(c->t);
}

/* The template grid's seat (without the weighted fitting): what these tests
   measure against the grid's own vertices and faces. */
static seat_result_t* grid_seat(seat_context_t* ctx, const seat_body_t* body, uint32_t model) {
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.model = model;
  p.flags = SEAT_GENERATE_NO_WEIGHTED_FITTING;
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, &p, &r), SEAT_OK, NULL);
  return r;
}

static seat_solid_t* make_solid(seat_context_t* ctx, const seat_result_t* r, double thickness) {
  seat_solid_params_t p;
  seat_solid_params_init(&p);
  p.thickness = thickness;
  seat_solid_t* s = NULL;
  expect_status(ctx, seat_solid_create(ctx, r, &p, &s), SEAT_OK, NULL);
  return s;
}

/* The default 10 mm solid of the upright seat: closed, the seat's own
   vertices first, its volume and box what its triangles say, and about
   thickness x area. */
static void solid_is_closed_and_measured(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_UPRIGHT);
  seat_result_t* r = grid_seat(ctx, body, SEAT_MODEL_ADVANCED);
  seat_copy seat = read_seat(r);
  seat_solid_t* solid = NULL;
  expect_status(ctx, seat_solid_create(ctx, r, NULL, &solid), SEAT_OK, NULL);
  solid_copy c = read_solid(solid);
  assert_true(c.s.thickness == 0.01);
  assert_int_equal(c.s.faces_left_out, 0);
  assert_int_equal(c.s.vertex_count, 2 * seat.grid_vertices);
  const uint64_t boundary_edges = 2ull * (seat.rows + seat.cols);
  assert_int_equal(c.s.triangle_count, 4ull * seat.rows * seat.cols + 2 * boundary_edges);
  assert_memory_equal(c.v, seat.vertices, sizeof(double) * 3 * seat.grid_vertices);
  check_closed(&c);
  const double volume = enclosed_volume(&c);
  assert_true(volume > 0); /* facing out */
  assert_true(fabs(volume - c.s.volume) <= 1e-9 * volume);
  const double ratio = volume / (c.s.thickness * surface_area(&seat));
  if (!(ratio > 0.9 && ratio < 1.5)) fail_msg("volume / (thickness x area) = %.3f", ratio);
  for (uint64_t i = 0; i < c.s.vertex_count; ++i)
    for (int k = 0; k < 3; ++k) {
      assert_true(c.v[3 * i + k] >= c.s.bbox_min[k] && c.v[3 * i + k] <= c.s.bbox_max[k]);
    }
  /* away from the body: the offset of the seat face's vertices is lower */
  for (uint32_t f = 0; f < seat.rows * seat.cols; ++f) {
    if (seat.faces[f].part != SEAT_ROW_SEAT) continue;
    const uint32_t v = seat.quads[4 * f];
    assert_true(c.v[3 * (seat.grid_vertices + v) + 2] < c.v[3 * v + 2] - 0.005);
  }
  seat_solid_t* again = make_solid(ctx, r, 0.01);
  solid_copy d = read_solid(again);
  assert_memory_equal(c.v, d.v, sizeof(double) * 3 * c.s.vertex_count); /* deterministic */
  free_solid(&d);
  seat_solid_destroy(again);
  seat_result_destroy(r); /* the solid does not refer to the result */
  solid_copy e = read_solid(solid);
  assert_memory_equal(c.v, e.v, sizeof(double) * 3 * c.s.vertex_count);
  free_solid(&e);
  free_solid(&c);
  free_seat(&seat);
  seat_solid_destroy(solid);
  seat_body_destroy(body);
}

/* Too thick for the surface's curvature: refused with the largest that
   works, which seat_solid_max_thickness gives too and which is accepted. */
static void too_thick_is_refused_with_the_largest(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_UPRIGHT);
  seat_result_t* r = grid_seat(ctx, body, SEAT_MODEL_ADVANCED);
  seat_solid_params_t p;
  seat_solid_params_init(&p);
  p.thickness = 0.2;
  seat_solid_t* s = (seat_solid_t*)&p; /* must come back NULL */
  expect_status(ctx, seat_solid_create(ctx, r, &p, &s), SEAT_ERR_OUT_OF_RANGE,
                "the largest that works is ");
  assert_null(s);
  const char* message = seat_context_last_error(ctx);
  assert_non_null(strstr(message, "smallest radius of curvature"));
  const double named = strtod(strstr(message, "works is ") + strlen("works is "), NULL);
  double largest = 0;
  expect_status(ctx, seat_solid_max_thickness(ctx, r, &largest), SEAT_OK, NULL);
  assert_true(largest == named);
  assert_true(largest > 0.005 && largest < 0.2); /* 25 mm */
  seat_solid_t* made = make_solid(ctx, r, largest);
  seat_solid_destroy(made);
  seat_result_destroy(r);
  seat_body_destroy(body);
}

/* The params: a thickness that is not a number, negative, unknown flags,
   reserved bytes, the struct size, NULLs. */
static void params_are_checked(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_UPRIGHT);
  seat_result_t* r = grid_seat(ctx, body, SEAT_MODEL_ADVANCED);
  seat_solid_params_t p;
  seat_solid_t* s = NULL;
  seat_solid_params_init(&p);
  p.thickness = NAN;
  expect_status(ctx, seat_solid_create(ctx, r, &p, &s), SEAT_ERR_NOT_FINITE,
                "thickness is not finite");
  p.thickness = INFINITY;
  expect_status(ctx, seat_solid_create(ctx, r, &p, &s), SEAT_ERR_NOT_FINITE, "thickness");
  p.thickness = -0.001;
  expect_status(ctx, seat_solid_create(ctx, r, &p, &s), SEAT_ERR_OUT_OF_RANGE,
                "thickness -0.001 is negative");
  seat_solid_params_init(&p);
  p.flags = 1;
  expect_status(ctx, seat_solid_create(ctx, r, &p, &s), SEAT_ERR_INVALID_ARGUMENT, "flags");
  seat_solid_params_init(&p);
  p.reserved[5] = 1;
  expect_status(ctx, seat_solid_create(ctx, r, &p, &s), SEAT_ERR_INVALID_ARGUMENT, "reserved[5]");
  seat_solid_params_init(&p);
  p.struct_size = 4;
  expect_status(ctx, seat_solid_create(ctx, r, &p, &s), SEAT_ERR_INVALID_ARGUMENT, "struct_size");
  seat_solid_params_init(&p);
  expect_status(ctx, seat_solid_create(ctx, NULL, &p, &s), SEAT_ERR_INVALID_ARGUMENT,
                "result is NULL");
  expect_status(ctx, seat_solid_create(ctx, r, &p, NULL), SEAT_ERR_INVALID_ARGUMENT, "out is NULL");
  expect_status(ctx, seat_solid_max_thickness(ctx, r, NULL), SEAT_ERR_INVALID_ARGUMENT,
                "thickness is NULL");
  assert_null(s);
  seat_solid_destroy(NULL);
  seat_solid_stats_t stats;
  stats.struct_size = 8;
  s = make_solid(ctx, r, 0.005);
  assert_int_equal(seat_solid_stats(s, &stats), SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_solid_stats(NULL, &stats), SEAT_ERR_INVALID_ARGUMENT);
  uint32_t few[3];
  uint64_t n = 0;
  assert_int_equal(seat_solid_copy_triangles(s, few, 3, &n), SEAT_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(seat_solid_copy_vertices(NULL, NULL, 0, &n), SEAT_ERR_INVALID_ARGUMENT);
  seat_solid_destroy(s);
  seat_result_destroy(r);
  seat_body_destroy(body);
}

/* In the body's units and axes: the manikin in millimetres, Y up, facing
   +Z, takes its thickness in millimetres and hands back millimetres. */
static void solid_is_in_the_bodys_units(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* mm = seat_test_manikin_mm(ctx);
  seat_result_t* r = grid_seat(ctx, mm, SEAT_MODEL_ADVANCED);
  seat_copy seat = read_seat(r);
  seat_solid_t* s = make_solid(ctx, r, 10);
  solid_copy c = read_solid(s);
  assert_true(c.s.thickness == 10);
  assert_memory_equal(c.v, seat.vertices, sizeof(double) * 3 * seat.grid_vertices);
  check_closed(&c);
  assert_true(enclosed_volume(&c) > 0); /* the axes are a rotation: still facing out */
  const double ratio = c.s.volume / (10 * surface_area(&seat));
  assert_true(ratio > 0.9 && ratio < 1.5);
  /* the seat face's offsets lie below it along the caller's up, +Y */
  for (uint32_t f = 0; f < seat.rows * seat.cols; ++f) {
    if (seat.faces[f].part != SEAT_ROW_SEAT) continue;
    const uint32_t v = seat.quads[4 * f];
    assert_true(c.v[3 * (seat.grid_vertices + v) + 1] < c.v[3 * v + 1] - 5);
  }
  seat_solid_params_t p;
  seat_solid_params_init(&p);
  p.thickness = 200; /* mm */
  seat_solid_t* none = NULL;
  expect_status(ctx, seat_solid_create(ctx, r, &p, &none), SEAT_ERR_OUT_OF_RANGE,
                "thickness 200 is more than");
  free_solid(&c);
  free_seat(&seat);
  seat_solid_destroy(s);
  seat_result_destroy(r);
  seat_body_destroy(mm);
}

/* The initial model's armrests are faces outside the grid, left out of the
   solid and counted; the strip alone is thickened. */
static void armrests_outside_the_grid_are_left_out(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_FOREARMS_ON_ARMRESTS);
  seat_result_t* r = grid_seat(ctx, body, SEAT_MODEL_INITIAL);
  seat_copy seat = read_seat(r);
  assert_int_equal(seat.extra_face_count, 4);
  seat_solid_t* s = make_solid(ctx, r, 0.01);
  solid_copy c = read_solid(s);
  assert_int_equal(c.s.faces_left_out, 4);
  assert_int_equal(c.s.vertex_count, 2 * seat.grid_vertices);
  check_closed(&c);
  free_solid(&c);
  free_seat(&seat);
  seat_solid_destroy(s);
  seat_result_destroy(r);
  seat_body_destroy(body);
}

/* A fitted seat's solid thickens the smooth surface (seat.h): its vertices
   first, at the largest thickness it takes up to 10 mm, closed. */
static void fitted_surface_is_what_is_thickened(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_UPRIGHT);
  seat_result_t* r = seat_test_generate(ctx, body, SEAT_MODEL_ADVANCED);
  seat_metrics_t m;
  m.struct_size = sizeof m;
  assert_int_equal(seat_result_metrics(r, &m), SEAT_OK);
  assert_true(m.surface_status == SEAT_SURFACE_FITTED || m.surface_status == SEAT_SURFACE_REFITTED);
  uint64_t n = 0;
  assert_int_equal(seat_result_copy_surface_vertices(r, NULL, 0, &n), SEAT_OK);
  double largest = 0;
  assert_int_equal(seat_solid_max_thickness(ctx, r, &largest), SEAT_OK);
  assert_true(largest > 0.001);
  seat_solid_t* solid = make_solid(ctx, r, largest < 0.01 ? 0.99 * largest : 0.01);
  solid_copy c = read_solid(solid);
  check_closed(&c);
  assert_int_equal(c.s.vertex_count, 2 * (n / 3));
  free_solid(&c);
  seat_solid_destroy(solid);
  seat_result_destroy(r);
  seat_body_destroy(body);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(solid_is_closed_and_measured),
      cmocka_unit_test(too_thick_is_refused_with_the_largest),
      cmocka_unit_test(params_are_checked),
      cmocka_unit_test(solid_is_in_the_bodys_units),
      cmocka_unit_test(armrests_outside_the_grid_are_left_out),
      cmocka_unit_test(fitted_surface_is_what_is_thickened),
  };
  return cmocka_run_group_tests(tests, seat_test_setup_ctx, seat_test_teardown_ctx);
}
