/* The built-in manikin: anthropometry (stature and mass within 2 %), a closed,
   oriented, 2-manifold skin without self-intersections in every pose, at most
   four skinning weights a vertex summing to one, one joint per role, the
   pose inputs (named poses, joint rotations, bone directions), the output
   frame, determinism and every parameter error. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "support/expect.h"
#include "support/mesh_checks.h"

static const double kPi = 3.14159265358979323846;

typedef struct {
  double* positions;
  uint32_t* triangles;
  seat_joint_t joints[SEAT_ROLE_COUNT];
  int32_t* influence_joints;
  double* influence_weights;
  seat_body_stats_t stats;
} arrays;

static seat_body_t* make(seat_context_t* ctx, const seat_manikin_params_t* p) {
  seat_context_t* own = NULL;
  if (ctx == NULL) assert_int_equal(seat_context_create(NULL, &own), SEAT_OK);
  seat_body_t* body = NULL;
  expect_status(ctx ? ctx : own, seat_manikin_create(ctx ? ctx : own, p, &body), SEAT_OK, NULL);
  seat_context_destroy(own);
  return body;
}

static seat_manikin_params_t params(double female, double stature, double mass, int32_t pose,
                                    int32_t vertices) {
  seat_manikin_params_t p;
  seat_manikin_params_init(&p);
  p.female = female;
  p.stature_m = stature;
  p.mass_kg = mass;
  p.pose = pose;
  p.target_vertices = vertices;
  return p;
}

static arrays read_arrays(const seat_body_t* body) {
  arrays a;
  memset(&a, 0, sizeof a);
  a.stats.struct_size = sizeof a.stats;
  assert_int_equal(seat_body_stats(body, &a.stats), SEAT_OK);
  uint64_t v = a.stats.vertex_count, t = a.stats.triangle_count, n = 0;
  a.positions = malloc(sizeof(double) * 3 * v);
  a.triangles = malloc(sizeof(uint32_t) * 3 * t);
  a.influence_joints = malloc(sizeof(int32_t) * 4 * v);
  a.influence_weights = malloc(sizeof(double) * 4 * v);
  assert_int_equal(seat_body_copy_positions(body, a.positions, 3 * v, &n), SEAT_OK);
  assert_int_equal(seat_body_copy_triangles(body, a.triangles, 3 * t, &n), SEAT_OK);
  assert_int_equal(seat_body_copy_joints(body, a.joints, SEAT_ROLE_COUNT, &n), SEAT_OK);
  assert_int_equal(n, SEAT_ROLE_COUNT - 1);
  assert_int_equal(
      seat_body_copy_influences(body, 4, a.influence_joints, a.influence_weights, v, &n), SEAT_OK);
  return a;
}

static void free_arrays(arrays* a) {
  free(a->positions);
  free(a->triangles);
  free(a->influence_joints);
  free(a->influence_weights);
}

static const seat_joint_t* joint_with_role(const arrays* a, int32_t role) {
  for (int j = 0; j < SEAT_ROLE_COUNT - 1; ++j) {
    if (a->joints[j].role == role) return &a->joints[j];
  }
  fail_msg("no joint has role %s", seat_role_name(role));
  return NULL;
}

static void assert_sound_skin(const arrays* a, const char* what) {
  mc_topology topo =
      mc_check_topology(a->stats.vertex_count, a->triangles, a->stats.triangle_count);
  if (!topo.closed_and_oriented) {
    fail_msg("%s: %llu boundary and %llu repeated directed edges", what,
             (unsigned long long)topo.boundary_edges, (unsigned long long)topo.repeated_edges);
  }
  if (topo.components != 1) fail_msg("%s: %llu pieces", what, (unsigned long long)topo.components);
  uint64_t crossings = mc_count_self_intersections(a->positions, a->stats.vertex_count,
                                                   a->triangles, a->stats.triangle_count);
  if (crossings)
    fail_msg("%s: %llu self-intersecting triangle pairs", what, (unsigned long long)crossings);
  assert_true(a->stats.volume > 0);
  assert_int_equal(a->stats.degenerate_triangle_count, 0);
  assert_true(a->stats.max_influences <= 4);
  for (uint64_t v = 0; v < a->stats.vertex_count; ++v) {
    double sum = 0;
    for (int k = 0; k < 4; ++k) sum += a->influence_weights[4 * v + k];
    if (fabs(sum - 1.0) > 1e-9)
      fail_msg("%s: weights of vertex %llu sum to %.12f", what, (unsigned long long)v, sum);
  }
}

static void default_manikin(void** state) {
  (void)state;
  seat_context_t* ctx = NULL;
  assert_int_equal(seat_context_create(NULL, &ctx), SEAT_OK);
  seat_body_t* body = make(ctx, NULL);
  arrays a = read_arrays(body);
  assert_true(a.stats.vertex_count > 12000 * 0.85 && a.stats.vertex_count < 12000 * 1.15);
  assert_true(a.stats.mass_kg == 75.0);
  /* one joint per role, in role order, parents first */
  for (int j = 0; j < SEAT_ROLE_COUNT - 1; ++j) {
    assert_int_equal(a.joints[j].role, j + 1);
    assert_true(a.joints[j].parent < j);
  }
  for (int32_t role = 1; role < SEAT_ROLE_COUNT; ++role) {
    if (a.stats.role_vertex_count[role] == 0)
      fail_msg("no vertex is dominated by %s", seat_role_name(role));
  }
  /* upright sitting: hip centre at x = y = 0, feet on the floor, knees forward */
  const seat_joint_t* thigh = joint_with_role(&a, SEAT_ROLE_THIGH_L);
  assert_true(thigh->tail[0] < thigh->head[0] - 0.3);
  assert_float_equal(a.stats.bbox_min[2], 0.0, 1e-12);
  assert_sound_skin(&a, "upright");
  free_arrays(&a);
  seat_body_destroy(body);
  seat_context_destroy(ctx);
}

