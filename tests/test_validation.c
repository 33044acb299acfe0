/* Every rejection of seat_body_create: its own status, a message naming the
   field and index, and no half-made handle. Each test breaks one thing in an
   otherwise valid body. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "support/expect.h"
#include "support/test_bodies.h"

#include "support/box_fixture.h"

/* Creates the body and checks status, message and that no handle is left. */
#define expect_rejected(f, status, fragment)                                               \
  do {                                                                                     \
    seat_body_t* body_ = (seat_body_t*)(uintptr_t)1;                                       \
    expect_status((f)->ctx, seat_body_create((f)->ctx, &(f)->body.desc, &body_), (status), \
                  (fragment));                                                             \
    assert_null(body_);                                                                    \
  } while (0)

static void the_unbroken_body_is_accepted(void** state) {
  fixture* f = *state;
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_OK, NULL);
  assert_non_null(body);
  seat_body_destroy(body);
}

static void required_arrays(void** state) {
  fixture* f = *state;
  f->body.desc.positions.data = NULL;
  expect_rejected(f, SEAT_ERR_INVALID_ARGUMENT, "positions is required");
  tb_update_desc(&f->body);
  f->body.desc.joint_tails.data = NULL;
  expect_rejected(f, SEAT_ERR_INVALID_ARGUMENT, "joint_tails is required");
  tb_update_desc(&f->body);
  f->body.desc.skin_weights.data = NULL;
  expect_rejected(f, SEAT_ERR_INVALID_ARGUMENT, "skin_weights is required");
}

static void array_types(void** state) {
  fixture* f = *state;
  f->body.desc.positions.scalar_type = 9;
  expect_rejected(f, SEAT_ERR_BAD_ARRAY_TYPE,
                  "positions.scalar_type 9 is not allowed: use SEAT_SCALAR_F32 or SEAT_SCALAR_F64");
  f->body.desc.positions.scalar_type = SEAT_SCALAR_I32;
  expect_rejected(f, SEAT_ERR_BAD_ARRAY_TYPE, "positions.scalar_type 3");
  tb_update_desc(&f->body);
  f->body.desc.positions.components = 2;
  expect_rejected(f, SEAT_ERR_BAD_ARRAY_TYPE, "positions.components is 2; it must be 3");
  tb_update_desc(&f->body);
  f->body.desc.triangles.scalar_type = SEAT_SCALAR_F32;
  expect_rejected(f, SEAT_ERR_BAD_ARRAY_TYPE,
                  "triangles.scalar_type 1 is not allowed: use SEAT_SCALAR_I32 or SEAT_SCALAR_U32");
  tb_update_desc(&f->body);
  f->body.desc.joint_parents.scalar_type = SEAT_SCALAR_U32;
  expect_rejected(f, SEAT_ERR_BAD_ARRAY_TYPE, "joint_parents.scalar_type 4");
  tb_update_desc(&f->body);
  f->body.desc.skin_weights.components = TB_JOINTS - 1; /* dense needs J */
  expect_rejected(f, SEAT_ERR_BAD_ARRAY_TYPE,
                  "skin_weights needs one weight per joint (9), but it has 8");
}

/* Influence-layout weights without their joints: the message names what is
   missing, not a component count the caller never meant. */
static void missing_skin_joints_says_so(void** state) {
  fixture* f = *state;
  f->body.desc.skin_weights.components = 4;
  f->body.desc.skin_weights.stride_bytes = sizeof(double) * TB_JOINTS;
  expect_rejected(f, SEAT_ERR_BAD_ARRAY_TYPE,
                  "skin_joints is not given, so skin_weights needs one weight per joint (9), but "
                  "it has 4: give skin_joints");
}

