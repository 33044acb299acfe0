/* The template model (thesis chapter 4): the seat as a grid, its validity, support,
   special cases, impossible poses, determinism and every params error
   (threads: test_threads.c). Through seat.h only. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "support/expect.h"
#include "support/seat_copy.h"
#include "support/test_bodies.h"

static seat_body_t* manikin(seat_context_t* ctx, int32_t pose, double female, double stature,
                            double mass, int32_t vertices) {
  seat_manikin_params_t p;
  seat_manikin_params_init(&p);
  p.pose = pose;
  p.female = female;
  if (stature > 0) p.stature_m = stature;
  if (mass > 0) p.mass_kg = mass;
  if (vertices > 0) p.target_vertices = vertices;
  seat_body_t* body = NULL;
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_OK, NULL);
  return body;
}

/* A seat with a ground ring stands on the floor (the ring's first vertex):
   no vertex of the smooth surface goes below it. */
static void check_surface_floor(const seat_result_t* r, const seat_copy* c) {
  if (c->rows == 0 || c->cols == 0 || c->faces[0].kind != SEAT_FACE_GROUND) return;
  uint64_t n = 0;
  assert_int_equal(seat_result_copy_surface_vertices(r, NULL, 0, &n), SEAT_OK);
  double* v = malloc(sizeof(double) * n);
  assert_int_equal(seat_result_copy_surface_vertices(r, v, n, &n), SEAT_OK);
  for (uint64_t i = 0; i < n / 3; ++i)
    if (v[3 * i + 2] < c->vertices[2] - 1e-9)
      fail_msg("surface vertex %llu lies %.3g mm below the floor", (unsigned long long)i,
               1000 * (c->vertices[2] - v[3 * i + 2]));
  free(v);
}

static seat_copy generate(seat_context_t* ctx, const seat_body_t* body,
                          const seat_generate_params_t* params) {
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, params, &r), SEAT_OK, NULL);
  seat_copy c = read_seat(r);
  seat_result_destroy(r);
  return c;
}

/* The same, in seat's own frame (Z up), with the surface's floor checked. */
static seat_copy generate_on_floor(seat_context_t* ctx, const seat_body_t* body) {
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, NULL, &r), SEAT_OK, NULL);
  seat_copy c = read_seat(r);
  check_surface_floor(r, &c);
  seat_result_destroy(r);
  return c;
}

/* A fitted surface's control mesh is the grid refined once (seat.h): its
   rows and columns per template row and column. */
static uint32_t cage_step(const seat_copy* c) {
  const uint32_t st = c->m.surface_status;
  return st == SEAT_SURFACE_FITTED || st == SEAT_SURFACE_REFITTED || st == SEAT_SURFACE_LIMIT ? 2
                                                                                              : 1;
}

/* One connected manifold quad grid: quads in the documented order, every
   vertex used, every interior edge shared by exactly two faces, each face
   reachable from the first through shared edges, and no quad with a repeated
   or coincident corner. */
static void check_grid(const seat_copy* c) {
  const uint32_t w = c->cols + 1;
  for (uint32_t r = 0; r < c->rows; ++r) {
    for (uint32_t k = 0; k < c->cols; ++k) {
      const uint32_t* q = c->quads + 4 * (r * c->cols + k);
      assert_int_equal(q[0], r * w + k);
      assert_int_equal(q[1], (r + 1) * w + k);
      assert_int_equal(q[2], (r + 1) * w + k + 1);
      assert_int_equal(q[3], r * w + k + 1);
      for (int i = 0; i < 4; ++i) {
        const double* a = c->vertices + 3 * q[i];
        const double* b = c->vertices + 3 * q[(i + 1) % 4];
        const double d = hypot(hypot(a[0] - b[0], a[1] - b[1]), a[2] - b[2]);
        assert_true(d > 1e-6);
        assert_true(isfinite(a[0]) && isfinite(a[1]) && isfinite(a[2]));
      }
    }
  }
  /* A grid with a ground ring stands on the floor: the outer ring lies on it
     (its first vertex is on the floor) and nothing goes below. A fitted
     surface's control cage may dip below it where the surface does not
     (seat.h): check_surface_floor checks the surface. */
  const uint32_t st = c->m.surface_status;
  const int cage = st == SEAT_SURFACE_FITTED || st == SEAT_SURFACE_REFITTED;
  const int ringed = !cage && c->rows > 0 && c->cols > 0 && c->faces[0].kind == SEAT_FACE_GROUND;
  for (uint32_t v = 0; ringed && v < (c->rows + 1) * w; ++v) {
    if (c->vertices[3 * v + 2] < c->vertices[2] - 1e-12) {
      fail_msg("seat vertex %u lies %.3g mm below the floor", v,
               1000 * (c->vertices[2] - c->vertices[3 * v + 2]));
    }
  }
}

static void check_valid(const seat_copy* c, const char* what) {
  if (c->m.validity != 0 || c->m.penetrating_vertices != 0) {
    fail_msg(
        "%s: validity 0x%x (%u self-intersecting, %u non-convex, %u short), %llu vertices "
        "%.1f mm past their softness",
        what, c->m.validity, c->m.self_intersecting_faces, c->m.non_convex_faces, c->m.short_edges,
        (unsigned long long)c->m.penetrating_vertices, 1000 * c->m.penetration_m);
  }
}

