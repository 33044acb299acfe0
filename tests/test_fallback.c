/* The fallback ladder, the constructions beyond the thesis and the armrests'
   reasons (docs/template.md, "The fallback ladder", "Beyond the thesis",
   "Armrests"; seat.h 0.7.0). Through seat.h only, on the built-in manikin. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "support/expect.h"

static seat_metrics_t generate_shape(seat_context_t* ctx, int32_t pose, double female,
                                     double stature, double mass, uint32_t flags) {
  seat_body_t* body = seat_test_manikin_shape(ctx, pose, female, stature, mass);
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.flags = flags;
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, &p, &r), SEAT_OK, NULL);
  seat_metrics_t m;
  memset(&m, 0, sizeof m);
  m.struct_size = sizeof m;
  assert_int_equal(seat_result_metrics(r, &m), SEAT_OK);
  seat_result_destroy(r);
  seat_body_destroy(body);
  return m;
}

/* One of the manikin's bones turned onto a direction after the upright pose
   (seat_manikin_params_t.bone_directions; Z up, facing -X, left -Y). */
typedef struct {
  int32_t role;
  double direction[3];
} aimed_bone_t;

/* The upright manikin with some bones aimed, seated with the defaults and
   flags; a negative floor_height puts the floor that far below its lowest
   point. */
static seat_metrics_t generate_aimed_flags(seat_context_t* ctx, const aimed_bone_t* bones,
                                           size_t count, double floor_height, uint32_t flags) {
  double directions[SEAT_ROLE_COUNT][3];
  memset(directions, 0, sizeof directions);
  for (size_t i = 0; i < count; ++i) memcpy(directions[bones[i].role], bones[i].direction, 24);
  seat_manikin_params_t mp;
  seat_manikin_params_init(&mp);
  mp.bone_directions.data = directions;
  mp.bone_directions.count = SEAT_ROLE_COUNT;
  mp.bone_directions.scalar_type = SEAT_SCALAR_F64;
  mp.bone_directions.components = 3;
  seat_body_t* body = NULL;
  expect_status(ctx, seat_manikin_create(ctx, &mp, &body), SEAT_OK, NULL);
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.flags = flags;
  if (floor_height < 0) {
    p.flags |= SEAT_GENERATE_FLOOR_HEIGHT;
    p.floor_height = floor_height;
  }
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, &p, &r), SEAT_OK, NULL);
  seat_metrics_t m;
  memset(&m, 0, sizeof m);
  m.struct_size = sizeof m;
  assert_int_equal(seat_result_metrics(r, &m), SEAT_OK);
  seat_result_destroy(r);
  seat_body_destroy(body);
  return m;
}

static seat_metrics_t generate_aimed(seat_context_t* ctx, const aimed_bone_t* bones, size_t count,
                                     double floor_height) {
  return generate_aimed_flags(ctx, bones, count, floor_height, 0);
}

static void check_step(const seat_metrics_t* m, int32_t step) {
  if (m->fit_step != (uint32_t)step)
    fail_msg("fit step %s, expected %s", seat_fit_step_name((int32_t)m->fit_step),
             seat_fit_step_name(step));
}

static seat_metrics_t generate(seat_context_t* ctx, int32_t pose, uint32_t flags) {
  return generate_shape(ctx, pose, 0, 0, 0, flags);
}

static void check_valid(const seat_metrics_t* m) {
  if (m->validity != 0 || m->penetrating_vertices != 0)
    fail_msg("validity 0x%x (%u triangle pairs), %llu vertices %.1f mm past their softness",
             m->validity, m->self_intersecting_triangle_pairs,
             (unsigned long long)m->penetrating_vertices, 1000 * m->penetration_m);
}

static void names_are_static_and_total(void** state) {
  (void)state;
  assert_string_equal(seat_fit_step_name(SEAT_FIT_STEP_TEMPLATE), "template");
  assert_string_equal(seat_fit_step_name(SEAT_FIT_STEP_NO_ARMRESTS), "no_armrests");
  assert_string_equal(seat_fit_step_name(SEAT_FIT_STEP_MERGED_LEGS), "merged_legs");
  assert_string_equal(seat_fit_step_name(SEAT_FIT_STEP_LEG_REST), "leg_rest");
  assert_string_equal(seat_fit_step_name(SEAT_FIT_STEP_NARROW_OUTER), "narrow_outer");
  assert_string_equal(seat_fit_step_name(SEAT_FIT_STEP_SKELETON_ROWS), "skeleton_rows");
  assert_string_equal(seat_fit_step_name(6), "unknown");
  assert_string_equal(seat_fit_step_name(-1), "unknown");
  assert_string_equal(seat_armrest_reason_name(SEAT_ARMREST_NOT_TRIED), "not_tried");
  assert_string_equal(seat_armrest_reason_name(SEAT_ARMREST_ACCEPTED), "accepted");
  assert_string_equal(seat_armrest_reason_name(SEAT_ARMREST_CUTS_BODY), "cuts_body");
  assert_string_equal(seat_armrest_reason_name(SEAT_ARMREST_BROKE_SEAT), "broke_seat");
  assert_string_equal(seat_armrest_reason_name(9), "unknown");
}

