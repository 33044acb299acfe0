/* libFuzzer harness for seat_importance_compute. It builds a valid body that
   reaches the solver (a bumpy star-shaped sphere with fuzzed radii, size,
   skinning and mass, and the nine-joint skeleton of fuzz_body.c) and fuzzed
   params: flags, role masks, friction, cone, floor band, iteration cap,
   per-role stiffness (wild values included) and a host importance array.
   Each input runs twice and must give a known status (never INTERNAL), a
   message exactly on failure, the same bytes both times, and on success a
   finite, non-negative field in equilibrium. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_contract.h"
#include "fuzz_producer.h"
#include "seat.h"

enum { JOINTS = 9, MAX_RING = 12, MAX_STACKS = 8 };

static const int32_t kParents[JOINTS] = {-1, 0, 0, 0, 2, 3, 4, 5, 1};
static const int32_t kRoles[JOINTS] = {SEAT_ROLE_PELVIS,  SEAT_ROLE_SPINE_LOWER, SEAT_ROLE_THIGH_L,
                                       SEAT_ROLE_THIGH_R, SEAT_ROLE_SHIN_L,      SEAT_ROLE_SHIN_R,
                                       SEAT_ROLE_FOOT_L,  SEAT_ROLE_FOOT_R,      SEAT_ROLE_HEAD};

typedef struct {
  uint32_t vertices, triangles;
  double positions[3 * (2 + (MAX_STACKS - 1) * MAX_RING)];
  uint32_t tris[3 * 2 * MAX_RING * (MAX_STACKS - 1)];
  double weights[JOINTS * (2 + (MAX_STACKS - 1) * MAX_RING)];
  double heads[3 * JOINTS], tails[3 * JOINTS];
  double importance[2 + (MAX_STACKS - 1) * MAX_RING];
  seat_body_desc_t desc;
} blob;

static seat_array_t array(const void* data, uint64_t count, int32_t type, int32_t comps) {
  seat_array_t a;
  memset(&a, 0, sizeof a);
  a.data = data;
  a.count = count;
  a.scalar_type = type;
  a.components = comps;
  return a;
}

/* Radius r (1 +- 0.4) per vertex keeps the sphere star-shaped, so it stays
   closed, outward-wound and of positive volume: the body validation passes
   and the solver sees odd but legal geometry. */