static void counts(void** state) {
  fixture* f = *state;
  f->body.desc.positions.count = 2;
  expect_rejected(f, SEAT_ERR_BAD_COUNT, "positions.count is 2; at least 3 needed");
  tb_update_desc(&f->body);
  f->body.desc.triangles.count = 0;
  expect_rejected(f, SEAT_ERR_BAD_COUNT, "triangles.count is 0; at least 1 needed");
  tb_update_desc(&f->body);
  f->body.desc.positions.count = 50000001;
  expect_rejected(f, SEAT_ERR_BAD_COUNT, "positions.count is 50000001; at most 50000000");
  tb_update_desc(&f->body);
  f->body.desc.normals = f->body.desc.positions;
  f->body.desc.normals.count = 7;
  expect_rejected(f, SEAT_ERR_BAD_COUNT, "normals.count is 7; it must equal positions.count (8)");
  tb_update_desc(&f->body);
  f->body.desc.joint_roles.count = 8;
  expect_rejected(f, SEAT_ERR_BAD_COUNT,
                  "joint_roles.count is 8; it must equal joint_parents.count (9)");
  tb_update_desc(&f->body);
  f->body.desc.skin_weights.count = 7;
  expect_rejected(f, SEAT_ERR_BAD_COUNT, "skin_weights.count is 7");
}

static void strides(void** state) {
  fixture* f = *state;
  f->body.desc.positions.stride_bytes = 16;
  expect_rejected(f, SEAT_ERR_BAD_STRIDE,
                  "positions.stride_bytes 16 is smaller than one element (24 bytes)");
  tb_update_desc(&f->body);
  f->body.desc.positions.stride_bytes = UINT64_MAX / 4;
  expect_rejected(f, SEAT_ERR_SIZE_OVERFLOW,
                  "positions: count 8 x stride_bytes 4611686018427387903 overflows");
  tb_update_desc(&f->body);
  f->body.desc.triangles.stride_bytes = UINT64_MAX / 11;
  expect_rejected(f, SEAT_ERR_SIZE_OVERFLOW, "triangles: count 12 x stride_bytes");
}

static void strided_f32_input_is_read_correctly(void** state) {
  fixture* f = *state;
  /* positions as f32 inside a padded 20-byte record */
  unsigned char records[8 * 20];
  for (int i = 0; i < 8; ++i) {
    float p[3] = {(float)f->body.positions[3 * i], (float)f->body.positions[3 * i + 1],
                  (float)f->body.positions[3 * i + 2]};
    memset(records + 20 * i, 0xFF, 20);
    memcpy(records + 20 * i + 1, p, sizeof p); /* unaligned on purpose */
  }
  f->body.desc.positions.data = records + 1;
  f->body.desc.positions.scalar_type = SEAT_SCALAR_F32;
  f->body.desc.positions.stride_bytes = 20;
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_OK, NULL);
  double out[24];
  assert_int_equal(seat_body_copy_positions(body, out, 24, NULL), SEAT_OK);
  for (int i = 0; i < 24; ++i) assert_float_equal(out[i], f->body.positions[i], 1e-7);
  seat_body_destroy(body);
}

static void non_finite_values(void** state) {
  fixture* f = *state;
  f->body.positions[3 * 5 + 1] = NAN;
  expect_rejected(f, SEAT_ERR_NOT_FINITE, "positions[5] is not finite (component 1 is NaN)");
  f->body.positions[3 * 5 + 1] = 0.2;
  f->body.heads[3 * 4 + 2] = INFINITY;
  expect_rejected(f, SEAT_ERR_NOT_FINITE, "joint_heads[4] is not finite (component 2 is infinite)");
  f->body.heads[3 * 4 + 2] = 0.5;
  f->body.tails[0] = -INFINITY;
  expect_rejected(f, SEAT_ERR_NOT_FINITE, "joint_tails[0] is not finite");
  f->body.tails[0] = 0.0;
  f->body.weights[6 * TB_JOINTS + 2] = NAN;
  expect_rejected(f, SEAT_ERR_NOT_FINITE, "skin_weights[6] is not finite");
}

static void normals(void** state) {
  fixture* f = *state;
  f->body.normals = calloc(24, sizeof(double));
  for (int i = 0; i < 8; ++i) f->body.normals[3 * i + 2] = 2.0; /* any length */
  tb_update_desc(&f->body);
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_OK, NULL);
  double n[24];
  assert_int_equal(seat_body_copy_normals(body, n, 24, NULL), SEAT_OK);
  assert_float_equal(n[2], 1.0, 1e-15); /* given normals are normalised */
  seat_body_destroy(body);
  f->body.normals[3 * 4 + 0] = INFINITY;
  expect_rejected(f, SEAT_ERR_NOT_FINITE, "normals[4] is not finite");
  f->body.normals[3 * 4 + 0] = 0.0;
  f->body.normals[3 * 3 + 2] = 0.0;
  expect_rejected(f, SEAT_ERR_ZERO_NORMAL, "normals[3] has zero length");
}

