/* The elastic bed's contact pressure per vertex (seat.h, "contact pressure
   per vertex", since 0.7.0): on the body it sums to the contact load and
   peaks at the contact peak; on the seat it is a mean of the body's, 0 where
   nothing presses. Through seat.h only. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "support/expect.h"
#include "support/seat_copy.h"

typedef struct {
  uint64_t vertices;
  double* positions;
  double* area; /* a third of the triangles around each vertex, in m^2 */
} body_copy;

static body_copy read_body(const seat_body_t* body, double units_per_metre) {
  body_copy b;
  uint64_t n = 0, nt = 0;
  assert_int_equal(seat_body_copy_positions(body, NULL, 0, &n), SEAT_OK);
  assert_int_equal(seat_body_copy_triangles(body, NULL, 0, &nt), SEAT_OK);
  b.vertices = n / 3;
  b.positions = malloc(sizeof(double) * n);
  uint32_t* t = malloc(sizeof(uint32_t) * nt);
  assert_int_equal(seat_body_copy_positions(body, b.positions, n, &n), SEAT_OK);
  assert_int_equal(seat_body_copy_triangles(body, t, nt, &nt), SEAT_OK);
  b.area = calloc(b.vertices, sizeof(double));
  for (uint64_t i = 0; i < nt; i += 3) {
    const double* p[3] = {b.positions + 3 * t[i], b.positions + 3 * t[i + 1],
                          b.positions + 3 * t[i + 2]};
    double u[3], w[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = (p[1][k] - p[0][k]) / units_per_metre;
      w[k] = (p[2][k] - p[0][k]) / units_per_metre;
    }
    const double c[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                         u[0] * w[1] - u[1] * w[0]};
    const double third = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / 6;
    for (int k = 0; k < 3; ++k) b.area[t[i + k]] += third;
  }
  free(t);
  return b;
}

static double* copy_pressure(const seat_result_t* r, int seat, uint64_t* count) {
  seat_status_t (*copy)(const seat_result_t*, double*, uint64_t, uint64_t*) =
      seat ? seat_result_copy_seat_contact_pressure : seat_result_copy_body_contact_pressure;
  assert_int_equal(copy(r, NULL, 0, count), SEAT_OK);
  double* p = seat_copy_block(sizeof(double) * *count);
  uint64_t written = 0;
  assert_int_equal(copy(r, p, *count, &written), SEAT_OK);
  assert_int_equal(written, *count);
  return p;
}

/* The body's pressures are the bed's: their peak is the peak, pressure x
   area sums to the load, and they are 0 or positive. */
static void body_pressure_is_the_beds(void** state) {
  seat_context_t* ctx = *state;
  const int32_t poses[] = {SEAT_POSE_UPRIGHT, SEAT_POSE_RECLINED_120, SEAT_POSE_CROSSED_LEGS};
  for (size_t i = 0; i < sizeof poses / sizeof poses[0]; ++i) {
    seat_body_t* body = seat_test_manikin(ctx, poses[i]);
    seat_result_t* r = seat_test_generate(ctx, body, SEAT_MODEL_ADVANCED);
    seat_copy c = read_seat(r);
    body_copy b = read_body(body, 1);
    uint64_t n = 0;
    double* p = copy_pressure(r, 0, &n);
    assert_int_equal(n, b.vertices);
    double peak = 0, load = 0;
    uint64_t loaded = 0;
    for (uint64_t v = 0; v < n; ++v) {
      assert_true(p[v] >= 0);
      peak = fmax(peak, p[v]);
      load += p[v] * b.area[v];
      loaded += p[v] > 0;
    }
    assert_true(peak == c.m.contact_peak_pressure_pa);
    if (!(fabs(load - c.m.contact_load_n) <= 1e-9 * c.m.contact_load_n))
      fail_msg("%s: pressure x area sums to %.9g N, the load is %.9g N", seat_pose_name(poses[i]),
               load, c.m.contact_load_n);
    assert_true(loaded > 200); /* the buttocks and thighs at least */
    free(p);
    free(b.positions);
    free(b.area);
    free_seat(&c);
    seat_result_destroy(r);
    seat_body_destroy(body);
  }
}

/* The seat's pressures: one a seat vertex, a mean of the body's (so within
   their range), positive under the body and 0 on the floor. */
