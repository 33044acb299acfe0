/* The struct_size gate of every caller struct: older (smaller) callers get
   defaults for the fields they lack, newer (larger) callers are accepted when
   the tail the library does not know is zero, and reserved bytes must be 0. */
#define _DEFAULT_SOURCE /* mmap's MAP_ANONYMOUS */
#include <stdio.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <unistd.h>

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

/* `size` bytes that end where an inaccessible page begins: a library that
   reads or writes past them crashes the test. */
typedef struct {
  uint8_t* pages;
  size_t page;
} guarded;

static void* guarded_alloc(guarded* g, size_t size) {
  g->page = (size_t)sysconf(_SC_PAGESIZE);
  const size_t usable = (size + g->page - 1) / g->page * g->page;
  g->pages =
      mmap(NULL, usable + g->page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  assert_true(g->pages != MAP_FAILED);
  assert_int_equal(mprotect(g->pages + usable, g->page, PROT_NONE), 0);
  g->page = usable + g->page; /* from now on: the whole mapping's length */
  memset(g->pages, 0, usable);
  return g->pages + usable - size;
}

static void guarded_free(guarded* g) { munmap(g->pages, g->page); }

#define GARBAGE_SIZE 0xDEADBEEFu

/* var: a T against the guard page, set by its init function, whose
   struct_size is then garbage. */
#define GARBAGE_STRUCT(g, T, init, var)   \
  T* var = guarded_alloc((g), sizeof(T)); \
  init(var);                              \
  var->struct_size = GARBAGE_SIZE

/* A garbage struct_size (0xDEADBEEF) is rejected before any byte past the
   first four is read or written, input and output structs alike; the
   largest accepted is SEAT_MAX_STRUCT_SIZE. */
static void garbage_struct_size_is_rejected_before_any_access(void** state) {
  fixture* f = *state;
  guarded g;
  seat_body_t* body = NULL;
  seat_body_desc_t* d = guarded_alloc(&g, sizeof *d);
  *d = f->body.desc;
  d->struct_size = GARBAGE_SIZE;
  expect_status(f->ctx, seat_body_create(f->ctx, d, &body), SEAT_ERR_INVALID_ARGUMENT,
                "seat_body_desc_t.struct_size 3735928559 is larger than any struct may be "
                "(SEAT_MAX_STRUCT_SIZE, 65536)");
  assert_null(body);
  d->struct_size = SEAT_MAX_STRUCT_SIZE + 1;
  expect_status(f->ctx, seat_body_create(f->ctx, d, &body), SEAT_ERR_INVALID_ARGUMENT,
                "struct_size 65537 is larger than any struct may be");
  guarded_free(&g);

  body = seat_test_manikin(f->ctx, SEAT_POSE_UPRIGHT);
  GARBAGE_STRUCT(&g, seat_generate_params_t, seat_generate_params_init, gp);
  seat_result_t* r = NULL;
  expect_status(f->ctx, seat_generate(f->ctx, body, NULL, gp, &r), SEAT_ERR_INVALID_ARGUMENT,
                "seat_generate_params_t.struct_size 3735928559");
  guarded_free(&g);
  GARBAGE_STRUCT(&g, seat_importance_params_t, seat_importance_params_init, ip);
  seat_importance_t* map = NULL;
  expect_status(f->ctx, seat_importance_compute(f->ctx, body, ip, &map), SEAT_ERR_INVALID_ARGUMENT,
                "seat_importance_params_t.struct_size 3735928559");
  guarded_free(&g);
  GARBAGE_STRUCT(&g, seat_manikin_params_t, seat_manikin_params_init, mp);
  seat_body_t* other = NULL;
  expect_status(f->ctx, seat_manikin_create(f->ctx, mp, &other), SEAT_ERR_INVALID_ARGUMENT,
                "seat_manikin_params_t.struct_size 3735928559");
  guarded_free(&g);
  GARBAGE_STRUCT(&g, seat_pose_t, seat_pose_init, pose);
  expect_status(f->ctx, seat_body_pose(f->ctx, body, pose, &other), SEAT_ERR_INVALID_ARGUMENT,
                "seat_pose_t.struct_size 3735928559");
  guarded_free(&g);
  GARBAGE_STRUCT(&g, seat_context_desc_t, seat_context_desc_init, cd);
  seat_context_t* ctx = NULL;
  assert_int_equal(seat_context_create(cd, &ctx), SEAT_ERR_INVALID_ARGUMENT);
  assert_null(ctx);
  guarded_free(&g);

  /* the output structs */
  expect_status(f->ctx, seat_generate(f->ctx, body, NULL, NULL, &r), SEAT_OK, NULL);
  expect_status(f->ctx, seat_importance_compute(f->ctx, body, NULL, &map), SEAT_OK, NULL);
  seat_body_stats_t* bs = guarded_alloc(&g, sizeof *bs);
  bs->struct_size = GARBAGE_SIZE;
  assert_int_equal(seat_body_stats(body, bs), SEAT_ERR_INVALID_ARGUMENT);
  guarded_free(&g);
  seat_metrics_t* m = guarded_alloc(&g, sizeof *m);
  m->struct_size = GARBAGE_SIZE;
  assert_int_equal(seat_result_metrics(r, m), SEAT_ERR_INVALID_ARGUMENT);
  guarded_free(&g);
  seat_importance_summary_t* is = guarded_alloc(&g, sizeof *is);
  is->struct_size = GARBAGE_SIZE;
  assert_int_equal(seat_importance_summary(map, is), SEAT_ERR_INVALID_ARGUMENT);
  guarded_free(&g);
  /* the largest struct_size is accepted, and the tail past the library's
     struct comes back zero */
  uint8_t* big = guarded_alloc(&g, SEAT_MAX_STRUCT_SIZE);
  memset(big, 0xCD, SEAT_MAX_STRUCT_SIZE);
  ((seat_metrics_t*)big)->struct_size = SEAT_MAX_STRUCT_SIZE;
  assert_int_equal(seat_result_metrics(r, (seat_metrics_t*)big), SEAT_OK);
  assert_int_equal(big[SEAT_MAX_STRUCT_SIZE - 1], 0);
  ((seat_metrics_t*)big)->struct_size = SEAT_MAX_STRUCT_SIZE + 1;
  assert_int_equal(seat_result_metrics(r, (seat_metrics_t*)big), SEAT_ERR_INVALID_ARGUMENT);
  guarded_free(&g);
  seat_importance_destroy(map);
  seat_result_destroy(r);
  seat_body_destroy(body);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(garbage_struct_size_is_rejected_before_any_access, setup,
                                      teardown),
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