/* Each side says why it has an armrest or not. */
static void armrest_reasons(void** state) {
  seat_context_t* ctx = *state;
  seat_metrics_t m = generate(ctx, SEAT_POSE_FOREARMS_ON_ARMRESTS, 0);
  assert_int_equal(m.armrest_left, SEAT_ARMREST_ACCEPTED);
  assert_int_equal(m.armrest_right, SEAT_ARMREST_ACCEPTED);
  assert_int_equal(m.fit_step, SEAT_FIT_STEP_TEMPLATE);
  m = generate(ctx, SEAT_POSE_FOREARMS_ON_ARMRESTS, SEAT_GENERATE_NO_ARMRESTS);
  assert_int_equal(m.armrest_left, SEAT_ARMREST_NOT_TRIED);
  assert_int_equal(m.armrest_right, SEAT_ARMREST_NOT_TRIED);
  /* Hands on the lap: the forearms lie over the thighs. */
  m = generate(ctx, SEAT_POSE_HANDS_ON_LAP, 0);
  for (int side = 0; side < 2; ++side) {
    const uint32_t why = side == 0 ? m.armrest_left : m.armrest_right;
    if (why < SEAT_ARMREST_NO_LOAD || why > SEAT_ARMREST_CUTS_BODY)
      fail_msg("side %d: %s is not a refusal", side, seat_armrest_reason_name((int32_t)why));
  }
}

/* The ladder's first step: sideways, the 1.95 m, 100 kg shape's armrest
   breaks the seat; without it the seat is valid. */
static void no_armrests_step(void** state) {
  seat_context_t* ctx = *state;
  const seat_metrics_t m = generate_shape(ctx, SEAT_POSE_SIDEWAYS, 0, 1.95, 100, 0);
  check_valid(&m);
  assert_int_equal(m.fit_step, SEAT_FIT_STEP_NO_ARMRESTS);
  assert_true(m.armrest_left == SEAT_ARMREST_BROKE_SEAT ||
              m.armrest_right == SEAT_ARMREST_BROKE_SEAT);
  assert_int_equal(m.structure & (SEAT_STRUCTURE_ARMREST_LEFT | SEAT_STRUCTURE_ARMREST_RIGHT), 0);
}

/* The second step: the left knee out to the side (the thigh 24 degrees
   from forward, the shin down). The template's own row under each leg cut
   62.5 mm into the left thigh; one plane under both legs clears it (seen
   without the optimisation, whose planar stage comes after the ladder).
   Optimised, the merged seat's control mesh keeps a supporting face 8.8 %
   out of plane, so the ladder goes on, and the narrowed outer columns give
   a seat within 1 % (docs/template.md, "The fallback ladder"). */
static void merged_legs_step(void** state) {
  const aimed_bone_t bones[] = {{SEAT_ROLE_THIGH_L, {-0.9, -0.4, 0}},
                                {SEAT_ROLE_SHIN_L, {-0.3, 0, -1}}};
  const seat_metrics_t m = generate_aimed_flags(*state, bones, 2, 0, SEAT_GENERATE_NO_OPTIMIZE);
  check_valid(&m);
  check_step(&m, SEAT_FIT_STEP_MERGED_LEGS);
  const uint32_t merged =
      SEAT_STRUCTURE_MERGED_FEET | SEAT_STRUCTURE_MERGED_SHINS | SEAT_STRUCTURE_MERGED_THIGHS;
  assert_int_equal(m.structure & merged, merged);
  const seat_metrics_t planar = generate_aimed(*state, bones, 2, 0);
  check_valid(&planar);
  check_step(&planar, SEAT_FIT_STEP_NARROW_OUTER);
  assert_int_equal(planar.structure & merged, merged);
  assert_true(planar.control_max_support_planarity <= 0.01);
}

/* The third step: legs stretched out in front, rising 6 degrees, the feet
   off a floor 35 cm below the buttocks (a lounge chair). The template's feet
   row stood in front of the soles and cut 116.2 mm into the feet (and
   intersected itself), merging did not help (110.8 mm); the leg rest, flat
   under each calf and heel, is valid and carries the body. Rising 11
   degrees, as this body did before the smooth plane fit, the leg rest
   intersects itself and skeleton_rows seats it (docs/template.md). */
