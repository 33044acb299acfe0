/* libFuzzer harness for seat_generate. The bodies are the manikin at 3000
   vertices in the library's poses (made once per pose and kept: the harness,
   not the library, holds them), with the default importance map or a
   frictionless one, and fuzzed params: every flag bit, the model, few RANSAC
   samples, seeds, supporting distance, softness per role (wild values
   included), thresholds, angles, widths, the floor and the weighted
   fitting's levels, iterations and weights. Each input runs twice
   and must give a known status (never INTERNAL), a message exactly on
   failure, no handle on failure, the same bytes both times, and on success a
   grid and a smooth surface whose read-outs agree and are finite, contact
   pressures that are finite and >= 0, and a solid of a fuzzed thickness
   (since 0.7.0) that is made, closed over its vertices and finite, or
   refused with a known status. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_contract.h"
#include "fuzz_producer.h"
#include "seat.h"

static seat_body_t* g_bodies[SEAT_POSE_COUNT];

static const seat_body_t* body_for(int32_t pose) {
  if (g_bodies[pose] == NULL) {
    seat_context_t* ctx = NULL;
    if (seat_context_create(NULL, &ctx) != SEAT_OK) abort();
    seat_manikin_params_t mp;
    seat_manikin_params_init(&mp);
    mp.pose = pose;
    mp.target_vertices = 3000;
    if (seat_manikin_create(ctx, &mp, &g_bodies[pose]) != SEAT_OK) abort();
    seat_context_destroy(ctx);
  }
  return g_bodies[pose];
}

static double wild_length(fuzz_producer* p) {
  switch (fuzz_u32(p, 0, 3)) {
    case 0:
      return fuzz_bits_f64(p);
    case 1:
      return -fuzz_f64(p);
    default:
      return 0.3 * fuzz_f64(p);
  }
}

/* Mostly the meaningful range of each field, sometimes anything. */
static void build_params(seat_generate_params_t* gp, fuzz_producer* p) {
  seat_generate_params_init(gp);
  /* every known bit (SEAT_GENERATE_GENERIC_PATCH, 512, since 0.8.0), and sometimes unknown ones */
  gp->flags = fuzz_u32(p, 0, 7) == 0 ? fuzz_u32(p, 0, 4095) : fuzz_u32(p, 0, 1023) & ~8u;
  gp->model = fuzz_u32(p, 0, 7) == 0 ? fuzz_u32(p, 0, 3) : fuzz_u32(p, 0, 1);
  if (gp->model == SEAT_MODEL_INITIAL && fuzz_u32(p, 0, 1)) gp->flags |= SEAT_GENERATE_HEADREST;
  gp->ransac_iterations = fuzz_u32(p, 0, 15) == 0 ? fuzz_u32(p, 0, 200000) : fuzz_u32(p, 1, 30);
  gp->seed = fuzz_u64(p);
  if (fuzz_u32(p, 0, 3) == 0) gp->supporting_distance = wild_length(p);
  const uint32_t soft = fuzz_u32(p, 0, 3);
  for (uint32_t k = 0; k < soft; ++k) {
    gp->softness[fuzz_u32(p, 0, SEAT_ROLE_CAPACITY - 1)] = wild_length(p);
  }
  double* fields[] = {&gp->skin_threshold, &gp->importance_threshold, &gp->reference_penalty,
                      &gp->angle_penalty,  &gp->inner_width_fraction, &gp->back_row_share};
  for (size_t i = 0; i < sizeof fields / sizeof fields[0]; ++i) {
    if (fuzz_u32(p, 0, 4) == 0)
      *fields[i] = fuzz_u32(p, 0, 5) == 0 ? fuzz_bits_f64(p) : fuzz_f64(p);
  }
  if (fuzz_u32(p, 0, 4) == 0) gp->reference_angle_deg = 200 * fuzz_f64(p);
  if (fuzz_u32(p, 0, 4) == 0) gp->parent_angle_deg = 200 * fuzz_f64(p);
  if (fuzz_u32(p, 0, 4) == 0) gp->border_width = wild_length(p);
  if (fuzz_u32(p, 0, 4) == 0) gp->crossed_legs_distance = wild_length(p);
  if (fuzz_u32(p, 0, 4) == 0) gp->min_edge_length = wild_length(p);
  if (gp->flags & SEAT_GENERATE_FLOOR_HEIGHT) gp->floor_height = -wild_length(p);
  if (fuzz_u32(p, 0, 15) == 0) gp->reserved[fuzz_u32(p, 0, sizeof gp->reserved - 1)] = 1;
  double* factors[] = {&gp->smoothing_factor,     &gp->data_factor,
                       &gp->laplacian_factor,     &gp->regular_angle_factor,
                       &gp->max_angle_factor,     &gp->vertex_distance_factor,
                       &gp->plane_distance_factor};
  for (size_t i = 0; i < sizeof factors / sizeof factors[0]; ++i) {
    if (fuzz_u32(p, 0, 5) == 0) {
      *factors[i] = fuzz_u32(p, 0, 5) == 0 ? fuzz_bits_f64(p) : 40 * fuzz_f64(p) - 2;
    }
  }
  if (fuzz_u32(p, 0, 7) == 0) gp->min_base_height = wild_length(p);
  if (fuzz_u32(p, 0, 7) == 0) gp->optimize_iterations = fuzz_u32(p, 0, 1100);
  if (fuzz_u32(p, 0, 31) == 0) gp->reserved_0_5 = 1;
  /* the weighted fitting: few iterations keep a run short */
  if (fuzz_u32(p, 0, 3) == 0) gp->subdivision_levels = fuzz_u32(p, 0, 6);
  gp->fit_iterations = fuzz_u32(p, 0, 15) == 0 ? fuzz_u32(p, 0, 120) : fuzz_u32(p, 1, 3);
  double* weights[] = {&gp->fit_smoothing, &gp->fit_point_weight, &gp->fit_plane_weight,
                       &gp->fit_penetration_weight, &gp->fit_pull_weight};
  for (size_t i = 0; i < sizeof weights / sizeof weights[0]; ++i) {
    if (fuzz_u32(p, 0, 5) == 0) {
      *weights[i] = fuzz_u32(p, 0, 5) == 0 ? fuzz_bits_f64(p) : 40 * fuzz_f64(p) - 2;
    }
  }
}