static void stature_and_mass_within_two_percent(void** state) {
  (void)state;
  static const double shapes[][3] = {{0, 1.75, 75}, {1, 1.62, 58},   {0, 2.05, 125},
                                     {1, 1.45, 42}, {0.5, 1.85, 95}, {0, 1.70, 148}};
  seat_context_t* ctx = NULL;
  assert_int_equal(seat_context_create(NULL, &ctx), SEAT_OK);
  for (size_t i = 0; i < sizeof shapes / sizeof shapes[0]; ++i) {
    seat_manikin_params_t p =
        params(shapes[i][0], shapes[i][1], shapes[i][2], SEAT_POSE_STANDING, 8000);
    seat_body_t* body = make(ctx, &p);
    seat_body_stats_t s;
    s.struct_size = sizeof s;
    assert_int_equal(seat_body_stats(body, &s), SEAT_OK);
    double stature_error = fabs(s.height - p.stature_m) / p.stature_m;
    double mass_error = fabs(s.volume * 1010.0 - p.mass_kg) / p.mass_kg;
    if (stature_error > 0.02 || mass_error > 0.02) {
      fail_msg("shape %zu: height %.4f for %.2f m, volume mass %.2f for %.1f kg", i, s.height,
               p.stature_m, s.volume * 1010.0, p.mass_kg);
    }
    seat_body_destroy(body);
  }
  seat_context_destroy(ctx);
}

/* Every pose x five body shapes (small female to heavy tall male) x three
   resolutions: one closed, oriented, 2-manifold piece without
   self-intersections, and sound weights. */