static void leg_rest_step(void** state) {
  const aimed_bone_t bones[] = {{SEAT_ROLE_THIGH_L, {-1, 0, 0.1}},
                                {SEAT_ROLE_THIGH_R, {-1, 0, 0.1}},
                                {SEAT_ROLE_SHIN_L, {-1, 0, 0.1}},
                                {SEAT_ROLE_SHIN_R, {-1, 0, 0.1}}};
  const seat_metrics_t m = generate_aimed(*state, bones, 4, -0.35);
  check_valid(&m);
  check_step(&m, SEAT_FIT_STEP_LEG_REST);
  assert_true(m.structure & SEAT_STRUCTURE_LEG_REST);
  assert_true(m.contact_weight_share >= 0.5);
}

/* The fourth step: the arms hanging at the sides, the forearms 22 degrees
   back from vertical. The outer columns, 2 cm wider than the trunk, cut
   4.7 mm into the arms (merging the leg rows did not help: 3.2 mm); no
   wider than the trunk, they clear them. With the forearms 14 degrees back,
   as before the smooth plane fit, the template's own seat is valid
   (docs/template.md). */
static void narrow_outer_step(void** state) {
  const aimed_bone_t bones[] = {{SEAT_ROLE_UPPER_ARM_L, {0, 0, -1}},
                                {SEAT_ROLE_UPPER_ARM_R, {0, 0, -1}},
                                {SEAT_ROLE_FOREARM_L, {0.4, 0, -1}},
                                {SEAT_ROLE_FOREARM_R, {0.4, 0, -1}}};
  const seat_metrics_t m = generate_aimed(*state, bones, 4, 0);
  check_valid(&m);
  check_step(&m, SEAT_FIT_STEP_NARROW_OUTER);
}

/* The last step: the left knee out to the side and raised (the thigh 27
   degrees from forward, 11 up). The fitted rows cut 95.9 mm, merged 69.4 mm,
   narrowed 67.4 mm; the offending rows rebuilt on the skeleton's support
   planes clear the body. */
static void skeleton_rows_step(void** state) {
  const aimed_bone_t bones[] = {{SEAT_ROLE_THIGH_L, {-0.9, -0.45, 0.2}}};
  const seat_metrics_t m = generate_aimed(*state, bones, 1, 0);
  check_valid(&m);
  check_step(&m, SEAT_FIT_STEP_SKELETON_ROWS);
}

/* Sideways sits on the template's own leg rows (each follows its leg) and
   supports most of the body weight. The elastic bed finds the contact: its
   first pass moves this body 17 cm, and the later passes once dropped every
   spring whose distance bound the motion had lowered past the band (0.09 N;
   docs/metrics.md, "Elastic bed"). */
static void sideways_is_seated(void** state) {
  seat_context_t* ctx = *state;
  const seat_metrics_t m = generate(ctx, SEAT_POSE_SIDEWAYS, 0);
  check_valid(&m);
  assert_int_equal(m.fit_step, SEAT_FIT_STEP_TEMPLATE);
  assert_true(m.supported_weight_share >= 0.5);
  if (!(m.contact_weight_share >= 0.25))
    fail_msg("the elastic bed carries %.1f N, %.0f %% of the weight", m.contact_load_n,
             100 * m.contact_weight_share);
}

/* Feet tucked under: the kneeling seat (a pad under the shins and feet, a
   riser behind the body, the lower back row leaning from it to the back) is
   valid as the template builds it in every test shape, and the pad carries
   the body. */
static void kneeling_seat(void** state) {
  seat_context_t* ctx = *state;
  static const struct {
    double female, stature, mass;
  } shapes[] = {{0, 1.75, 75}, {1, 1.62, 62}, {0, 1.95, 100}, {1, 1.50, 48}, {0, 1.70, 110}};
  for (size_t i = 0; i < sizeof shapes / sizeof shapes[0]; ++i) {
    const seat_metrics_t m = generate_shape(ctx, SEAT_POSE_FEET_TUCKED_UNDER, shapes[i].female,
                                            shapes[i].stature, shapes[i].mass, 0);
    check_valid(&m);
    assert_true(m.structure & SEAT_STRUCTURE_KNEELING);
    assert_int_equal(m.fit_step, SEAT_FIT_STEP_TEMPLATE);
    if (!(m.contact_weight_share >= 0.5))
      fail_msg("shape %zu: the bed carries %.0f %% of the weight", i, 100 * m.contact_weight_share);
  }
}