/* Cancels at the stop-th report: the cancel path must leave no handle. */
static int32_t cancel_at(void* user, int32_t stage, double fraction) {
  (void)stage;
  (void)fraction;
  uint32_t* left = user;
  return *left > 0 && --*left == 0;
}

typedef struct {
  seat_status_t status;
  char message[512];
  uint32_t rows, cols;
  seat_metrics_t metrics;
  uint64_t checksum;
  seat_status_t solid_status;
  char solid_message[512];
  uint64_t solid_checksum;
} outcome;

static uint64_t fnv(uint64_t h, const void* data, size_t bytes) {
  const unsigned char* c = data;
  for (size_t i = 0; i < bytes; ++i) h = (h ^ c[i]) * 1099511628211ull;
  return h;
}

/* The smooth surface's read-outs agree with its dims and are finite. */
static uint64_t check_surface(const seat_result_t* r, uint32_t grid_faces) {
  uint32_t rows = 0, cols = 0;
  if (seat_result_surface_dims(r, &rows, &cols) != SEAT_OK || rows == 0 || cols == 0) abort();
  const uint64_t nv = (uint64_t)(rows + 1) * (cols + 1), nq = (uint64_t)rows * cols;
  double* v = malloc(sizeof(double) * 3 * nv);
  double* nrm = malloc(sizeof(double) * 3 * nv);
  double* pr = malloc(sizeof(double) * nv);
  uint32_t* q = malloc(sizeof(uint32_t) * 4 * nq);
  uint32_t* cf = malloc(sizeof(uint32_t) * nq);
  uint8_t* locked = malloc(nv);
  uint64_t n = 0;
  if (seat_result_copy_surface_vertices(r, v, 3 * nv, &n) != SEAT_OK || n != 3 * nv) abort();
  if (seat_result_copy_surface_normals(r, nrm, 3 * nv, &n) != SEAT_OK || n != 3 * nv) abort();
  if (seat_result_copy_surface_pressure(r, pr, nv, &n) != SEAT_OK || n != nv) abort();
  if (seat_result_copy_surface_quads(r, q, 4 * nq, &n) != SEAT_OK || n != 4 * nq) abort();
  if (seat_result_copy_surface_control_faces(r, cf, nq, &n) != SEAT_OK || n != nq) abort();
  if (seat_result_copy_surface_locked(r, locked, nv, &n) != SEAT_OK || n != nv) abort();
  for (uint64_t i = 0; i < nv; ++i) {
    const double len =
        nrm[3 * i] * nrm[3 * i] + nrm[3 * i + 1] * nrm[3 * i + 1] + nrm[3 * i + 2] * nrm[3 * i + 2];
    if (!isfinite(v[3 * i]) || !isfinite(v[3 * i + 1]) || !isfinite(v[3 * i + 2])) abort();
    if (!(fabs(len - 1) < 1e-9 || len == 0) || !(pr[i] >= 0) || locked[i] > 1) abort();
  }
  for (uint64_t i = 0; i < 4 * nq; ++i)
    if (q[i] >= nv) abort();
  for (uint64_t i = 0; i < nq; ++i)
    if (cf[i] >= grid_faces) abort();
  const uint64_t sum = fnv(1469598103934665603ull, v, sizeof(double) * 3 * nv);
  free(v);
  free(nrm);
  free(pr);
  free(q);
  free(cf);
  free(locked);
  return sum;
}

