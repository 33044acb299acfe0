/* The seat does not depend on where the body lies or which axes the host
   declares (docs/frames.md, "Precision"; docs/stability.md): the same body
   moved 1e4 .. 1e7 m from the origin (f64 input) and the same body turned by
   the host into each of the 24 right-handed axis pairs give the same seat in
   the body's own frame, to 1e-9 of the body's size. Through seat.h only. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "support/body_arrays.h"
#include "support/test_bodies.h"

static const int32_t kPoses[] = {SEAT_POSE_UPRIGHT, SEAT_POSE_ASYMMETRIC_LEGS,
                                 SEAT_POSE_FOREARMS_ON_ARMRESTS};
static const double kTolerance = 1e-9; /* of the body's size */

static size_t pose_count(void) { return seat_test_quick() ? 1 : sizeof kPoses / sizeof kPoses[0]; }

static double body_size(const body_arrays* b) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (uint64_t i = 0; i < b->vertex_count; ++i) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = fmin(lo[a], b->positions[3 * i + a]);
      hi[a] = fmax(hi[a], b->positions[3 * i + a]);
    }
  }
  return fmax(fmax(hi[0] - lo[0], hi[1] - lo[1]), hi[2] - lo[2]);
}

/* The same decisions, every vertex (taken back into the reference's frame
   by `back`) within the tolerance of the reference's, and the metrics within
   metric_tolerance of theirs. */
static void assert_same_seat(const seat_copy* ref, const seat_copy* got,
                             void (*back)(double*, const void*), const void* arg, double size,
                             double metric_tolerance, const char* what) {
  if (got->rows != ref->rows || got->cols != ref->cols || got->m.structure != ref->m.structure) {
    fail_msg("%s: grid %ux%u structure 0x%x, reference %ux%u 0x%x", what, got->rows, got->cols,
             got->m.structure, ref->rows, ref->cols, ref->m.structure);
  }
  double worst = 0;
  for (uint64_t i = 0; i < ref->grid_vertices; ++i) {
    double x[3];
    memcpy(x, got->vertices + 3 * i, sizeof x);
    back(x, arg);
    for (int a = 0; a < 3; ++a) worst = fmax(worst, fabs(x[a] - ref->vertices[3 * i + a]));
  }
  if (!(worst <= kTolerance * size)) {
    fail_msg("%s: a seat vertex differs by %.3g m (%.3g of the body's size)", what, worst,
             worst / size);
  }
  const double metrics[][2] = {{ref->m.total_support, got->m.total_support},
                               {ref->m.supported_weight_share, got->m.supported_weight_share},
                               {ref->m.contact_mean_pressure_pa, got->m.contact_mean_pressure_pa},
                               {ref->m.visual_error_after, got->m.visual_error_after}};
  for (size_t k = 0; k < sizeof metrics / sizeof metrics[0]; ++k) {
    const double a = metrics[k][0], b = metrics[k][1];
    if (!(fabs(a - b) <= metric_tolerance * fabs(a))) {
      fail_msg("%s: metric %zu is %.17g, reference %.17g", what, k, b, a);
    }
  }
}

static void add_offset(double* p, const void* arg) {
  const double* o = arg;
  for (int a = 0; a < 3; ++a) p[a] += o[a];
}

static void remove_offset(double* p, const void* arg) {
  const double* o = arg;
  for (int a = 0; a < 3; ++a) p[a] -= o[a];
}

/* The moved body's f64 coordinates are rounded to the offset's precision
   (2e-9 m at 1e7 m); the reference is that same rounded body taken back to
   the origin, exactly, so the two describe one geometry. */
