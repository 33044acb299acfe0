/* The importance map (docs/importance.md): equilibrium, KKT optimality, the uniform
   pressure of a box, mesh and frame independence, friction on the backrest,
   unsupportable configurations and every params error. Through seat.h only. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/expect.h"
#include "support/test_bodies.h"

#define G 9.81
#define ALL_ROLES 0x7FFFFFu /* bits 0..22 */

typedef struct {
  seat_importance_summary_t s;
  double* pressure; /* V */
  double* force;    /* V x 3 */
  double* positions;
  double* normals;
  uint64_t vertices;
} map_result;

static seat_body_t* make_manikin(seat_context_t* ctx, int32_t pose, int32_t vertices) {
  seat_manikin_params_t p;
  seat_manikin_params_init(&p);
  p.pose = pose;
  p.target_vertices = vertices;
  seat_body_t* body = NULL;
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_OK, NULL);
  return body;
}

static double* copy_vectors(const seat_body_t* body, int normals, uint64_t* count) {
  uint64_t n = 0;
  if (normals)
    seat_body_copy_normals(body, NULL, 0, &n);
  else
    seat_body_copy_positions(body, NULL, 0, &n);
  double* v = malloc(sizeof(double) * n);
  assert_non_null(v);
  if (normals)
    assert_int_equal(seat_body_copy_normals(body, v, n, &n), SEAT_OK);
  else
    assert_int_equal(seat_body_copy_positions(body, v, n, &n), SEAT_OK);
  *count = n / 3;
  return v;
}

/* Computes the map and reads everything back; fails the test on error. */
static map_result compute(seat_context_t* ctx, const seat_body_t* body,
                          const seat_importance_params_t* params) {
  map_result r;
  memset(&r, 0, sizeof r);
  seat_importance_t* map = NULL;
  expect_status(ctx, seat_importance_compute(ctx, body, params, &map), SEAT_OK, NULL);
  r.s.struct_size = sizeof r.s;
  assert_int_equal(seat_importance_summary(map, &r.s), SEAT_OK);
  uint64_t n = 0;
  assert_int_equal(seat_importance_copy_pressure(map, NULL, 0, &n), SEAT_OK);
  r.vertices = n;
  r.pressure = malloc(sizeof(double) * n);
  r.force = malloc(sizeof(double) * 3 * n);
  assert_int_equal(seat_importance_copy_pressure(map, r.pressure, n, &n), SEAT_OK);
  assert_int_equal(seat_importance_copy_forces(map, r.force, 3 * n, &n), SEAT_OK);
  seat_importance_destroy(map);
  uint64_t count = 0;
  r.positions = copy_vectors(body, 0, &count);
  assert_int_equal(count, r.vertices);
  r.normals = copy_vectors(body, 1, &count);
  return r;
}

static void free_result(map_result* r) {
  free(r->pressure);
  free(r->force);
  free(r->positions);
  free(r->normals);
}

static double body_weight(const seat_body_t* body) {
  seat_body_stats_t st;
  st.struct_size = sizeof st;
  assert_int_equal(seat_body_stats(body, &st), SEAT_OK);
  return st.mass_kg * G;
}

/* Equilibrium recomputed from the per-vertex forces the caller reads:
   sum F = M g up and no torque about the centre of mass (up is +Z here). */
static void check_equilibrium(const seat_body_t* body, const map_result* r) {
  seat_body_stats_t st;
  st.struct_size = sizeof st;
  assert_int_equal(seat_body_stats(body, &st), SEAT_OK);
  const double weight = st.mass_kg * G;
  double f[3] = {0, 0, 0}, t[3] = {0, 0, 0};
  for (uint64_t i = 0; i < r->vertices; ++i) {
    const double* F = r->force + 3 * i;
    double x[3];
    for (int c = 0; c < 3; ++c) {
      f[c] += F[c];
      x[c] = r->positions[3 * i + c] - st.centre_of_mass[c];
    }
    t[0] += x[1] * F[2] - x[2] * F[1];
    t[1] += x[2] * F[0] - x[0] * F[2];
    t[2] += x[0] * F[1] - x[1] * F[0];
  }
  f[2] -= weight;
  const double force_residual = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  const double torque_residual = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  if (force_residual > 1e-6 * weight || torque_residual > 1e-6) {
    fail_msg("equilibrium residual %g N (weight %g N), %g N m", force_residual, weight,
             torque_residual);
  }
  /* the library's own figures agree */
  assert_true(r->s.force_residual_n <= 1e-6 * weight);
  assert_true(r->s.torque_residual_nm <= 1e-6);
  assert_true(fabs(r->s.body_weight_n - weight) <= 1e-12 * weight);
}

/* ---- the box: uniform pressure M g / A -------------------------------- */

static void check_uniform_box(seat_context_t* ctx, const seat_importance_params_t* params) {
  tb_body box;
  tb_make_tiled_box(&box, 0.5, 0.4, 1.2, 6);
  seat_body_t* body = NULL;
  expect_status(ctx, seat_body_create(ctx, &box.desc, &body), SEAT_OK, NULL);
  map_result r = compute(ctx, body, params);
  const double expected = body_weight(body) / (0.5 * 0.4);
  for (uint64_t i = 0; i < r.vertices; ++i) {
    const int bottom = r.normals[3 * i + 2] < -0.5;
    const double want = bottom ? expected : 0.0;
    if (fabs(r.pressure[i] - want) > 1e-9 * expected) {
      fail_msg("vertex %llu (%s) pressure %.12g, expected %.12g", (unsigned long long)i,
               bottom ? "bottom" : "side or top", r.pressure[i], want);
    }
  }
  check_equilibrium(body, &r);
  assert_true(fabs(r.s.loaded_area_m2 - 0.2) < 1e-9);
  assert_true(fabs(r.s.mean_pressure_pa - expected) < 1e-9 * expected);
  assert_int_equal(r.s.loaded_vertices, 49);
  free_result(&r);
  seat_body_destroy(body);
  tb_free(&box);
}

static void box_frictionless_pressure_is_weight_over_area(void** state) {
  seat_context_t* ctx = *state;
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  p.flags = SEAT_IMPORTANCE_FRICTIONLESS;
  check_uniform_box(ctx, &p);
}

/* With friction the side walls could hold the box too; below 90 degrees
   they are not candidates and the friction pyramid's tangential parts cancel. */
static void box_with_friction_pressure_is_weight_over_area(void** state) {
  seat_context_t* ctx = *state;
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  p.support_cone_deg = 80;
  check_uniform_box(ctx, &p);
}

static double role_load(const seat_importance_summary_t* s, int role);

/* Two tiled boxes 0.5 x 0.4 x 0.3 m, the second 5 cm above the first, as one
   body: the lower skinned to the pelvis, the upper to the spine. */
static void make_stacked_boxes(tb_body* b) {
  tb_body top;
  tb_make_tiled_box(b, 0.5, 0.4, 0.3, 6);
  tb_make_tiled_box(&top, 0.5, 0.4, 0.3, 6);
  const uint32_t v = b->vertex_count, t = b->triangle_count;
  b->positions = realloc(b->positions, sizeof(double) * 6 * v);
  b->weights = realloc(b->weights, sizeof(double) * 2 * v * TB_JOINTS);
  b->triangles = realloc(b->triangles, sizeof(uint32_t) * 6 * t);
  assert_true(b->positions && b->weights && b->triangles);
  for (uint32_t i = 0; i < 3 * v; ++i)
    b->positions[3 * v + i] = top.positions[i] + (i % 3 == 2 ? 0.35 : 0.0);
  /* The upper box is another part (the spine): the body covering itself
     means one part in front of another (seat.h, support_cone_deg). */
  memset(b->weights + v * TB_JOINTS, 0, sizeof(double) * v * TB_JOINTS);
  for (uint32_t i = 0; i < v; ++i) b->weights[(v + i) * TB_JOINTS + TB_SPINE] = 1.0;
  for (uint32_t i = 0; i < 3 * t; ++i) b->triangles[3 * t + i] = top.triangles[i] + v;
  b->vertex_count = 2 * v;
  b->triangle_count = 2 * t;
  tb_update_desc(b);
  tb_free(&top);
}