static void check_result(const seat_result_t* r, outcome* out) {
  if (seat_result_grid_dims(r, &out->rows, &out->cols) != SEAT_OK) abort();
  if (out->rows == 0 || out->cols == 0) abort();
  const uint64_t nv = 3ull * (out->rows + 1) * (out->cols + 1),
                 nf = (uint64_t)out->rows * out->cols;
  double* v = malloc(sizeof(double) * nv);
  uint32_t* q = malloc(sizeof(uint32_t) * 4 * nf);
  seat_face_t* f = malloc(sizeof(seat_face_t) * nf);
  uint64_t n = 0, planes = 0;
  if (seat_result_copy_vertices(r, v, nv, &n) != SEAT_OK || n != nv) abort();
  if (seat_result_copy_quads(r, q, 4 * nf, &n) != SEAT_OK || n != 4 * nf) abort();
  if (seat_result_copy_faces(r, f, nf, &n) != SEAT_OK || n != nf) abort();
  if (seat_result_copy_planes(r, NULL, 0, &planes) != SEAT_OK) abort();
  for (uint64_t i = 0; i < nv; ++i) {
    if (!isfinite(v[i])) abort();
  }
  for (uint64_t i = 0; i < 4 * nf; ++i) {
    if (q[i] >= nv / 3) abort();
  }
  for (uint64_t i = 0; i < nf; ++i) {
    if (f[i].kind < SEAT_FACE_SUPPORT || f[i].kind > SEAT_FACE_GROUND) abort();
    if (f[i].plane < -1 || f[i].plane >= (int64_t)planes) abort();
  }
  /* The faces outside the grid: indices into the grid's vertices and theirs. */
  uint64_t nev = 0, neq = 0, nef = 0;
  if (seat_result_copy_extra_vertices(r, NULL, 0, &nev) != SEAT_OK || nev % 3 != 0) abort();
  if (seat_result_copy_extra_quads(r, NULL, 0, &neq) != SEAT_OK) abort();
  if (seat_result_copy_extra_faces(r, NULL, 0, &nef) != SEAT_OK || neq != 4 * nef) abort();
  double* ev = malloc(sizeof(double) * (nev + 1));
  uint32_t* eq = malloc(sizeof(uint32_t) * (neq + 1));
  seat_face_t* ef = malloc(sizeof(seat_face_t) * (nef + 1));
  if (seat_result_copy_extra_vertices(r, ev, nev, &n) != SEAT_OK || n != nev) abort();
  if (seat_result_copy_extra_quads(r, eq, neq, &n) != SEAT_OK || n != neq) abort();
  if (seat_result_copy_extra_faces(r, ef, nef, &n) != SEAT_OK || n != nef) abort();
  for (uint64_t i = 0; i < nev; ++i) {
    if (!isfinite(ev[i])) abort();
  }
  for (uint64_t i = 0; i < neq; ++i) {
    if (eq[i] >= (nv + nev) / 3) abort();
  }
  for (uint64_t i = 0; i < nef; ++i) {
    if (ef[i].kind != SEAT_FACE_CONNECTOR && ef[i].kind != SEAT_FACE_ARMREST) abort();
    if (ef[i].plane < -1 || ef[i].plane >= (int64_t)planes || ef[i].column != -1) abort();
  }
  free(ev);
  free(eq);
  free(ef);
  out->metrics.struct_size = sizeof out->metrics;
  if (seat_result_metrics(r, &out->metrics) != SEAT_OK) abort();
  const seat_metrics_t* m = &out->metrics;
  if (!isfinite(m->total_support) || !isfinite(m->supported_weight_share) ||
      !isfinite(m->penetration_m) || !isfinite(m->contact_mean_pressure_pa)) {
    abort();
  }
  out->metrics.fit_seconds = out->metrics.metrics_seconds = 0; /* wall times */
  out->metrics.optimize_seconds = out->metrics.surface_seconds = 0;
  out->checksum =
      fnv(fnv(check_surface(r, (uint32_t)nf), v, sizeof(double) * nv), f, sizeof(seat_face_t) * nf);
  free(v);
  free(q);
  free(f);
}