static void build_blob(blob* b, fuzz_producer* p) {
  const int stacks = (int)fuzz_u32(p, 2, MAX_STACKS);
  const int slices = (int)fuzz_u32(p, 3, MAX_RING);
  const double r = 0.3 + 0.01 * fuzz_u32(p, 0, 50); /* size 0.6 .. 2.24 m */
  b->vertices = (uint32_t)(2 + (stacks - 1) * slices);
  b->triangles = (uint32_t)(2 * slices * (stacks - 1));
  double* pos = b->positions;
  const double bottom = r * (1 + 0.1 * ((double)fuzz_u32(p, 0, 8) - 4) / 4);
  pos[0] = pos[1] = 0;
  pos[2] = r - bottom;
  pos[3 * (b->vertices - 1)] = pos[3 * (b->vertices - 1) + 1] = 0;
  pos[3 * (b->vertices - 1) + 2] = 2 * r;
  for (int s = 1; s < stacks; ++s) {
    for (int k = 0; k < slices; ++k) {
      const double th = 3.14159265358979 * s / stacks, ph = 6.28318530717959 * k / slices;
      const double rr = r * (1 + 0.1 * ((double)fuzz_u32(p, 0, 8) - 4));
      double* q = pos + 3 * (1 + (s - 1) * slices + k);
      q[0] = rr * sin(th) * cos(ph);
      q[1] = rr * sin(th) * sin(ph);
      q[2] = r - rr * cos(th);
    }
  }
  uint32_t* tri = b->tris;
  const uint32_t v = b->vertices, top = (uint32_t)(1 + (stacks - 2) * slices);
  for (int k = 0; k < slices; ++k) {
    const uint32_t k1 = (uint32_t)((k + 1) % slices);
    uint32_t* q = tri + 6 * k;
    q[0] = 0, q[1] = 1 + k1, q[2] = 1 + (uint32_t)k;
    q[3] = v - 1, q[4] = top + (uint32_t)k, q[5] = top + k1;
  }
  uint32_t* q = tri + 6 * slices;
  for (int s = 1; s < stacks - 1; ++s) {
    for (int k = 0; k < slices; ++k, q += 6) {
      const uint32_t a = (uint32_t)(1 + (s - 1) * slices + k);
      const uint32_t c = (uint32_t)(1 + (s - 1) * slices + (k + 1) % slices);
      q[0] = a, q[1] = c, q[2] = c + (uint32_t)slices;
      q[3] = a, q[4] = c + (uint32_t)slices, q[5] = a + (uint32_t)slices;
    }
  }
  /* one or two joints a vertex, chosen by the input */
  memset(b->weights, 0, sizeof b->weights);
  for (uint32_t i = 0; i < v; ++i) {
    b->weights[i * JOINTS + fuzz_u32(p, 0, JOINTS - 1)] += 1.0;
    b->weights[i * JOINTS + fuzz_u32(p, 0, JOINTS - 1)] += 0.25 * fuzz_u32(p, 0, 4);
  }
  for (int j = 0; j < JOINTS; ++j) {
    const double side = (j >= 2 && j <= 7) ? ((j % 2) ? 0.3 : -0.3) * r : 0.0;
    b->heads[3 * j] = 0;
    b->heads[3 * j + 1] = b->tails[3 * j + 1] = side;
    b->heads[3 * j + 2] = r * (1.0 - 0.1 * j);
    b->tails[3 * j + 2] = r * (0.9 - 0.1 * j);
    b->tails[3 * j] = -0.2 * r;
  }
  seat_body_desc_init(&b->desc);
  b->desc.positions = array(b->positions, v, SEAT_SCALAR_F64, 3);
  b->desc.triangles = array(b->tris, b->triangles, SEAT_SCALAR_U32, 3);
  b->desc.skin_weights = array(b->weights, v, SEAT_SCALAR_F64, JOINTS);
  b->desc.joint_parents = array(kParents, JOINTS, SEAT_SCALAR_I32, 1);
  b->desc.joint_roles = array(kRoles, JOINTS, SEAT_SCALAR_I32, 1);
  b->desc.joint_heads = array(b->heads, JOINTS, SEAT_SCALAR_F64, 3);
  b->desc.joint_tails = array(b->tails, JOINTS, SEAT_SCALAR_F64, 3);
  if (fuzz_u32(p, 0, 3) == 0) b->desc.mass_kg = 1.0 + fuzz_u32(p, 0, 300);
}

/* Mostly the meaningful range of each field, sometimes anything. */
static void build_params(seat_importance_params_t* ip, blob* b, fuzz_producer* p) {
  seat_importance_params_init(ip);
  ip->flags = fuzz_u32(p, 0, 7) == 0 ? fuzz_u32(p, 0, 31) : fuzz_u32(p, 0, 3);
  switch (fuzz_u32(p, 0, 3)) {
    case 0:
      ip->supported_roles = fuzz_u32(p, 0, UINT32_MAX);
      break;
    case 1:
      ip->supported_roles = fuzz_u32(p, 0, 0x7FFFFF);
      break;
    case 2:
      ip->supported_roles = SEAT_ROLES_NONE;
      break;
    default:
      break;
  }
  if (fuzz_u32(p, 0, 2) == 0) ip->friction_edges = fuzz_u32(p, 0, 70);
  if (fuzz_u32(p, 0, 2) == 0) ip->friction_mu = fuzz_f64(p) * 2.5;
  if (fuzz_u32(p, 0, 2) == 0) ip->support_cone_deg = fuzz_f64(p) * 200;
  if (fuzz_u32(p, 0, 3) == 0) ip->floor_band = fuzz_f64(p);
  ip->max_iterations = fuzz_u32(p, 0, 3) == 0 ? fuzz_u32(p, 0, 12000) : fuzz_u32(p, 0, 200);
  const uint32_t stiff = fuzz_u32(p, 0, 4);
  for (uint32_t k = 0; k < stiff; ++k) {
    const uint32_t role = fuzz_u32(p, 0, SEAT_ROLE_CAPACITY - 1);
    ip->role_stiffness[role] =
        fuzz_u32(p, 0, 1) ? fuzz_f64(p) * 1e6 : pow(10.0, (double)fuzz_u32(p, 0, 40) - 10);
  }
  if (fuzz_u32(p, 0, 3) == 0) {
    for (uint32_t i = 0; i < b->vertices; ++i) b->importance[i] = fuzz_u32(p, 0, 3);
    if (fuzz_u32(p, 0, 3) == 0) b->importance[fuzz_u32(p, 0, b->vertices - 1)] = fuzz_f64(p);
    ip->importance = array(b->importance, b->vertices - fuzz_u32(p, 0, 1) * fuzz_u32(p, 0, 1),
                           SEAT_SCALAR_F64, 1);
  }
}