static void far_from_the_origin_gives_the_same_seat(void** state) {
  seat_context_t* ctx = *state;
  static const double kOffsets[] = {1e4, 1e5, 1e6, 1e7};
  for (size_t i = 0; i < pose_count(); ++i) {
    body_arrays base = ba_manikin(ctx, kPoses[i], 0, 1.75, 75, 3000);
    const double size = body_size(&base);
    for (size_t k = 0; k < sizeof kOffsets / sizeof kOffsets[0]; ++k) {
      const double offset[3] = {kOffsets[k], -0.7 * kOffsets[k], 0.4 * kOffsets[k]};
      body_arrays far = ba_copy(&base);
      ba_map_points(&far, add_offset, offset);
      body_arrays near = ba_copy(&far);
      ba_map_points(&near, remove_offset, offset);
      seat_body_t* a = ba_create(ctx, &near, 0, 0, 0);
      seat_body_t* b = ba_create(ctx, &far, 0, 0, 0);
      seat_copy ref = ba_seat(ctx, a, NULL), got = ba_seat(ctx, b, NULL);
      char what[96];
      snprintf(what, sizeof what, "%s at %g m", seat_pose_name(kPoses[i]), kOffsets[k]);
      assert_same_seat(&ref, &got, remove_offset, offset, size, kTolerance, what);
      free_seat(&ref);
      free_seat(&got);
      seat_body_destroy(a);
      seat_body_destroy(b);
      ba_free(&far);
      ba_free(&near);
    }
    ba_free(&base);
  }
}

typedef struct {
  double up[3], forward[3];
} axes;

/* caller = x (-forward) + y (up x -forward) + z up, as docs/frames.md has
   it, the way a host turns its data: with a matrix from cos and sin, whose
   zeros are cos(pi / 2) = 6e-17, not 0. */
static void to_caller(double* p, const void* arg) {
  const axes* f = arg;
  const double x[3] = {-f->forward[0], -f->forward[1], -f->forward[2]};
  const double y[3] = {f->up[1] * x[2] - f->up[2] * x[1], f->up[2] * x[0] - f->up[0] * x[2],
                       f->up[0] * x[1] - f->up[1] * x[0]};
  const double* columns[3] = {x, y, f->up};
  const double zero = cos(2 * atan(1.0));
  double c[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    for (int k = 0; k < 3; ++k) c[a] += p[k] * (columns[k][a] != 0 ? columns[k][a] : zero);
  }
  memcpy(p, c, sizeof c);
}

static void to_internal(double* p, const void* arg) {
  const axes* f = arg;
  const double x[3] = {-f->forward[0], -f->forward[1], -f->forward[2]};
  const double y[3] = {f->up[1] * x[2] - f->up[2] * x[1], f->up[2] * x[0] - f->up[0] * x[2],
                       f->up[0] * x[1] - f->up[1] * x[0]};
  const double q[3] = {p[0] * x[0] + p[1] * x[1] + p[2] * x[2],
                       p[0] * y[0] + p[1] * y[1] + p[2] * y[2],
                       p[0] * f->up[0] + p[1] * f->up[1] + p[2] * f->up[2]};
  memcpy(p, q, sizeof q);
}

static void every_axis_pair_gives_the_same_seat(void** state) {
  seat_context_t* ctx = *state;
  for (size_t i = 0; i < pose_count(); ++i) {
    body_arrays base = ba_manikin(ctx, kPoses[i], 0, 1.75, 75, 3000);
    const double size = body_size(&base);
    seat_body_t* z_up = ba_create(ctx, &base, 0, 0, 0);
    seat_copy ref = ba_seat(ctx, z_up, NULL);
    int pairs = 0;
    for (int32_t up = SEAT_AXIS_POS_X; up <= SEAT_AXIS_NEG_Z; ++up) {
      for (int32_t fw = SEAT_AXIS_POS_X; fw <= SEAT_AXIS_NEG_Z; ++fw) {
        if ((up - 1) / 2 == (fw - 1) / 2) continue; /* parallel axes */
        axes f;
        tb_axis(up, f.up);
        tb_axis(fw, f.forward);
        body_arrays turned = ba_copy(&base);
        ba_map_points(&turned, to_caller, &f);
        seat_body_t* body = ba_create(ctx, &turned, up, fw, 0);
        seat_copy got = ba_seat(ctx, body, NULL);
        char what[96];
        snprintf(what, sizeof what, "%s, up %d forward %d", seat_pose_name(kPoses[i]), up, fw);
        assert_same_seat(&ref, &got, to_internal, &f, size, kTolerance, what);
        free_seat(&got);
        seat_body_destroy(body);
        ba_free(&turned);
        ++pairs;
      }
    }
    assert_int_equal(pairs, 24);
    free_seat(&ref);
    seat_body_destroy(z_up);
    ba_free(&base);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(far_from_the_origin_gives_the_same_seat),
      cmocka_unit_test(every_axis_pair_gives_the_same_seat),
  };
  return cmocka_run_group_tests(tests, seat_test_setup_ctx, seat_test_teardown_ctx);
}
