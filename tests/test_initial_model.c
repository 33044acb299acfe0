/* The initial template model (thesis 4.2; docs/template.md): the strip of
   free faces on its own, its headrest, and its armrests, which stay outside
   the grid and are joined to the seat face by one connector face each
   (seat.h, "Faces outside the grid", since 0.6.0). Through seat.h only. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "support/expect.h"
#include "support/seat_copy.h"

static seat_copy generate(seat_context_t* ctx, int32_t pose, uint32_t model, uint32_t flags) {
  seat_body_t* body = seat_test_manikin(ctx, pose);
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.model = model;
  p.flags = flags;
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, &p, &r), SEAT_OK, NULL);
  seat_copy c = read_seat(r);
  seat_result_destroy(r);
  seat_body_destroy(body);
  return c;
}

static const double* vertex(const seat_copy* c, uint32_t i) { return c->vertices + 3 * i; }

/* The quad's normal by the right-hand rule: the diagonals' cross product. */
static void quad_normal(const seat_copy* c, const uint32_t* q, double n[3]) {
  const double* a = vertex(c, q[0]);
  const double* b = vertex(c, q[1]);
  const double* d = vertex(c, q[2]);
  const double* e = vertex(c, q[3]);
  const double u[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  const double w[3] = {e[0] - b[0], e[1] - b[1], e[2] - b[2]};
  n[0] = u[1] * w[2] - u[2] * w[1];
  n[1] = u[2] * w[0] - u[0] * w[2];
  n[2] = u[0] * w[1] - u[1] * w[0];
  const double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  assert_true(len > 0);
  for (int k = 0; k < 3; ++k) n[k] /= len;
}

static void check_valid(const seat_copy* c) {
  if (c->m.validity != 0 || c->m.penetrating_vertices != 0)
    fail_msg("validity 0x%x, %llu vertices %.1f mm past their softness", c->m.validity,
             (unsigned long long)c->m.penetrating_vertices, 1000 * c->m.penetration_m);
}

/* The strip (figure 4.3) stands on its own: no rings, five faces on five
   planes in the hierarchy's order, a valid seat that cuts into nobody. */
static void strip_stands_on_its_own(void** state) {
  seat_context_t* ctx = *state;
  /* the template's own strip: the weighted fitting would hand out its cage */
  seat_copy c =
      generate(ctx, SEAT_POSE_UPRIGHT, SEAT_MODEL_INITIAL, SEAT_GENERATE_NO_WEIGHTED_FITTING);
  assert_int_equal(c.cols, 1);
  assert_int_equal(c.rows, 5);
  assert_int_equal(c.plane_count, 5);
  const int32_t parts[5] = {SEAT_ROW_FEET, SEAT_ROW_SHINS, SEAT_ROW_SEAT, SEAT_ROW_LOWER_BACK,
                            SEAT_ROW_UPPER_BACK};
  for (int r = 0; r < 5; ++r) {
    assert_int_equal(c.faces[r].kind, SEAT_FACE_SUPPORT);
    assert_int_equal(c.faces[r].part, parts[r]);
  }
  check_valid(&c);
  assert_true(c.m.supported_weight_share > 0.6); /* 70.3 % */
  assert_int_equal(c.extra_face_count, 0);       /* upright rests no forearm */
  free_seat(&c);
  c = generate(ctx, SEAT_POSE_UPRIGHT, SEAT_MODEL_INITIAL,
               SEAT_GENERATE_HEADREST | SEAT_GENERATE_NO_WEIGHTED_FITTING);
  assert_int_equal(c.rows, 7);
  check_valid(&c); /* its foot above the upper back's top, not folded over it */
  assert_true(c.m.structure & SEAT_STRUCTURE_HEADREST);
  assert_int_equal(c.faces[6].part, SEAT_PART_HEADREST);
  assert_int_equal(c.faces[5].kind, SEAT_FACE_CONNECTOR);
  free_seat(&c);
}

/* Thesis 4.2.4: each armrest is a rectangle on its forearm's plane, joined
   by one connector face to the seat face's side edge, outside the grid. */
static void armrests_are_joined_to_the_seat_face(void** state) {
  seat_context_t* ctx = *state;
  seat_copy c = generate(ctx, SEAT_POSE_FOREARMS_ON_ARMRESTS, SEAT_MODEL_INITIAL, 0);
  check_valid(&c);
  assert_int_equal(c.cols, 1); /* the armrests are not grid columns */
  const uint32_t both = SEAT_STRUCTURE_ARMREST_LEFT | SEAT_STRUCTURE_ARMREST_RIGHT;
  assert_int_equal(c.m.structure & both, both);
  assert_int_equal(c.extra_vertex_count, 8);
  assert_int_equal(c.extra_face_count, 4);
  /* The seat face is row 2 of the strip: vertices 4, 5 (front) and 6, 7. */
  assert_int_equal(c.faces[2].part, SEAT_ROW_SEAT);
  const int32_t part[2] = {SEAT_PART_ARMREST_LEFT, SEAT_PART_ARMREST_RIGHT};
  const uint32_t seat_edge[2][2] = {{4, 6}, {5, 7}};
  for (int side = 0; side < 2; ++side) {
    const seat_face_t* connector = &c.extra_faces[2 * side];
    const seat_face_t* rest = &c.extra_faces[2 * side + 1];
    assert_int_equal(connector->kind, SEAT_FACE_CONNECTOR);
    assert_int_equal(connector->part, SEAT_PART_NONE);
    assert_int_equal(connector->column, -1);
    assert_int_equal(rest->kind, SEAT_FACE_ARMREST);
    assert_int_equal(rest->part, part[side]);
    assert_int_equal(rest->column, -1);
    assert_true(rest->plane >= 0 && (uint64_t)rest->plane < c.plane_count);
    const seat_plane_t* plane = &c.planes[rest->plane];
    assert_int_equal(plane->part, part[side]);

    /* The connector uses exactly the seat face's side edge of the grid. */
    const uint32_t* cq = c.extra_quads + 8 * side;
    const uint32_t* aq = cq + 4;
    int grid_corners = 0, on_edge = 0;
    for (int k = 0; k < 4; ++k) {
      if (cq[k] < c.grid_vertices) ++grid_corners;
      on_edge += cq[k] == seat_edge[side][0] || cq[k] == seat_edge[side][1];
      assert_true(aq[k] >= c.grid_vertices); /* the armrest is its own */
      assert_true(aq[k] < c.grid_vertices + c.extra_vertex_count);
    }
    assert_int_equal(grid_corners, 2);
    assert_int_equal(on_edge, 2);
    /* ... and shares the armrest's inner edge: two corners in common. */
    int shared = 0;
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 4; ++k) shared += cq[i] == aq[k];
    assert_int_equal(shared, 2);

    /* The armrest lies on its plane and faces up (the forearm); it stands
       outside the seat's side, and the connector faces the body's middle. */
    double n[3];
    quad_normal(&c, aq, n);
    assert_true(n[2] > 0.8);
    assert_true(n[0] * plane->normal[0] + n[1] * plane->normal[1] + n[2] * plane->normal[2] >
                0.999999);
    const double edge_y = vertex(&c, seat_edge[side][0])[1];
    const double sign = side == 0 ? -1.0 : 1.0; /* the person's left is -Y */
    for (int k = 0; k < 4; ++k) {
      const double* v = vertex(&c, aq[k]);
      const double off = (v[0] - plane->centre[0]) * plane->normal[0] +
                         (v[1] - plane->centre[1]) * plane->normal[1] +
                         (v[2] - plane->centre[2]) * plane->normal[2];
      assert_true(fabs(off) < 1e-9);
      assert_true(sign * (v[1] - edge_y) > 0);
      assert_true(v[2] > vertex(&c, seat_edge[side][0])[2]); /* above the seat */
    }
    quad_normal(&c, cq, n);
    assert_true(sign * n[1] < 0);
  }
  /* The forearms count towards the support: more than without armrests (the
     templates themselves, without the weighted fitting, which would follow
     the body on both). */
  free_seat(&c);
  c = generate(ctx, SEAT_POSE_FOREARMS_ON_ARMRESTS, SEAT_MODEL_INITIAL,
               SEAT_GENERATE_NO_WEIGHTED_FITTING);
  seat_copy bare = generate(ctx, SEAT_POSE_FOREARMS_ON_ARMRESTS, SEAT_MODEL_INITIAL,
                            SEAT_GENERATE_NO_ARMRESTS | SEAT_GENERATE_NO_WEIGHTED_FITTING);
  assert_int_equal(bare.extra_face_count, 0);
  assert_true(c.m.total_support > 1.05 * bare.m.total_support); /* 4.06e6 against 3.48e6 */
  assert_true(c.m.supported_weight_share > bare.m.supported_weight_share + 0.05);
  free_seat(&bare);
  free_seat(&c);
}