/* The upper box's underside faces the lower box's top 5 cm below it, so no
   seat can reach it (seat.h, support_cone_deg): the lower underside carries
   the whole weight, evenly. Seen through the body, both undersides share it. */
static void covered_vertices_carry_nothing(void** state) {
  seat_context_t* ctx = *state;
  tb_body stack;
  make_stacked_boxes(&stack);
  seat_body_t* body = NULL;
  expect_status(ctx, seat_body_create(ctx, &stack.desc, &body), SEAT_OK, NULL);
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  p.flags = SEAT_IMPORTANCE_FRICTIONLESS;
  p.support_cone_deg = 80;
  for (int through = 0; through < 2; ++through) {
    if (through) p.flags |= SEAT_IMPORTANCE_THROUGH_BODY;
    map_result r = compute(ctx, body, &p);
    check_equilibrium(body, &r);
    const double area = 0.5 * 0.4, weight = body_weight(body);
    for (uint64_t i = 0; i < r.vertices; ++i) {
      const int bottom = r.normals[3 * i + 2] < -0.5;
      const int upper = r.positions[3 * i + 2] > 0.32;
      const double want = !bottom   ? 0.0
                          : through ? weight / (2 * area)
                          : upper   ? 0.0
                                    : weight / area;
      if (fabs(r.pressure[i] - want) > 1e-9 * weight / area) {
        fail_msg("%s: vertex %llu (%s %s) pressure %.12g, expected %.12g",
                 through ? "through the body" : "default", (unsigned long long)i,
                 upper ? "upper" : "lower", bottom ? "underside" : "side or top", r.pressure[i],
                 want);
      }
    }
    assert_int_equal(r.s.loaded_vertices, through ? 98 : 49);
    free_result(&r);
  }
  seat_body_destroy(body);
  tb_free(&stack);
}

/* A hand on the lap and the upper leg of crossed legs rest on the body, not
   on a seat: their vertices are not candidates, and the load they took seen
   through the body moves to the parts a seat can reach. */
static void self_covered_parts_lose_their_load(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = make_manikin(ctx, SEAT_POSE_HANDS_ON_LAP, 6000);
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  map_result covered = compute(ctx, body, &p);
  p.flags = SEAT_IMPORTANCE_THROUGH_BODY;
  map_result through = compute(ctx, body, &p);
  check_equilibrium(body, &covered);
  assert_true(covered.s.candidate_vertices < through.s.candidate_vertices);
  const double arms_covered =
      role_load(&covered.s, SEAT_ROLE_FOREARM_L) + role_load(&covered.s, SEAT_ROLE_FOREARM_R);
  const double arms_through =
      role_load(&through.s, SEAT_ROLE_FOREARM_L) + role_load(&through.s, SEAT_ROLE_FOREARM_R);
  if (!(arms_covered < 0.75 * arms_through)) {
    fail_msg("forearms carry %.1f N, %.1f N seen through the body", arms_covered, arms_through);
  }
  free_result(&covered);
  free_result(&through);
  seat_body_destroy(body);
}

/* ---- KKT -------------------------------------------------------------- */