/* Each contact pressure copy-out: as many values as it says, finite, >= 0. */
static void check_pressure(const seat_result_t* r) {
  seat_status_t (*const copies[2])(const seat_result_t*, double*, uint64_t, uint64_t*) = {
      seat_result_copy_body_contact_pressure, seat_result_copy_seat_contact_pressure};
  for (int c = 0; c < 2; ++c) {
    uint64_t n = 0, written = 0;
    if (copies[c](r, NULL, 0, &n) != SEAT_OK || n == 0) abort();
    double* p = malloc(sizeof(double) * n);
    if (copies[c](r, p, n, &written) != SEAT_OK || written != n) abort();
    for (uint64_t i = 0; i < n; ++i)
      if (!isfinite(p[i]) || p[i] < 0) abort();
    free(p);
  }
}

/* The solid of the fuzzed thickness: made and sound over its read-outs, or
   refused with a status the contract knows and a message. */
static void check_solid(seat_context_t* ctx, const seat_result_t* r, double thickness,
                        outcome* out) {
  seat_solid_params_t sp;
  seat_solid_params_init(&sp);
  sp.thickness = thickness;
  seat_solid_t* s = (seat_solid_t*)(uintptr_t)1;
  out->solid_status = seat_solid_create(ctx, r, &sp, &s);
  snprintf(out->solid_message, sizeof out->solid_message, "%s", seat_context_last_error(ctx));
  if (out->solid_status != SEAT_OK) {
    if (s != NULL) abort();
    fuzz_check_status(out->solid_status, out->solid_message);
    return;
  }
  seat_solid_stats_t st;
  memset(&st, 0, sizeof st);
  st.struct_size = sizeof st;
  if (seat_solid_stats(s, &st) != SEAT_OK || !(st.volume > 0) || st.vertex_count == 0) abort();
  double* v = malloc(sizeof(double) * 3 * st.vertex_count);
  uint32_t* t = malloc(sizeof(uint32_t) * 3 * st.triangle_count);
  uint64_t n = 0;
  if (seat_solid_copy_vertices(s, v, 3 * st.vertex_count, &n) != SEAT_OK) abort();
  if (seat_solid_copy_triangles(s, t, 3 * st.triangle_count, &n) != SEAT_OK) abort();
  for (uint64_t i = 0; i < 3 * st.vertex_count; ++i)
    if (!isfinite(v[i])) abort();
  for (uint64_t i = 0; i < 3 * st.triangle_count; ++i)
    if (t[i] >= st.vertex_count) abort();
  out->solid_checksum = fnv(1469598103934665603ull, v, sizeof(double) * 3 * st.vertex_count);
  free(v);
  free(t);
  seat_solid_destroy(s);
}

