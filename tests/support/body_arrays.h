/* A body copied out of the library into plain f64 arrays (positions,
   triangles, joints, influences, mass) and rebuilt from them, so a test can
   move it (translate, rotate, re-express in other axes) and seat it again:
   test_stability.c and test_invariance.c. Only seat.h is used. */
#ifndef SEAT_TEST_BODY_ARRAYS_H
#define SEAT_TEST_BODY_ARRAYS_H

#include <math.h>

#include "support/expect.h"
#include "support/seat_copy.h"

typedef struct {
  uint64_t vertex_count, triangle_count, joint_count;
  uint32_t influences;
  double* positions; /* V x 3 */
  uint32_t* triangles;
  int32_t* parents;
  int32_t* roles;
  double* heads; /* J x 3 */
  double* tails;
  int32_t* influence_joints; /* V x influences */
  double* influence_weights;
  double mass_kg;
  double pelvis[3]; /* the pelvis joint's head */
} body_arrays;

static inline body_arrays ba_read(const seat_body_t* body) {
  body_arrays b;
  memset(&b, 0, sizeof b);
  seat_body_stats_t s;
  memset(&s, 0, sizeof s);
  s.struct_size = sizeof s;
  assert_int_equal(seat_body_stats(body, &s), SEAT_OK);
  b.vertex_count = s.vertex_count;
  b.triangle_count = s.triangle_count;
  b.joint_count = s.joint_count;
  b.influences = s.max_influences;
  b.mass_kg = s.mass_kg;
  uint64_t n = 0;
  b.positions = seat_copy_block(sizeof(double) * 3 * b.vertex_count);
  assert_int_equal(seat_body_copy_positions(body, b.positions, 3 * b.vertex_count, &n), SEAT_OK);
  b.triangles = seat_copy_block(sizeof(uint32_t) * 3 * b.triangle_count);
  assert_int_equal(seat_body_copy_triangles(body, b.triangles, 3 * b.triangle_count, &n), SEAT_OK);
  seat_joint_t* joints = seat_copy_block(sizeof(seat_joint_t) * b.joint_count);
  assert_int_equal(seat_body_copy_joints(body, joints, b.joint_count, &n), SEAT_OK);
  b.parents = seat_copy_block(sizeof(int32_t) * b.joint_count);
  b.roles = seat_copy_block(sizeof(int32_t) * b.joint_count);
  b.heads = seat_copy_block(sizeof(double) * 3 * b.joint_count);
  b.tails = seat_copy_block(sizeof(double) * 3 * b.joint_count);
  for (uint64_t j = 0; j < b.joint_count; ++j) {
    b.parents[j] = joints[j].parent;
    b.roles[j] = joints[j].role;
    memcpy(b.heads + 3 * j, joints[j].head, sizeof joints[j].head);
    memcpy(b.tails + 3 * j, joints[j].tail, sizeof joints[j].tail);
    if (joints[j].role == SEAT_ROLE_PELVIS) memcpy(b.pelvis, joints[j].head, sizeof b.pelvis);
  }
  free(joints);
  b.influence_joints = seat_copy_block(sizeof(int32_t) * b.influences * b.vertex_count);
  b.influence_weights = seat_copy_block(sizeof(double) * b.influences * b.vertex_count);
  assert_int_equal(seat_body_copy_influences(body, b.influences, b.influence_joints,
                                             b.influence_weights, b.vertex_count, &n),
                   SEAT_OK);
  return b;
}

