/* Handles, NULL safety, messages that survive reading, version and names. */
#include <stdio.h>
#include <stdlib.h>

#include "support/expect.h"
#include "support/test_bodies.h"

static void destroy_accepts_null(void** state) {
  (void)state;
  seat_context_destroy(NULL);
  seat_body_destroy(NULL);
  seat_context_desc_init(NULL);
  seat_body_desc_init(NULL);
}

static void context_create_rejects_null_out(void** state) {
  (void)state;
  assert_int_equal(seat_context_create(NULL, NULL), SEAT_ERR_INVALID_ARGUMENT);
  seat_context_t* ctx = NULL;
  assert_int_equal(seat_context_create(NULL, &ctx), SEAT_OK);
  assert_non_null(ctx);
  assert_string_equal(seat_context_last_error(ctx), "");
  seat_context_destroy(ctx);
  assert_non_null(seat_context_last_error(NULL));
}

static void body_create_null_arguments(void** state) {
  (void)state;
  seat_context_t* ctx = NULL;
  assert_int_equal(seat_context_create(NULL, &ctx), SEAT_OK);
  seat_body_t* body = (seat_body_t*)(uintptr_t)1;
  expect_status(ctx, seat_body_create(ctx, NULL, &body), SEAT_ERR_INVALID_ARGUMENT,
                "seat_body_desc_t is NULL");
  assert_null(body);
  tb_body b;
  tb_make_box(&b, 0.5, 0.4, 1.2);
  expect_status(ctx, seat_body_create(ctx, &b.desc, NULL), SEAT_ERR_INVALID_ARGUMENT,
                "out is NULL");
  /* A NULL context is allowed: the status is then the whole answer. */
  assert_int_equal(seat_body_create(NULL, &b.desc, &body), SEAT_OK);
  seat_body_destroy(body);
  assert_int_equal(seat_body_stats(NULL, NULL), SEAT_ERR_INVALID_ARGUMENT);
  assert_int_equal(seat_body_copy_positions(NULL, NULL, 0, NULL), SEAT_ERR_INVALID_ARGUMENT);
  tb_free(&b);
  seat_context_destroy(ctx);
}

static void message_is_not_cleared_by_reading(void** state) {
  (void)state;
  seat_context_t* ctx = NULL;
  assert_int_equal(seat_context_create(NULL, &ctx), SEAT_OK);
  tb_body b;
  tb_make_box(&b, 0.5, 0.4, 1.2);
  b.positions[5] = 0.0 / 0.0;
  seat_body_t* body = NULL;
  assert_int_equal(seat_body_create(ctx, &b.desc, &body), SEAT_ERR_NOT_FINITE);
  char first[256];
  snprintf(first, sizeof first, "%s", seat_context_last_error(ctx));
  assert_string_equal(first, "positions[1] is not finite (component 2 is NaN)");
  assert_string_equal(seat_context_last_error(ctx), first);
  /* the next successful call on the context clears it */
  b.positions[5] = 0.0;
  expect_status(ctx, seat_body_create(ctx, &b.desc, &body), SEAT_OK, NULL);
  seat_body_destroy(body);
  tb_free(&b);
  seat_context_destroy(ctx);
}

static void body_outlives_its_context(void** state) {
  (void)state;
  seat_context_t* ctx = NULL;
  assert_int_equal(seat_context_create(NULL, &ctx), SEAT_OK);
  tb_body b;
  tb_make_box(&b, 0.5, 0.4, 1.2);
  seat_body_t* body = NULL;
  assert_int_equal(seat_body_create(ctx, &b.desc, &body), SEAT_OK);
  seat_context_destroy(ctx);
  tb_free(&b); /* the body copied its input */
  seat_body_stats_t stats;
  stats.struct_size = sizeof stats;
  assert_int_equal(seat_body_stats(body, &stats), SEAT_OK);
  assert_int_equal(stats.vertex_count, 8);
  assert_float_equal(stats.height, 1.2, 1e-12);
  seat_body_destroy(body);
}