static void run_once(const seat_body_t* body, int frictionless, const seat_generate_params_t* gp,
                     uint32_t cancel_report, double thickness, outcome* out) {
  memset(out, 0, sizeof *out);
  seat_context_t* ctx = NULL;
  if (seat_context_create(NULL, &ctx) != SEAT_OK) abort();
  seat_importance_t* map = NULL;
  if (frictionless) {
    seat_importance_params_t ip;
    seat_importance_params_init(&ip);
    ip.flags = SEAT_IMPORTANCE_FRICTIONLESS;
    if (seat_importance_compute(ctx, body, &ip, &map) != SEAT_OK) abort();
  }
  uint32_t left = cancel_report;
  if (seat_context_set_progress(ctx, cancel_at, &left) != SEAT_OK) abort();
  seat_result_t* r = (seat_result_t*)(uintptr_t)1;
  out->status = seat_generate(ctx, body, map, gp, &r);
  snprintf(out->message, sizeof out->message, "%s", seat_context_last_error(ctx));
  if (out->status == SEAT_OK) {
    check_result(r, out);
    check_pressure(r);
    check_solid(ctx, r, thickness, out);
    if (!(gp->flags & SEAT_GENERATE_ALLOW_INVALID) &&
        (out->metrics.validity != 0 || out->metrics.penetrating_vertices != 0)) {
      abort();
    }
    seat_result_destroy(r);
  } else if (r != NULL) {
    abort(); /* a failed call must leave no handle */
  }
  seat_importance_destroy(map);
  seat_context_destroy(ctx);
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz_producer p = {data, size};
  const int32_t pose = (int32_t)fuzz_u32(&p, 0, SEAT_POSE_COUNT - 1);
  const int frictionless = fuzz_u32(&p, 0, 3) == 0;
  seat_generate_params_t gp;
  build_params(&gp, &p);
  /* 0: never; else the report at which the callback cancels */
  const uint32_t cancel_report = fuzz_u32(&p, 0, 7) == 0 ? fuzz_u32(&p, 1, 40) : 0;
  /* the solid's thickness: the default, a few millimetres to decimetres, or any double */
  const uint32_t kind = fuzz_u32(&p, 0, 3);
  const double thickness = kind == 0   ? 0.0
                           : kind == 1 ? fuzz_f64(&p)
                                       : 0.001 * fuzz_u32(&p, 1, kind == 2 ? 40 : 200);
  const seat_body_t* body = body_for(pose);
  outcome first, second;
  run_once(body, frictionless, &gp, cancel_report, thickness, &first);
  run_once(body, frictionless, &gp, cancel_report, thickness, &second);
  fuzz_check_status(first.status, first.message);
  if (memcmp(&first, &second, sizeof first) != 0) abort();
#ifdef SEAT_FUZZ_TRACE
  printf("%s %s\n", seat_status_string(first.status), first.message);
#endif
  return 0;
}