static void default_manikin_gets_a_valid_chair(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = manikin(ctx, SEAT_POSE_UPRIGHT, 0, 0, 0, 0);
  seat_copy c = generate_on_floor(ctx, body);
  check_grid(&c);
  check_valid(&c, "upright");
  /* seven rows of three fitted faces, one border ring and one ground ring */
  assert_int_equal(c.rows, cage_step(&c) * (7 + 4));
  assert_int_equal(c.cols, cage_step(&c) * (3 + 4));
  assert_int_equal(c.m.rows, 7);
  assert_int_equal(c.m.structure, 0);
  assert_true(c.m.supported_weight_share >= 0.5);
  assert_true(c.m.supported_weight_share <= 1.0);
  assert_true(c.m.total_support > 0 && c.m.support_fraction > 0.3 && c.m.support_fraction <= 1);
  assert_true(c.m.contact_load_n > 0);
  assert_true(c.m.contact_mean_pressure_pa > 500 && c.m.contact_mean_pressure_pa < 20000);
  /* face kinds: the ground ring outside, the border ring inside it, and the
     fitted grid's faces support their rows; the leg rows' middle column is a
     connector; each face of a refined cage has its template face's */
  const uint32_t step = cage_step(&c), rows = c.rows / step, cols = c.cols / step;
  for (uint32_t fr = 0; fr < c.rows; ++fr) {
    for (uint32_t fk = 0; fk < c.cols; ++fk) {
      const seat_face_t* f = c.faces + fr * c.cols + fk;
      const uint32_t r = fr / step, k = fk / step;
      const int ring = (r == 0 || k == 0 || r + 1 == rows || k + 1 == cols)   ? 2
                       : (r == 1 || k == 1 || r + 2 == rows || k + 2 == cols) ? 1
                                                                              : 0;
      if (ring == 2) assert_int_equal(f->kind, SEAT_FACE_GROUND);
      if (ring == 1) assert_int_equal(f->kind, SEAT_FACE_BORDER);
      if (ring == 0) {
        assert_int_equal(f->part, (int32_t)(r - 2));
        assert_int_equal(f->column, (int32_t)(k - 2));
        const int leg_middle = r - 2 < SEAT_ROW_SEAT && k - 2 == 1;
        assert_int_equal(f->kind, leg_middle ? SEAT_FACE_CONNECTOR : SEAT_FACE_SUPPORT);
        if (!leg_middle) {
          assert_true(f->plane >= 0 && (uint64_t)f->plane < c.plane_count);
          assert_int_equal(c.planes[f->plane].part, f->part);
        }
      }
    }
  }
  /* the ground ring's outer vertices lie on one rectangle on the floor (z = 0
     for the manikin, or just below where the feet's plate sinks in) */
  const double zfloor = c.vertices[2];
  assert_true(zfloor <= 1e-9 && zfloor > -0.05);
  for (uint32_t r = 0; r <= c.rows; ++r) {
    for (uint32_t k = 0; k <= c.cols; ++k) {
      if (r != 0 && k != 0 && r != c.rows && k != c.cols) continue;
      assert_true(fabs(c.vertices[3 * (r * (c.cols + 1) + k) + 2] - zfloor) < 1e-12);
    }
  }
  free_seat(&c);
  seat_body_destroy(body);
}

/* Five body shapes (sex 0 male .. 1 female, stature m, mass kg): the default
   manikin first. */
static const double kShapes[5][3] = {
    {0, 1.75, 75}, {1, 1.62, 62}, {0, 1.95, 100}, {1, 1.50, 48}, {0, 1.70, 110}};

/* The regular and special poses, each in the five shapes (12k vertices), give
   valid seats; the forward-leaning ones are stools and crossed legs share a
   plane. min_share is the supported share of body weight every shape
   reaches, at least half; the lowest shape's share is noted where
   it is within a few points (docs/template_bench.md has the table). */
static const struct {
  int32_t pose;
  double min_share;
} kPoseExpectations[] = {
    {SEAT_POSE_UPRIGHT, 0.6},
    {SEAT_POSE_RECLINED_100, 0.6},
    {SEAT_POSE_RECLINED_110, 0.6},
    {SEAT_POSE_RECLINED_120, 0.55}, /* 55.7 % (1.95 m) */
    {SEAT_POSE_LEGS_ON_FOOTREST, 0.65},
    {SEAT_POSE_ASYMMETRIC_LEGS, 0.6},
    {SEAT_POSE_ONE_LEG_STRETCHED, 0.65},
    {SEAT_POSE_HANDS_ON_LAP, 0.6},
    {SEAT_POSE_FOREARMS_ON_ARMRESTS, 0.7},
    {SEAT_POSE_SLOUCHED, 0.55},
    {SEAT_POSE_CROSSED_LEGS, 0.5}, /* 51.0 % (110 kg), 51.1 % (1.75 m): the merged rows */
    {SEAT_POSE_ANKLE_ON_KNEE, 0.65},
    {SEAT_POSE_LEAN_FORWARD_ELBOWS_ON_KNEES, 0.5}, /* 53.9 % (110 kg) */
    {SEAT_POSE_LEAN_FORWARD_NO_BACK, 0.55},        /* 57.2 % (110 kg) */
};