static void every_pose_shape_and_resolution_is_sound(void** state) {
  (void)state;
  static const double shapes[5][3] = {
      {1, 1.45, 42}, {1, 1.63, 60}, {0.5, 1.72, 70}, {0, 1.78, 82}, {0, 2.05, 130}};
  static const int32_t resolutions[3] = {3000, 6000, 12000};
  /* SEAT_TEST_QUICK (the Valgrind and sanitizer runs of .ci/run): one shape
     a pose, turning through the five, every resolution: each shape, pose and
     resolution is still built, in 60 bodies instead of 300. */
  const int one_shape = seat_test_quick();
  seat_context_t* ctx = NULL;
  assert_int_equal(seat_context_create(NULL, &ctx), SEAT_OK);
  for (int32_t pose = 0; pose < SEAT_POSE_COUNT; ++pose) {
    for (int s = 0; s < 5; ++s) {
      if (one_shape && s != pose % 5) continue;
      for (int r = 0; r < 3; ++r) {
        seat_manikin_params_t p =
            params(shapes[s][0], shapes[s][1], shapes[s][2], pose, resolutions[r]);
        seat_body_t* body = make(ctx, &p);
        arrays a = read_arrays(body);
        char what[96];
        snprintf(what, sizeof what, "%s, shape %d, %d vertices", seat_pose_name(pose), s,
                 resolutions[r]);
        assert_sound_skin(&a, what);
        assert_true(a.stats.mass_kg == shapes[s][2]);
        free_arrays(&a);
        seat_body_destroy(body);
      }
    }
  }
  seat_context_destroy(ctx);
}

static void standing_skin_is_a_sphere_topologically(void** state) {
  (void)state;
  seat_manikin_params_t p = params(0, 1.75, 75, SEAT_POSE_STANDING, 6000);
  seat_body_t* body = make(NULL, &p);
  arrays a = read_arrays(body);
  mc_topology topo = mc_check_topology(a.stats.vertex_count, a.triangles, a.stats.triangle_count);
  assert_int_equal(topo.euler, 2); /* one closed surface of genus 0 */
  free_arrays(&a);
  seat_body_destroy(body);
}

static void resolution_follows_the_target(void** state) {
  (void)state;
  static const int32_t targets[] = {3000, 6000, 12000, 24000};
  for (size_t i = 0; i < 4; ++i) {
    seat_manikin_params_t p = params(0, 1.75, 75, SEAT_POSE_UPRIGHT, targets[i]);
    seat_body_t* body = make(NULL, &p);
    seat_body_stats_t s;
    s.struct_size = sizeof s;
    assert_int_equal(seat_body_stats(body, &s), SEAT_OK);
    if (fabs((double)s.vertex_count - targets[i]) > 0.15 * targets[i]) {
      fail_msg("target %d gave %llu vertices", targets[i], (unsigned long long)s.vertex_count);
    }
    seat_body_destroy(body);
  }
}

/* Half breadth of the skin whose dominant joint has `role`. */
static double half_breadth(const arrays* a, int32_t role) {
  double widest = 0;
  for (uint64_t v = 0; v < a->stats.vertex_count; ++v) {
    if (a->joints[a->influence_joints[4 * v]].role == role) {
      widest = fmax(widest, fabs(a->positions[3 * v + 1]));
    }
  }
  return widest;
}

static void shape_follows_mass_and_sex(void** state) {
  (void)state;
  seat_manikin_params_t light = params(0, 1.75, 60, SEAT_POSE_STANDING, 5000);
  seat_manikin_params_t heavy = params(0, 1.75, 120, SEAT_POSE_STANDING, 5000);
  seat_manikin_params_t female = params(1, 1.75, 60, SEAT_POSE_STANDING, 5000);
  seat_body_t *bl = make(NULL, &light), *bh = make(NULL, &heavy), *bf = make(NULL, &female);
  arrays l = read_arrays(bl), h = read_arrays(bh), f = read_arrays(bf);
  /* at one stature, more mass means broader and deeper, not taller */
  assert_true(half_breadth(&h, SEAT_ROLE_PELVIS) > 1.15 * half_breadth(&l, SEAT_ROLE_PELVIS));
  assert_true(h.stats.bbox_max[0] - h.stats.bbox_min[0] >
              1.1 * (l.stats.bbox_max[0] - l.stats.bbox_min[0]));
  assert_true(fabs(h.stats.height - l.stats.height) < 0.02 * 1.75);
  /* the female tables: broader hips, narrower shoulders than the male ones */
  assert_true(half_breadth(&f, SEAT_ROLE_PELVIS) > 1.03 * half_breadth(&l, SEAT_ROLE_PELVIS));
  assert_true(half_breadth(&f, SEAT_ROLE_CLAVICLE_L) < half_breadth(&l, SEAT_ROLE_CLAVICLE_L));
  free_arrays(&l);
  free_arrays(&h);
  free_arrays(&f);
  seat_body_destroy(bl);
  seat_body_destroy(bh);
  seat_body_destroy(bf);
}

