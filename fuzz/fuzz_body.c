/* libFuzzer harness for seat_body_create. It starts from a valid body (a UV
   sphere of fuzzed size and resolution with a nine-joint skeleton) and applies
   fuzzed mutations: NaN/Inf and wild values, out-of-range indices, parents
   and roles, broken weights, wrong types, counts and strides, missing arrays,
   mirrored or inverted geometry, odd units and axes, the influence layout.
   Each input is run twice and must give a known status, a non-empty message
   on failure (empty on success), and the same bytes both times. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_contract.h"
#include "fuzz_producer.h"
#include "seat.h"

enum { JOINTS = 9, MAX_RING = 12, MAX_STACKS = 8, MAX_MUTATIONS = 12 };
/* Largest span an array may describe; larger ones must overflow so that
   validation rejects them before anything is read. */
enum { MAX_SPAN = 1 << 20 };

typedef struct {
  seat_array_t* view;
  unsigned char* buffer;
  size_t capacity;
} owned_array;

typedef struct {
  seat_body_desc_t desc;
  owned_array arrays[9];
} fuzz_body;

static const int32_t kParents[JOINTS] = {-1, 0, 0, 0, 2, 3, 4, 5, 1};
static const int32_t kRoles[JOINTS] = {SEAT_ROLE_PELVIS,  SEAT_ROLE_SPINE_LOWER, SEAT_ROLE_THIGH_L,
                                       SEAT_ROLE_THIGH_R, SEAT_ROLE_SHIN_L,      SEAT_ROLE_SHIN_R,
                                       SEAT_ROLE_FOOT_L,  SEAT_ROLE_FOOT_R,      SEAT_ROLE_HEAD};

static unsigned char* own(fuzz_body* b, int slot, seat_array_t* view, size_t bytes) {
  owned_array* a = &b->arrays[slot];
  a->view = view;
  a->buffer = calloc(1, bytes ? bytes : 1);
  a->capacity = bytes;
  view->data = a->buffer;
  return a->buffer;
}

static void set_view(seat_array_t* v, uint64_t count, int32_t type, int32_t comps) {
  v->count = count;
  v->stride_bytes = 0;
  v->scalar_type = type;
  v->components = comps;
}