static void vertex_without_triangles_has_no_normal(void** state) {
  fixture* f = *state;
  /* a ninth vertex that no triangle uses, inside the box */
  tb_body* b = &f->body;
  b->positions = realloc(b->positions, sizeof(double) * 27);
  b->positions[24] = 0.0;
  b->positions[25] = 0.0;
  b->positions[26] = 0.5;
  b->weights = realloc(b->weights, sizeof(double) * 9 * TB_JOINTS);
  memset(b->weights + 8 * TB_JOINTS, 0, sizeof(double) * TB_JOINTS);
  b->weights[8 * TB_JOINTS] = 1.0;
  b->vertex_count = 9;
  tb_update_desc(b);
  expect_rejected(f, SEAT_ERR_ZERO_NORMAL,
                  "positions[8] is in no triangle with an area, so its normal cannot be computed");
}

static void triangle_indices(void** state) {
  fixture* f = *state;
  f->body.triangles[3 * 2 + 1] = 99;
  expect_rejected(f, SEAT_ERR_INDEX_OUT_OF_RANGE,
                  "triangles[2][1] = 99 is out of range: positions has 8 vertices");
  f->body.triangles[3 * 2 + 1] = 8;
  expect_rejected(f, SEAT_ERR_INDEX_OUT_OF_RANGE, "triangles[2][1] = 8 is out of range");
  f->body.triangles[3 * 2 + 1] = (uint32_t)-1; /* read as i32: -1 */
  f->body.desc.triangles.scalar_type = SEAT_SCALAR_I32;
  expect_rejected(f, SEAT_ERR_INDEX_OUT_OF_RANGE, "triangles[2][1] = -1 is out of range");
  f->body.desc.triangles.scalar_type = SEAT_SCALAR_U32;
  expect_rejected(f, SEAT_ERR_INDEX_OUT_OF_RANGE, "triangles[2][1] = 4294967295");
}

static void degenerate_triangles_are_counted_not_fatal(void** state) {
  fixture* f = *state;
  tb_body* b = &f->body;
  b->triangles = realloc(b->triangles, sizeof(uint32_t) * 3 * 14);
  uint32_t extra[6] = {0, 0, 1, /* repeated index */ 4, 6, 4};
  memcpy(b->triangles + 36, extra, sizeof extra);
  b->triangle_count = 14;
  tb_update_desc(b);
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &b->desc, &body), SEAT_OK, NULL);
  seat_body_stats_t s;
  s.struct_size = sizeof s;
  assert_int_equal(seat_body_stats(body, &s), SEAT_OK);
  assert_int_equal(s.triangle_count, 14);
  assert_int_equal(s.degenerate_triangle_count, 2);
  assert_float_equal(s.volume, 0.24, 1e-12); /* they add nothing */
  seat_body_destroy(body);
}

static void skinning_weights(void** state) {
  fixture* f = *state;
  f->body.weights[6 * TB_JOINTS + 0] = -0.5;
  expect_rejected(f, SEAT_ERR_NEGATIVE_WEIGHT, "skin_weights[6][0] = -0.5 is negative");
  f->body.weights[6 * TB_JOINTS + 0] = 0.0;
  expect_rejected(f, SEAT_ERR_ZERO_WEIGHT_SUM, "skin_weights[6] sums to zero");
}