/* Skinning weights change gradually over the skin: summed over joints, the
   weight difference across one mesh edge stays well below a full switch from
   one joint to another (2), and is small on average. Seams where two separate
   limbs touch (a hand resting on a thigh) are left out: there the skin
   belongs to one limb or the other, by design. */
static int skeleton_neighbours(const arrays* a, int32_t j, int32_t k) {
  return j == k || a->joints[j].parent == k || a->joints[k].parent == j;
}

static void skin_weights_are_smooth(void** state) {
  (void)state;
  static const int32_t poses[] = {SEAT_POSE_UPRIGHT, SEAT_POSE_SLOUCHED,
                                  SEAT_POSE_LEAN_FORWARD_ELBOWS_ON_KNEES,
                                  SEAT_POSE_CHAISE_LYING_BACK};
  for (size_t i = 0; i < 4; ++i) {
    seat_manikin_params_t p = params(0, 1.75, 75, poses[i], 12000);
    seat_body_t* body = make(NULL, &p);
    arrays a = read_arrays(body);
    double worst = 0, sum = 0;
    uint64_t seams = 0;
    for (uint64_t t = 0; t < a.stats.triangle_count; ++t) {
      for (int c = 0; c < 3; ++c) {
        uint32_t u = a.triangles[3 * t + c], v = a.triangles[3 * t + (c + 1) % 3];
        if (!skeleton_neighbours(&a, a.influence_joints[4 * u], a.influence_joints[4 * v])) {
          ++seams;
          continue;
        }
        double per_joint[SEAT_ROLE_COUNT] = {0};
        for (int k = 0; k < 4; ++k) {
          if (a.influence_joints[4 * u + k] >= 0)
            per_joint[a.influence_joints[4 * u + k]] += a.influence_weights[4 * u + k];
          if (a.influence_joints[4 * v + k] >= 0)
            per_joint[a.influence_joints[4 * v + k]] -= a.influence_weights[4 * v + k];
        }
        double l1 = 0;
        for (int j = 0; j < SEAT_ROLE_COUNT; ++j) l1 += fabs(per_joint[j]);
        worst = fmax(worst, l1);
        sum += l1;
      }
    }
    double edges = 3.0 * (double)a.stats.triangle_count;
    double mean = sum / (edges - (double)seams);
    if (worst > 1.3 || mean > 0.12 || seams > 0.02 * edges) {
      fail_msg("%s: weight change across an edge: largest %.3f, mean %.4f; %llu seam edges",
               seat_pose_name(poses[i]), worst, mean, (unsigned long long)seams);
    }
    free_arrays(&a);
    seat_body_destroy(body);
  }
}

static void same_params_give_same_bytes(void** state) {
  (void)state;
  seat_manikin_params_t p = params(0.3, 1.68, 70, SEAT_POSE_CROSSED_LEGS, 5000);
  seat_body_t *a = make(NULL, &p), *b = make(NULL, &p);
  arrays x = read_arrays(a), y = read_arrays(b);
  assert_int_equal(x.stats.vertex_count, y.stats.vertex_count);
  assert_memory_equal(x.positions, y.positions, sizeof(double) * 3 * x.stats.vertex_count);
  assert_memory_equal(x.influence_weights, y.influence_weights,
                      sizeof(double) * 4 * x.stats.vertex_count);
  free_arrays(&x);
  free_arrays(&y);
  seat_body_destroy(a);
  seat_body_destroy(b);
}