/* Both armrests in every shape: the female shapes' forearms lie partly over
   the seat's edge, and their armrests are trimmed to clear it. */
static void check_pose_structure(const seat_copy* c, int32_t pose, int shape) {
  const int stool =
      pose == SEAT_POSE_LEAN_FORWARD_ELBOWS_ON_KNEES || pose == SEAT_POSE_LEAN_FORWARD_NO_BACK;
  assert_int_equal(!!(c->m.structure & SEAT_STRUCTURE_STOOL), stool);
  if (stool) assert_int_equal(c->m.rows, 4);
  /* The shins and feet always; the thighs too where they lie within
     crossed_legs_distance (not for the 1.95 m shape). */
  const uint32_t lower_legs = SEAT_STRUCTURE_MERGED_FEET | SEAT_STRUCTURE_MERGED_SHINS;
  if (pose == SEAT_POSE_CROSSED_LEGS) assert_int_equal(c->m.structure & lower_legs, lower_legs);
  if (pose == SEAT_POSE_CROSSED_LEGS && shape == 0)
    assert_true(c->m.structure & SEAT_STRUCTURE_MERGED_THIGHS);
  if (pose == SEAT_POSE_FOREARMS_ON_ARMRESTS) {
    const uint32_t both = SEAT_STRUCTURE_ARMREST_LEFT | SEAT_STRUCTURE_ARMREST_RIGHT;
    const uint32_t arms = c->m.structure & both;
    const int count = (arms & SEAT_STRUCTURE_ARMREST_LEFT ? 1 : 0) +
                      (arms & SEAT_STRUCTURE_ARMREST_RIGHT ? 1 : 0);
    assert_int_equal(arms, both);
    const uint32_t step = cage_step(c);
    /* armrest and bridge columns */
    assert_int_equal(c->cols, step * (3 + 4 + 2 * (uint32_t)count));
    int armrests = 0;
    for (uint32_t f = 0; f < c->rows * c->cols; ++f)
      armrests += c->faces[f].kind == SEAT_FACE_ARMREST;
    assert_int_equal(armrests, count * (int)(step * step));
  }
}

static void library_poses_and_shapes_get_valid_seats(void** state) {
  seat_context_t* ctx = *state;
  const int quick = seat_test_quick(); /* one shape per pose, in turn */
  for (size_t i = 0; i < sizeof kPoseExpectations / sizeof kPoseExpectations[0]; ++i) {
    const int32_t pose = kPoseExpectations[i].pose;
    for (int s = 0; s < 5; ++s) {
      if (quick && (size_t)s != i % 5) continue;
      seat_body_t* body = manikin(ctx, pose, kShapes[s][0], kShapes[s][1], kShapes[s][2], 0);
      seat_copy c = generate_on_floor(ctx, body);
      char what[96];
      snprintf(what, sizeof what, "%s, shape %d", seat_pose_name(pose), s);
      check_grid(&c);
      check_valid(&c, what);
      if (c.m.supported_weight_share < kPoseExpectations[i].min_share) {
        fail_msg("%s: supported share %.3f", what, c.m.supported_weight_share);
      }
      check_pose_structure(&c, pose, s);
      free_seat(&c);
      seat_body_destroy(body);
    }
  }
}

/* Forward leaning without the special cases keeps all seven rows. */
static void special_cases_can_be_switched_off(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = manikin(ctx, SEAT_POSE_LEAN_FORWARD_NO_BACK, 0, 0, 0, 0);
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.flags = SEAT_GENERATE_NO_SPECIAL_CASES | SEAT_GENERATE_ALLOW_INVALID;
  seat_copy c = generate(ctx, body, &p);
  assert_int_equal(c.m.rows, 7);
  assert_int_equal(c.m.structure & SEAT_STRUCTURE_STOOL, 0);
  free_seat(&c);
  seat_body_destroy(body);
}

