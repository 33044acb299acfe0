/* libFuzzer harness for seat_manikin_create and seat_body_pose: fuzzed body
   shape, pose, resolution, flags and reserved bytes, joint rotations and bone
   directions (NaN, infinity, zero quaternions, wrong counts and types), then,
   when a body comes out, a fuzzed pose of it. Each input runs twice and must
   give a known status, a message exactly on failure, and the same bytes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_producer.h"
#include "seat.h"

enum { ROWS = SEAT_ROLE_COUNT, JOINTS = SEAT_ROLE_COUNT - 1 };

typedef struct {
  seat_status_t manikin, pose;
  char message[512];
  seat_body_stats_t stats, posed;
} outcome;

static double near_valid(fuzz_producer* p, double lo, double hi) {
  return fuzz_u32(p, 0, 3) ? lo + (hi - lo) * fuzz_u32(p, 0, 1000) / 1000.0 : fuzz_f64(p);
}

static void fill(fuzz_producer* p, double* values, size_t n, double base_w) {
  for (size_t i = 0; i < n; ++i) values[i] = (i % 4 == 3) ? base_w : 0.0;
  uint32_t pokes = fuzz_u32(p, 0, 6);
  for (uint32_t k = 0; k < pokes; ++k) values[fuzz_u32(p, 0, (uint32_t)n - 1)] = fuzz_f64(p);
}

static void build_params(fuzz_producer* p, seat_manikin_params_t* m, double* rotations,
                         double* directions) {
  seat_manikin_params_init(m);
  m->female = near_valid(p, 0, 1);
  m->stature_m = near_valid(p, 1.4, 2.1);
  m->mass_kg = near_valid(p, 40, 150);
  m->pose = (int32_t)fuzz_u32(p, 0, SEAT_POSE_COUNT + 1) - 1;
  m->target_vertices = fuzz_u32(p, 0, 15) ? 3000 : (int32_t)fuzz_u32(p, 0, 60000);
  if (fuzz_u32(p, 0, 15) == 0) m->flags = fuzz_u32(p, 0, 3);
  if (fuzz_u32(p, 0, 15) == 0) m->reserved[fuzz_u32(p, 0, sizeof m->reserved - 1)] = 1;
  if (fuzz_u32(p, 0, 3) == 0) {
    fill(p, rotations, 4 * ROWS, 1.0);
    m->joint_rotations = (seat_array_t){rotations, ROWS, 0, SEAT_SCALAR_F64, 4};
    if (fuzz_u32(p, 0, 7) == 0) m->joint_rotations.count = fuzz_u32(p, 0, ROWS);
    if (fuzz_u32(p, 0, 7) == 0) m->joint_rotations.components = (int32_t)fuzz_u32(p, 0, 4);
  }
  if (fuzz_u32(p, 0, 3) == 0) {
    fill(p, directions, 3 * ROWS, 0.0);
    m->bone_directions = (seat_array_t){directions, ROWS, 0, SEAT_SCALAR_F64, 3};
  }
  if (fuzz_u32(p, 0, 7) == 0) m->up_axis = (int32_t)fuzz_u32(p, 0, 7);
}

static void run(fuzz_producer p, outcome* out) {
  memset(out, 0, sizeof *out);
  double rotations[4 * ROWS], directions[3 * ROWS], pose_rotations[9 * JOINTS];
  seat_manikin_params_t m;
  build_params(&p, &m, rotations, directions);
  seat_context_t* ctx = NULL;
  if (seat_context_create(NULL, &ctx) != SEAT_OK) abort();
  seat_body_t* body = (seat_body_t*)(uintptr_t)1;
  out->manikin = seat_manikin_create(ctx, &m, &body);
  if ((out->manikin == SEAT_OK) != (seat_context_last_error(ctx)[0] == '\0')) abort();
  snprintf(out->message, sizeof out->message, "%s", seat_context_last_error(ctx));
  if (out->manikin != SEAT_OK) {
    if (body != NULL) abort();
    seat_context_destroy(ctx);
    return;
  }
  out->stats.struct_size = sizeof out->stats;
  seat_body_stats(body, &out->stats);
  const int32_t components = fuzz_u32(&p, 0, 1) ? 4 : 9;
  for (int i = 0; i < 9 * JOINTS; ++i) {
    pose_rotations[i] = components == 4 ? (i % 4 == 3) : (i % 9 == 0 || i % 9 == 4 || i % 9 == 8);
  }
  uint32_t pokes = fuzz_u32(&p, 0, 4);
  for (uint32_t k = 0; k < pokes; ++k)
    pose_rotations[fuzz_u32(&p, 0, 9 * JOINTS - 1)] = fuzz_f64(&p);
  seat_pose_t pose;
  seat_pose_init(&pose);
  pose.rotations = (seat_array_t){pose_rotations, JOINTS, 0, SEAT_SCALAR_F64, components};
  pose.space = (int32_t)fuzz_u32(&p, 0, 2);
  seat_body_t* posed = (seat_body_t*)(uintptr_t)1;
  out->pose = seat_body_pose(ctx, body, &pose, &posed);
  if ((out->pose == SEAT_OK) != (seat_context_last_error(ctx)[0] == '\0')) abort();
  if (out->pose == SEAT_OK) {
    out->posed.struct_size = sizeof out->posed;
    seat_body_stats(posed, &out->posed);
    seat_body_destroy(posed);
  } else if (posed != NULL) {
    abort();
  }
  seat_body_destroy(body);
  seat_context_destroy(ctx);
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz_producer p = {data, size};
  outcome a, b;
  run(p, &a);
  run(p, &b);
  if (strcmp(seat_status_string(a.manikin), "SEAT_ERR_UNKNOWN") == 0) abort();
  if (a.manikin == SEAT_ERR_INTERNAL || a.pose == SEAT_ERR_INTERNAL) abort();
  if (memcmp(&a, &b, sizeof a) != 0) abort();
  return 0;
}