/* Solves the 6x6 system a x = b by Gaussian elimination with pivoting. */
static void solve6(double a[6][6], double b[6], double x[6]) {
  for (int c = 0; c < 6; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 6; ++r) {
      if (fabs(a[r][c]) > fabs(a[pivot][c])) pivot = r;
    }
    for (int k = 0; k < 6; ++k) {
      double t = a[c][k];
      a[c][k] = a[pivot][k];
      a[pivot][k] = t;
    }
    double t = b[c];
    b[c] = b[pivot];
    b[pivot] = t;
    for (int r = c + 1; r < 6; ++r) {
      const double f = a[r][c] / a[c][c];
      for (int k = c; k < 6; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int c = 5; c >= 0; --c) {
    double v = b[c];
    for (int k = c + 1; k < 6; ++k) v -= a[c][k] * x[k];
    x[c] = v / a[c][c];
  }
}

/* a = [m; x x m] with m = -n: the generator of a frictionless vertex. */
static void generator(const map_result* r, uint64_t i, double a[6]) {
  const double* x = r->positions + 3 * i;
  const double m[3] = {-r->normals[3 * i], -r->normals[3 * i + 1], -r->normals[3 * i + 2]};
  a[0] = m[0];
  a[1] = m[1];
  a[2] = m[2];
  a[3] = x[1] * m[2] - x[2] * m[1];
  a[4] = x[2] * m[0] - x[0] * m[2];
  a[5] = x[0] * m[1] - x[1] * m[0];
}

/* KKT of min sum A p^2 / k s.t. balance, p >= 0: there is a multiplier l with
   p_i = (k / 2) max(0, a_i . l) at every candidate. Fit l to the loaded
   vertices, then check the fit is exact there and a_i . l <= 0 at every
   unloaded candidate (complementarity and dual feasibility). */
static void frictionless_map_satisfies_kkt(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = make_manikin(ctx, SEAT_POSE_UPRIGHT, 6000);
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  /* Every facing vertex a candidate, as the check below assumes. */
  p.flags = SEAT_IMPORTANCE_FRICTIONLESS | SEAT_IMPORTANCE_THROUGH_BODY;
  p.supported_roles = ALL_ROLES; /* every vertex has the same stiffness k */
  const double k = p.role_stiffness[0];
  map_result r = compute(ctx, body, &p);
  check_equilibrium(body, &r);

  double ata[6][6] = {{0}}, atb[6] = {0}, l[6];
  double largest = 0;
  for (uint64_t i = 0; i < r.vertices; ++i) {
    assert_true(r.pressure[i] >= 0);
    if (r.pressure[i] <= 0) continue;
    double a[6];
    generator(&r, i, a);
    const double target = 2 * r.pressure[i] / k;
    if (target > largest) largest = target;
    for (int u = 0; u < 6; ++u) {
      atb[u] += a[u] * target;
      for (int v = 0; v < 6; ++v) ata[u][v] += a[u] * a[v];
    }
  }
  solve6(ata, atb, l);
  const double cone_cos = cos(100.0 * 3.14159265358979323846 / 180.0);
  uint64_t unloaded_candidates = 0;
  for (uint64_t i = 0; i < r.vertices; ++i) {
    double a[6];
    generator(&r, i, a);
    double al = 0;
    for (int u = 0; u < 6; ++u) al += a[u] * l[u];
    if (r.pressure[i] > 0) {
      if (fabs(al - 2 * r.pressure[i] / k) > 1e-8 * largest) {
        fail_msg("vertex %llu: 2p/k = %.12g but a.l = %.12g", (unsigned long long)i,
                 2 * r.pressure[i] / k, al);
      }
      /* the force is the pressure along the support direction */
      const double* F = r.force + 3 * i;
      const double along =
          -(F[0] * r.normals[3 * i] + F[1] * r.normals[3 * i + 1] + F[2] * r.normals[3 * i + 2]);
      const double norm = sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
      assert_true(fabs(along - norm) <= 1e-9 * norm);
    } else if (-r.normals[3 * i + 2] >= cone_cos && -r.normals[3 * i] <= 0.5) {
      /* a candidate: within the cone about up, not pushing from the front */
      ++unloaded_candidates;
      if (al > 1e-8 * largest) {
        fail_msg("unloaded candidate %llu has a.l = %g > 0", (unsigned long long)i, al);
      }
    }
  }
  assert_true(unloaded_candidates > 100); /* the check above had something to check */
  assert_true(r.s.iterations >= 1 && r.s.iterations <= 20);
  free_result(&r);
  seat_body_destroy(body);
}

/* The friction pyramid of a vertex as docs/importance.md defines it: tangent
   t1 from world Z projected on the tangent plane (world X where |m_z| >= 0.7),
   t2 = m x t1, edges e_j = (m + mu (cos phi_j t1 + sin phi_j t2)) / sqrt(1 + mu^2). */
static void pyramid_edges(const double m[3], double mu, int k, double e[][3]) {
  double ref[3] = {0, 0, 0};
  ref[fabs(m[2]) < 0.7 ? 2 : 0] = 1;
  const double d = ref[0] * m[0] + ref[1] * m[1] + ref[2] * m[2];
  double t1[3] = {ref[0] - d * m[0], ref[1] - d * m[1], ref[2] - d * m[2]};
  const double n1 = sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
  for (int c = 0; c < 3; ++c) t1[c] /= n1;
  const double t2[3] = {m[1] * t1[2] - m[2] * t1[1], m[2] * t1[0] - m[0] * t1[2],
                        m[0] * t1[1] - m[1] * t1[0]};
  const double scale = 1 / sqrt(1 + mu * mu);
  for (int j = 0; j < k; ++j) {
    const double phi = 2 * 3.14159265358979323846 * j / k;
    for (int c = 0; c < 3; ++c) {
      e[j][c] = scale * (m[c] + mu * (cos(phi) * t1[c] + sin(phi) * t2[c]));
    }
  }
}

/* KKT with friction: beta_ij = (w_ij / 2) max(0, a_ij . l), w_ij = k A_i / K.
   Per vertex F_i = (k A_i / 2K) sum_j max(0, e_ij . u_i) e_ij with
   u_i = l_f + l_t x x_i. Fit l on the most loaded vertices (every edge active
   there, so F_i is linear in l), then check the formula at every candidate. */
static void friction_map_satisfies_kkt(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = make_manikin(ctx, SEAT_POSE_RECLINED_110, 3000);
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  p.flags = SEAT_IMPORTANCE_THROUGH_BODY; /* every facing vertex a candidate */
  p.supported_roles = ALL_ROLES;
  const double k = p.role_stiffness[0], mu = p.friction_mu;
  enum { K = 8 };
  map_result r = compute(ctx, body, &p);
  check_equilibrium(body, &r);
  seat_body_stats_t st;
  st.struct_size = sizeof st;
  assert_int_equal(seat_body_stats(body, &st), SEAT_OK);
  uint32_t* tri = malloc(sizeof(uint32_t) * 3 * st.triangle_count);
  double* area = calloc(r.vertices, sizeof(double));
  uint64_t n = 0;
  assert_int_equal(seat_body_copy_triangles(body, tri, 3 * st.triangle_count, &n), SEAT_OK);
  for (uint64_t t = 0; t < st.triangle_count; ++t) {
    const double* a = r.positions + 3 * tri[3 * t];
    const double* b = r.positions + 3 * tri[3 * t + 1];
    const double* c = r.positions + 3 * tri[3 * t + 2];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double x[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
    const double third = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) / 6;
    for (int c2 = 0; c2 < 3; ++c2) area[tri[3 * t + c2]] += third;
  }
  /* F_i = G_i l in the fully active regime: G_i = M_i [I | -[x_i]x],
     M_i = (k A_i / 2) c^2 ((1 - mu^2 / 2) m m^T + (mu^2 / 2) I) */
  double largest = 0;
  for (uint64_t i = 0; i < r.vertices; ++i) {
    if (r.pressure[i] > largest) largest = r.pressure[i];
  }
  double ata[6][6] = {{0}}, atb[6] = {0}, l[6];
  int fitted = 0;
  for (uint64_t i = 0; i < r.vertices; ++i) {
    if (r.pressure[i] < 0.5 * largest) continue;
    ++fitted;
    const double* x = r.positions + 3 * i;
    const double m[3] = {-r.normals[3 * i], -r.normals[3 * i + 1], -r.normals[3 * i + 2]};
    const double c2 = 1 / (1 + mu * mu), g = 0.5 * k * area[i] * c2;
    double M[3][3],
        B[3][6] = {{1, 0, 0, 0, x[2], -x[1]}, {0, 1, 0, -x[2], 0, x[0]}, {0, 0, 1, x[1], -x[0], 0}};
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        M[a][b] = g * ((1 - 0.5 * mu * mu) * m[a] * m[b] + (a == b ? 0.5 * mu * mu : 0));
      }
    }
    double Gm[3][6];
    for (int a = 0; a < 3; ++a) {
      for (int q = 0; q < 6; ++q) {
        Gm[a][q] = 0;
        for (int b = 0; b < 3; ++b) Gm[a][q] += M[a][b] * B[b][q];
      }
    }
    for (int a = 0; a < 3; ++a) {
      for (int u = 0; u < 6; ++u) {
        atb[u] += Gm[a][u] * r.force[3 * i + a];
        for (int v = 0; v < 6; ++v) ata[u][v] += Gm[a][u] * Gm[a][v];
      }
    }
  }
  assert_true(fitted > 20);
  solve6(ata, atb, l);
  double worst = 0, peak_force = 0;
  uint64_t checked = 0;
  for (uint64_t i = 0; i < r.vertices; ++i) {
    const double* x = r.positions + 3 * i;
    const double m[3] = {-r.normals[3 * i], -r.normals[3 * i + 1], -r.normals[3 * i + 2]};
    const int candidate = m[2] >= cos(100.0 * 3.14159265358979323846 / 180.0) && m[0] <= 0.5;
    double want[3] = {0, 0, 0};
    if (candidate) {
      ++checked;
      const double u[3] = {l[0] + l[4] * x[2] - l[5] * x[1], l[1] + l[5] * x[0] - l[3] * x[2],
                           l[2] + l[3] * x[1] - l[4] * x[0]};
      double e[K][3];
      pyramid_edges(m, mu, K, e);
      for (int j = 0; j < K; ++j) {
        const double s = e[j][0] * u[0] + e[j][1] * u[1] + e[j][2] * u[2];
        if (s <= 0) continue;
        for (int c = 0; c < 3; ++c) want[c] += k * area[i] / (2.0 * K) * s * e[j][c];
      }
    }
    for (int c = 0; c < 3; ++c) {
      const double f = r.force[3 * i + c];
      if (fabs(f) > peak_force) peak_force = fabs(f);
      if (fabs(f - want[c]) > worst) worst = fabs(f - want[c]);
    }
  }
  assert_true(checked > 1000);
  if (worst > 1e-6 * peak_force)
    fail_msg("KKT force mismatch %g N (largest force %g N)", worst, peak_force);
  free(tri);
  free(area);
  free_result(&r);
  seat_body_destroy(body);
}

/* With friction: balance, and every force inside the friction cone. */
static void friction_forces_lie_in_the_cone(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = make_manikin(ctx, SEAT_POSE_RECLINED_110, 6000);
  map_result r = compute(ctx, body, NULL);
  check_equilibrium(body, &r);
  double tangential_total = 0;
  for (uint64_t i = 0; i < r.vertices; ++i) {
    const double* F = r.force + 3 * i;
    const double* n = r.normals + 3 * i;
    const double normal = -(F[0] * n[0] + F[1] * n[1] + F[2] * n[2]);
    double t2 = F[0] * F[0] + F[1] * F[1] + F[2] * F[2] - normal * normal;
    const double tangential = sqrt(t2 > 0 ? t2 : 0);
    assert_true(normal >= -1e-12);
    assert_true(tangential <= 0.5 * normal * (1 + 1e-9) + 1e-12);
    tangential_total += tangential;
  }
  assert_true(tangential_total > 0.05 * r.s.body_weight_n); /* friction is used */
  assert_true(r.s.friction_share > 0.05 && r.s.friction_share <= 0.5);
  free_result(&r);
  seat_body_destroy(body);
}

