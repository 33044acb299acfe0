/* The penetration a host sees (docs/metrics.md, "Penetration"): the seat
   handed out, split into triangles, and every body vertex measured against
   its nearest triangle the way a host's own check does it: a vertex whose
   nearest point lies inside a triangle's face and behind it by more than
   the softness cuts the seat into the body. The library's seat has none,
   and its metrics say so. Through seat.h only, on the built-in manikin. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/expect.h"

#define SOFTNESS 0.03 /* m: seat_generate's default for the pelvis and thighs */

typedef struct {
  double a[3], b[3], c[3];
} triangle_t;

static void sub3(const double* p, const double* q, double* out) {
  for (int i = 0; i < 3; ++i) out[i] = p[i] - q[i];
}
static double dot3(const double* p, const double* q) {
  return p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
}

/* The squared distance from p to t, and whether its nearest point is
   inside the face (not on an edge or corner); *height: p's signed distance
   to t's plane along its right-hand-rule normal. */
static double nearest_on(const triangle_t* t, const double* p, int* in_face, double* height) {
  double ab[3], ac[3], ap[3], n[3];
  sub3(t->b, t->a, ab);
  sub3(t->c, t->a, ac);
  sub3(p, t->a, ap);
  n[0] = ab[1] * ac[2] - ab[2] * ac[1];
  n[1] = ab[2] * ac[0] - ab[0] * ac[2];
  n[2] = ab[0] * ac[1] - ab[1] * ac[0];
  const double nn = dot3(n, n);
  *in_face = 0;
  *height = 0;
  if (!(nn > 0)) return INFINITY;
  *height = dot3(ap, n) / sqrt(nn);
  /* Barycentric coordinates of p's projection. */
  const double d00 = dot3(ab, ab), d01 = dot3(ab, ac), d11 = dot3(ac, ac);
  const double d20 = dot3(ap, ab), d21 = dot3(ap, ac), den = d00 * d11 - d01 * d01;
  const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  if (v >= 0 && w >= 0 && v + w <= 1) {
    *in_face = 1;
    return *height * *height;
  }
  /* Outside the face: the nearest point is on one of the edges. */
  const double* corner[3] = {t->a, t->b, t->c};
  double best = INFINITY;
  for (int e = 0; e < 3; ++e) {
    const double* s = corner[e];
    const double* f = corner[(e + 1) % 3];
    double sf[3], sp[3];
    sub3(f, s, sf);
    sub3(p, s, sp);
    double u = dot3(sp, sf) / dot3(sf, sf);
    u = u < 0 ? 0 : (u > 1 ? 1 : u);
    double q[3] = {s[0] + u * sf[0] - p[0], s[1] + u * sf[1] - p[1], s[2] + u * sf[2] - p[2]};
    const double d2 = dot3(q, q);
    if (d2 < best) best = d2;
  }
  return best;
}

/* The surface handed out, each quad split along its corner 0-2 diagonal. */
static triangle_t* surface_triangles(const seat_result_t* r, uint64_t* count) {
  uint64_t nv = 0, nq = 0;
  assert_int_equal(seat_result_copy_surface_vertices(r, NULL, 0, &nv), SEAT_OK);
  assert_int_equal(seat_result_copy_surface_quads(r, NULL, 0, &nq), SEAT_OK);
  double* v = malloc(sizeof(double) * nv);
  uint32_t* q = malloc(sizeof(uint32_t) * nq);
  assert_int_equal(seat_result_copy_surface_vertices(r, v, nv, &nv), SEAT_OK);
  assert_int_equal(seat_result_copy_surface_quads(r, q, nq, &nq), SEAT_OK);
  triangle_t* t = malloc(sizeof(triangle_t) * (nq / 2));
  for (uint64_t f = 0; f < nq / 4; ++f) {
    const uint32_t* c = q + 4 * f;
    memcpy(t[2 * f].a, v + 3 * c[0], 24);
    memcpy(t[2 * f].b, v + 3 * c[1], 24);
    memcpy(t[2 * f].c, v + 3 * c[2], 24);
    memcpy(t[2 * f + 1].a, v + 3 * c[0], 24);
    memcpy(t[2 * f + 1].b, v + 3 * c[2], 24);
    memcpy(t[2 * f + 1].c, v + 3 * c[3], 24);
  }
  *count = nq / 2;
  free(v);
  free(q);
  return t;
}

/* How many body vertices lie behind their nearest triangle's face deeper
   than the softness; *deepest: the deepest of them, m. */
static uint64_t host_penetration(const seat_body_t* body, const seat_result_t* r, double* deepest) {
  uint64_t nt = 0, np = 0, cut = 0;
  triangle_t* t = surface_triangles(r, &nt);
  assert_int_equal(seat_body_copy_positions(body, NULL, 0, &np), SEAT_OK);
  double* p = malloc(sizeof(double) * np);
  assert_int_equal(seat_body_copy_positions(body, p, np, &np), SEAT_OK);
  *deepest = 0;
  for (uint64_t i = 0; i < np / 3; ++i) {
    double best = INFINITY, height = 0;
    int in_face = 0;
    for (uint64_t k = 0; k < nt; ++k) {
      int f;
      double h;
      const double d2 = nearest_on(&t[k], p + 3 * i, &f, &h);
      if (d2 < best) {
        best = d2;
        in_face = f;
        height = h;
      }
    }
    if (in_face && height < -SOFTNESS) {
      ++cut;
      if (-height > *deepest) *deepest = -height;
    }
  }
  free(p);
  free(t);
  return cut;
}

/* The chaise longue for a tall, heavy manikin: its pelvis reaches under the
   seat's floor polygon (the ground ring stands 15 mm above the body's
   lowest point), where a solid-only measure saw nothing. */
static void chaise_seat_is_clear_as_a_host_sees_it(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin_shape(ctx, SEAT_POSE_CHAISE_LYING_BACK, 0, 1.95, 100);
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, &p, &r), SEAT_OK, NULL);
  seat_metrics_t m;
  memset(&m, 0, sizeof m);
  m.struct_size = sizeof m;
  assert_int_equal(seat_result_metrics(r, &m), SEAT_OK);
  double deepest = 0;
  const uint64_t cut = host_penetration(body, r, &deepest);
  if (cut != 0 || m.penetrating_vertices != 0)
    fail_msg(
        "a host finds %llu vertices behind the seat past %.0f mm (deepest %.2f mm); the "
        "library %llu",
        (unsigned long long)cut, 1000 * SOFTNESS, 1000 * deepest,
        (unsigned long long)m.penetrating_vertices);
  seat_result_destroy(r);
  seat_body_destroy(body);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(chaise_seat_is_clear_as_a_host_sees_it),
  };
  return cmocka_run_group_tests(tests, seat_test_setup_ctx, seat_test_teardown_ctx);
}
