/* seat_body_pose: forward kinematics and linear blend skinning of a rest
   body, in local and world rotation spaces, as quaternions or matrices, in
   the caller's frame, and every error of its input. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "support/expect.h"

enum { J = SEAT_ROLE_COUNT - 1 }; /* the manikin: one joint per role */
static const double kPi = 3.14159265358979323846;

typedef struct {
  seat_context_t* ctx;
  seat_body_t* rest;
  double* rest_positions;
  uint64_t vertices;
  seat_joint_t joints[J];
} fixture;

static seat_body_t* standing_manikin(double units, int32_t up, int32_t forward) {
  seat_manikin_params_t p;
  seat_manikin_params_init(&p);
  p.pose = SEAT_POSE_STANDING;
  p.target_vertices = 3000;
  p.units_per_metre = units;
  p.up_axis = up;
  p.forward_axis = forward;
  seat_body_t* body = NULL;
  if (seat_manikin_create(NULL, &p, &body) != SEAT_OK) return NULL;
  return body;
}

static double* copy_positions(const seat_body_t* b, uint64_t* n) {
  seat_body_copy_positions(b, NULL, 0, n);
  double* p = malloc(sizeof(double) * *n);
  assert_int_equal(seat_body_copy_positions(b, p, *n, n), SEAT_OK);
  *n /= 3;
  return p;
}

static int setup(void** state) {
  fixture* f = calloc(1, sizeof *f);
  if (!f || seat_context_create(NULL, &f->ctx) != SEAT_OK) return -1;
  f->rest = standing_manikin(1, 0, 0);
  if (!f->rest) return -1;
  f->rest_positions = copy_positions(f->rest, &f->vertices);
  uint64_t n = 0;
  seat_body_copy_joints(f->rest, f->joints, J, &n);
  *state = f;
  return 0;
}

static int teardown(void** state) {
  fixture* f = *state;
  free(f->rest_positions);
  seat_body_destroy(f->rest);
  seat_context_destroy(f->ctx);
  free(f);
  return 0;
}

static void identity(double q[J][4]) {
  memset(q, 0, sizeof(double) * J * 4);
  for (int j = 0; j < J; ++j) q[j][3] = 1.0;
}

static seat_body_t* pose_with(fixture* f, const void* rotations, int32_t type, int32_t components,
                              int32_t space, const double translation[3]) {
  seat_pose_t pose;
  seat_pose_init(&pose);
  pose.rotations = (seat_array_t){rotations, J, 0, type, components};
  pose.space = space;
  if (translation) memcpy(pose.root_translation, translation, sizeof pose.root_translation);
  seat_body_t* out = NULL;
  expect_status(f->ctx, seat_body_pose(f->ctx, f->rest, &pose, &out), SEAT_OK, NULL);
  return out;
}

static void assert_positions_close(const seat_body_t* a, const double* expected, uint64_t n,
                                   double tol) {
  uint64_t m = 0;
  double* p = copy_positions(a, &m);
  assert_int_equal(m, n);
  double worst = 0;
  for (uint64_t i = 0; i < 3 * n; ++i) worst = fmax(worst, fabs(p[i] - expected[i]));
  if (worst > tol) fail_msg("positions differ by %.3g (> %.3g)", worst, tol);
  free(p);
}

static void identity_keeps_the_body(void** state) {
  fixture* f = *state;
  double q[J][4];
  identity(q);
  for (int32_t space = SEAT_ROTATION_LOCAL; space <= SEAT_ROTATION_WORLD; ++space) {
    seat_body_t* posed = pose_with(f, q, SEAT_SCALAR_F64, 4, space, NULL);
    assert_positions_close(posed, f->rest_positions, f->vertices, 1e-12);
    seat_body_stats_t a, b;
    a.struct_size = b.struct_size = sizeof a;
    seat_body_stats(posed, &a);
    seat_body_stats(f->rest, &b);
    assert_true(a.mass_kg == b.mass_kg); /* posing keeps the mass */
    seat_body_destroy(posed);
  }
}