static void influence_layout(void** state) {
  fixture* f = *state;
  float w[8][2];
  int32_t j[8][2];
  for (int i = 0; i < 8; ++i) {
    w[i][0] = 3.0f; /* rows are relative: 3 and 1 mean 0.75 and 0.25 */
    w[i][1] = 1.0f;
    j[i][0] = i < 4 ? TB_THIGH_L : TB_THIGH_R;
    j[i][1] = TB_PELVIS;
  }
  w[7][1] = 0.0f;
  j[7][1] = -1; /* padding: a zero weight's index is not read */
  seat_body_desc_t* d = &f->body.desc;
  d->skin_weights.data = w;
  d->skin_weights.scalar_type = SEAT_SCALAR_F32;
  d->skin_weights.components = 2;
  d->skin_joints.data = j;
  d->skin_joints.count = 8;
  d->skin_joints.scalar_type = SEAT_SCALAR_I32;
  d->skin_joints.components = 2;
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, d, &body), SEAT_OK, NULL);
  seat_body_stats_t s;
  s.struct_size = sizeof s;
  assert_int_equal(seat_body_stats(body, &s), SEAT_OK);
  assert_int_equal(s.role_vertex_count[SEAT_ROLE_THIGH_L], 4);
  assert_int_equal(s.role_vertex_count[SEAT_ROLE_THIGH_R], 4);
  assert_int_equal(s.role_vertex_count[SEAT_ROLE_PELVIS], 0);
  seat_body_destroy(body);

  j[3][0] = 40;
  expect_rejected(f, SEAT_ERR_INDEX_OUT_OF_RANGE,
                  "skin_joints[3][0] = 40 is out of range: the skeleton has 9 joints");
  j[3][0] = TB_THIGH_L;
  w[3][1] = -1.0f;
  expect_rejected(f, SEAT_ERR_NEGATIVE_WEIGHT, "skin_weights[3][1] = -1 is negative");
  w[3][1] = 1.0f;
  d->skin_joints.components = 3;
  expect_rejected(f, SEAT_ERR_BAD_ARRAY_TYPE, "skin_joints.components is 3; it must be 2");
  d->skin_joints.components = 2;
  d->skin_joints.count = 9;
  expect_rejected(f, SEAT_ERR_BAD_COUNT, "skin_joints.count is 9; it must equal positions.count");
}

static void joint_parents(void** state) {
  fixture* f = *state;
  f->body.parents[2] = 17;
  expect_rejected(f, SEAT_ERR_BAD_PARENT,
                  "joint_parents[2] = 17 is out of range: use -1 for a root or 0..8");
  f->body.parents[2] = -2;
  expect_rejected(f, SEAT_ERR_BAD_PARENT, "joint_parents[2] = -2 is out of range");
  f->body.parents[2] = 2;
  expect_rejected(f, SEAT_ERR_BAD_PARENT, "joint_parents[2] = 2 is the joint itself");
  f->body.parents[2] = 0;
  /* 4 (shin_l) -> 2 (thigh_l) -> 6 (foot_l) -> 4 */
  f->body.parents[2] = 6;
  expect_rejected(
      f, SEAT_ERR_SKELETON_CYCLE,
      "joint_parents: joint 2 is on a cycle (2 -> 6 -> 4 -> 2) that never reaches a root");
  f->body.parents[2] = 0;
  f->body.parents[0] = 1; /* the root's parent is its child: no root at all */
  expect_rejected(f, SEAT_ERR_SKELETON_CYCLE, "joint 0 is on a cycle (0 -> 1 -> 0)");
}

static void joint_roles(void** state) {
  fixture* f = *state;
  f->body.roles[3] = 99;
  expect_rejected(f, SEAT_ERR_BAD_ROLE, "joint_roles[3] = 99 is not a SEAT_ROLE_* value (0..22)");
  f->body.roles[3] = -1;
  expect_rejected(f, SEAT_ERR_BAD_ROLE, "joint_roles[3] = -1");
  f->body.roles[3] = SEAT_ROLE_THIGH_R;
  static const struct {
    int joint;
    const char* name;
  } required[] = {{TB_PELVIS, "pelvis"}, {TB_THIGH_L, "thigh_l"}, {TB_THIGH_R, "thigh_r"},
                  {TB_SHIN_L, "shin_l"}, {TB_SHIN_R, "shin_r"},   {TB_FOOT_L, "foot_l"},
                  {TB_FOOT_R, "foot_r"}};
  for (size_t i = 0; i < sizeof required / sizeof required[0]; ++i) {
    int32_t keep = f->body.roles[required[i].joint];
    f->body.roles[required[i].joint] = SEAT_ROLE_OTHER;
    char expected[96];
    snprintf(expected, sizeof expected, "joint_roles: no joint has the required role %s",
             required[i].name);
    expect_rejected(f, SEAT_ERR_MISSING_ROLE, expected);
    f->body.roles[required[i].joint] = keep;
  }
  f->body.roles[TB_SPINE] = SEAT_ROLE_NECK;
  expect_rejected(f, SEAT_ERR_MISSING_ROLE, "no joint has a spine role");
  f->body.roles[TB_SPINE] = SEAT_ROLE_SPINE_UPPER; /* any spine role will do */
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_OK, NULL);
  seat_body_destroy(body);
}

