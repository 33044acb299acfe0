/* cmocka helpers shared by the tests: a call's status and a substring of the
   context's message, checked together; the context fixture; the quick-run
   switch. */
#ifndef SEAT_TEST_EXPECT_H
#define SEAT_TEST_EXPECT_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "seat.h"

/* Asserts that `status` is `expected` and that the context's last error
   contains `fragment` (NULL: the message must be empty after success). */
static inline void expect_status_at(seat_context_t* ctx, seat_status_t got, seat_status_t expected,
                                    const char* fragment, const char* file, int line) {
  const char* msg = seat_context_last_error(ctx);
  if (got != expected) {
    fail_msg("%s:%d: status %s (%d), expected %s; message: %s", file, line, seat_status_string(got),
             got, seat_status_string(expected), msg);
  }
  if (fragment == NULL) {
    if (msg[0] != '\0') fail_msg("%s:%d: message \"%s\" should be empty", file, line, msg);
  } else if (strstr(msg, fragment) == NULL) {
    fail_msg("%s:%d: message \"%s\" lacks \"%s\"", file, line, msg, fragment);
  }
}
#define expect_status(ctx, status, expected, fragment) \
  expect_status_at((ctx), (status), (expected), (fragment), __FILE__, __LINE__)

/* The library's manikin in a pose, the default shape. */
static inline seat_body_t* seat_test_manikin(seat_context_t* ctx, int32_t pose) {
  seat_manikin_params_t p;
  seat_manikin_params_init(&p);
  p.pose = pose;
  seat_body_t* body = NULL;
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_OK, NULL);
  return body;
}

/* The library's manikin in a pose and a shape (female 0 or 1, standing
   height in metres, mass in kg). */
static inline seat_body_t* seat_test_manikin_shape(seat_context_t* ctx, int32_t pose, double female,
                                                   double stature_m, double mass_kg) {
  seat_manikin_params_t p;
  seat_manikin_params_init(&p);
  p.pose = pose;
  p.female = female;
  p.stature_m = stature_m;
  p.mass_kg = mass_kg;
  seat_body_t* body = NULL;
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_OK, NULL);
  return body;
}

/* The default manikin in millimetres, Y up, facing +Z (a glTF host's axes). */
static inline seat_body_t* seat_test_manikin_mm(seat_context_t* ctx) {
  seat_manikin_params_t p;
  seat_manikin_params_init(&p);
  p.units_per_metre = 1000;
  p.up_axis = SEAT_AXIS_POS_Y;
  p.forward_axis = SEAT_AXIS_POS_Z;
  seat_body_t* body = NULL;
  expect_status(ctx, seat_manikin_create(ctx, &p, &body), SEAT_OK, NULL);
  return body;
}

/* The seat of a body with the default params of a template model. */
static inline seat_result_t* seat_test_generate(seat_context_t* ctx, const seat_body_t* body,
                                                uint32_t model) {
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.model = model;
  seat_result_t* r = NULL;
  expect_status(ctx, seat_generate(ctx, body, NULL, &p, &r), SEAT_OK, NULL);
  return r;
}

/* cmocka group setup and teardown: one context in *state for every test. */
static inline int seat_test_setup_ctx(void** state) {
  seat_context_t* ctx = NULL;
  if (seat_context_create(NULL, &ctx) != SEAT_OK) return -1;
  *state = ctx;
  return 0;
}

static inline int seat_test_teardown_ctx(void** state) {
  seat_context_destroy(*state);
  return 0;
}

/* SEAT_TEST_QUICK (set by .ci/run for the Valgrind and sanitizer runs, which
   need the code paths, not every body): the tests that loop over many bodies
   take a subset. Any value but "" or "0" turns it on. */
static inline int seat_test_quick(void) {
  const char* quick = getenv("SEAT_TEST_QUICK");
  return quick != NULL && quick[0] != '\0' && strcmp(quick, "0") != 0;
}

#endif
