/* Distinct contexts on distinct threads (seat.h's thread rule): two threads
   generating seats at once give the same bytes as one after the other. CI
   runs this program under Valgrind's helgrind as well, which reports any
   data race between the two. Through seat.h only. */
#include <pthread.h>
#include <stdlib.h>

#include "support/expect.h"

typedef struct {
  int32_t pose;
  double* vertices;
  uint64_t count;
  seat_status_t status;
} job;

static void* generate_on_own_context(void* arg) {
  job* j = arg;
  seat_context_t* ctx = NULL;
  j->status = seat_context_create(NULL, &ctx);
  if (j->status != SEAT_OK) return NULL;
  seat_manikin_params_t mp;
  seat_manikin_params_init(&mp);
  mp.pose = j->pose;
  mp.target_vertices = 6000;
  seat_body_t* body = NULL;
  seat_result_t* r = NULL;
  seat_generate_params_t gp;
  seat_generate_params_init(&gp);
  gp.flags = SEAT_GENERATE_ALLOW_INVALID; /* the bytes matter here, not validity */
  j->status = seat_manikin_create(ctx, &mp, &body);
  if (j->status == SEAT_OK) j->status = seat_generate(ctx, body, NULL, &gp, &r);
  if (j->status == SEAT_OK) {
    seat_result_copy_vertices(r, NULL, 0, &j->count);
    j->vertices = malloc(sizeof(double) * j->count);
    j->status = seat_result_copy_vertices(r, j->vertices, j->count, &j->count);
  }
  seat_result_destroy(r);
  seat_body_destroy(body);
  seat_context_destroy(ctx);
  return NULL;
}

static void two_threads_give_the_same_bytes(void** state) {
  (void)state;
  job sequential[2] = {{SEAT_POSE_UPRIGHT, NULL, 0, 0}, {SEAT_POSE_RECLINED_110, NULL, 0, 0}};
  job parallel[2] = {{SEAT_POSE_UPRIGHT, NULL, 0, 0}, {SEAT_POSE_RECLINED_110, NULL, 0, 0}};
  /* The two threads run first, so that nothing the library initialises on
     first use is set up by this thread before they start (thread creation
     would order it before them and hide a race from helgrind). */
  pthread_t t[2];
  for (int i = 0; i < 2; ++i) {
    assert_int_equal(pthread_create(&t[i], NULL, generate_on_own_context, &parallel[i]), 0);
  }
  for (int i = 0; i < 2; ++i) assert_int_equal(pthread_join(t[i], NULL), 0);
  generate_on_own_context(&sequential[0]);
  generate_on_own_context(&sequential[1]);
  /* the two poses' seats differ, so equal bytes mean each thread kept its own */
  assert_true(sequential[0].count != sequential[1].count ||
              memcmp(sequential[0].vertices, sequential[1].vertices,
                     sizeof(double) * sequential[0].count) != 0);
  for (int i = 0; i < 2; ++i) {
    assert_int_equal(sequential[i].status, SEAT_OK);
    assert_int_equal(parallel[i].status, SEAT_OK);
    assert_int_equal(sequential[i].count, parallel[i].count);
    assert_memory_equal(sequential[i].vertices, parallel[i].vertices,
                        sizeof(double) * sequential[i].count);
    free(sequential[i].vertices);
    free(parallel[i].vertices);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(two_threads_give_the_same_bytes),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