static void identity_rotations_give_the_standing_pose(void** state) {
  (void)state;
  double q[SEAT_ROLE_COUNT][4];
  memset(q, 0, sizeof q);
  for (int r = 0; r < SEAT_ROLE_COUNT; ++r) q[r][3] = 1.0;
  seat_manikin_params_t p = params(0, 1.75, 75, SEAT_POSE_UPRIGHT, 4000);
  p.joint_rotations = (seat_array_t){q, SEAT_ROLE_COUNT, 0, SEAT_SCALAR_F64, 4};
  seat_manikin_params_t standing = params(0, 1.75, 75, SEAT_POSE_STANDING, 4000);
  seat_body_t *a = make(NULL, &p), *b = make(NULL, &standing);
  arrays x = read_arrays(a), y = read_arrays(b);
  assert_int_equal(x.stats.vertex_count, y.stats.vertex_count);
  assert_memory_equal(x.positions, y.positions, sizeof(double) * 3 * x.stats.vertex_count);
  free_arrays(&x);
  free_arrays(&y);
  seat_body_destroy(a);
  seat_body_destroy(b);
}

static void joint_rotation_bends_the_knee(void** state) {
  (void)state;
  float q[SEAT_ROLE_COUNT][4];
  memset(q, 0, sizeof q);
  for (int r = 0; r < SEAT_ROLE_COUNT; ++r) q[r][3] = 1.0f;
  /* 90 degrees about the caller's +Y (default axes): the shin swings from
     straight down to pointing forward, towards -X */
  q[SEAT_ROLE_SHIN_L][1] = (float)sin(kPi / 4);
  q[SEAT_ROLE_SHIN_L][3] = (float)cos(kPi / 4);
  seat_manikin_params_t p = params(0, 1.75, 75, SEAT_POSE_STANDING, 3000);
  p.joint_rotations = (seat_array_t){q, SEAT_ROLE_COUNT, 0, SEAT_SCALAR_F32, 4};
  seat_body_t* body = make(NULL, &p);
  arrays a = read_arrays(body);
  const seat_joint_t* shin = joint_with_role(&a, SEAT_ROLE_SHIN_L);
  double d[3], length = 0;
  for (int c = 0; c < 3; ++c) {
    d[c] = shin->tail[c] - shin->head[c];
    length += d[c] * d[c];
  }
  length = sqrt(length);
  assert_float_equal(d[0] / length, -1.0, 1e-6);
  assert_float_equal(d[2] / length, 0.0, 1e-6);
  assert_float_equal(length, (0.285 - 0.039) * 1.75, 1e-6); /* Drillis-Contini shank */
  free_arrays(&a);
  seat_body_destroy(body);
}

static void bone_directions_aim_bones(void** state) {
  (void)state;
  double dirs[SEAT_ROLE_COUNT][3];
  memset(dirs, 0, sizeof dirs);
  dirs[SEAT_ROLE_UPPER_ARM_R][1] = 2.0; /* straight out to the right; any length */
  seat_manikin_params_t p = params(0, 1.75, 75, SEAT_POSE_UPRIGHT, 3000);
  p.bone_directions = (seat_array_t){dirs, SEAT_ROLE_COUNT, 0, SEAT_SCALAR_F64, 3};
  seat_body_t* body = make(NULL, &p);
  arrays a = read_arrays(body);
  const seat_joint_t* arm = joint_with_role(&a, SEAT_ROLE_UPPER_ARM_R);
  const seat_joint_t* forearm = joint_with_role(&a, SEAT_ROLE_FOREARM_R);
  double len = 0;
  for (int c = 0; c < 3; ++c) len += pow(arm->tail[c] - arm->head[c], 2);
  assert_float_equal((arm->tail[1] - arm->head[1]) / sqrt(len), 1.0, 1e-9);
  /* the forearm keeps its angle to the upper arm: it moved along */
  assert_true(forearm->head[1] > arm->head[1] + 0.2);
  free_arrays(&a);
  seat_body_destroy(body);
}