typedef struct {
  seat_status_t status;
  char message[512];
  seat_importance_summary_t summary;
  uint64_t checksum; /* of the per-vertex outputs' bytes */
} outcome;

static uint64_t fnv(uint64_t h, const void* data, size_t bytes) {
  const unsigned char* c = data;
  for (size_t i = 0; i < bytes; ++i) h = (h ^ c[i]) * 1099511628211ull;
  return h;
}

/* The accepted map is finite, non-negative and in equilibrium. */
static void check_map(const seat_importance_t* map, outcome* out) {
  out->summary.struct_size = sizeof out->summary;
  if (seat_importance_summary(map, &out->summary) != SEAT_OK) abort();
  const seat_importance_summary_t* s = &out->summary;
  const uint64_t v = s->vertex_count;
  double* pressure = malloc(sizeof(double) * v);
  double* force = malloc(sizeof(double) * 3 * v);
  double* importance = malloc(sizeof(double) * v);
  uint64_t n = 0;
  if (seat_importance_copy_pressure(map, pressure, v, &n) != SEAT_OK || n != v) abort();
  if (seat_importance_copy_forces(map, force, 3 * v, &n) != SEAT_OK || n != 3 * v) abort();
  if (seat_importance_copy_importance(map, importance, v, &n) != SEAT_OK || n != v) abort();
  double total = 0;
  for (uint64_t i = 0; i < v; ++i) {
    if (!isfinite(pressure[i]) || pressure[i] < 0 || !isfinite(importance[i])) abort();
    if (importance[i] < 0) abort();
    for (int c = 0; c < 3; ++c) {
      if (!isfinite(force[3 * i + c])) abort();
    }
    total += force[3 * i + 2];
  }
  if (!isfinite(s->mean_pressure_pa) || !isfinite(s->peak_pressure_pa) ||
      !isfinite(s->loaded_area_m2) || !isfinite(s->friction_share)) {
    abort();
  }
  if (!(s->force_residual_n <= 1e-6 * s->body_weight_n) || !(s->torque_residual_nm <= 1e-6))
    abort();
  if (!(fabs(total - s->body_weight_n) <= 1e-6 * s->body_weight_n)) abort();
  out->checksum =
      fnv(fnv(fnv(1469598103934665603ull, pressure, 8 * v), force, 24 * v), importance, 8 * v);
  free(pressure);
  free(force);
  free(importance);
}

static void run_once(const seat_body_t* body, const seat_importance_params_t* ip, outcome* out) {
  memset(out, 0, sizeof *out);
  seat_context_t* ctx = NULL;
  if (seat_context_create(NULL, &ctx) != SEAT_OK) abort();
  seat_importance_t* map = (seat_importance_t*)(uintptr_t)1;
  out->status = seat_importance_compute(ctx, body, ip, &map);
  snprintf(out->message, sizeof out->message, "%s", seat_context_last_error(ctx));
  if (out->status == SEAT_OK) {
    check_map(map, out);
    seat_importance_destroy(map);
  } else if (map != NULL) {
    abort(); /* a failed call must leave no handle */
  }
  seat_context_destroy(ctx);
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz_producer p = {data, size};
  blob* b = calloc(1, sizeof *b);
  if (!b) abort();
  build_blob(b, &p);
  seat_importance_params_t ip;
  build_params(&ip, b, &p);

  seat_context_t* ctx = NULL;
  if (seat_context_create(NULL, &ctx) != SEAT_OK) abort();
  seat_body_t* body = NULL;
  if (seat_body_create(ctx, &b->desc, &body) != SEAT_OK) abort(); /* built valid */
  seat_context_destroy(ctx);

  outcome first, second;
  run_once(body, &ip, &first);
  run_once(body, &ip, &second);
  fuzz_check_status(first.status, first.message);
  if (memcmp(&first, &second, sizeof first) != 0) abort();
#ifdef SEAT_FUZZ_TRACE /* coverage of outcomes: build the replay driver with it */
  printf("%s %s\n", seat_status_string(first.status), first.message);
#endif
  seat_body_destroy(body);
  free(b);
  return 0;
}
