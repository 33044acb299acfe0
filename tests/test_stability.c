/* The seat is a continuous function of the body (docs/stability.md): moving
   the body by 1 um or turning it by 0.001 or 0.1 degrees about its pelvis
   moves no seat vertex, taken back into the body's frame, by more than ten
   times the largest move of a body vertex (plus a nanometre of rounding),
   and no decision (rows, structure, plane methods) flips. A few library
   poses at the manikin's lowest resolution; `seat bench-stability` runs the
   whole library and the fixtures. Through seat.h only. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "support/body_arrays.h"

static const double kTarget = 10.0;   /* seat move over body move */
static const double kRounding = 1e-9; /* m */

typedef struct {
  double r[3][3];
  double pivot[3], t[3];
} motion;

static void apply(double* p, const void* arg) {
  const motion* m = arg;
  const double d[3] = {p[0] - m->pivot[0], p[1] - m->pivot[1], p[2] - m->pivot[2]};
  for (int a = 0; a < 3; ++a)
    p[a] = m->pivot[a] + m->r[a][0] * d[0] + m->r[a][1] * d[1] + m->r[a][2] * d[2] + m->t[a];
}

/* pivot + R^T (x - pivot - t) */
static void back(const motion* m, const double* x, double* out) {
  double d[3];
  for (int a = 0; a < 3; ++a) d[a] = x[a] - m->pivot[a] - m->t[a];
  for (int a = 0; a < 3; ++a)
    out[a] = m->pivot[a] + m->r[0][a] * d[0] + m->r[1][a] * d[1] + m->r[2][a] * d[2];
}

/* Rodrigues' rotation about the unit axis k; a translation along a
   direction on no axis (0.8, 0.48, 0.36 is unit). */
static motion make_motion(const double pivot[3], double degrees, double translation) {
  motion m;
  memset(&m, 0, sizeof m);
  const double k[3] = {0.0, 0.6, 0.8}, dir[3] = {0.8, 0.48, 0.36};
  const double th = degrees * 3.14159265358979323846 / 180.0;
  const double c = cos(th), s = sin(th), v = 1 - c;
  const double r[3][3] = {
      {c + v * k[0] * k[0], v * k[0] * k[1] - s * k[2], v * k[0] * k[2] + s * k[1]},
      {v * k[0] * k[1] + s * k[2], c + v * k[1] * k[1], v * k[1] * k[2] - s * k[0]},
      {v * k[0] * k[2] - s * k[1], v * k[1] * k[2] + s * k[0], c + v * k[2] * k[2]}};
  memcpy(m.r, r, sizeof r);
  memcpy(m.pivot, pivot, sizeof m.pivot);
  for (int a = 0; a < 3; ++a) m.t[a] = translation * dir[a];
  return m;
}

/* The largest distance a body vertex moves. */
static double body_move(const body_arrays* a, const body_arrays* b) {
  double worst = 0;
  for (uint64_t i = 0; i < a->vertex_count; ++i) {
    const double* p = a->positions + 3 * i;
    const double* q = b->positions + 3 * i;
    worst = fmax(worst, sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                             (p[2] - q[2]) * (p[2] - q[2])));
  }
  return worst;
}

static void assert_same_decisions(const seat_copy* a, const seat_copy* b, const char* what) {
  if (a->rows != b->rows || a->cols != b->cols || a->m.structure != b->m.structure ||
      a->m.rows != b->m.rows || a->plane_count != b->plane_count) {
    fail_msg("%s: the seat's structure flipped (grid %ux%u -> %ux%u, structure 0x%x -> 0x%x)", what,
             a->rows, a->cols, b->rows, b->cols, a->m.structure, b->m.structure);
  }
  for (uint64_t p = 0; p < a->plane_count; ++p) {
    if (a->planes[p].method != b->planes[p].method)
      fail_msg("%s: plane %llu's method flipped", what, (unsigned long long)p);
  }
}