static void output_frame_and_units(void** state) {
  (void)state;
  seat_manikin_params_t m = params(0, 1.75, 75, SEAT_POSE_RECLINED_110, 4000);
  seat_manikin_params_t mm = m;
  mm.units_per_metre = 1000;
  mm.up_axis = SEAT_AXIS_POS_Y;
  mm.forward_axis = SEAT_AXIS_POS_Z;
  seat_body_t *a = make(NULL, &m), *b = make(NULL, &mm);
  seat_body_stats_t sa, sb;
  sa.struct_size = sb.struct_size = sizeof sa;
  seat_body_stats(a, &sa);
  seat_body_stats(b, &sb);
  assert_float_equal(sb.height, 1000 * sa.height, 1e-9 * sb.height);
  assert_float_equal(sb.volume, 1e9 * sa.volume, 1e-9 * sb.volume);
  /* internal +X (backwards) is the caller's -Z when the person faces +Z */
  assert_float_equal(sb.bbox_min[2], -1000 * sa.bbox_max[0], 1e-9 * 2000);
  assert_float_equal(sb.bbox_max[1], 1000 * sa.bbox_max[2], 1e-9 * 2000);
  seat_body_destroy(a);
  seat_body_destroy(b);
}

static void parameter_errors(void** state) {
  (void)state;
  seat_context_t* ctx = NULL;
  assert_int_equal(seat_context_create(NULL, &ctx), SEAT_OK);
  seat_body_t* body = (seat_body_t*)(uintptr_t)1;
  struct {
    double female, stature, mass;
    int32_t pose, vertices;
    const char* message;
  } bad[] = {
      {0, 2.5, 75, 0, 12000, "stature_m 2.5 is outside 1.4-2.1"},
      {0, 0.3, 75, 0, 12000, "stature_m 0.3 is outside 1.4-2.1"},
      {0, 1.75, NAN, 0, 12000, "mass_kg nan is outside 40-150"},
      {0, 1.2, 75, 0, 12000, "stature_m 1.2 is outside 1.4-2.1"},
      {0, 1.75, 30, 0, 12000, "mass_kg 30 is outside 40-150"},
      {0, 1.75, 200, 0, 12000, "mass_kg 200 is outside 40-150"},
      {1.5, 1.75, 75, 0, 12000, "female 1.5 is outside 0-1"},
      {NAN, 1.75, 75, 0, 12000, "female nan is outside 0-1"},
      {0, 1.75, 75, 99, 12000, "pose 99 is not a SEAT_POSE_* value (0..19)"},
      {0, 1.75, 75, -1, 12000, "pose -1 is not a SEAT_POSE_* value"},
      {0, 1.75, 75, 0, 100, "target_vertices 100 is outside 3000-50000"},
      {0, 1.75, 75, 0, 60000, "target_vertices 60000 is outside 3000-50000"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
    seat_manikin_params_t p =
        params(bad[i].female, bad[i].stature, bad[i].mass, bad[i].pose, bad[i].vertices);
    expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_ERR_OUT_OF_RANGE, bad[i].message);
    assert_null(body);
  }
  seat_manikin_params_t p = params(0, 1.75, 75, 0, 3000);
  p.reserved[7] = 1;
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_ERR_INVALID_ARGUMENT,
                "seat_manikin_params_t.reserved[7] is not zero");
  p.reserved[7] = 0;
  p.flags = 2;
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_ERR_INVALID_ARGUMENT, "flags 0x2");
  p.flags = 0;
  double q[SEAT_ROLE_COUNT][4];
  memset(q, 0, sizeof q);
  for (int r = 0; r < SEAT_ROLE_COUNT; ++r) q[r][3] = 1.0;
  p.joint_rotations = (seat_array_t){q, SEAT_ROLE_COUNT - 1, 0, SEAT_SCALAR_F64, 4};
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_ERR_BAD_COUNT,
                "joint_rotations.count is 22; at least 23 needed");
  p.joint_rotations.count = SEAT_ROLE_COUNT;
  p.joint_rotations.components = 3;
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_ERR_BAD_ARRAY_TYPE,
                "joint_rotations.components is 3; it must be 4 (quaternion) or 9 (matrix)");
  p.joint_rotations.components = 4;
  q[SEAT_ROLE_THIGH_L][3] = 0.0;
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_ERR_OUT_OF_RANGE,
                "joint_rotations[15] is not a unit quaternion (length 0)");
  q[SEAT_ROLE_THIGH_L][3] = NAN;
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_ERR_NOT_FINITE,
                "joint_rotations[15] is not finite");
  memset(&p.joint_rotations, 0, sizeof p.joint_rotations);
  p.up_axis = SEAT_AXIS_POS_X;
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_ERR_INVALID_ARGUMENT,
                "forward_axis -X is not perpendicular to up_axis +X");
  assert_null(body);
  p.up_axis = 0;
  p.units_per_metre = 2e9; /* the manikin's frame is checked like a body's */
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_ERR_INVALID_ARGUMENT,
                "units_per_metre 2e+09 is outside 1e-06-1e+09 (0 = metres)");
  assert_null(body);
  expect_status(ctx, seat_manikin_create(ctx, NULL, NULL), SEAT_ERR_INVALID_ARGUMENT,
                "out is NULL");
  seat_context_destroy(ctx);
}