static void scale_suggests_units(void** state) {
  fixture* f = *state;
  tb_to_frame(&f->body, SEAT_AXIS_POS_Z, SEAT_AXIS_NEG_X, 1000.0);
  f->body.desc.units_per_metre = 0; /* the caller forgot: metres assumed */
  expect_rejected(f, SEAT_ERR_BODY_SCALE,
                  "positions: body size 1200 m (largest bounding-box extent 1200 at "
                  "units_per_metre = 1) is outside 0.5-2.6 m; the numbers look like "
                  "millimetres: set units_per_metre = 1000");
  f->body.desc.units_per_metre = 1000;
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_OK, NULL);
  seat_body_destroy(body);

  tb_free(&f->body);
  tb_make_box(&f->body, 0.5, 0.4, 1.2);
  tb_to_frame(&f->body, SEAT_AXIS_POS_Z, SEAT_AXIS_NEG_X, 1.0 / 0.0254);
  f->body.desc.units_per_metre = 1;
  expect_rejected(f, SEAT_ERR_BODY_SCALE, "inches: set units_per_metre = 39.3701");

  f->body.desc.units_per_metre = 1000; /* inches taken as millimetres */
  expect_rejected(f, SEAT_ERR_BODY_SCALE, "body size 0.0472441 m");
  expect_rejected(f, SEAT_ERR_BODY_SCALE, "inches: set units_per_metre = 39.3701");
}

static void scale_without_a_plausible_unit(void** state) {
  fixture* f = *state;
  tb_free(&f->body);
  tb_make_box(&f->body, 0.1, 0.1, 0.3); /* a doll: 0.3 m */
  expect_rejected(f, SEAT_ERR_BODY_SCALE,
                  "is outside 0.5-2.6 m; check the positions and units_per_metre");
}

static void mirrored_bodies(void** state) {
  fixture* f = *state;
  /* Data from a left-handed host: mirrored geometry whose winding is
     counter-clockwise in the mirror, read as right-handed. */
  tb_body* b = &f->body;
  for (uint32_t i = 0; i < b->vertex_count; ++i) b->positions[3 * i + 1] *= -1;
  for (int j = 0; j < TB_JOINTS; ++j) {
    b->heads[3 * j + 1] *= -1;
    b->tails[3 * j + 1] *= -1;
  }
  tb_flip_winding(b);
  expect_rejected(f, SEAT_ERR_MIRRORED,
                  "joint_heads: the body is mirrored: its left-role joints (thigh_l, "
                  "clavicle_l, upper_arm_l) lie on its right for up_axis +Z and "
                  "forward_axis -X");
  /* The same body, correct again. */
  tb_free(b);
  tb_make_box(b, 0.5, 0.4, 1.2);
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &b->desc, &body), SEAT_OK, NULL);
  seat_body_destroy(body);
  /* Swapped labels. */
  b->roles[TB_THIGH_L] = SEAT_ROLE_THIGH_R;
  b->roles[TB_THIGH_R] = SEAT_ROLE_THIGH_L;
  expect_rejected(f, SEAT_ERR_MIRRORED, "the left/right roles may be swapped");
  b->roles[TB_THIGH_L] = SEAT_ROLE_THIGH_L;
  b->roles[TB_THIGH_R] = SEAT_ROLE_THIGH_R;
  /* A person facing +X declared as facing -X: turned, not mirrored. */
  tb_to_frame(b, SEAT_AXIS_POS_Z, SEAT_AXIS_POS_X, 1.0);
  b->desc.forward_axis = SEAT_AXIS_NEG_X;
  expect_rejected(f, SEAT_ERR_ROTATED,
                  "joint_heads: the body looks rotated: it faces +X; set forward_axis (it is -X)");
}

/* Degenerate triangles enclose no volume; that is what the message says,
   not that they are wound clockwise. */