/* 90 degrees about +Y for the left shin: the lower leg swings forward. */
static void bent_knee(double q[J][4]) {
  identity(q);
  q[SEAT_ROLE_SHIN_L - 1][1] = sin(kPi / 4);
  q[SEAT_ROLE_SHIN_L - 1][3] = cos(kPi / 4);
}

static void local_rotation_bends_the_knee(void** state) {
  fixture* f = *state;
  double q[J][4];
  bent_knee(q);
  seat_body_t* posed = pose_with(f, q, SEAT_SCALAR_F64, 4, SEAT_ROTATION_LOCAL, NULL);
  seat_joint_t joints[J];
  uint64_t n = 0;
  assert_int_equal(seat_body_copy_joints(posed, joints, J, &n), SEAT_OK);
  const seat_joint_t *shin = &joints[SEAT_ROLE_SHIN_L - 1],
                     *rest = &f->joints[SEAT_ROLE_SHIN_L - 1];
  double length = fabs(rest->tail[2] - rest->head[2]);
  /* R_y(90) takes straight down (0, 0, -1) to (-1, 0, 0): forward */
  assert_float_equal(shin->tail[0], shin->head[0] - length, 1e-9);
  assert_float_equal(shin->tail[2], shin->head[2], 1e-9);
  /* the foot went with the shin; the other leg did not move */
  const seat_joint_t* foot = &joints[SEAT_ROLE_FOOT_L - 1];
  assert_float_equal(foot->head[0], shin->tail[0], 1e-9);
  for (int c = 0; c < 3; ++c) {
    assert_float_equal(joints[SEAT_ROLE_SHIN_R - 1].tail[c],
                       f->joints[SEAT_ROLE_SHIN_R - 1].tail[c], 1e-12);
  }
  /* vertices carried (almost) by the shin alone moved rigidly with it */
  uint64_t vertices = f->vertices;
  int32_t* ij = malloc(sizeof(int32_t) * 4 * vertices);
  double* iw = malloc(sizeof(double) * 4 * vertices);
  assert_int_equal(seat_body_copy_influences(f->rest, 4, ij, iw, vertices, &n), SEAT_OK);
  uint64_t m = 0;
  double* p = copy_positions(posed, &m);
  int checked = 0;
  for (uint64_t v = 0; v < vertices; ++v) {
    if (ij[4 * v] != SEAT_ROLE_SHIN_L - 1 || iw[4 * v] < 0.9999) continue;
    const double* r = f->rest_positions + 3 * v;
    double d[3] = {r[0] - rest->head[0], r[1] - rest->head[1], r[2] - rest->head[2]};
    double want[3] = {rest->head[0] + d[2], rest->head[1] + d[1], rest->head[2] - d[0]};
    /* the other joints' at most 1e-4 of weight move it by at most 1e-4 of 1 m */
    for (int c = 0; c < 3; ++c) assert_float_equal(p[3 * v + c], want[c], 1e-4);
    ++checked;
  }
  assert_true(checked > 10);
  free(p);
  free(ij);
  free(iw);
  seat_body_destroy(posed);
}

static void world_matrices_equal_local_quaternions(void** state) {
  fixture* f = *state;
  double q[J][4];
  bent_knee(q);
  seat_body_t* local = pose_with(f, q, SEAT_SCALAR_F64, 4, SEAT_ROTATION_LOCAL, NULL);
  uint64_t n = 0;
  double* expected = copy_positions(local, &n);
  /* the same pose as world matrices: the shin and everything below it turn */
  float m[J][9];
  memset(m, 0, sizeof m);
  for (int j = 0; j < J; ++j) m[j][0] = m[j][4] = m[j][8] = 1;
  static const int32_t turned[] = {SEAT_ROLE_SHIN_L, SEAT_ROLE_FOOT_L, SEAT_ROLE_TOES_L};
  for (int k = 0; k < 3; ++k) {
    float* r = m[turned[k] - 1];
    /* R_y(90) = [0 0 1; 0 1 0; -1 0 0], row-major */
    memset(r, 0, sizeof(float) * 9);
    r[2] = 1;
    r[4] = 1;
    r[6] = -1;
  }
  seat_body_t* world = pose_with(f, m, SEAT_SCALAR_F32, 9, SEAT_ROTATION_WORLD, NULL);
  assert_positions_close(world, expected, n, 1e-9);
  free(expected);
  seat_body_destroy(local);
  seat_body_destroy(world);
}