static void impossible_poses_say_why(void** state) {
  seat_context_t* ctx = *state;
  const struct {
    int32_t pose;
    const char* reason;
  } cases[] = {
      {SEAT_POSE_STANDING, "no seat contact: the thighs hang 0 degrees from vertical"},
      {SEAT_POSE_HALF_STANDING_WALL, "no seat contact: the thighs hang 28 degrees"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    seat_body_t* body = manikin(ctx, cases[i].pose, 0, 0, 0, 0);
    seat_result_t* r = (seat_result_t*)1;
    expect_status(ctx, seat_generate(ctx, body, NULL, NULL, &r), SEAT_ERR_UNSUPPORTED_POSE,
                  cases[i].reason);
    assert_null(r);
    seat_body_destroy(body);
  }
  /* the rest of the challenge set gives a valid seat or says why not */
  for (int32_t pose = SEAT_POSE_SIDEWAYS; pose <= SEAT_POSE_CHAISE_LYING_BACK; ++pose) {
    seat_body_t* body = manikin(ctx, pose, 0, 0, 0, 0);
    seat_result_t* r = NULL;
    const seat_status_t st = seat_generate(ctx, body, NULL, NULL, &r);
    if (st == SEAT_OK) {
      seat_copy c = read_seat(r);
      check_valid(&c, seat_pose_name(pose));
      free_seat(&c);
    } else {
      assert_int_equal(st, SEAT_ERR_UNSUPPORTED_POSE);
      assert_true(strlen(seat_context_last_error(ctx)) > 10);
    }
    seat_result_destroy(r);
    seat_body_destroy(body);
  }
}

static int same_vertices(const seat_copy* a, const seat_copy* b) {
  return a->rows == b->rows && a->cols == b->cols &&
         memcmp(a->vertices, b->vertices, sizeof(double) * 3 * (a->rows + 1) * (a->cols + 1)) == 0;
}

/* Same seed, same bytes; and over five seeds total support spreads (max - min
   over the mean) by under 2 % (docs/template.md, "Determinism"), also in the poses where the
   sampled planes alone spread it by 9-18 % (docs/template.md, "Smooth
   search"). */
static void same_seed_same_bytes_and_seeds_agree(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = manikin(ctx, SEAT_POSE_UPRIGHT, 0, 0, 0, 0);
  seat_copy a = generate(ctx, body, NULL);
  seat_copy b = generate(ctx, body, NULL);
  assert_true(same_vertices(&a, &b));
  assert_memory_equal(a.planes, b.planes, sizeof(seat_plane_t) * a.plane_count);
  assert_true(a.m.total_support == b.m.total_support);
  free_seat(&a);
  free_seat(&b);
  seat_body_destroy(body);

  /* The smooth search lands each plane on its basin's optimum whatever the
     seed (docs/template.md, "Smooth search"); a seed counts only where a
     sample leads to a better optimum. Since the parent row's plane is a
     start of its own, the high stool's seat no longer depends on the seed;
     the kneeling seat of feet_tucked_under still does, so it comes first (the
     quick runs take two poses). */
  static const int32_t kPoses[] = {SEAT_POSE_FEET_TUCKED_UNDER, SEAT_POSE_HIGH_STOOL_DANGLING,
                                   SEAT_POSE_UPRIGHT,           SEAT_POSE_SLOUCHED,
                                   SEAT_POSE_ASYMMETRIC_LEGS,   SEAT_POSE_CROSSED_LEGS,
                                   SEAT_POSE_ANKLE_ON_KNEE};
  const int quick = seat_test_quick();
  const size_t poses = quick ? 2 : sizeof kPoses / sizeof kPoses[0];
  const uint64_t seeds = quick ? 3 : 5;
  int differs = 0;
  for (size_t i = 0; i < poses; ++i) {
    body = manikin(ctx, kPoses[i], 0, 0, 0, 0);
    seat_generate_params_t p;
    seat_generate_params_init(&p);
    seat_copy first = generate(ctx, body, &p);
    double lo = first.m.total_support, hi = lo, sum = lo;
    for (uint64_t seed = 1; seed < seeds; ++seed) {
      p.seed = seed * 7919;
      seat_copy c = generate(ctx, body, &p);
      differs |= !same_vertices(&first, &c);
      lo = fmin(lo, c.m.total_support);
      hi = fmax(hi, c.m.total_support);
      sum += c.m.total_support;
      free_seat(&c);
    }
    const double spread = (hi - lo) / (sum / (double)seeds);
    if (!(spread < 0.02)) {
      fail_msg("%s: TS spreads by %.1f %% over %llu seeds", seat_pose_name(kPoses[i]), 100 * spread,
               (unsigned long long)seeds);
    }
    free_seat(&first);
    seat_body_destroy(body);
  }
  assert_true(differs); /* the seed is used */
}

/* The surface's vertices, 3 doubles each; *n their doubles. */
static double* surface_vertices(seat_context_t* ctx, const seat_body_t* body,
                                const seat_generate_params_t* params, uint64_t* n) {
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, params, &r), SEAT_OK, NULL);
  assert_int_equal(seat_result_copy_surface_vertices(r, NULL, 0, n), SEAT_OK);
  double* v = malloc(sizeof(double) * *n);
  assert_int_equal(seat_result_copy_surface_vertices(r, v, *n, n), SEAT_OK);
  seat_result_destroy(r);
  return v;
}

/* A context keeps the weighted fitting's topology work between calls
   (docs/speed.md, "The context's fit cache"): after seats of another pose
   and of another cage topology on it, a seat has the bytes a fresh context
   gives. */
static void a_reused_context_gives_a_fresh_contexts_bytes(void** state) {
  seat_context_t* ctx = *state;
  seat_context_t* fresh = NULL;
  assert_int_equal(seat_context_create(NULL, &fresh), SEAT_OK);
  seat_body_t* upright = manikin(fresh, SEAT_POSE_UPRIGHT, 0, 0, 0, 0);
  seat_body_t* slouched = manikin(ctx, SEAT_POSE_SLOUCHED, 0, 0, 0, 0);
  uint64_t n = 0, m = 0;
  double* want = surface_vertices(fresh, upright, NULL, &n);
  seat_generate_params_t grid_cage;
  seat_generate_params_init(&grid_cage);
  grid_cage.flags |= SEAT_GENERATE_GRID_CAGE;
  for (int pass = 0; pass < 2; ++pass) {
    double* other = surface_vertices(ctx, slouched, pass == 0 ? NULL : &grid_cage, &m);
    free(other);
    double* got = surface_vertices(ctx, upright, NULL, &m);
    assert_int_equal(m, n);
    assert_memory_equal(got, want, sizeof(double) * n);
    free(got);
  }
  /* and again with nothing between: the kept topology's second use */
  double* again = surface_vertices(ctx, upright, NULL, &m);
  assert_int_equal(m, n);
  assert_memory_equal(again, want, sizeof(double) * n);
  free(again);
  free(want);
  seat_body_destroy(upright);
  seat_body_destroy(slouched);
  seat_context_destroy(fresh);
}

