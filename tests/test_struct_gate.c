/* The struct_size gate of every caller struct: older (smaller) callers get
   defaults for the fields they lack, newer (larger) callers are accepted when
   the tail the library does not know is zero, and reserved bytes must be 0. */
#include <stdio.h>
#include <stdlib.h>

#include "support/expect.h"
#include "support/test_bodies.h"

#include "support/box_fixture.h"

/* The desc embedded at the start of a larger buffer, as a newer caller's. */
typedef struct {
  seat_body_desc_t desc;
  uint8_t newer_fields[64];
} newer_desc;

static void desc_init_sets_size_and_defaults(void** state) {
  (void)state;
  seat_body_desc_t d;
  memset(&d, 0xAB, sizeof d);
  seat_body_desc_init(&d);
  assert_int_equal(d.struct_size, sizeof d);
  assert_int_equal(d.flags, 0);
  assert_null(d.positions.data);
  assert_true(d.units_per_metre == 1.0);
  assert_int_equal(d.up_axis, SEAT_AXIS_POS_Z);
  assert_int_equal(d.forward_axis, SEAT_AXIS_NEG_X);
  for (size_t i = 0; i < sizeof d.reserved; ++i) assert_int_equal(d.reserved[i], 0);
  seat_context_desc_t c;
  memset(&c, 0xAB, sizeof c);
  seat_context_desc_init(&c);
  assert_int_equal(c.struct_size, sizeof c);
  assert_int_equal(c.flags, 0);
}

static void too_small_struct_is_rejected(void** state) {
  fixture* f = *state;
  seat_body_t* body = NULL;
  f->body.desc.struct_size = SEAT_BODY_DESC_MIN_SIZE - 8;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_ERR_INVALID_ARGUMENT,
                "seat_body_desc_t.struct_size");
  assert_null(body);
  f->body.desc.struct_size = 0;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_ERR_INVALID_ARGUMENT,
                "smaller than the smallest supported");
}

static void older_struct_gets_defaults_for_missing_fields(void** state) {
  fixture* f = *state;
  /* The body in millimetres, but an older caller whose struct ends before
     units_per_metre: the library must not read past struct_size, so the
     1000 below is never seen and the body is taken in metres... */
  tb_to_frame(&f->body, SEAT_AXIS_POS_Z, SEAT_AXIS_NEG_X, 1.0);
  f->body.desc.units_per_metre = 1000.0;
  f->body.desc.mass_kg = 80.0;
  f->body.desc.struct_size = SEAT_BODY_DESC_MIN_SIZE;
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_OK, NULL);
  seat_body_stats_t s;
  s.struct_size = sizeof s;
  assert_int_equal(seat_body_stats(body, &s), SEAT_OK);
  assert_float_equal(s.height, 1.2, 1e-12);           /* metres, not mm */
  assert_float_equal(s.mass_kg, 0.24 * 1010.0, 1e-9); /* mass_kg unseen */
  seat_body_destroy(body);
}

static void larger_struct_with_zero_tail_is_accepted(void** state) {
  fixture* f = *state;
  newer_desc n;
  memset(&n, 0, sizeof n);
  n.desc = f->body.desc;
  n.desc.struct_size = sizeof n;
  seat_body_t* body = NULL;
  expect_status(f->ctx, seat_body_create(f->ctx, &n.desc, &body), SEAT_OK, NULL);
  assert_non_null(body);
  seat_body_destroy(body);
}

static void larger_struct_with_nonzero_tail_is_rejected(void** state) {
  fixture* f = *state;
  newer_desc n;
  memset(&n, 0, sizeof n);
  n.desc = f->body.desc;
  n.desc.struct_size = sizeof n;
  n.newer_fields[5] = 1;
  seat_body_t* body = NULL;
  char expected[128];
  snprintf(expected, sizeof expected, "byte %u of the unknown tail is not zero",
           (unsigned)(sizeof(seat_body_desc_t) + 5));
  expect_status(f->ctx, seat_body_create(f->ctx, &n.desc, &body), SEAT_ERR_INVALID_ARGUMENT,
                expected);
  assert_null(body);
}