static void root_translation_moves_everything(void** state) {
  fixture* f = *state;
  double q[J][4];
  identity(q);
  const double t[3] = {0.1, -0.2, 0.05};
  seat_body_t* posed = pose_with(f, q, SEAT_SCALAR_F64, 4, SEAT_ROTATION_LOCAL, t);
  double* expected = malloc(sizeof(double) * 3 * f->vertices);
  for (uint64_t i = 0; i < 3 * f->vertices; ++i) expected[i] = f->rest_positions[i] + t[i % 3];
  assert_positions_close(posed, expected, f->vertices, 1e-12);
  free(expected);
  seat_body_destroy(posed);
}

static void rotations_are_in_the_callers_axes(void** state) {
  fixture* f = *state;
  /* the same manikin in millimetres, Y up, facing +Z (a glTF host) */
  seat_body_t* rest = standing_manikin(1000, SEAT_AXIS_POS_Y, SEAT_AXIS_POS_Z);
  /* internal +Y is the caller's -X here: bend the knee about -X */
  double q[J][4];
  identity(q);
  q[SEAT_ROLE_SHIN_L - 1][0] = -sin(kPi / 4);
  q[SEAT_ROLE_SHIN_L - 1][3] = cos(kPi / 4);
  seat_pose_t pose;
  seat_pose_init(&pose);
  pose.rotations = (seat_array_t){q, J, 0, SEAT_SCALAR_F64, 4};
  seat_body_t* posed = NULL;
  expect_status(f->ctx, seat_body_pose(f->ctx, rest, &pose, &posed), SEAT_OK, NULL);
  seat_joint_t joints[J];
  uint64_t n = 0;
  seat_body_copy_joints(posed, joints, J, &n);
  const seat_joint_t* shin = &joints[SEAT_ROLE_SHIN_L - 1];
  /* forward is the caller's +Z; lengths in millimetres */
  assert_float_equal(shin->tail[1], shin->head[1], 1e-6);
  assert_true(shin->tail[2] - shin->head[2] > 400.0);
  seat_body_destroy(posed);
  seat_body_destroy(rest);
}