/* ---- mesh and frame independence -------------------------------------- */

static double role_load(const seat_importance_summary_t* s, int role) {
  return s->vertical_load_per_role_n[role];
}

/* Load per role and mean pressure of one manikin at 6k, 12k and 24k vertices,
   against 24k. The tolerance on a role is 2 % of its load plus 0.5 % of the
   body weight (so every role's share of the weight agrees to well within 2
   percentage points): small parts (toes, clavicles) carry a few newtons and
   differ by the manikin's coarser geometry at 6k (its feet have 5 % less
   area and its centre of mass sits 4 mm further back), not by the model, as
   the refinement of one fixed surface below shows. */
static void map_is_mesh_independent_across_manikin_resolutions(void** state) {
  seat_context_t* ctx = *state;
  const int32_t resolutions[3] = {6000, 12000, 24000};
  seat_importance_summary_t s[3];
  for (int k = 0; k < 3; ++k) {
    seat_body_t* body = make_manikin(ctx, SEAT_POSE_UPRIGHT, resolutions[k]);
    map_result r = compute(ctx, body, NULL);
    check_equilibrium(body, &r);
    s[k] = r.s;
    free_result(&r);
    seat_body_destroy(body);
  }
  const double weight = s[2].body_weight_n;
  for (int k = 0; k < 2; ++k) {
    for (int role = 0; role < SEAT_ROLE_COUNT; ++role) {
      const double a = role_load(&s[k], role), b = role_load(&s[2], role);
      if (fabs(a - b) > 0.02 * fabs(b) + 0.005 * weight) {
        fail_msg("%s at %d vertices carries %.2f N, at 24000 %.2f N", seat_role_name(role),
                 resolutions[k], a, b);
      }
    }
    /* the roles that carry the most, relative alone, from 12k up (at 6k the
       thighs gain up to 2.6 % from the feet, which are 5 % smaller there) */
    const int big[3] = {SEAT_ROLE_PELVIS, SEAT_ROLE_THIGH_L, SEAT_ROLE_THIGH_R};
    for (int j = 0; k == 1 && j < 3; ++j) {
      const double a = role_load(&s[k], big[j]), b = role_load(&s[2], big[j]);
      if (fabs(a / b - 1) > 0.02) {
        fail_msg("%s at %d vertices carries %.2f N, at 24000 %.2f N", seat_role_name(big[j]),
                 resolutions[k], a, b);
      }
    }
    const double mean = s[k].mean_pressure_pa / s[2].mean_pressure_pa - 1;
    if (fabs(mean) > 0.03) fail_msg("mean pressure differs by %.2f %%", 100 * mean);
  }
}

/* A body's skeleton copied out into the four joint arrays of a desc, each
   joint position passed through `move` (NULL: kept as it is). */
typedef struct {
  uint32_t count;
  int32_t* parents;
  int32_t* roles;
  double* heads;
  double* tails;
} skeleton_arrays;

static skeleton_arrays copy_skeleton(const seat_body_t* body, uint32_t count,
                                     void (*move)(double out[3], const double in[3])) {
  skeleton_arrays k = {count, malloc(sizeof(int32_t) * count), malloc(sizeof(int32_t) * count),
                       malloc(sizeof(double) * 3 * count), malloc(sizeof(double) * 3 * count)};
  seat_joint_t* joints = malloc(sizeof(seat_joint_t) * count);
  uint64_t n = 0;
  assert_int_equal(seat_body_copy_joints(body, joints, count, &n), SEAT_OK);
  for (uint32_t j = 0; j < count; ++j) {
    k.parents[j] = joints[j].parent;
    k.roles[j] = joints[j].role;
    memcpy(k.heads + 3 * j, joints[j].head, sizeof joints[j].head);
    memcpy(k.tails + 3 * j, joints[j].tail, sizeof joints[j].tail);
    if (move) {
      move(k.heads + 3 * j, joints[j].head);
      move(k.tails + 3 * j, joints[j].tail);
    }
  }
  free(joints);
  return k;
}

static void skeleton_into_desc(const skeleton_arrays* k, seat_body_desc_t* d) {
  const seat_array_t parents = {k->parents, k->count, 0, SEAT_SCALAR_I32, 1};
  const seat_array_t roles = {k->roles, k->count, 0, SEAT_SCALAR_I32, 1};
  const seat_array_t heads = {k->heads, k->count, 0, SEAT_SCALAR_F64, 3};
  const seat_array_t tails = {k->tails, k->count, 0, SEAT_SCALAR_F64, 3};
  d->joint_parents = parents;
  d->joint_roles = roles;
  d->joint_heads = heads;
  d->joint_tails = tails;
}

static void free_skeleton(skeleton_arrays* k) {
  free(k->parents);
  free(k->roles);
  free(k->heads);
  free(k->tails);
}

/* The same surface with four times the triangles (each split at its edge
   midpoints, weights interpolated): the model's own discretisation error. */
static seat_body_t* refine_by_midpoints(seat_context_t* ctx, const seat_body_t* body) {
  seat_body_stats_t st;
  st.struct_size = sizeof st;
  assert_int_equal(seat_body_stats(body, &st), SEAT_OK);
  const uint64_t V = st.vertex_count, T = st.triangle_count;
  const uint32_t J = st.joint_count;
  uint64_t n = 0;
  double* pos = malloc(sizeof(double) * 3 * (V + 3 * T));
  uint32_t* tri = malloc(sizeof(uint32_t) * 3 * T);
  uint32_t* out_tri = malloc(sizeof(uint32_t) * 12 * T);
  double* dense = calloc((V + 3 * T) * J, sizeof(double));
  int32_t* ij = malloc(sizeof(int32_t) * 8 * V);
  double* iw = malloc(sizeof(double) * 8 * V);
  assert_int_equal(seat_body_copy_positions(body, pos, 3 * V, &n), SEAT_OK);
  assert_int_equal(seat_body_copy_triangles(body, tri, 3 * T, &n), SEAT_OK);
  assert_int_equal(seat_body_copy_influences(body, 8, ij, iw, V, &n), SEAT_OK);
  for (uint64_t v = 0; v < V; ++v) {
    for (int k = 0; k < 8; ++k) {
      if (ij[8 * v + k] >= 0) dense[v * J + (uint32_t)ij[8 * v + k]] += iw[8 * v + k];
    }
  }
  /* A midpoint per triangle edge; an edge shared by two triangles gets two
     coincident vertices, which keeps the code short and the surface the same
     (vertex normals are then per side, so this body's normals are given:
     interpolated from the edge's ends, like a smooth subdivision would). */
  double* nrm = malloc(sizeof(double) * 3 * (V + 3 * T));
  assert_int_equal(seat_body_copy_normals(body, nrm, 3 * V, &n), SEAT_OK);
  uint64_t next = V;
  for (uint64_t t = 0; t < T; ++t) {
    uint32_t c[3] = {tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]}, m[3];
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = c[e], b = c[(e + 1) % 3];
      m[e] = (uint32_t)next;
      for (int k = 0; k < 3; ++k) {
        pos[3 * next + k] = 0.5 * (pos[3 * a + k] + pos[3 * b + k]);
        nrm[3 * next + k] = 0.5 * (nrm[3 * a + k] + nrm[3 * b + k]);
      }
      for (uint32_t j = 0; j < J; ++j)
        dense[next * J + j] = 0.5 * (dense[a * J + j] + dense[b * J + j]);
      ++next;
    }
    const uint32_t quads[4][3] = {
        {c[0], m[0], m[2]}, {m[0], c[1], m[1]}, {m[2], m[1], c[2]}, {m[0], m[1], m[2]}};
    memcpy(out_tri + 12 * t, quads, sizeof quads);
  }
  skeleton_arrays skeleton = copy_skeleton(body, J, NULL);
  seat_body_desc_t d;
  seat_body_desc_init(&d);
  const seat_array_t a_pos = {pos, next, 0, SEAT_SCALAR_F64, 3};
  const seat_array_t a_nrm = {nrm, next, 0, SEAT_SCALAR_F64, 3};
  const seat_array_t a_tri = {out_tri, 4 * T, 0, SEAT_SCALAR_U32, 3};
  const seat_array_t a_w = {dense, next, 0, SEAT_SCALAR_F64, (int32_t)J};
  d.positions = a_pos;
  d.normals = a_nrm;
  d.triangles = a_tri;
  d.skin_weights = a_w;
  skeleton_into_desc(&skeleton, &d);
  d.mass_kg = st.mass_kg;
  seat_body_t* fine = NULL;
  expect_status(ctx, seat_body_create(ctx, &d, &fine), SEAT_OK, NULL);
  free(pos);
  free(nrm);
  free(tri);
  free(out_tri);
  free(dense);
  free(ij);
  free(iw);
  free_skeleton(&skeleton);
  return fine;
}