/* A sphere with `stacks` x `slices` and the skeleton inside it. */
static void build_valid(fuzz_body* b, fuzz_producer* p) {
  const int stacks = (int)fuzz_u32(p, 2, MAX_STACKS);
  const int slices = (int)fuzz_u32(p, 3, MAX_RING);
  const double r = 0.3 + 0.01 * fuzz_u32(p, 0, 90);
  const uint32_t v = (uint32_t)(2 + (stacks - 1) * slices);
  const uint32_t t = (uint32_t)(2 * slices * (stacks - 1));
  seat_body_desc_init(&b->desc);
  seat_body_desc_t* d = &b->desc;

  double* pos = (double*)own(b, 0, &d->positions, sizeof(double) * 3 * v);
  set_view(&d->positions, v, SEAT_SCALAR_F64, 3);
  pos[2] = 0;
  pos[3 * (v - 1) + 2] = 2 * r;
  for (int s = 1; s < stacks; ++s) {
    for (int k = 0; k < slices; ++k) {
      double th = 3.14159265358979 * s / stacks, ph = 6.28318530717959 * k / slices;
      double* q = pos + 3 * (1 + (s - 1) * slices + k);
      q[0] = r * sin(th) * cos(ph);
      q[1] = r * sin(th) * sin(ph);
      q[2] = r - r * cos(th);
    }
  }
  uint32_t* tri = (uint32_t*)own(b, 1, &d->triangles, sizeof(uint32_t) * 3 * t);
  set_view(&d->triangles, t, SEAT_SCALAR_U32, 3);
  const uint32_t top = (uint32_t)(1 + (stacks - 2) * slices);
  for (int k = 0; k < slices; ++k) {
    uint32_t k1 = (uint32_t)((k + 1) % slices);
    uint32_t* q = tri + 6 * k;
    q[0] = 0, q[1] = 1 + k1, q[2] = 1 + (uint32_t)k;
    q[3] = v - 1, q[4] = top + (uint32_t)k, q[5] = top + k1;
  }
  uint32_t* q = tri + 6 * slices;
  for (int s = 1; s < stacks - 1; ++s) {
    for (int k = 0; k < slices; ++k, q += 6) {
      uint32_t a = (uint32_t)(1 + (s - 1) * slices + k);
      uint32_t bb = (uint32_t)(1 + (s - 1) * slices + (k + 1) % slices);
      q[0] = a, q[1] = bb, q[2] = bb + (uint32_t)slices;
      q[3] = a, q[4] = bb + (uint32_t)slices, q[5] = a + (uint32_t)slices;
    }
  }
  double* w = (double*)own(b, 2, &d->skin_weights, sizeof(double) * v * JOINTS);
  set_view(&d->skin_weights, v, SEAT_SCALAR_F64, JOINTS);
  for (uint32_t i = 0; i < v; ++i) w[i * JOINTS + (i % JOINTS)] = 1.0;

  int32_t* par = (int32_t*)own(b, 3, &d->joint_parents, sizeof kParents);
  memcpy(par, kParents, sizeof kParents);
  set_view(&d->joint_parents, JOINTS, SEAT_SCALAR_I32, 1);
  int32_t* rol = (int32_t*)own(b, 4, &d->joint_roles, sizeof kRoles);
  memcpy(rol, kRoles, sizeof kRoles);
  set_view(&d->joint_roles, JOINTS, SEAT_SCALAR_I32, 1);
  double* heads = (double*)own(b, 5, &d->joint_heads, sizeof(double) * 3 * JOINTS);
  double* tails = (double*)own(b, 6, &d->joint_tails, sizeof(double) * 3 * JOINTS);
  set_view(&d->joint_heads, JOINTS, SEAT_SCALAR_F64, 3);
  set_view(&d->joint_tails, JOINTS, SEAT_SCALAR_F64, 3);
  for (int j = 0; j < JOINTS; ++j) {
    double side = (j >= 2 && j <= 7) ? ((j % 2) ? 0.3 : -0.3) * r : 0.0;
    heads[3 * j + 1] = tails[3 * j + 1] = side;
    heads[3 * j + 2] = r * (1.0 - 0.1 * j);
    tails[3 * j + 2] = r * (0.9 - 0.1 * j);
    tails[3 * j + 0] = -0.2 * r;
  }
  own(b, 7, &d->normals, sizeof(double) * 3 * v); /* filled when enabled */
  d->normals.data = NULL;
  own(b, 8, &d->skin_joints, sizeof(int32_t) * v * 4);
  d->skin_joints.data = NULL;
}

/* Grows an array's buffer to cover what its view now describes, unless the
   description overflows (then validation must reject it unread). */
static void cover_span(owned_array* a) {
  seat_array_t* v = a->view;
  if (!v->data || v->count == 0) return;
  uint64_t scalar = v->scalar_type == SEAT_SCALAR_F64 ? 8 : 4;
  uint64_t comps = v->components > 0 ? (uint64_t)v->components : 0;
  uint64_t element = scalar * comps;
  uint64_t stride = v->stride_bytes ? v->stride_bytes : element;
  if (comps > 4096 || stride < element) return; /* rejected before reading */
  if (v->count - 1 > (UINT64_MAX - element) / (stride ? stride : 1)) return;
  uint64_t span = (v->count - 1) * stride + element;
  if (span > MAX_SPAN) {
    v->stride_bytes = UINT64_MAX / 2; /* make it overflow instead */
    if (v->count < 3) v->count = 3;
    return;
  }
  if (span > a->capacity) {
    unsigned char* grown = calloc(1, span);
    memcpy(grown, a->buffer, a->capacity);
    free(a->buffer);
    a->buffer = grown;
    a->capacity = span;
    v->data = grown;
  }
}

static void mutate_array_layout(fuzz_body* b, fuzz_producer* p) {
  owned_array* a = &b->arrays[fuzz_u32(p, 0, 8)];
  seat_array_t* v = a->view;
  switch (fuzz_u32(p, 0, 5)) {
    case 0:
      v->scalar_type = (int32_t)fuzz_u32(p, 0, 6) - 1;
      break;
    case 1:
      v->components = (int32_t)fuzz_u32(p, 0, 12) - 1;
      break;
    case 2:
      v->count = fuzz_u32(p, 0, 300);
      break;
    case 3:
      v->stride_bytes = fuzz_u32(p, 0, 64);
      break;
    case 4:
      v->stride_bytes = fuzz_u64(p) | (1ull << 62);
      break;
    default:
      v->data = v->data ? NULL : a->buffer;
      break;
  }
}