static void seat_pressure_is_a_mean_of_the_bodys(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_UPRIGHT);
  seat_result_t* r = seat_test_generate(ctx, body, SEAT_MODEL_ADVANCED);
  seat_copy c = read_seat(r);
  uint64_t n = 0;
  double* p = copy_pressure(r, 1, &n);
  assert_int_equal(n, c.grid_vertices + c.extra_vertex_count);
  /* the outer ring lies on the floor (its first vertex); a fitted surface's
     control cage may dip below it inside the ring (seat.h) */
  const double floor_z = c.vertices[2];
  double back_x = -INFINITY, peak = 0;
  for (uint64_t v = 0; v < c.grid_vertices; ++v)
    if (fabs(c.vertices[3 * v + 2] - floor_z) < 1e-9) back_x = fmax(back_x, c.vertices[3 * v]);
  uint64_t loaded = 0, back_floor = 0;
  for (uint64_t v = 0; v < n; ++v) {
    assert_true(p[v] >= 0);
    peak = fmax(peak, p[v]);
    loaded += p[v] > 0;
    /* the ground ring's back edge, on the floor behind the person */
    if (fabs(c.vertices[3 * v + 2] - floor_z) < 1e-9 && c.vertices[3 * v] > back_x - 1e-9) {
      assert_true(p[v] == 0);
      ++back_floor;
    }
  }
  assert_true(back_floor >= 2);
  assert_true(peak <= c.m.contact_peak_pressure_pa);
  assert_true(peak > 0.25 * c.m.contact_peak_pressure_pa); /* 6.2 of 12.3 kPa */
  assert_true(loaded >= 10 && loaded < n / 2);
  /* The seat face's vertices carry the buttocks: some of them are loaded. */
  int seat_face_loaded = 0;
  for (uint32_t f = 0; f < c.rows * c.cols; ++f) {
    if (c.faces[f].part != SEAT_ROW_SEAT) continue;
    for (int k = 0; k < 4; ++k) seat_face_loaded |= p[c.quads[4 * f + k]] > 0;
  }
  assert_true(seat_face_loaded);
  free(p);
  free_seat(&c);
  seat_result_destroy(r);
  seat_body_destroy(body);
}

/* The initial model's armrests lie outside the grid, where the bed does not
   rest the body: their vertices get 0, after the grid's. */
static void faces_outside_the_grid_get_zero(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_FOREARMS_ON_ARMRESTS);
  seat_result_t* r = seat_test_generate(ctx, body, SEAT_MODEL_INITIAL);
  seat_copy c = read_seat(r);
  assert_true(c.extra_vertex_count > 0);
  uint64_t n = 0;
  double* p = copy_pressure(r, 1, &n);
  assert_int_equal(n, c.grid_vertices + c.extra_vertex_count);
  double grid_peak = 0;
  for (uint64_t v = 0; v < c.grid_vertices; ++v) grid_peak = fmax(grid_peak, p[v]);
  assert_true(grid_peak > 0);
  for (uint64_t v = c.grid_vertices; v < n; ++v) assert_true(p[v] == 0);
  free(p);
  free_seat(&c);
  seat_result_destroy(r);
  seat_body_destroy(body);
}

/* Pa whatever the body's units: the manikin in millimetres, Y up, gives the
   same pressures as in metres, up to the fit's rounding. */
static void pressure_is_in_pascals_in_any_units(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* mm = seat_test_manikin_mm(ctx);
  seat_result_t* r = seat_test_generate(ctx, mm, SEAT_MODEL_ADVANCED);
  seat_copy c = read_seat(r);
  body_copy b = read_body(mm, 1000);
  uint64_t n = 0;
  double* p = copy_pressure(r, 0, &n);
  double load = 0, peak = 0;
  for (uint64_t v = 0; v < n; ++v) {
    load += p[v] * b.area[v];
    peak = fmax(peak, p[v]);
  }
  assert_true(fabs(load - c.m.contact_load_n) <= 1e-9 * c.m.contact_load_n);
  assert_true(peak == c.m.contact_peak_pressure_pa);
  assert_true(peak > 5000 && peak < 30000); /* Pa, not Pa per mm^2 */
  free(p);
  free(b.positions);
  free(b.area);
  free_seat(&c);
  seat_result_destroy(r);
  seat_body_destroy(mm);
}

static void copy_outs_check_their_arguments(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_UPRIGHT);
  seat_result_t* r = seat_test_generate(ctx, body, SEAT_MODEL_ADVANCED);
  double few[4];
  uint64_t n = 0;
  assert_int_equal(seat_result_copy_body_contact_pressure(NULL, few, 4, &n),
                   SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_result_copy_seat_contact_pressure(NULL, NULL, 0, &n),
                   SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_result_copy_body_contact_pressure(r, NULL, 0, NULL),
                   SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_result_copy_body_contact_pressure(r, few, 4, &n),
                   SEAT_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(seat_result_copy_seat_contact_pressure(r, few, 4, &n),
                   SEAT_ERR_BUFFER_TOO_SMALL);
  assert_true(n > 4);
  seat_result_destroy(r);
  seat_body_destroy(body);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(body_pressure_is_the_beds),
      cmocka_unit_test(seat_pressure_is_a_mean_of_the_bodys),
      cmocka_unit_test(faces_outside_the_grid_get_zero),
      cmocka_unit_test(pressure_is_in_pascals_in_any_units),
      cmocka_unit_test(copy_outs_check_their_arguments),
  };
  return cmocka_run_group_tests(tests, seat_test_setup_ctx, seat_test_teardown_ctx);
}