static void degenerate_triangles_say_so(void** state) {
  fixture* f = *state;
  for (uint32_t t = 0; t < f->body.triangle_count; ++t) {
    f->body.triangles[3 * t + 2] = f->body.triangles[3 * t + 1];
  }
  expect_rejected(f, SEAT_ERR_INVALID_INPUT,
                  "triangles: 12 of the 12 triangles are degenerate (no area: repeated or "
                  "collinear corners), so the mesh encloses no volume");
}

/* Proper rotations (wrong axes, a body turned) are not mirror images: the
   message names the axes the body appears to have. */
static void rotated_bodies_are_not_mirrored(void** state) {
  fixture* f = *state;
  tb_body* b = &f->body;
  /* Upside down: Z-up data declared with up_axis -Z. */
  b->desc.up_axis = SEAT_AXIS_NEG_Z;
  expect_rejected(f, SEAT_ERR_ROTATED,
                  "joint_heads: the body looks rotated: its up axis appears to be +Z; set "
                  "up_axis (it is -Z)");
  /* A Y-up glTF body (facing +Z) given with the default axes. */
  tb_to_frame(b, SEAT_AXIS_POS_Y, SEAT_AXIS_POS_Z, 1.0);
  b->desc.up_axis = SEAT_AXIS_DEFAULT;
  b->desc.forward_axis = SEAT_AXIS_DEFAULT;
  expect_rejected(f, SEAT_ERR_ROTATED,
                  "the body looks rotated: its up axis appears to be +Y; set up_axis");
  /* and with them set, it is accepted */
  b->desc.up_axis = SEAT_AXIS_POS_Y;
  b->desc.forward_axis = SEAT_AXIS_POS_Z;
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &b->desc, &body), SEAT_OK, NULL);
  seat_body_destroy(body);
}

static uint64_t inward_normal_count(fixture* f) {
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_OK, NULL);
  seat_body_stats_t s;
  memset(&s, 0, sizeof s);
  s.struct_size = sizeof s;
  assert_int_equal(seat_body_stats(body, &s), SEAT_OK);
  seat_body_destroy(body);
  return s.inward_normal_count;
}

/* Given normals against the outward-wound triangles: a few pointing inwards
   are a warning count in the stats; mostly inwards is an error of its own. */
static void given_normals_are_compared_with_the_triangles(void** state) {
  fixture* f = *state;
  tb_body* b = &f->body;
  b->normals = calloc(3 * b->vertex_count, sizeof(double));
  for (uint32_t i = 0; i < b->vertex_count; ++i) { /* a box corner's: away from its centre */
    b->normals[3 * i] = b->positions[3 * i];
    b->normals[3 * i + 1] = b->positions[3 * i + 1];
    b->normals[3 * i + 2] = b->positions[3 * i + 2] - 0.6;
  }
  tb_update_desc(b);
  assert_int_equal(inward_normal_count(f), 0);
  for (int c = 0; c < 3; ++c) b->normals[3 * 5 + c] *= -1;
  assert_int_equal(inward_normal_count(f), 1);
  for (uint32_t i = 0; i < 3 * b->vertex_count; ++i) b->normals[i] *= -1;
  expect_rejected(f, SEAT_ERR_INVERTED_MESH,
                  "normals: 7 of 8 given normals point into the body, against its outward-wound "
                  "triangles: negate the normals");
  /* without normals there is nothing to count */
  b->desc.normals.data = NULL;
  assert_int_equal(inward_normal_count(f), 0);
}

/* A given mass has a range (a person's), checked like every other field. */
static void mass_has_a_range(void** state) {
  fixture* f = *state;
  f->body.desc.mass_kg = 1e300;
  expect_rejected(f, SEAT_ERR_OUT_OF_RANGE, "mass_kg 1e+300 is outside 1-1000 kg");
  f->body.desc.mass_kg = 0.5;
  expect_rejected(f, SEAT_ERR_OUT_OF_RANGE, "mass_kg 0.5 is outside 1-1000 kg");
  f->body.desc.mass_kg = 1000.5;
  expect_rejected(f, SEAT_ERR_OUT_OF_RANGE, "mass_kg 1000.5 is outside 1-1000 kg");
  f->body.desc.mass_kg = 1000;
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_OK, NULL);
  seat_body_destroy(body);
}

/* A weight row whose sum overflows would become all zeros: rejected, while
   the same ratios at a finite scale are kept. */