static inline body_arrays ba_copy(const body_arrays* a) {
  body_arrays b = *a;
  const size_t v = a->vertex_count, j = a->joint_count, k = a->influences;
  b.positions = seat_copy_block(sizeof(double) * 3 * v);
  memcpy(b.positions, a->positions, sizeof(double) * 3 * v);
  b.triangles = seat_copy_block(sizeof(uint32_t) * 3 * a->triangle_count);
  memcpy(b.triangles, a->triangles, sizeof(uint32_t) * 3 * a->triangle_count);
  b.parents = seat_copy_block(sizeof(int32_t) * j);
  memcpy(b.parents, a->parents, sizeof(int32_t) * j);
  b.roles = seat_copy_block(sizeof(int32_t) * j);
  memcpy(b.roles, a->roles, sizeof(int32_t) * j);
  b.heads = seat_copy_block(sizeof(double) * 3 * j);
  memcpy(b.heads, a->heads, sizeof(double) * 3 * j);
  b.tails = seat_copy_block(sizeof(double) * 3 * j);
  memcpy(b.tails, a->tails, sizeof(double) * 3 * j);
  b.influence_joints = seat_copy_block(sizeof(int32_t) * k * v);
  memcpy(b.influence_joints, a->influence_joints, sizeof(int32_t) * k * v);
  b.influence_weights = seat_copy_block(sizeof(double) * k * v);
  memcpy(b.influence_weights, a->influence_weights, sizeof(double) * k * v);
  return b;
}

static inline void ba_free(body_arrays* b) {
  free(b->positions);
  free(b->triangles);
  free(b->parents);
  free(b->roles);
  free(b->heads);
  free(b->tails);
  free(b->influence_joints);
  free(b->influence_weights);
}

/* Applies f(point, arg) to every position and joint end. */
static inline void ba_map_points(body_arrays* b, void (*f)(double*, const void*), const void* arg) {
  for (uint64_t i = 0; i < b->vertex_count; ++i) f(b->positions + 3 * i, arg);
  for (uint64_t j = 0; j < b->joint_count; ++j) {
    f(b->heads + 3 * j, arg);
    f(b->tails + 3 * j, arg);
  }
  f(b->pelvis, arg);
}

/* The body in the given axes and units (0 = the defaults); normals are
   computed by the library from the triangles. */
static inline seat_body_t* ba_create(seat_context_t* ctx, const body_arrays* b, int32_t up,
                                     int32_t forward, double units) {
  seat_body_desc_t d;
  seat_body_desc_init(&d);
  const int32_t k = (int32_t)b->influences;
  d.positions = (seat_array_t){b->positions, b->vertex_count, 0, SEAT_SCALAR_F64, 3};
  d.triangles = (seat_array_t){b->triangles, b->triangle_count, 0, SEAT_SCALAR_U32, 3};
  d.skin_weights = (seat_array_t){b->influence_weights, b->vertex_count, 0, SEAT_SCALAR_F64, k};
  d.skin_joints = (seat_array_t){b->influence_joints, b->vertex_count, 0, SEAT_SCALAR_I32, k};
  d.joint_parents = (seat_array_t){b->parents, b->joint_count, 0, SEAT_SCALAR_I32, 1};
  d.joint_roles = (seat_array_t){b->roles, b->joint_count, 0, SEAT_SCALAR_I32, 1};
  d.joint_heads = (seat_array_t){b->heads, b->joint_count, 0, SEAT_SCALAR_F64, 3};
  d.joint_tails = (seat_array_t){b->tails, b->joint_count, 0, SEAT_SCALAR_F64, 3};
  d.mass_kg = b->mass_kg;
  d.up_axis = up;
  d.forward_axis = forward;
  d.units_per_metre = units;
  seat_body_t* body = NULL;
  expect_status(ctx, seat_body_create(ctx, &d, &body), SEAT_OK, NULL);
  return body;
}

/* The seat of a body, which must be seated. */
static inline seat_copy ba_seat(seat_context_t* ctx, const seat_body_t* body,
                                const seat_generate_params_t* params) {
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, params, &r), SEAT_OK, NULL);
  seat_copy c = read_seat(r);
  seat_result_destroy(r);
  return c;
}

/* The manikin at a resolution, copied out. */
static inline body_arrays ba_manikin(seat_context_t* ctx, int32_t pose, double female,
                                     double stature, double mass, int32_t vertices) {
  seat_manikin_params_t p;
  seat_manikin_params_init(&p);
  p.pose = pose;
  p.female = female;
  p.stature_m = stature;
  p.mass_kg = mass;
  p.target_vertices = vertices;
  seat_body_t* body = NULL;
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_OK, NULL);
  body_arrays b = ba_read(body);
  seat_body_destroy(body);
  return b;
}

#endif