static void poke_scalar(owned_array* a, fuzz_producer* p) {
  seat_array_t* v = a->view;
  if (!v->data || a->capacity < 4) return;
  size_t at = fuzz_u32(p, 0, (uint32_t)(a->capacity / 4 - 1)) * 4;
  if (v->scalar_type == SEAT_SCALAR_F64 && at + 8 <= a->capacity) {
    double d = fuzz_f64(p);
    memcpy(a->buffer + (at & ~(size_t)7), &d, 8);
  } else if (v->scalar_type == SEAT_SCALAR_F32) {
    float f = (float)fuzz_f64(p);
    memcpy(a->buffer + at, &f, 4);
  } else {
    int32_t i = (int32_t)fuzz_u32(p, 0, 80) - 40;
    if (fuzz_u32(p, 0, 3) == 0) i = (int32_t)fuzz_u32(p, 0, UINT32_MAX);
    memcpy(a->buffer + at, &i, 4);
  }
}

static void enable_influences(fuzz_body* b, fuzz_producer* p) {
  seat_body_desc_t* d = &b->desc;
  const uint64_t v = d->positions.count;
  owned_array* joints = &b->arrays[8];
  owned_array* weights = &b->arrays[2];
  d->skin_joints.data = joints->buffer;
  set_view(&d->skin_joints, v, SEAT_SCALAR_I32, 4);
  set_view(&d->skin_weights, v, SEAT_SCALAR_F64, 4);
  cover_span(joints);
  cover_span(weights);
  int32_t* idx = (int32_t*)joints->buffer;
  double* w = (double*)weights->buffer;
  for (uint64_t i = 0; i < v && 4 * (i + 1) * sizeof(double) <= weights->capacity &&
                       4 * (i + 1) * sizeof(int32_t) <= joints->capacity;
       ++i) {
    for (int c = 0; c < 4; ++c) {
      idx[4 * i + c] = (int32_t)((i + (uint64_t)c) % JOINTS);
      w[4 * i + c] = c == 0 ? 1.0 : 0.25 * fuzz_u32(p, 0, 2);
    }
  }
}

static void mirror_and_or_flip(fuzz_body* b, fuzz_producer* p) {
  seat_body_desc_t* d = &b->desc;
  const uint32_t what = fuzz_u32(p, 1, 3);
  if (what & 1) {
    double* pos = (double*)b->arrays[0].buffer;
    for (size_t i = 1; i < b->arrays[0].capacity / sizeof(double); i += 3) pos[i] = -pos[i];
    double* h = (double*)b->arrays[5].buffer;
    double* t = (double*)b->arrays[6].buffer;
    for (int i = 1; i < 3 * JOINTS; i += 3) h[i] = -h[i], t[i] = -t[i];
  }
  if (what & 2) {
    uint32_t* tri = (uint32_t*)b->arrays[1].buffer;
    for (size_t i = 0; i + 2 < b->arrays[1].capacity / sizeof(uint32_t); i += 3) {
      uint32_t tmp = tri[i + 1];
      tri[i + 1] = tri[i + 2];
      tri[i + 2] = tmp;
    }
  }
  (void)d;
}

static void mutate(fuzz_body* b, fuzz_producer* p) {
  seat_body_desc_t* d = &b->desc;
  switch (fuzz_u32(p, 0, 9)) {
    case 0:
      poke_scalar(&b->arrays[0], p);
      break; /* positions */
    case 1:
      poke_scalar(&b->arrays[1], p);
      break; /* triangles */
    case 2:
      poke_scalar(&b->arrays[2], p);
      break; /* weights */
    case 3:
      poke_scalar(&b->arrays[3 + fuzz_u32(p, 0, 3)], p);
      break; /* skeleton */
    case 4:
      mutate_array_layout(b, p);
      break;
    case 5:
      d->units_per_metre = fuzz_u32(p, 0, 1) ? fuzz_f64(p) : 1000.0;
      d->mass_kg = fuzz_u32(p, 0, 3) ? d->mass_kg : fuzz_f64(p);
      break;
    case 6:
      d->up_axis = (int32_t)fuzz_u32(p, 0, 8) - 1;
      d->forward_axis = (int32_t)fuzz_u32(p, 0, 8) - 1;
      break;
    case 7:
      mirror_and_or_flip(b, p);
      break;
    case 8:
      enable_influences(b, p);
      break;
    default:
      d->normals.data = b->arrays[7].buffer;
      set_view(&d->normals, d->positions.count, SEAT_SCALAR_F64, 3);
      for (size_t i = 2; i < b->arrays[7].capacity / sizeof(double); i += 3) {
        ((double*)b->arrays[7].buffer)[i] = 1.0;
      }
      break;
  }
  for (int i = 0; i < 9; ++i) cover_span(&b->arrays[i]);
}