static void check_motion(seat_context_t* ctx, const body_arrays* base, const seat_copy* ref,
                         double degrees, double translation, const char* pose) {
  const motion m = make_motion(base->pelvis, degrees, translation);
  body_arrays moved = ba_copy(base);
  ba_map_points(&moved, apply, &m);
  const double e = body_move(base, &moved);
  seat_body_t* body = ba_create(ctx, &moved, 0, 0, 0);
  seat_copy got = ba_seat(ctx, body, NULL);
  char what[128];
  snprintf(what, sizeof what, "%s turned %g degrees, moved %g m", pose, degrees, translation);
  assert_same_decisions(ref, &got, what);
  double worst = 0;
  for (uint64_t i = 0; i < ref->grid_vertices; ++i) {
    double x[3];
    back(&m, got.vertices + 3 * i, x);
    const double* y = ref->vertices + 3 * i;
    worst = fmax(worst, sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                             (x[2] - y[2]) * (x[2] - y[2])));
  }
  if (!(worst <= kTarget * e + kRounding)) {
    fail_msg("%s: a seat vertex moved %.3g m, %.3g times the body's %.3g m", what, worst, worst / e,
             e);
  }
  free_seat(&got);
  seat_body_destroy(body);
  ba_free(&moved);
}

static void small_motions_move_the_seat_a_little(void** state) {
  seat_context_t* ctx = *state;
  static const int32_t kPoses[] = {SEAT_POSE_UPRIGHT, SEAT_POSE_SLOUCHED, SEAT_POSE_RECLINED_120,
                                   SEAT_POSE_HIGH_STOOL_DANGLING};
  const size_t poses = seat_test_quick() ? 2 : sizeof kPoses / sizeof kPoses[0];
  for (size_t i = 0; i < poses; ++i) {
    body_arrays base = ba_manikin(ctx, kPoses[i], 0, 1.75, 75, SEAT_MANIKIN_VERTICES_MIN);
    seat_body_t* body = ba_create(ctx, &base, 0, 0, 0);
    seat_copy ref = ba_seat(ctx, body, NULL);
    const char* name = seat_pose_name(kPoses[i]);
    check_motion(ctx, &base, &ref, 0.0, 1e-6, name);
    check_motion(ctx, &base, &ref, 0.001, 0.0, name);
    check_motion(ctx, &base, &ref, 0.1, 0.0, name);
    free_seat(&ref);
    seat_body_destroy(body);
    ba_free(&base);
  }
}

/* SplitMix64 (Steele, Lea & Flood 2014), to [-1, 1): the noise of
   `seat bench-stability`. */
static double noise(uint64_t* state) {
  uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return 2.0 * (double)(z >> 11) / 9007199254740992.0 - 1.0;
}

/* 1 um of noise on every vertex of the manikin upright (1.75 m, 75 kg, its
   default resolution) moves no seat coordinate by more than ten times the
   largest body move, and flips no decision. Before the parent row's plane
   became a start of the smooth search (docs/stability.md, "Noise, traced
   again") it moved one by 37.9 mm, 2.2e4 times: a back row's better
   optimum, parallel to its parent's plane, was found only when RANSAC's
   winning sample fell into it, which the noise decided. */
static void noise_on_every_vertex_moves_the_seat_a_little(void** state) {
  seat_context_t* ctx = *state;
  seat_manikin_params_t p;
  seat_manikin_params_init(&p);
  body_arrays base = ba_manikin(ctx, SEAT_POSE_UPRIGHT, 0, 1.75, 75, p.target_vertices);
  seat_body_t* body = ba_create(ctx, &base, 0, 0, 0);
  seat_copy ref = ba_seat(ctx, body, NULL);
  seat_body_destroy(body);
  body_arrays noisy = ba_copy(&base);
  uint64_t seed = 0x5eed;
  for (uint64_t i = 0; i < 3 * noisy.vertex_count; ++i) noisy.positions[i] += 1e-6 * noise(&seed);
  const double e = body_move(&base, &noisy);
  body = ba_create(ctx, &noisy, 0, 0, 0);
  seat_copy got = ba_seat(ctx, body, NULL);
  assert_same_decisions(&ref, &got, "upright with 1 um of noise");
  double worst = 0;
  for (uint64_t i = 0; i < 3 * ref.grid_vertices; ++i)
    worst = fmax(worst, fabs(got.vertices[i] - ref.vertices[i]));
  if (!(worst <= kTarget * e + kRounding))
    fail_msg("1 um of noise moved a seat coordinate %.3g m, %.3g times the body's %.3g m", worst,
             worst / e, e);
  free_seat(&got);
  free_seat(&ref);
  seat_body_destroy(body);
  ba_free(&noisy);
  ba_free(&base);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(small_motions_move_the_seat_a_little),
      cmocka_unit_test(noise_on_every_vertex_moves_the_seat_a_little),
  };
  return cmocka_run_group_tests(tests, seat_test_setup_ctx, seat_test_teardown_ctx);
}