/* The solver is mesh independent to 1 % + 0.1 % of the weight per role. The
   self-cover (seat.h, support_cone_deg) is resolved to about an edge: its
   edge moves up to 0.2 % of the weight between roles and changes the loaded
   area by up to 3 % (docs/importance.md). */
static void map_is_mesh_independent_on_one_surface(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* coarse = make_manikin(ctx, SEAT_POSE_UPRIGHT, 6000);
  seat_body_t* fine = refine_by_midpoints(ctx, coarse);
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  for (int through = 1; through >= 0; --through) {
    p.flags = through ? SEAT_IMPORTANCE_THROUGH_BODY : 0;
    const double role_tolerance = through ? 0.001 : 0.002, area_tolerance = through ? 0.01 : 0.03;
    map_result a = compute(ctx, coarse, &p), b = compute(ctx, fine, &p);
    check_equilibrium(fine, &b);
    assert_true(b.vertices > 3 * a.vertices);
    const double weight = a.s.body_weight_n;
    for (int role = 0; role < SEAT_ROLE_COUNT; ++role) {
      const double x = role_load(&a.s, role), y = role_load(&b.s, role);
      if (fabs(x - y) > 0.01 * fabs(y) + role_tolerance * weight) {
        fail_msg("%s: %s carries %.3f N, refined %.3f N", through ? "through" : "default",
                 seat_role_name(role), x, y);
      }
    }
    const double mean = a.s.mean_pressure_pa / b.s.mean_pressure_pa - 1;
    const double area = a.s.loaded_area_m2 / b.s.loaded_area_m2 - 1;
    if (fabs(mean) > area_tolerance || fabs(area) > area_tolerance) {
      fail_msg("mean pressure differs by %.2f %%, loaded area by %.2f %%", 100 * mean, 100 * area);
    }
    /* the pressure at the original vertices, too, where no cover edge runs
       between them */
    if (!through) {
      free_result(&a);
      free_result(&b);
      continue;
    }
    double largest = 0, worst = 0;
    for (uint64_t i = 0; i < a.vertices; ++i) {
      if (a.pressure[i] > largest) largest = a.pressure[i];
      const double d = fabs(a.pressure[i] - b.pressure[i]);
      if (d > worst) worst = d;
    }
    if (worst > 0.05 * largest) fail_msg("pressure differs by up to %g Pa of %g", worst, largest);
    free_result(&a);
    free_result(&b);
  }
  seat_body_destroy(fine);
  seat_body_destroy(coarse);
}

/* internal (x, y, z) metres -> caller (-y, z, -x) millimetres: Y up, +Z
   forward, left = up x forward = +X */
static void to_millimetres_y_up(double out[3], const double in[3]) {
  const double x = in[0], y = in[1], z = in[2];
  out[0] = -1000 * y;
  out[1] = 1000 * z;
  out[2] = -1000 * x;
}

/* The default manikin re-entered in millimetres with Y up and +Z forward
   (left = up x forward = +X): the same field, forces rotated. */
static void millimetres_and_y_up_give_the_same_field(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = make_manikin(ctx, SEAT_POSE_RECLINED_100, 6000);
  map_result ref = compute(ctx, body, NULL);

  seat_body_stats_t st;
  st.struct_size = sizeof st;
  assert_int_equal(seat_body_stats(body, &st), SEAT_OK);
  const uint64_t V = st.vertex_count, T = st.triangle_count;
  const uint32_t J = st.joint_count;
  uint64_t n = 0;
  double* pos = malloc(sizeof(double) * 3 * V);
  uint32_t* tri = malloc(sizeof(uint32_t) * 3 * T);
  int32_t* ij = malloc(sizeof(int32_t) * 4 * V);
  double* iw = malloc(sizeof(double) * 4 * V);
  assert_int_equal(seat_body_copy_positions(body, pos, 3 * V, &n), SEAT_OK);
  assert_int_equal(seat_body_copy_triangles(body, tri, 3 * T, &n), SEAT_OK);
  assert_int_equal(seat_body_copy_influences(body, 4, ij, iw, V, &n), SEAT_OK);
  for (uint64_t v = 0; v < V; ++v) to_millimetres_y_up(pos + 3 * v, pos + 3 * v);
  skeleton_arrays skeleton = copy_skeleton(body, J, to_millimetres_y_up);
  seat_body_desc_t d;
  seat_body_desc_init(&d);
  const seat_array_t a_pos = {pos, V, 0, SEAT_SCALAR_F64, 3};
  const seat_array_t a_tri = {tri, T, 0, SEAT_SCALAR_U32, 3};
  const seat_array_t a_w = {iw, V, 0, SEAT_SCALAR_F64, 4};
  const seat_array_t a_j = {ij, V, 0, SEAT_SCALAR_I32, 4};
  d.positions = a_pos;
  d.triangles = a_tri;
  d.skin_weights = a_w;
  d.skin_joints = a_j;
  skeleton_into_desc(&skeleton, &d);
  d.units_per_metre = 1000;
  d.up_axis = SEAT_AXIS_POS_Y;
  d.forward_axis = SEAT_AXIS_POS_Z;
  d.mass_kg = st.mass_kg;
  seat_body_t* moved = NULL;
  expect_status(ctx, seat_body_create(ctx, &d, &moved), SEAT_OK, NULL);
  seat_importance_t* map = NULL;
  expect_status(ctx, seat_importance_compute(ctx, moved, NULL, &map), SEAT_OK, NULL);
  seat_importance_summary_t s;
  s.struct_size = sizeof s;
  assert_int_equal(seat_importance_summary(map, &s), SEAT_OK);
  double* pressure = malloc(sizeof(double) * V);
  double* force = malloc(sizeof(double) * 3 * V);
  assert_int_equal(seat_importance_copy_pressure(map, pressure, V, &n), SEAT_OK);
  assert_int_equal(seat_importance_copy_forces(map, force, 3 * V, &n), SEAT_OK);

  const double peak = ref.s.peak_pressure_pa, weight = ref.s.body_weight_n;
  for (uint64_t v = 0; v < V; ++v) {
    if (fabs(pressure[v] - ref.pressure[v]) > 1e-6 * peak) {
      fail_msg("vertex %llu: %.9g Pa in mm/Y-up, %.9g Pa in m/Z-up", (unsigned long long)v,
               pressure[v], ref.pressure[v]);
    }
    double expected[3];
    to_millimetres_y_up(expected, ref.force + 3 * v);
    for (int c = 0; c < 3; ++c) {
      assert_true(fabs(force[3 * v + c] - expected[c] / 1000) <= 1e-6 * weight / 100);
    }
  }
  assert_true(fabs(s.loaded_area_m2 / ref.s.loaded_area_m2 - 1) < 1e-6);
  assert_true(fabs(s.mean_pressure_pa / ref.s.mean_pressure_pa - 1) < 1e-6);
  for (int role = 0; role < SEAT_ROLE_COUNT; ++role) {
    assert_true(fabs(s.vertical_load_per_role_n[role] - ref.s.vertical_load_per_role_n[role]) <
                1e-6 * weight);
  }
  seat_importance_destroy(map);
  seat_body_destroy(moved);
  free(pressure);
  free(force);
  free(pos);
  free(tri);
  free(ij);
  free(iw);
  free_skeleton(&skeleton);
  free_result(&ref);
  seat_body_destroy(body);
}