static void nonzero_reserved_and_flags_are_rejected(void** state) {
  fixture* f = *state;
  seat_body_t* body = NULL;
  f->body.desc.reserved[3] = 7;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_ERR_INVALID_ARGUMENT,
                "seat_body_desc_t.reserved[3] is not zero");
  f->body.desc.reserved[3] = 0;
  f->body.desc.flags = 4;
  expect_status(f->ctx, seat_body_create(f->ctx, &f->body.desc, &body), SEAT_ERR_INVALID_ARGUMENT,
                "seat_body_desc_t.flags 0x4");
  assert_null(body);
}

static void context_desc_gate(void** state) {
  (void)state;
  seat_context_desc_t d;
  seat_context_desc_init(&d);
  seat_context_t* ctx = (seat_context_t*)(uintptr_t)1;
  d.reserved[0] = 1;
  assert_int_equal(seat_context_create(&d, &ctx), SEAT_ERR_INVALID_ARGUMENT);
  assert_null(ctx);
  d.reserved[0] = 0;
  d.flags = 1;
  assert_int_equal(seat_context_create(&d, &ctx), SEAT_ERR_INVALID_ARGUMENT);
  d.flags = 0;
  d.struct_size = 2;
  assert_int_equal(seat_context_create(&d, &ctx), SEAT_ERR_INVALID_ARGUMENT);
  d.struct_size = sizeof(uint32_t); /* the oldest caller: struct_size alone */
  assert_int_equal(seat_context_create(&d, &ctx), SEAT_OK);
  seat_context_destroy(ctx);
}

typedef struct {
  seat_body_stats_t stats;
  uint8_t newer_fields[32];
} newer_stats;

static void stats_gate(void** state) {
  fixture* f = *state;
  seat_body_t* body = NULL;
  assert_int_equal(seat_body_create(f->ctx, &f->body.desc, &body), SEAT_OK);

  seat_body_stats_t s;
  memset(&s, 0xCD, sizeof s);
  s.struct_size = (uint32_t)offsetof(seat_body_stats_t, bbox_min) - 1;
  assert_int_equal(seat_body_stats(body, &s), SEAT_ERR_INVALID_ARGUMENT);

  /* an older caller: only the fields up to mass_kg are written */
  s.struct_size = (uint32_t)offsetof(seat_body_stats_t, bbox_min);
  assert_int_equal(seat_body_stats(body, &s), SEAT_OK);
  assert_float_equal(s.mass_kg, 0.24 * 1010.0, 1e-9);
  const uint8_t* after = (const uint8_t*)&s + offsetof(seat_body_stats_t, bbox_min);
  assert_int_equal(after[0], 0xCD);

  /* a newer caller: the tail this version does not know comes back zero */
  newer_stats n;
  memset(&n, 0xCD, sizeof n);
  n.stats.struct_size = sizeof n;
  assert_int_equal(seat_body_stats(body, &n.stats), SEAT_OK);
  assert_int_equal(n.stats.struct_size, sizeof n);
  for (size_t i = 0; i < sizeof n.newer_fields; ++i) assert_int_equal(n.newer_fields[i], 0);
  assert_int_equal(n.stats.role_vertex_count[SEAT_ROLE_COUNT], 0);
  seat_body_destroy(body);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(desc_init_sets_size_and_defaults),
      cmocka_unit_test_setup_teardown(too_small_struct_is_rejected, setup, teardown),
      cmocka_unit_test_setup_teardown(older_struct_gets_defaults_for_missing_fields, setup,
                                      teardown),
      cmocka_unit_test_setup_teardown(larger_struct_with_zero_tail_is_accepted, setup, teardown),
      cmocka_unit_test_setup_teardown(larger_struct_with_nonzero_tail_is_rejected, setup, teardown),
      cmocka_unit_test_setup_teardown(nonzero_reserved_and_flags_are_rejected, setup, teardown),
      cmocka_unit_test(context_desc_gate),
      cmocka_unit_test_setup_teardown(stats_gate, setup, teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