/* Thesis figure 7.9: the initial model rests arms where the advanced one
   cannot, its armrest columns having to run the grid's length. */
static void initial_model_rests_arms_the_advanced_cannot(void** state) {
  seat_context_t* ctx = *state;
  const uint32_t both = SEAT_STRUCTURE_ARMREST_LEFT | SEAT_STRUCTURE_ARMREST_RIGHT;
  seat_copy advanced = generate(ctx, SEAT_POSE_LEGS_ON_FOOTREST, SEAT_MODEL_ADVANCED, 0);
  assert_int_equal(advanced.m.structure & both, 0);
  assert_int_equal(advanced.extra_face_count, 0);
  seat_copy initial = generate(ctx, SEAT_POSE_LEGS_ON_FOOTREST, SEAT_MODEL_INITIAL, 0);
  check_valid(&initial);
  assert_int_equal(initial.m.structure & both, both);
  assert_int_equal(initial.extra_face_count, 4);
  free_seat(&advanced);
  free_seat(&initial);
}

static void extra_copy_outs_check_their_buffers(void** state) {
  seat_context_t* ctx = *state;
  seat_body_t* body = seat_test_manikin(ctx, SEAT_POSE_FOREARMS_ON_ARMRESTS);
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.model = SEAT_MODEL_INITIAL;
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, &p, &r), SEAT_OK, NULL);
  double v[3];
  uint32_t q[4];
  seat_face_t f[1];
  uint64_t n = 0;
  assert_int_equal(seat_result_copy_extra_vertices(r, v, 3, &n), SEAT_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(seat_result_copy_extra_quads(r, q, 4, &n), SEAT_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(seat_result_copy_extra_faces(r, f, 1, &n), SEAT_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(seat_result_copy_extra_vertices(NULL, v, 3, &n), SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_result_copy_extra_quads(NULL, q, 4, &n), SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_result_copy_extra_faces(NULL, f, 1, &n), SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_result_copy_extra_faces(r, NULL, 0, NULL), SEAT_ERR_INVALID_ARGUMENT);
  seat_result_destroy(r);
  /* The advanced model has none: sizes of 0, and an empty buffer will do. */
  r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, NULL, &r), SEAT_OK, NULL);
  n = 99;
  assert_int_equal(seat_result_copy_extra_vertices(r, NULL, 0, &n), SEAT_OK);
  assert_int_equal(n, 0);
  n = 99;
  assert_int_equal(seat_result_copy_extra_quads(r, q, 0, &n), SEAT_OK);
  assert_int_equal(n, 0);
  n = 99;
  assert_int_equal(seat_result_copy_extra_faces(r, f, 1, &n), SEAT_OK);
  assert_int_equal(n, 0);
  seat_result_destroy(r);
  seat_body_destroy(body);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(strip_stands_on_its_own),
      cmocka_unit_test(armrests_are_joined_to_the_seat_face),
      cmocka_unit_test(initial_model_rests_arms_the_advanced_cannot),
      cmocka_unit_test(extra_copy_outs_check_their_buffers),
  };
  return cmocka_run_group_tests(tests, seat_test_setup_ctx, seat_test_teardown_ctx);
}