/* ---- physics ----------------------------------------------------------- */

static double back_load(const seat_importance_summary_t* s) {
  return s->vertical_load_per_role_n[SEAT_ROLE_SPINE_LOWER] +
         s->vertical_load_per_role_n[SEAT_ROLE_SPINE_MIDDLE] +
         s->vertical_load_per_role_n[SEAT_ROLE_SPINE_UPPER];
}

/* A frictionless support can hold a reclined back only by its slope; friction
   lets the backrest carry weight along it too (docs/importance.md). */
static void friction_raises_the_backrest_load_when_reclined(void** state) {
  seat_context_t* ctx = *state;
  const int32_t poses[3] = {SEAT_POSE_RECLINED_100, SEAT_POSE_RECLINED_110, SEAT_POSE_RECLINED_120};
  for (int k = 0; k < 3; ++k) {
    seat_body_t* body = make_manikin(ctx, poses[k], 6000);
    seat_importance_params_t p;
    seat_importance_params_init(&p);
    p.flags = SEAT_IMPORTANCE_FRICTIONLESS;
    map_result smooth = compute(ctx, body, &p);
    map_result rough = compute(ctx, body, NULL);
    const double a = back_load(&smooth.s), b = back_load(&rough.s);
    if (!(b > 1.2 * a))
      fail_msg("%s: back %.1f N frictionless, %.1f N with friction", seat_pose_name(poses[k]), a,
               b);
    free_result(&smooth);
    free_result(&rough);
    seat_body_destroy(body);
  }
}

/* Upright: the peak lies under the ischial region (pelvis or the top of the
   thighs) and buttocks plus thighs carry most of the weight. */
static void upright_load_goes_to_buttocks_and_thighs(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = make_manikin(ctx, SEAT_POSE_UPRIGHT, 6000);
  map_result r = compute(ctx, body, NULL);
  const seat_importance_summary_t* s = &r.s;
  const double seat_share = (s->vertical_load_per_role_n[SEAT_ROLE_PELVIS] +
                             s->vertical_load_per_role_n[SEAT_ROLE_THIGH_L] +
                             s->vertical_load_per_role_n[SEAT_ROLE_THIGH_R]) /
                            s->body_weight_n;
  assert_true(seat_share > 0.5);
  assert_true(s->peak_role == SEAT_ROLE_PELVIS || s->peak_role == SEAT_ROLE_THIGH_L ||
              s->peak_role == SEAT_ROLE_THIGH_R);
  /* the peak vertex lies below the centre of mass */
  seat_body_stats_t st;
  st.struct_size = sizeof st;
  assert_int_equal(seat_body_stats(body, &st), SEAT_OK);
  assert_true(r.positions[3 * s->peak_vertex + 2] < st.centre_of_mass[2]);
  assert_true(s->vertical_load_per_role_n[SEAT_ROLE_HEAD] == 0);
  assert_true(s->vertical_load_per_role_n[SEAT_ROLE_HAND_L] == 0);
  double sum = 0;
  for (int role = 0; role < SEAT_ROLE_COUNT; ++role) sum += s->vertical_load_per_role_n[role];
  assert_true(fabs(sum - s->body_weight_n) < 1e-6 * s->body_weight_n);
  assert_true(s->total_normal_force_n > s->body_weight_n);
  assert_true(s->loaded_area_m2 > 0.3 && s->loaded_area_m2 < 1.5);
  free_result(&r);
  seat_body_destroy(body);
}

/* A seat pushes from below, behind and the sides: the front of the chest and
   shins (support direction within 60 degrees of pushing the person back, +X)
   carries nothing unless the host allows front support. */
static void support_never_pushes_from_the_front(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = make_manikin(ctx, SEAT_POSE_UPRIGHT, 3000);
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  for (int allowed = 0; allowed < 2; ++allowed) {
    p.flags = allowed ? SEAT_IMPORTANCE_FRONT_SUPPORT : 0;
    map_result r = compute(ctx, body, &p);
    check_equilibrium(body, &r);
    double front = 0;
    uint64_t front_vertices = 0;
    for (uint64_t i = 0; i < r.vertices; ++i) {
      if (-r.normals[3 * i] <= 0.5) continue;
      ++front_vertices;
      front += fabs(r.force[3 * i]) + fabs(r.force[3 * i + 1]) + fabs(r.force[3 * i + 2]);
    }
    assert_true(front_vertices > 100);
    if (allowed)
      assert_true(front > 0.01 * r.s.body_weight_n);
    else
      assert_true(front == 0);
    free_result(&r);
  }
  seat_body_destroy(body);
}

/* A stiffer support under the thighs takes more of the load there. */
static void stiffer_roles_take_more_load(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = make_manikin(ctx, SEAT_POSE_UPRIGHT, 3000);
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  map_result soft = compute(ctx, body, &p);
  p.role_stiffness[SEAT_ROLE_THIGH_L] = p.role_stiffness[SEAT_ROLE_THIGH_R] = 1e6;
  map_result stiff = compute(ctx, body, &p);
  assert_true(stiff.s.vertical_load_per_role_n[SEAT_ROLE_THIGH_L] >
              1.1 * soft.s.vertical_load_per_role_n[SEAT_ROLE_THIGH_L]);
  check_equilibrium(body, &stiff);
  free_result(&soft);
  free_result(&stiff);
  seat_body_destroy(body);
}

/* On a floor the feet are pushed up (straight up without friction, within
   the friction cone about up with it), only near their lowest point. */
static void check_floor(seat_context_t* ctx, seat_body_t* body, uint32_t flags) {
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  p.flags = flags;
  map_result r = compute(ctx, body, &p);
  check_equilibrium(body, &r);
  const int32_t feet[4] = {SEAT_ROLE_FOOT_L, SEAT_ROLE_FOOT_R, SEAT_ROLE_TOES_L, SEAT_ROLE_TOES_R};
  double feet_load = 0, lowest = 1e300;
  for (int k = 0; k < 4; ++k) feet_load += r.s.vertical_load_per_role_n[feet[k]];
  assert_true(feet_load > 0.03 * r.s.body_weight_n);
  seat_joint_t joints[32];
  uint64_t n;
  assert_int_equal(seat_body_copy_joints(body, joints, 32, &n), SEAT_OK);
  /* the manikin has up to 4 influences a vertex, largest first */
  int32_t* ij = malloc(sizeof(int32_t) * 4 * r.vertices);
  double* iw = malloc(sizeof(double) * 4 * r.vertices);
  assert_int_equal(seat_body_copy_influences(body, 4, ij, iw, r.vertices, &n), SEAT_OK);
  for (uint64_t v = 0; v < r.vertices; ++v) {
    if (r.positions[3 * v + 2] < lowest) lowest = r.positions[3 * v + 2];
  }
  for (uint64_t v = 0; v < r.vertices; ++v) {
    const int32_t role = joints[ij[4 * v]].role;
    const int foot = role == SEAT_ROLE_FOOT_L || role == SEAT_ROLE_FOOT_R ||
                     role == SEAT_ROLE_TOES_L || role == SEAT_ROLE_TOES_R;
    if (!foot || iw[4 * v] <= 0.5) continue;
    const double* F = r.force + 3 * v;
    const double sideways = sqrt(F[0] * F[0] + F[1] * F[1]);
    assert_true(F[2] >= 0);
    if (flags & SEAT_IMPORTANCE_FRICTIONLESS)
      assert_true(sideways == 0);
    else
      assert_true(sideways <= 0.5 * F[2] * (1 + 1e-9));
    if (F[2] > 0) assert_true(r.positions[3 * v + 2] <= lowest + 0.02 + 1e-9);
  }
  free(ij);
  free(iw);
  free_result(&r);
}