static void millimetres_and_y_up_give_the_same_seat(void** state) {
  seat_context_t* ctx = *state;
  seat_manikin_params_t mp;
  seat_manikin_params_init(&mp);
  seat_body_t* metres = NULL;
  expect_status(ctx, seat_manikin_create(ctx, &mp, &metres), SEAT_OK, NULL);
  mp.units_per_metre = 1000;
  mp.up_axis = SEAT_AXIS_POS_Y;
  mp.forward_axis = SEAT_AXIS_POS_Z;
  seat_body_t* mm = NULL;
  expect_status(ctx, seat_manikin_create(ctx, &mp, &mm), SEAT_OK, NULL);
  seat_copy a = generate(ctx, metres, NULL);
  seat_copy b = generate(ctx, mm, NULL);
  assert_int_equal(a.rows, b.rows);
  assert_int_equal(a.cols, b.cols);
  /* internal (x, y, z) -> caller: forward +Z is internal -X, up +Y is z,
     and x = up x forward ... checked through one rule: distances agree */
  const uint64_t n = (uint64_t)(a.rows + 1) * (a.cols + 1);
  double worst = 0;
  for (uint64_t i = 1; i < n; ++i) {
    const double *p0 = a.vertices, *p1 = a.vertices + 3 * i;
    const double *q0 = b.vertices, *q1 = b.vertices + 3 * i;
    const double da = hypot(hypot(p1[0] - p0[0], p1[1] - p0[1]), p1[2] - p0[2]);
    const double db = hypot(hypot(q1[0] - q0[0], q1[1] - q0[1]), q1[2] - q0[2]) / 1000;
    worst = fmax(worst, fabs(da - db));
    /* the caller's up coordinate is the height */
    assert_true(fabs(p1[2] - b.vertices[3 * i + 1] / 1000) < 0.01);
  }
  assert_true(worst < 0.01);
  assert_true(fabs(a.m.supported_weight_share - b.m.supported_weight_share) < 0.02);
  free_seat(&a);
  free_seat(&b);
  seat_body_destroy(metres);
  seat_body_destroy(mm);
}

static void importance_must_come_from_the_body(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* a = manikin(ctx, SEAT_POSE_UPRIGHT, 0, 0, 0, 0);
  seat_body_t* b = manikin(ctx, SEAT_POSE_RECLINED_100, 0, 0, 0, 0);
  seat_importance_t* map = NULL;
  expect_status(ctx, seat_importance_compute(ctx, a, NULL, &map), SEAT_OK, NULL);
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, b, map, NULL, &r), SEAT_ERR_INVALID_ARGUMENT,
                "importance was computed on a different body");
  expect_status(ctx, seat_generate(ctx, a, map, NULL, &r), SEAT_OK, NULL);
  seat_copy given = read_seat(r);
  seat_result_destroy(r);
  seat_copy own = generate(ctx, a, NULL);
  assert_true(same_vertices(&given, &own)); /* NULL means the default map */
  free_seat(&given);
  free_seat(&own);
  seat_importance_destroy(map);
  seat_body_destroy(a);
  seat_body_destroy(b);
}