static void copy_out_size_query_and_capacity(void** state) {
  (void)state;
  tb_body b;
  tb_make_box(&b, 0.5, 0.4, 1.2);
  seat_body_t* body = NULL;
  assert_int_equal(seat_body_create(NULL, &b.desc, &body), SEAT_OK);
  uint64_t needed = 0;
  assert_int_equal(seat_body_copy_positions(body, NULL, 0, &needed), SEAT_OK);
  assert_int_equal(needed, 24);
  double small[23];
  assert_int_equal(seat_body_copy_positions(body, small, 23, &needed), SEAT_ERR_BUFFER_TOO_SMALL);
  double out[24];
  assert_int_equal(seat_body_copy_positions(body, out, 24, &needed), SEAT_OK);
  for (int i = 0; i < 24; ++i) assert_float_equal(out[i], b.positions[i], 1e-15);
  uint32_t tris[36];
  assert_int_equal(seat_body_copy_triangles(body, NULL, 0, &needed), SEAT_OK);
  assert_int_equal(needed, 36);
  assert_int_equal(seat_body_copy_triangles(body, tris, 36, &needed), SEAT_OK);
  assert_memory_equal(tris, b.triangles, sizeof tris);
  double normals[24];
  assert_int_equal(seat_body_copy_normals(body, normals, 24, NULL), SEAT_OK);
  /* vertex 0 is the (-,-,bottom) corner: its area-weighted normal */
  for (int c = 0; c < 3; ++c) assert_true(normals[c] < 0.0);
  seat_body_destroy(body);
  tb_free(&b);
}

static void version_and_names(void** state) {
  (void)state;
  char expected[32];
  snprintf(expected, sizeof expected, "%d.%d.%d", SEAT_VERSION_MAJOR, SEAT_VERSION_MINOR,
           SEAT_VERSION_PATCH);
  assert_string_equal(seat_version_string(), expected);
  assert_int_equal(seat_version_number(), SEAT_VERSION_NUMBER);
  assert_string_equal(seat_status_string(SEAT_OK), "SEAT_OK");
  assert_string_equal(seat_status_string(SEAT_ERR_NOT_FINITE), "SEAT_ERR_NOT_FINITE");
  assert_string_equal(seat_status_string(SEAT_ERR_INVERTED_MESH), "SEAT_ERR_INVERTED_MESH");
  assert_string_equal(seat_status_string(SEAT_ERR_OUT_OF_RANGE), "SEAT_ERR_OUT_OF_RANGE");
  assert_string_equal(seat_status_string(SEAT_ERR_UNSUPPORTABLE), "SEAT_ERR_UNSUPPORTABLE");
  assert_string_equal(seat_status_string(SEAT_ERR_UNSUPPORTED_POSE), "SEAT_ERR_UNSUPPORTED_POSE");
  assert_string_equal(seat_status_string(SEAT_ERR_ROTATED), "SEAT_ERR_ROTATED");
  assert_string_equal(seat_status_string(SEAT_ERR_ROTATED + 1), "SEAT_ERR_UNKNOWN");
  assert_string_equal(seat_status_string(-1), "SEAT_ERR_UNKNOWN");
  assert_string_equal(seat_role_name(SEAT_ROLE_THIGH_L), "thigh_l");
  assert_string_equal(seat_role_name(SEAT_ROLE_OTHER), "other");
  assert_string_equal(seat_role_name(SEAT_ROLE_TOES_R), "toes_r");
  assert_null(seat_role_name(SEAT_ROLE_COUNT));
  assert_null(seat_role_name(-1));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(destroy_accepts_null),
      cmocka_unit_test(context_create_rejects_null_out),
      cmocka_unit_test(body_create_null_arguments),
      cmocka_unit_test(message_is_not_cleared_by_reading),
      cmocka_unit_test(body_outlives_its_context),
      cmocka_unit_test(copy_out_size_query_and_capacity),
      cmocka_unit_test(version_and_names),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