static void floor_pushes_the_feet_up(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = make_manikin(ctx, SEAT_POSE_UPRIGHT, 3000);
  check_floor(ctx, body, SEAT_IMPORTANCE_FLOOR);
  check_floor(ctx, body, SEAT_IMPORTANCE_FLOOR | SEAT_IMPORTANCE_FRICTIONLESS);
  seat_body_destroy(body);
}

/* ---- outputs ----------------------------------------------------------- */

static void same_input_gives_the_same_bytes(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = make_manikin(ctx, SEAT_POSE_SLOUCHED, 3000);
  map_result a = compute(ctx, body, NULL), b = compute(ctx, body, NULL);
  assert_memory_equal(a.pressure, b.pressure, sizeof(double) * a.vertices);
  assert_memory_equal(a.force, b.force, sizeof(double) * 3 * a.vertices);
  assert_memory_equal(&a.s, &b.s, sizeof a.s);
  free_result(&a);
  free_result(&b);
  seat_body_destroy(body);
}

static void host_importance_replaces_the_pressure_as_weight(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = make_manikin(ctx, SEAT_POSE_UPRIGHT, 3000);
  map_result plain = compute(ctx, body, NULL);
  float* mine = malloc(sizeof(float) * plain.vertices);
  for (uint64_t v = 0; v < plain.vertices; ++v) mine[v] = (float)(v % 7);
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  const seat_array_t a = {mine, plain.vertices, 0, SEAT_SCALAR_F32, 1};
  p.importance = a;
  seat_importance_t* map = NULL;
  expect_status(ctx, seat_importance_compute(ctx, body, &p, &map), SEAT_OK, NULL);
  double* got = malloc(sizeof(double) * plain.vertices);
  double* pressure = malloc(sizeof(double) * plain.vertices);
  uint64_t n = 0;
  assert_int_equal(seat_importance_copy_importance(map, got, plain.vertices, &n), SEAT_OK);
  assert_int_equal(seat_importance_copy_pressure(map, pressure, plain.vertices, &n), SEAT_OK);
  for (uint64_t v = 0; v < plain.vertices; ++v) assert_true(got[v] == (double)(v % 7));
  assert_memory_equal(pressure, plain.pressure, sizeof(double) * plain.vertices);
  seat_importance_destroy(map);
  /* without it, the importance is the pressure */
  expect_status(ctx, seat_importance_compute(ctx, body, NULL, &map), SEAT_OK, NULL);
  assert_int_equal(seat_importance_copy_importance(map, got, plain.vertices, &n), SEAT_OK);
  assert_memory_equal(got, plain.pressure, sizeof(double) * plain.vertices);
  seat_importance_destroy(map);
  free(mine);
  free(got);
  free(pressure);
  free_result(&plain);
  seat_body_destroy(body);
}