static void pose_errors(void** state) {
  fixture* f = *state;
  double q[J][4];
  identity(q);
  seat_pose_t pose;
  seat_pose_init(&pose);
  pose.rotations = (seat_array_t){q, J, 0, SEAT_SCALAR_F64, 4};
  seat_body_t* out = (seat_body_t*)(uintptr_t)1;
  expect_status(f->ctx, seat_body_pose(f->ctx, NULL, &pose, &out), SEAT_ERR_INVALID_ARGUMENT,
                "rest is NULL");
  assert_null(out);
  expect_status(f->ctx, seat_body_pose(f->ctx, f->rest, NULL, &out), SEAT_ERR_INVALID_ARGUMENT,
                "seat_pose_t is NULL");
  pose.space = 7;
  expect_status(f->ctx, seat_body_pose(f->ctx, f->rest, &pose, &out), SEAT_ERR_INVALID_ARGUMENT,
                "space 7 is not SEAT_ROTATION_LOCAL or SEAT_ROTATION_WORLD");
  pose.space = 0;
  pose.reserved[0] = 1;
  expect_status(f->ctx, seat_body_pose(f->ctx, f->rest, &pose, &out), SEAT_ERR_INVALID_ARGUMENT,
                "seat_pose_t.reserved[0] is not zero");
  pose.reserved[0] = 0;
  pose.root_translation[1] = INFINITY;
  expect_status(f->ctx, seat_body_pose(f->ctx, f->rest, &pose, &out), SEAT_ERR_NOT_FINITE,
                "root_translation[1] is not finite");
  pose.root_translation[1] = 0;
  pose.rotations.count = 5;
  expect_status(f->ctx, seat_body_pose(f->ctx, f->rest, &pose, &out), SEAT_ERR_BAD_COUNT,
                "rotations.count is 5; at least 22 needed");
  pose.rotations.count = J;
  pose.rotations.components = 5;
  expect_status(f->ctx, seat_body_pose(f->ctx, f->rest, &pose, &out), SEAT_ERR_BAD_ARRAY_TYPE,
                "rotations.components is 5; it must be 4 (quaternion) or 9 (matrix)");
  pose.rotations.components = 4;
  q[3][0] = NAN;
  expect_status(f->ctx, seat_body_pose(f->ctx, f->rest, &pose, &out), SEAT_ERR_NOT_FINITE,
                "rotations[3] is not finite");
  identity(q);
  q[3][3] = 0;
  expect_status(f->ctx, seat_body_pose(f->ctx, f->rest, &pose, &out), SEAT_ERR_OUT_OF_RANGE,
                "rotations[3] is not a unit quaternion (length 0)");
  double mirror[J][9];
  memset(mirror, 0, sizeof mirror);
  for (int j = 0; j < J; ++j) mirror[j][0] = mirror[j][4] = mirror[j][8] = 1;
  mirror[3][0] = -1; /* a reflection, not a rotation */
  pose.rotations = (seat_array_t){mirror, J, 0, SEAT_SCALAR_F64, 9};
  expect_status(f->ctx, seat_body_pose(f->ctx, f->rest, &pose, &out), SEAT_ERR_OUT_OF_RANGE,
                "rotations[3] is not a rotation matrix (|R^T R - I| = 0, det = -1)");
  pose.rotations.data = NULL;
  expect_status(f->ctx, seat_body_pose(f->ctx, f->rest, &pose, &out), SEAT_ERR_INVALID_ARGUMENT,
                "rotations is required");
  assert_null(out);
}

/* Turning the whole body upside down (the pelvis, the root, 180 degrees
   about X) is a rotation, not a mirror image: the message says so. */
static void upside_down_pose_is_rotated_not_mirrored(void** state) {
  fixture* f = *state;
  double q[J][4];
  identity(q);
  int root = -1;
  for (int j = 0; j < J; ++j) {
    if (f->joints[j].role == SEAT_ROLE_PELVIS) root = j;
  }
  assert_true(root >= 0 && f->joints[root].parent < 0);
  q[root][0] = 1.0; /* (x, y, z, w) = (1, 0, 0, 0): half a turn about X */
  q[root][3] = 0.0;
  seat_pose_t pose;
  seat_pose_init(&pose);
  pose.rotations = (seat_array_t){q, J, 0, SEAT_SCALAR_F64, 4};
  seat_body_t* out = NULL;
  expect_status(f->ctx, seat_body_pose(f->ctx, f->rest, &pose, &out), SEAT_ERR_ROTATED,
                "the body looks rotated: its up axis appears to be -Z; set up_axis (it is +Z)");
  assert_null(out);
}

#define T(name) cmocka_unit_test_setup_teardown(name, setup, teardown)

int main(void) {
  const struct CMUnitTest tests[] = {
      T(identity_keeps_the_body),
      T(local_rotation_bends_the_knee),
      T(world_matrices_equal_local_quaternions),
      T(root_translation_moves_everything),
      T(rotations_are_in_the_callers_axes),
      T(pose_errors),
      T(upside_down_pose_is_rotated_not_mirrored),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
