/* libFuzzer harness for the struct gates: a valid body desc, context desc and
   stats struct, embedded in larger buffers whose struct_size, flags, reserved
   bytes and tails are fuzzed. Every outcome must be SEAT_OK or
   SEAT_ERR_INVALID_ARGUMENT with a message, the same twice, and the library
   must never write past the stats struct_size the caller gave. The name
   lookups (status, role, stage) take any integer and answer from static
   storage: a name for the values seat.h lists, the documented fallback
   otherwise. */
#include <stdlib.h>
#include <string.h>

#include "fuzz_producer.h"
#include "seat.h"

static const double kBox[8][3] = {{-0.25, -0.2, 0}, {0.25, -0.2, 0},    {0.25, 0.2, 0},
                                  {-0.25, 0.2, 0},  {-0.25, -0.2, 1.2}, {0.25, -0.2, 1.2},
                                  {0.25, 0.2, 1.2}, {-0.25, 0.2, 1.2}};
static const uint32_t kTris[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7},
                                      {0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                                      {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
static const int32_t kParents[8] = {-1, 0, 0, 0, 2, 3, 4, 5};
static const int32_t kRoles[8] = {SEAT_ROLE_PELVIS,  SEAT_ROLE_SPINE_LOWER, SEAT_ROLE_THIGH_L,
                                  SEAT_ROLE_THIGH_R, SEAT_ROLE_SHIN_L,      SEAT_ROLE_SHIN_R,
                                  SEAT_ROLE_FOOT_L,  SEAT_ROLE_FOOT_R};
static const double kHeads[8][3] = {{0, 0, 0.6},       {0, 0, 0.7},       {0, -0.1, 0.6},
                                    {0, 0.1, 0.6},     {-0.2, -0.1, 0.5}, {-0.2, 0.1, 0.5},
                                    {-0.2, -0.1, 0.1}, {-0.2, 0.1, 0.1}};
static const float kWeights[8] = {1, 1, 1, 1, 1, 1, 1, 1};
static const int32_t kJoints[8] = {0, 0, 0, 0, 0, 0, 0, 0};

static seat_array_t view(const void* data, uint64_t n, int32_t type, int32_t comps) {
  seat_array_t a = {data, n, 0, type, comps};
  return a;
}

enum { SLACK = 64 };

typedef struct {
  seat_status_t context_status, body_status;
  unsigned char stats[sizeof(seat_body_stats_t) + SLACK];
} outcome;

static void fuzz_bytes(fuzz_producer* p, unsigned char* bytes, size_t n) {
  uint32_t pokes = fuzz_u32(p, 0, 4);
  for (uint32_t i = 0; i < pokes && n; ++i)
    bytes[fuzz_u32(p, 0, (uint32_t)n - 1)] = (unsigned char)fuzz_u32(p, 0, 255);
}

static void check_names(fuzz_producer* p) {
  const int32_t any = (int32_t)fuzz_u32(p, 0, UINT32_MAX);
  const char* stage = seat_stage_name(any);
  if (stage == NULL ||
      (strcmp(stage, "unknown") == 0) != (any < 0 || any > SEAT_STAGE_WEIGHTED_FIT)) {
    abort();
  }
  const char* role = seat_role_name(any);
  if ((role == NULL) != (any < 0 || any >= SEAT_ROLE_COUNT)) abort();
  if (role != NULL && role[0] == '\0') abort();
  const char* status = seat_status_string((seat_status_t)any);
  if (status == NULL || strncmp(status, "SEAT_", 5) != 0) abort();
}

static void run(fuzz_producer p, outcome* out) {
  memset(out, 0, sizeof *out);
  unsigned char cbuf[sizeof(seat_context_desc_t) + SLACK] = {0};
  seat_context_desc_t cdesc;
  seat_context_desc_init(&cdesc);
  memcpy(cbuf, &cdesc, sizeof cdesc);
  if (fuzz_u32(&p, 0, 1)) fuzz_bytes(&p, cbuf + 4, sizeof cbuf - 4);
  uint32_t csize = fuzz_u32(&p, 0, 1) ? fuzz_u32(&p, 0, sizeof cbuf) : sizeof cdesc;
  memcpy(cbuf, &csize, 4);

  seat_context_t* ctx = (seat_context_t*)(uintptr_t)1;
  out->context_status = seat_context_create((const seat_context_desc_t*)cbuf, &ctx);
  if (out->context_status != SEAT_OK) {
    if (out->context_status != SEAT_ERR_INVALID_ARGUMENT || ctx != NULL) abort();
    if (seat_context_create(NULL, &ctx) != SEAT_OK) abort();
  }

  _Alignas(8) unsigned char bbuf[sizeof(seat_body_desc_t) + SLACK] = {0};
  seat_body_desc_t desc;
  seat_body_desc_init(&desc);
  desc.positions = view(kBox, 8, SEAT_SCALAR_F64, 3);
  desc.triangles = view(kTris, 12, SEAT_SCALAR_U32, 3);
  desc.skin_weights = view(kWeights, 8, SEAT_SCALAR_F32, 1);
  desc.skin_joints = view(kJoints, 8, SEAT_SCALAR_I32, 1);
  desc.joint_parents = view(kParents, 8, SEAT_SCALAR_I32, 1);
  desc.joint_roles = view(kRoles, 8, SEAT_SCALAR_I32, 1);
  desc.joint_heads = view(kHeads, 8, SEAT_SCALAR_F64, 3);
  desc.joint_tails = view(kHeads, 8, SEAT_SCALAR_F64, 3);
  memcpy(bbuf, &desc, sizeof desc);
  /* only the fields that are not pointers: flags, the optional tail, beyond */
  if (fuzz_u32(&p, 0, 1)) {
    size_t from = offsetof(seat_body_desc_t, reserved);
    if (fuzz_u32(&p, 0, 1)) from = offsetof(seat_body_desc_t, flags);
    fuzz_bytes(&p, bbuf + from, from == 4 ? 4 : sizeof bbuf - from);
  }
  uint32_t bsize = fuzz_u32(&p, 0, 1) ? fuzz_u32(&p, 0, sizeof bbuf) : sizeof desc;
  memcpy(bbuf, &bsize, 4);

  seat_body_t* body = (seat_body_t*)(uintptr_t)1;
  out->body_status = seat_body_create(ctx, (const seat_body_desc_t*)bbuf, &body);
  const char* msg = seat_context_last_error(ctx);
  if ((out->body_status == SEAT_OK) != (msg[0] == '\0')) abort();
  if (out->body_status != SEAT_OK && body != NULL) abort();
  if (out->body_status == SEAT_OK) {
    uint32_t ssize = fuzz_u32(&p, 0, sizeof(seat_body_stats_t) + SLACK);
    memset(out->stats, 0xEE, sizeof out->stats);
    memcpy(out->stats, &ssize, 4);
    seat_status_t s = seat_body_stats(body, (seat_body_stats_t*)out->stats);
    if (s != SEAT_OK && s != SEAT_ERR_INVALID_ARGUMENT) abort();
    if (s == SEAT_OK) {
      for (size_t i = ssize; i < sizeof out->stats; ++i) {
        if (out->stats[i] != 0xEE) abort(); /* wrote past struct_size */
      }
    }
    seat_body_destroy(body);
  }
  check_names(&p); /* last, so the corpus drives the structs as before */
  seat_context_destroy(ctx);
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz_producer p = {data, size};
  outcome a, b;
  run(p, &a);
  run(p, &b);
  if (memcmp(&a, &b, sizeof a) != 0) abort();
  return 0;
}