/* Only a pose without seat contact is refused, and the message says so. */
static void standing_is_refused_for_no_seat_contact(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_STANDING);
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, NULL, &r), SEAT_ERR_UNSUPPORTED_POSE,
                "no seat contact");
  assert_null(r);
  seat_body_destroy(body);
}

/* The planarity figures: the worst quad is at least as far from planar as
   the worst supporting face, and both are measured. */
static void planarity_is_reported(void** state) {
  seat_context_t* ctx = *state;
  const seat_metrics_t m = generate(ctx, SEAT_POSE_UPRIGHT, 0);
  assert_true(m.max_support_planarity > 0);
  assert_true(m.max_planarity >= m.max_support_planarity);
  assert_int_equal(m.self_intersecting_triangle_pairs, 0);
  /* The control mesh's figures are those of the seat without the weighted
     fitting, whose surface is that grid; its supporting faces are planar. */
  const seat_metrics_t grid = generate(ctx, SEAT_POSE_UPRIGHT, SEAT_GENERATE_NO_WEIGHTED_FITTING);
  assert_true(m.control_max_support_planarity > 0);
  assert_true(m.control_max_support_planarity <= 0.01);
  assert_true(m.control_max_planarity == grid.max_planarity);
  assert_true(m.control_max_support_planarity == grid.max_support_planarity);
}

/* The stages in the order they run (seat.h): their rank, to check a call's
   reports never go back. */
static int stage_rank(int32_t stage) {
  static const int kRank[] = {0, 1, 2, 4, 3}; /* importance fit optimize metrics weighted_fit */
  return stage >= 0 && stage < 5 ? kRank[stage] : -1;
}

typedef struct {
  int32_t last_stage;
  double last_fraction;
  int backwards; /* reports that went back a stage, or lower within one */
} stage_watch_t;

static int32_t watch_order(void* user, int32_t stage, double fraction) {
  stage_watch_t* w = user;
  if (w->last_stage >= 0) {
    const int back = stage_rank(stage) < stage_rank(w->last_stage);
    const int lower = stage == w->last_stage && fraction < w->last_fraction;
    if (back || lower) ++w->backwards;
  }
  w->last_stage = stage;
  w->last_fraction = fraction;
  return 0;
}

/* A seat whose supporting faces the planar stage cannot make planar within
   1 % is broken for a host that triangulates it: the ladder goes on as for
   a broken seat (docs/template.md, "The fallback ladder"). ankle_on_knee
   in the f1.50/48 shape: the template's control mesh keeps the crossed
   shin's face 25 % out of plane; merged legs give one plane under both
   shins, made planar, valid, held by the bed, its peak within the rescued
   seats' bound; the repeated stages' reports keep the stages in order. */
static void non_planar_seat_climbs_the_ladder(void** state) {
  seat_context_t* ctx = *state;
  stage_watch_t watch = {-1, 0, 0};
  assert_int_equal(seat_context_set_progress(ctx, watch_order, &watch), SEAT_OK);
  const seat_metrics_t m = generate_shape(ctx, SEAT_POSE_ANKLE_ON_KNEE, 1, 1.50, 48, 0);
  assert_int_equal(seat_context_set_progress(ctx, NULL, NULL), SEAT_OK);
  assert_int_equal(watch.backwards, 0);
  assert_int_equal(m.fit_step, SEAT_FIT_STEP_MERGED_LEGS);
  assert_true(m.control_max_support_planarity <= 0.01);
  assert_int_equal(m.control_validity, 0);
  assert_int_equal(m.validity, 0);
  assert_int_equal(m.penetrating_vertices, 0);
  assert_int_equal(m.self_intersecting_triangle_pairs, 0);
  assert_int_equal(m.contact_held, 1);
  assert_true(m.contact_peak_pressure_pa <= 1.5 * 6660.0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(names_are_static_and_total),
      cmocka_unit_test(armrest_reasons),
      cmocka_unit_test(no_armrests_step),
      cmocka_unit_test(merged_legs_step),
      cmocka_unit_test(leg_rest_step),
      cmocka_unit_test(narrow_outer_step),
      cmocka_unit_test(skeleton_rows_step),
      cmocka_unit_test(sideways_is_seated),
      cmocka_unit_test(kneeling_seat),
      cmocka_unit_test(standing_is_refused_for_no_seat_contact),
      cmocka_unit_test(planarity_is_reported),
      cmocka_unit_test(non_planar_seat_climbs_the_ladder),
  };
  return cmocka_run_group_tests(tests, seat_test_setup_ctx, seat_test_teardown_ctx);
}