static void copy_outs_check_their_buffers(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = manikin(ctx, SEAT_POSE_UPRIGHT, 0, 0, 0, 0);
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, NULL, &r), SEAT_OK, NULL);
  double v[3];
  uint32_t q[4];
  seat_face_t f[1];
  seat_plane_t pl[1];
  uint64_t n = 0;
  assert_int_equal(seat_result_copy_vertices(r, v, 3, &n), SEAT_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(seat_result_copy_quads(r, q, 4, &n), SEAT_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(seat_result_copy_faces(r, f, 1, &n), SEAT_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(seat_result_copy_planes(r, pl, 1, &n), SEAT_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(seat_result_copy_vertices(NULL, v, 3, &n), SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_result_copy_vertices(r, NULL, 0, NULL), SEAT_ERR_INVALID_ARGUMENT);
  uint32_t rows = 0, cols = 0;
  assert_int_equal(seat_result_grid_dims(NULL, &rows, &cols), SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_result_grid_dims(r, NULL, &cols), SEAT_ERR_INVALID_ARGUMENT);
  seat_metrics_t m;
  memset(&m, 0, sizeof m);
  m.struct_size = 4;
  assert_int_equal(seat_result_metrics(r, &m), SEAT_ERR_INVALID_ARGUMENT);
  /* an older caller's shorter struct gets its prefix */
  m.struct_size = offsetof(seat_metrics_t, support_fraction);
  assert_int_equal(seat_result_metrics(r, &m), SEAT_OK);
  assert_true(m.total_support > 0);
  assert_true(m.support_fraction == 0);
  seat_result_destroy(r);
  seat_result_destroy(NULL);
  seat_body_destroy(body);
}

static void every_params_error_has_its_status_and_message(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = manikin(ctx, SEAT_POSE_UPRIGHT, 0, 0, 0, 0);
  seat_generate_params_t p;
  seat_result_t* r = NULL;
#define REJECT(assign, status, fragment)                                          \
  do {                                                                            \
    seat_generate_params_init(&p);                                                \
    assign;                                                                       \
    expect_status(ctx, seat_generate(ctx, body, NULL, &p, &r), status, fragment); \
    assert_null(r);                                                               \
  } while (0)
  REJECT(p.flags = 1u << 10, SEAT_ERR_INVALID_ARGUMENT, "flags 0x400 has bits");
  REJECT(p.flags = 1u << 11, SEAT_ERR_INVALID_ARGUMENT, "flags 0x800 has bits");
  /* 0.8.0: the generic patch replaces the control mesh of a fit that is skipped */
  REJECT(p.flags = SEAT_GENERATE_GENERIC_PATCH | SEAT_GENERATE_NO_WEIGHTED_FITTING,
         SEAT_ERR_INVALID_ARGUMENT, "SEAT_GENERATE_GENERIC_PATCH replaces");
  /* the weighted fitting's params (0 is each one's default) */
  REJECT(p.subdivision_levels = 5, SEAT_ERR_OUT_OF_RANGE, "subdivision_levels 5 is outside [1, 4]");
  REJECT(p.fit_iterations = 101, SEAT_ERR_OUT_OF_RANGE, "fit_iterations 101 is outside [1, 100]");
  REJECT(p.fit_smoothing = -1, SEAT_ERR_OUT_OF_RANGE, "fit_smoothing -1 is outside");
  REJECT(p.fit_point_weight = NAN, SEAT_ERR_NOT_FINITE, "fit_point_weight is not finite");
  REJECT(p.fit_plane_weight = 2e6, SEAT_ERR_OUT_OF_RANGE, "fit_plane_weight 2e+06 is outside");
  REJECT(p.fit_penetration_weight = INFINITY, SEAT_ERR_NOT_FINITE,
         "fit_penetration_weight is not finite");
  REJECT(p.fit_pull_weight = -0.5, SEAT_ERR_OUT_OF_RANGE, "fit_pull_weight -0.5 is outside");
  REJECT(p.model = 2, SEAT_ERR_INVALID_ARGUMENT, "model 2 is not a SEAT_MODEL_* value");
  REJECT(p.flags = SEAT_GENERATE_HEADREST, SEAT_ERR_INVALID_ARGUMENT,
         "SEAT_GENERATE_HEADREST needs model SEAT_MODEL_INITIAL");
  REJECT(p.ransac_iterations = 100001, SEAT_ERR_OUT_OF_RANGE,
         "ransac_iterations 100001 is outside [1, 100000]");
  REJECT(p.supporting_distance = NAN, SEAT_ERR_NOT_FINITE, "supporting_distance is not finite");
  REJECT(p.supporting_distance = -0.01, SEAT_ERR_OUT_OF_RANGE,
         "supporting_distance -0.01 is outside (0, ");
  REJECT(p.softness[SEAT_ROLE_PELVIS] = -1, SEAT_ERR_OUT_OF_RANGE,
         "softness[1] -1 is outside (0, ");
  REJECT(p.softness[SEAT_ROLE_THIGH_L] = INFINITY, SEAT_ERR_NOT_FINITE,
         "softness[15] is not finite");
  REJECT(p.softness[28] = 0.01, SEAT_ERR_INVALID_ARGUMENT,
         "softness[28] is 0.01 but role 28 does not exist");
  REJECT(p.skin_threshold = 1.5, SEAT_ERR_OUT_OF_RANGE, "skin_threshold 1.5 is outside (0, 1]");
  REJECT(p.importance_threshold = 1, SEAT_ERR_OUT_OF_RANGE,
         "importance_threshold 1 is outside [0, 1)");
  REJECT(p.reference_penalty = 2, SEAT_ERR_OUT_OF_RANGE, "reference_penalty 2 is outside [0, 1]");
  REJECT(p.angle_penalty = -0.5, SEAT_ERR_OUT_OF_RANGE, "angle_penalty -0.5 is outside [0, 1]");
  REJECT(p.reference_angle_deg = 200, SEAT_ERR_OUT_OF_RANGE,
         "reference_angle_deg 200 is outside (0, 180]");
  REJECT(p.parent_angle_deg = NAN, SEAT_ERR_NOT_FINITE, "parent_angle_deg is not finite");
  REJECT(p.inner_width_fraction = 0.5, SEAT_ERR_OUT_OF_RANGE,
         "inner_width_fraction 0.5 is outside (0, 0.5)");
  REJECT(p.border_width = -1, SEAT_ERR_OUT_OF_RANGE, "border_width -1 is outside (0, ");
  REJECT(p.crossed_legs_distance = INFINITY, SEAT_ERR_NOT_FINITE,
         "crossed_legs_distance is not finite");
  REJECT(p.back_row_share = 1, SEAT_ERR_OUT_OF_RANGE, "back_row_share 1 is outside [0, 1)");
  REJECT(p.min_edge_length = 5, SEAT_ERR_OUT_OF_RANGE, "min_edge_length 5 is outside (0, ");
  REJECT((p.flags = SEAT_GENERATE_FLOOR_HEIGHT, p.floor_height = 0.5), SEAT_ERR_OUT_OF_RANGE,
         "floor_height 0.5 is above the body's lowest point");
  REJECT((p.flags = SEAT_GENERATE_FLOOR_HEIGHT, p.floor_height = -5), SEAT_ERR_OUT_OF_RANGE,
         "floor_height -5 is more than the body's size below its lowest point");
  REJECT((p.flags = SEAT_GENERATE_FLOOR_HEIGHT, p.floor_height = NAN), SEAT_ERR_NOT_FINITE,
         "floor_height is not finite");
  REJECT(p.reserved[7] = 1, SEAT_ERR_INVALID_ARGUMENT, "seat_generate_params_t.reserved[7]");
  REJECT(p.struct_size = 3, SEAT_ERR_INVALID_ARGUMENT, "struct_size 3 is smaller");
#undef REJECT
  expect_status(ctx, seat_generate(ctx, NULL, NULL, NULL, &r), SEAT_ERR_INVALID_ARGUMENT,
                "body is NULL");
  expect_status(ctx, seat_generate(ctx, body, NULL, NULL, NULL), SEAT_ERR_INVALID_ARGUMENT,
                "out is NULL");
  /* a floor below the body is accepted and the ground ring stands on it; the
     optimisation may then raise the base, never above the rest of the seat
     (thesis 5.5) nor below the floor */
  seat_generate_params_init(&p);
  p.flags = SEAT_GENERATE_FLOOR_HEIGHT | SEAT_GENERATE_NO_OPTIMIZE;
  p.floor_height = -0.2;
  seat_copy c = generate(ctx, body, &p);
  assert_true(fabs(c.vertices[2] + 0.2) < 1e-9);
  free_seat(&c);
  p.flags = SEAT_GENERATE_FLOOR_HEIGHT;
  c = generate(ctx, body, &p);
  assert_int_equal(c.m.optimize_status, SEAT_OPTIMIZE_APPLIED);
  assert_true(c.vertices[2] >= -0.2 - 1e-9);
  free_seat(&c);
  seat_body_destroy(body);
}

/* contact_held says whether the elastic bed carried the body: a held body's
   weight is carried (within 2 %), and a bed that carries less than half of
   it is never called held (a seat once reported a contact load of 0.6 N for
   a 70 kg body with status OK and nothing to tell it apart). The default
   upright seat is held, and so are nearly all the poses' seats. */
static void contact_held_tells_whether_the_bed_carried_the_body(void** state) {
  seat_context_t* ctx = *state;
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.flags = SEAT_GENERATE_ALLOW_INVALID;
  int held = 0, dropped = 0;
  for (int32_t pose = 0; pose < SEAT_POSE_STANDING; ++pose) {
    seat_body_t* body = manikin(ctx, pose, 0, 0, 0, 0);
    seat_result_t* r = NULL;
    if (seat_generate(ctx, body, NULL, &p, &r) == SEAT_OK) {
      seat_metrics_t m;
      m.struct_size = sizeof m;
      assert_int_equal(seat_result_metrics(r, &m), SEAT_OK);
      assert_true(m.contact_held == 0 || m.contact_held == 1);
      if (m.contact_held && fabs(m.contact_weight_share - 1) > 0.02)
        fail_msg("pose %d: held, but the bed carries %.3f of the weight", pose,
                 m.contact_weight_share);
      if (m.contact_weight_share < 0.5 && m.contact_held)
        fail_msg("pose %d: %.1f N carried, yet held", pose, m.contact_load_n);
      if (pose == SEAT_POSE_UPRIGHT) assert_int_equal(m.contact_held, 1);
      held += (int)m.contact_held;
      dropped += m.contact_weight_share < 0.5;
    }
    seat_result_destroy(r);
    seat_body_destroy(body);
  }
  print_message("# contact_held: %d seats held, %d carried under half the weight\n", held, dropped);
  /* With friction holding the body where it sits (docs/metrics.md,
     "Friction") 17 of these seats are held; the frictionless bed held 7 and
     let 7 bodies slide off under half their weight. */
  assert_true(held >= 16);
  assert_int_equal(dropped, 0);
}

/* The seat of a host importance of pressure x scale, generated through a
   map of its own. */
static seat_copy seat_of_scaled_importance(seat_context_t* ctx, const seat_body_t* body,
                                           const double* pressure, uint64_t n, double scale,
                                           seat_status_t expected) {
  double* mine = malloc(sizeof(double) * n);
  for (uint64_t v = 0; v < n; ++v) mine[v] = pressure[v] * scale;
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  const seat_array_t a = {mine, n, 0, SEAT_SCALAR_F64, 1};
  p.importance = a;
  seat_importance_t* map = NULL;
  expect_status(ctx, seat_importance_compute(ctx, body, &p, &map), SEAT_OK, NULL);
  seat_result_t* r = NULL;
  seat_copy c;
  memset(&c, 0, sizeof c);
  const seat_status_t s = seat_generate(ctx, body, map, NULL, &r);
  if (s != expected)
    fail_msg("scale %g: %s: %s", scale, seat_status_string(s), seat_context_last_error(ctx));
  if (s == SEAT_OK) c = read_seat(r);
  seat_result_destroy(r);
  seat_importance_destroy(map);
  free(mine);
  return c;
}

/* Only the ratios of the host's importance matter: any scale up to the
   stated maximum gives the same seat, byte for byte, and the importance
   figures scale with it; above the maximum it is rejected (1e308 at every
   vertex once gave "the template produced a non-finite vertex"). */
static void host_importance_is_scale_free(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = manikin(ctx, SEAT_POSE_UPRIGHT, 0, 0, 0, 0);
  seat_importance_t* map = NULL;
  expect_status(ctx, seat_importance_compute(ctx, body, NULL, &map), SEAT_OK, NULL);
  uint64_t n = 0;
  assert_int_equal(seat_importance_copy_pressure(map, NULL, 0, &n), SEAT_OK);
  double* pressure = malloc(sizeof(double) * n);
  assert_int_equal(seat_importance_copy_pressure(map, pressure, n, &n), SEAT_OK);
  seat_importance_destroy(map);
  seat_copy base = seat_of_scaled_importance(ctx, body, pressure, n, 1.0, SEAT_OK);
  static const int exponents[] = {-600, -40, 300};
  for (int k = 0; k < 3; ++k) {
    const double scale = ldexp(1.0, exponents[k]);
    seat_copy c = seat_of_scaled_importance(ctx, body, pressure, n, scale, SEAT_OK);
    if (!same_vertices(&base, &c)) fail_msg("importance x 2^%d moved the seat", exponents[k]);
    assert_true(c.m.total_support == base.m.total_support * scale);
    assert_int_equal(c.plane_count, base.plane_count);
    for (uint64_t i = 0; i < c.plane_count; ++i)
      assert_true(c.planes[i].supported_weight == base.planes[i].supported_weight * scale);
    free_seat(&c);
  }
  /* the largest allowed importance at every vertex is a valid seat */
  for (uint64_t v = 0; v < n; ++v) pressure[v] = 1.0;
  seat_copy top = seat_of_scaled_importance(ctx, body, pressure, n, 1e150, SEAT_OK);
  assert_true(isfinite(top.m.total_support) && isfinite(top.m.support_fraction));
  free_seat(&top);
  /* above it, rejected where the map is made */
  seat_importance_params_t p;
  seat_importance_params_init(&p);
  for (uint64_t v = 0; v < n; ++v) pressure[v] = 1e308;
  const seat_array_t a = {pressure, n, 0, SEAT_SCALAR_F64, 1};
  p.importance = a;
  expect_status(ctx, seat_importance_compute(ctx, body, &p, &map), SEAT_ERR_OUT_OF_RANGE,
                "importance[0] 1e+308 is above 1e+150: only the ratios matter, so scale it down");
  assert_null(map);
  free_seat(&base);
  free(pressure);
  seat_body_destroy(body);
}

/* A fit that reaches the floor is refitted with the floor's term raised
   there (docs/subdivide.md, "Never a broken surface"), not handed back as the
   control mesh: the first fits of these tall, heavy manikins dip up to
   1.3 mm below the floor rectangle (the seat pan of the chaise, the feet
   row of the others), which no raise of the thin plate or of a body
   vertex's penalty could lift. */
static void a_fit_below_the_floor_is_refitted(void** state) {
  seat_context_t* ctx = *state;
  static const int32_t poses[] = {SEAT_POSE_HANDS_ON_LAP, SEAT_POSE_LEAN_FORWARD_NO_BACK,
                                  SEAT_POSE_CHAISE_LYING_BACK};
  for (int k = 0; k < 3; ++k) {
    seat_body_t* body = manikin(ctx, poses[k], 0, 1.95, 100, 0);
    seat_copy c = generate_on_floor(ctx, body);
    check_valid(&c, "a tall, heavy manikin");
    if (c.m.surface_status != SEAT_SURFACE_FITTED && c.m.surface_status != SEAT_SURFACE_REFITTED)
      fail_msg("pose %d: the weighted fitting fell back (surface status %u)", poses[k],
               c.m.surface_status);
    free_seat(&c);
    seat_body_destroy(body);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(host_importance_is_scale_free),
      cmocka_unit_test(contact_held_tells_whether_the_bed_carried_the_body),
      cmocka_unit_test(default_manikin_gets_a_valid_chair),
      cmocka_unit_test(library_poses_and_shapes_get_valid_seats),
      cmocka_unit_test(a_fit_below_the_floor_is_refitted),
      cmocka_unit_test(special_cases_can_be_switched_off),
      cmocka_unit_test(impossible_poses_say_why),
      cmocka_unit_test(same_seed_same_bytes_and_seeds_agree),
      cmocka_unit_test(a_reused_context_gives_a_fresh_contexts_bytes),
      cmocka_unit_test(millimetres_and_y_up_give_the_same_seat),
      cmocka_unit_test(importance_must_come_from_the_body),
      cmocka_unit_test(copy_outs_check_their_buffers),
      cmocka_unit_test(every_params_error_has_its_status_and_message),
  };
  return cmocka_run_group_tests(tests, seat_test_setup_ctx, seat_test_teardown_ctx);
}