static void copy_out_errors(void** state) {
  (void)state;
  seat_manikin_params_t p = params(0, 1.75, 75, SEAT_POSE_UPRIGHT, 3000);
  seat_body_t* body = make(NULL, &p);
  seat_body_stats_t s;
  s.struct_size = sizeof s;
  seat_body_stats(body, &s);
  uint64_t n = 0;
  int32_t joints[4];
  double weights[4];
  assert_int_equal(seat_body_copy_joints(body, NULL, 0, &n), SEAT_OK);
  assert_int_equal(n, SEAT_ROLE_COUNT - 1);
  seat_joint_t few[3];
  assert_int_equal(seat_body_copy_joints(body, few, 3, &n), SEAT_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(seat_body_copy_joints(NULL, few, 3, &n), SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_body_copy_influences(body, 4, NULL, NULL, 0, &n), SEAT_OK);
  assert_int_equal(n, s.vertex_count);
  assert_int_equal(seat_body_copy_influences(body, 4, joints, weights, 1, &n),
                   SEAT_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(seat_body_copy_influences(body, 4, joints, NULL, 1, &n),
                   SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_body_copy_influences(body, 0, joints, weights, 1, &n),
                   SEAT_ERR_INVALID_ARGUMENT);
  /* fewer influences a row than some vertex has */
  assert_true(s.max_influences > 1);
  int32_t* j1 = malloc(sizeof(int32_t) * s.vertex_count);
  double* w1 = malloc(sizeof(double) * s.vertex_count);
  assert_int_equal(seat_body_copy_influences(body, 1, j1, w1, s.vertex_count, &n),
                   SEAT_ERR_BUFFER_TOO_SMALL);
  free(j1);
  free(w1);
  seat_body_destroy(body);
}

static void pose_names(void** state) {
  (void)state;
  assert_string_equal(seat_pose_name(SEAT_POSE_UPRIGHT), "upright");
  assert_string_equal(seat_pose_name(SEAT_POSE_RECLINED_110), "reclined_110");
  assert_string_equal(seat_pose_name(SEAT_POSE_CHAISE_LYING_BACK), "chaise_lying_back");
  assert_null(seat_pose_name(SEAT_POSE_COUNT));
  assert_null(seat_pose_name(-1));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(default_manikin),
      cmocka_unit_test(stature_and_mass_within_two_percent),
      cmocka_unit_test(every_pose_shape_and_resolution_is_sound),
      cmocka_unit_test(standing_skin_is_a_sphere_topologically),
      cmocka_unit_test(resolution_follows_the_target),
      cmocka_unit_test(shape_follows_mass_and_sex),
      cmocka_unit_test(skin_weights_are_smooth),
      cmocka_unit_test(same_params_give_same_bytes),
      cmocka_unit_test(identity_rotations_give_the_standing_pose),
      cmocka_unit_test(joint_rotation_bends_the_knee),
      cmocka_unit_test(bone_directions_aim_bones),
      cmocka_unit_test(output_frame_and_units),
      cmocka_unit_test(parameter_errors),
      cmocka_unit_test(copy_out_errors),
      cmocka_unit_test(pose_names),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