static void copy_outs_and_summary_check_their_buffers(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = make_manikin(ctx, SEAT_POSE_UPRIGHT, 3000);
  seat_importance_t* map = NULL;
  expect_status(ctx, seat_importance_compute(ctx, body, NULL, &map), SEAT_OK, NULL);
  uint64_t n = 0, v = 0;
  assert_int_equal(seat_importance_copy_pressure(map, NULL, 0, &v), SEAT_OK);
  assert_int_equal(seat_importance_copy_forces(map, NULL, 0, &n), SEAT_OK);
  assert_int_equal(n, 3 * v);
  double one[3];
  assert_int_equal(seat_importance_copy_forces(map, one, 3, &n), SEAT_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(seat_importance_copy_importance(map, NULL, 0, NULL), SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_importance_copy_pressure(NULL, one, 3, &n), SEAT_ERR_INVALID_ARGUMENT);

  seat_importance_summary_t s;
  s.struct_size = 8;
  assert_int_equal(seat_importance_summary(map, &s), SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_importance_summary(NULL, &s), SEAT_ERR_INVALID_ARGUMENT);
  /* a newer caller's larger struct: the tail is zeroed */
  unsigned char big[sizeof(seat_importance_summary_t) + 16];
  memset(big, 0xAB, sizeof big);
  seat_importance_summary_t* sb = (seat_importance_summary_t*)big;
  sb->struct_size = sizeof big;
  assert_int_equal(seat_importance_summary(map, sb), SEAT_OK);
  for (size_t i = sizeof(seat_importance_summary_t); i < sizeof big; ++i)
    assert_int_equal(big[i], 0);
  assert_int_equal(sb->vertex_count, v);
  /* an older caller's smaller struct: only its bytes are written */
  unsigned char small[sizeof(seat_importance_summary_t)];
  memset(small, 0xCD, sizeof small);
  seat_importance_summary_t* ss = (seat_importance_summary_t*)small;
  const uint32_t old = (uint32_t)offsetof(seat_importance_summary_t, friction_share);
  ss->struct_size = old;
  assert_int_equal(seat_importance_summary(map, ss), SEAT_OK);
  for (size_t i = old; i < sizeof small; ++i) assert_int_equal(small[i], 0xCD);
  seat_importance_destroy(map);
  seat_importance_destroy(NULL);
  seat_body_destroy(body);
}

/* ---- unsupportable configurations and errors --------------------------- */

typedef struct {
  seat_context_t* ctx;
  seat_body_t* body;
  uint64_t vertices;
} body_fixture;

static int setup_body(void** state) {
  body_fixture* f = calloc(1, sizeof *f);
  if (!f || seat_context_create(NULL, &f->ctx) != SEAT_OK) return -1;
  seat_manikin_params_t p;
  seat_manikin_params_init(&p);
  p.target_vertices = 3000;
  if (seat_manikin_create(f->ctx, &p, &f->body) != SEAT_OK) return -1;
  seat_body_stats_t st;
  st.struct_size = sizeof st;
  seat_body_stats(f->body, &st);
  f->vertices = st.vertex_count;
  *state = f;
  return 0;
}

static int teardown_body(void** state) {
  body_fixture* f = *state;
  seat_body_destroy(f->body);
  seat_context_destroy(f->ctx);
  free(f);
  return 0;
}

static void expect_rejected(body_fixture* f, const seat_importance_params_t* p,
                            seat_status_t status, const char* fragment) {
  seat_importance_t* map = (seat_importance_t*)(uintptr_t)1;
  expect_status(f->ctx, seat_importance_compute(f->ctx, f->body, p, &map), status, fragment);
  assert_null(map);
}

static void unsupportable_configurations_have_their_own_status(void** state) {
  body_fixture* f = *state;
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  p.supported_roles = SEAT_ROLES_NONE;
  expect_rejected(f, &p, SEAT_ERR_UNSUPPORTABLE,
                  "no vertex may be supported: supported_roles switches off every role");
  /* the upper back faces backwards: nothing within 60 degrees of up */
  p.supported_roles = SEAT_ROLE_BIT(SEAT_ROLE_SPINE_UPPER);
  p.support_cone_deg = 60;
  expect_rejected(f, &p, SEAT_ERR_UNSUPPORTABLE, "faces the support");
  /* the sole of one foot, in front of the centre of mass, cannot balance the
     body: its forces all push up ahead of it, and the sole is too flat for a
     couple of tangential forces to make up the torque */
  seat_importance_params_init(&p);
  p.supported_roles = SEAT_ROLE_BIT(SEAT_ROLE_FOOT_L);
  p.support_cone_deg = 30;
  expect_rejected(f, &p, SEAT_ERR_UNSUPPORTABLE, "cannot hold the body in equilibrium");
  p.flags = SEAT_IMPORTANCE_FRICTIONLESS;
  expect_rejected(f, &p, SEAT_ERR_UNSUPPORTABLE, "cannot hold the body in equilibrium");
}

static void iteration_cap_gives_no_convergence(void** state) {
  body_fixture* f = *state;
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  p.max_iterations = 1;
  expect_rejected(f, &p, SEAT_ERR_NO_CONVERGENCE, "reached max_iterations (1)");
}

static void every_params_error_has_its_status_and_message(void** state) {
  body_fixture* f = *state;
  seat_importance_params_t p;
#define REJECT(assign, status, fragment)      \
  do {                                        \
    seat_importance_params_init(&p);          \
    assign;                                   \
    expect_rejected(f, &p, status, fragment); \
  } while (0)
  REJECT(p.flags = 16, SEAT_ERR_INVALID_ARGUMENT, "flags 0x10 has bits");
  REJECT(p.supported_roles = SEAT_ROLE_BIT(25), SEAT_ERR_INVALID_ARGUMENT,
         "supported_roles bit 25 names no role");
  REJECT(p.supported_roles = SEAT_ROLES_NONE | 2, SEAT_ERR_INVALID_ARGUMENT,
         "supported_roles bit 31 names no role");
  REJECT(p.friction_edges = 2, SEAT_ERR_OUT_OF_RANGE, "friction_edges 2 is outside 3..64");
  REJECT(p.friction_edges = 65, SEAT_ERR_OUT_OF_RANGE, "friction_edges 65 is outside 3..64");
  REJECT(p.friction_mu = -0.5, SEAT_ERR_OUT_OF_RANGE, "friction_mu -0.5 is outside (0, 2]");
  REJECT(p.friction_mu = 2.5, SEAT_ERR_OUT_OF_RANGE, "friction_mu 2.5 is outside (0, 2]");
  REJECT(p.friction_mu = NAN, SEAT_ERR_NOT_FINITE, "friction_mu is not finite");
  REJECT(p.support_cone_deg = 181, SEAT_ERR_OUT_OF_RANGE,
         "support_cone_deg 181 is outside (0, 180]");
  REJECT(p.support_cone_deg = INFINITY, SEAT_ERR_NOT_FINITE, "support_cone_deg is not finite");
  REJECT(p.floor_band = -1, SEAT_ERR_OUT_OF_RANGE, "floor_band -1 is outside (0, ");
  REJECT(p.floor_band = 10, SEAT_ERR_OUT_OF_RANGE, "floor_band 10 is outside (0, ");
  REJECT(p.max_iterations = 20000, SEAT_ERR_OUT_OF_RANGE,
         "max_iterations 20000 is outside 1..10000");
  REJECT(p.role_stiffness[SEAT_ROLE_PELVIS] = -1, SEAT_ERR_OUT_OF_RANGE,
         "role_stiffness[1] -1 is outside [1e-06, 1e+12] N/m^3");
  REJECT(p.role_stiffness[SEAT_ROLE_PELVIS] = 1e13, SEAT_ERR_OUT_OF_RANGE,
         "role_stiffness[1] 1e+13 is outside");
  REJECT(p.role_stiffness[SEAT_ROLE_THIGH_L] = NAN, SEAT_ERR_NOT_FINITE,
         "role_stiffness[15] is not finite");
  REJECT(p.role_stiffness[30] = 1, SEAT_ERR_INVALID_ARGUMENT,
         "role_stiffness[30] is 1 but role 30 does not exist");
  REJECT(p.reserved0 = 1, SEAT_ERR_INVALID_ARGUMENT, "reserved0 is not zero");
  REJECT(p.reserved[3] = 1, SEAT_ERR_INVALID_ARGUMENT, "seat_importance_params_t.reserved[3]");
  REJECT(p.struct_size = 2, SEAT_ERR_INVALID_ARGUMENT, "struct_size 2 is smaller");

  double* values = calloc(f->vertices + 1, sizeof(double));
  for (uint64_t v = 0; v <= f->vertices; ++v) values[v] = 1;
  seat_array_t a = {values, f->vertices + 1, 0, SEAT_SCALAR_F64, 1};
  REJECT(p.importance = a, SEAT_ERR_BAD_COUNT, "importance.count is");
  a.count = f->vertices;
  a.components = 2;
  REJECT(p.importance = a, SEAT_ERR_BAD_ARRAY_TYPE, "importance");
  a.components = 1;
  values[3] = -1;
  REJECT(p.importance = a, SEAT_ERR_OUT_OF_RANGE, "importance[3] -1 is negative");
  values[3] = NAN;
  REJECT(p.importance = a, SEAT_ERR_NOT_FINITE, "importance[3]");
  memset(values, 0, sizeof(double) * f->vertices);
  REJECT(p.importance = a, SEAT_ERR_OUT_OF_RANGE, "importance is 0 at every vertex");
  free(values);
#undef REJECT

  seat_importance_t* map = NULL;
  expect_status(f->ctx, seat_importance_compute(f->ctx, NULL, NULL, &map),
                SEAT_ERR_INVALID_ARGUMENT, "body is NULL");
  expect_status(f->ctx, seat_importance_compute(f->ctx, f->body, NULL, NULL),
                SEAT_ERR_INVALID_ARGUMENT, "out is NULL");
  /* a newer caller's struct with a field this version lacks */
  unsigned char big[sizeof(seat_importance_params_t) + 8];
  memset(big, 0, sizeof big);
  seat_importance_params_init((seat_importance_params_t*)big);
  ((seat_importance_params_t*)big)->struct_size = sizeof big;
  expect_status(f->ctx,
                seat_importance_compute(f->ctx, f->body, (seat_importance_params_t*)big, &map),
                SEAT_OK, NULL);
  seat_importance_destroy(map);
  big[sizeof big - 1] = 1;
  expect_status(f->ctx,
                seat_importance_compute(f->ctx, f->body, (seat_importance_params_t*)big, &map),
                SEAT_ERR_INVALID_ARGUMENT, "of the unknown tail is not zero");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(box_frictionless_pressure_is_weight_over_area),
      cmocka_unit_test(box_with_friction_pressure_is_weight_over_area),
      cmocka_unit_test(covered_vertices_carry_nothing),
      cmocka_unit_test(self_covered_parts_lose_their_load),
      cmocka_unit_test(frictionless_map_satisfies_kkt),
      cmocka_unit_test(friction_map_satisfies_kkt),
      cmocka_unit_test(friction_forces_lie_in_the_cone),
      cmocka_unit_test(map_is_mesh_independent_across_manikin_resolutions),
      cmocka_unit_test(map_is_mesh_independent_on_one_surface),
      cmocka_unit_test(millimetres_and_y_up_give_the_same_field),
      cmocka_unit_test(friction_raises_the_backrest_load_when_reclined),
      cmocka_unit_test(upright_load_goes_to_buttocks_and_thighs),
      cmocka_unit_test(support_never_pushes_from_the_front),
      cmocka_unit_test(stiffer_roles_take_more_load),
      cmocka_unit_test(floor_pushes_the_feet_up),
      cmocka_unit_test(same_input_gives_the_same_bytes),
      cmocka_unit_test(host_importance_replaces_the_pressure_as_weight),
      cmocka_unit_test(copy_outs_and_summary_check_their_buffers),
      cmocka_unit_test_setup_teardown(unsupportable_configurations_have_their_own_status,
                                      setup_body, teardown_body),
      cmocka_unit_test_setup_teardown(iteration_cap_gives_no_convergence, setup_body,
                                      teardown_body),
      cmocka_unit_test_setup_teardown(every_params_error_has_its_status_and_message, setup_body,
                                      teardown_body),
  };
  return cmocka_run_group_tests(tests, seat_test_setup_ctx, seat_test_teardown_ctx);
}