static void weight_rows_must_sum_to_a_finite_value(void** state) {
  fixture* f = *state;
  double* row = f->body.weights + 5 * TB_JOINTS;
  row[0] = 1e308;
  row[1] = 1e308;
  expect_rejected(f, SEAT_ERR_NOT_FINITE,
                  "skin_weights[5] sums to infinity (its weights overflow double precision)");
  row[0] = row[1] = 1e300;
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_OK, NULL);
  int32_t joints[8][2];
  double weights[8][2];
  uint64_t rows = 0;
  assert_int_equal(seat_body_copy_influences(body, 2, &joints[0][0], &weights[0][0], 8, &rows),
                   SEAT_OK);
  assert_true(weights[5][0] == 0.5 && weights[5][1] == 0.5);
  seat_body_destroy(body);
}

static void inverted_winding(void** state) {
  fixture* f = *state;
  tb_flip_winding(&f->body);
  expect_rejected(f, SEAT_ERR_INVERTED_MESH,
                  "triangles enclose a volume of -0.24 m^3, which must be positive");
}

static void axes_and_units_arguments(void** state) {
  fixture* f = *state;
  f->body.desc.forward_axis = SEAT_AXIS_NEG_Z;
  expect_rejected(f, SEAT_ERR_INVALID_ARGUMENT,
                  "forward_axis -Z is not perpendicular to up_axis +Z");
  f->body.desc.forward_axis = 7;
  expect_rejected(f, SEAT_ERR_INVALID_ARGUMENT, "forward_axis 7 is not a SEAT_AXIS_* value");
  f->body.desc.forward_axis = SEAT_AXIS_NEG_X;
  f->body.desc.up_axis = -3;
  expect_rejected(f, SEAT_ERR_INVALID_ARGUMENT, "up_axis -3 is not a SEAT_AXIS_* value");
  f->body.desc.up_axis = SEAT_AXIS_POS_Z;
  f->body.desc.units_per_metre = -1000;
  expect_rejected(f, SEAT_ERR_INVALID_ARGUMENT,
                  "units_per_metre -1000 must be finite and positive");
  f->body.desc.units_per_metre = NAN;
  expect_rejected(f, SEAT_ERR_INVALID_ARGUMENT, "units_per_metre nan");
  /* a body 1e300 units tall would report its volume as infinity */
  f->body.desc.units_per_metre = 1e300;
  expect_rejected(f, SEAT_ERR_INVALID_ARGUMENT,
                  "units_per_metre 1e+300 is outside 1e-06-1e+09 (0 = metres)");
  f->body.desc.units_per_metre = 1e-7;
  expect_rejected(f, SEAT_ERR_INVALID_ARGUMENT,
                  "units_per_metre 1e-07 is outside 1e-06-1e+09 (0 = metres)");
  f->body.desc.units_per_metre = 1;
  f->body.desc.mass_kg = -70;
  expect_rejected(f, SEAT_ERR_INVALID_ARGUMENT, "mass_kg -70 must be finite and positive");
  f->body.desc.mass_kg = INFINITY;
  expect_rejected(f, SEAT_ERR_INVALID_ARGUMENT, "mass_kg inf");
}

#define T(name) cmocka_unit_test_setup_teardown(name, setup, teardown)

int main(void) {
  const struct CMUnitTest tests[] = {
      T(the_unbroken_body_is_accepted),
      T(required_arrays),
      T(array_types),
      T(counts),
      T(strides),
      T(strided_f32_input_is_read_correctly),
      T(non_finite_values),
      T(normals),
      T(vertex_without_triangles_has_no_normal),
      T(triangle_indices),
      T(degenerate_triangles_are_counted_not_fatal),
      T(skinning_weights),
      T(influence_layout),
      T(joint_parents),
      T(joint_roles),
      T(scale_suggests_units),
      T(scale_without_a_plausible_unit),
      T(mirrored_bodies),
      T(inverted_winding),
      T(missing_skin_joints_says_so),
      T(degenerate_triangles_say_so),
      T(rotated_bodies_are_not_mirrored),
      T(given_normals_are_compared_with_the_triangles),
      T(mass_has_a_range),
      T(weight_rows_must_sum_to_a_finite_value),
      T(axes_and_units_arguments),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