static void free_body(fuzz_body* b) {
  for (int i = 0; i < 9; ++i) free(b->arrays[i].buffer);
}

typedef struct {
  seat_status_t status;
  char message[512];
  seat_body_stats_t stats;
} outcome;

static void run_once(const seat_body_desc_t* desc, outcome* out) {
  memset(out, 0, sizeof *out);
  seat_context_t* ctx = NULL;
  if (seat_context_create(NULL, &ctx) != SEAT_OK) abort();
  seat_body_t* body = (seat_body_t*)(uintptr_t)1;
  out->status = seat_body_create(ctx, desc, &body);
  snprintf(out->message, sizeof out->message, "%s", seat_context_last_error(ctx));
  if (out->status == SEAT_OK) {
    out->stats.struct_size = sizeof out->stats;
    if (seat_body_stats(body, &out->stats) != SEAT_OK) abort();
    if (!isfinite(out->stats.volume) || !(out->stats.volume > 0)) abort();
    /* the scale check held: 0.5-2.6 m in the caller's units */
    const double u = desc->units_per_metre > 0 ? desc->units_per_metre : 1.0;
    if (!(out->stats.size / u >= 0.4999 && out->stats.size / u <= 2.6001)) abort();
    /* the read-outs work on every accepted body */
    uint64_t n = 0;
    if (seat_body_copy_joints(body, NULL, 0, &n) != SEAT_OK || n != out->stats.joint_count) abort();
    seat_joint_t* joints = malloc(sizeof(seat_joint_t) * n);
    if (seat_body_copy_joints(body, joints, n, &n) != SEAT_OK) abort();
    free(joints);
    const uint32_t k = out->stats.max_influences;
    if (k == 0 || k > 64) abort();
    int32_t* ij = malloc(sizeof(int32_t) * k * out->stats.vertex_count);
    double* iw = malloc(sizeof(double) * k * out->stats.vertex_count);
    if (seat_body_copy_influences(body, k, ij, iw, out->stats.vertex_count, &n) != SEAT_OK) abort();
    free(ij);
    free(iw);
    const uint64_t v3 = 3 * out->stats.vertex_count, t3 = 3 * out->stats.triangle_count;
    double* xyz = malloc(sizeof(double) * v3);
    uint32_t* tri = malloc(sizeof(uint32_t) * t3);
    if (seat_body_copy_positions(body, xyz, v3, &n) != SEAT_OK || n != v3) abort();
    if (seat_body_copy_normals(body, xyz, v3, &n) != SEAT_OK || n != v3) abort();
    for (uint64_t i = 0; i < v3; ++i) {
      if (!isfinite(xyz[i])) abort(); /* normals of an accepted body are finite */
    }
    if (seat_body_copy_triangles(body, tri, t3, &n) != SEAT_OK || n != t3) abort();
    free(xyz);
    free(tri);
    seat_body_destroy(body);
  } else if (body != NULL) {
    abort(); /* a failed call must leave no handle */
  }
  seat_context_destroy(ctx);
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz_producer p = {data, size};
  fuzz_body b;
  memset(&b, 0, sizeof b);
  build_valid(&b, &p);
  const uint32_t mutations = fuzz_u32(&p, 0, MAX_MUTATIONS);
  for (uint32_t m = 0; m < mutations; ++m) mutate(&b, &p);

  outcome first, second;
  run_once(&b.desc, &first);
  run_once(&b.desc, &second);
  fuzz_check_status(first.status, first.message);
  if (memcmp(&first, &second, sizeof first) != 0) abort();
#ifdef SEAT_FUZZ_TRACE /* coverage of outcomes: build the replay driver with it */
  printf("%s\n", seat_status_string(first.status));
#endif
  free_body(&b);
  return 0;
}
