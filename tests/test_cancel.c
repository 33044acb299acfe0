/* Cancel latency in every stage (docs/cancel.md): a progress callback tells a
   second thread when a stage has started, that thread asks to cancel at a
   point inside it, and the call must return within a small share of the
   stage's own duration, so a stage with a long stretch between cancel points
   fails wherever the machine's speed. Both are measured in the generating
   thread's CPU time, which a busy machine's other work does not stretch (the
   time between the request and the return that the thread spent running:
   the work it did before it saw the request, and the unwinding). The table
   at 200k and 850k vertices, in wall time, is `seat bench-cancel`'s, not a
   test's. Through seat.h only. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, nanosleep, pthread_getcpuclockid */
#include <pthread.h>
#include <stdio.h>
#include <time.h>

#include "support/expect.h"

/* Every stage, the weighted fitting (SEAT_STAGE_WEIGHTED_FIT, 4) included,
   which runs between the optimisation and the metrics. */
enum { kStages = 5, kRuns = 3 };

/* A latency up to this share of the stage passes (the fix makes it a few
   hundredths; a stage without cancel points in its loops gives about the
   part of the stage still to run). */
static const double kLatencyShare = 0.2;
/* Below this a latency passes whatever the stage: half of the 20 ms
   promised at 200k vertices (docs/cancel.md). The optimisation stops only
   between Ceres iterations, after the validity test and the problem's
   set-up: 2-9 ms of CPU on this 50k-vertex manikin when the machine is
   busy, so a tighter floor failed a library that meets the promise at
   random.
   Before the cancel points the stages' latencies were 17-26 ms at this
   size, over this floor and over their share. */
static const double kLatencyFloor = 0.010;

static double clock_seconds(clockid_t clock) {
  struct timespec t;
  clock_gettime(clock, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double now(void) { return clock_seconds(CLOCK_MONOTONIC); }

static void sleep_until(double when) {
  for (double left = when - now(); left > 0; left = when - now()) {
    const struct timespec pause = {0, (long)(left * 1e9)};
    nanosleep(&pause, NULL);
  }
}

typedef struct {
  seat_context_t* ctx;
  const seat_body_t* body;
  clockid_t cpu;           /* the generating thread's CPU clock */
  double started;          /* its CPU time when seat_generate was called */
  double first[kStages];   /* CPU seconds from then to each stage's first report; -1 none */
  int32_t awaited;         /* the stage the request waits for, -1 none */
  double delay;            /* seconds (wall) into that stage */
  int reached, done, sent; /* __atomic flags */
  double reached_at;       /* wall time the stage started */
  double asked;            /* the generating thread's CPU time at the request */
} cancel_run;

static int32_t watch_stages(void* user, int32_t stage, double fraction) {
  (void)fraction;
  cancel_run* run = user;
  if (stage < 0 || stage >= kStages) return 0;
  if (run->first[stage] < 0) run->first[stage] = clock_seconds(run->cpu) - run->started;
  if (stage == run->awaited && !__atomic_load_n(&run->reached, __ATOMIC_RELAXED)) {
    run->reached_at = now();
    __atomic_store_n(&run->reached, 1, __ATOMIC_RELEASE);
  }
  return 0;
}

static void* cancel_when_asked(void* arg) {
  cancel_run* run = arg;
  while (!__atomic_load_n(&run->reached, __ATOMIC_ACQUIRE)) {
    if (__atomic_load_n(&run->done, __ATOMIC_ACQUIRE)) return NULL;
    const struct timespec pause = {0, 50000};
    nanosleep(&pause, NULL);
  }
  sleep_until(run->reached_at + run->delay);
  if (__atomic_load_n(&run->done, __ATOMIC_ACQUIRE)) return NULL;
  run->asked = clock_seconds(run->cpu);
  __atomic_store_n(&run->sent, 1, __ATOMIC_RELEASE);
  seat_context_request_cancel(run->ctx);
  return NULL;
}

/* One seat_generate; with a stage awaited, the latency from the request to
   the return (-1 when the call ended before the request). */
static double generate(cancel_run* run) {
  for (int s = 0; s < kStages; ++s) run->first[s] = -1;
  run->reached = run->done = run->sent = 0;
  pthread_t t;
  const int threaded = run->awaited >= 0;
  if (threaded) assert_int_equal(pthread_create(&t, NULL, cancel_when_asked, run), 0);
  seat_generate_params_t gp;
  seat_generate_params_init(&gp);
  gp.flags = SEAT_GENERATE_ALLOW_INVALID; /* every stage runs to its end */
  seat_result_t* r = NULL;
  assert_int_equal(seat_context_set_progress(run->ctx, watch_stages, run), SEAT_OK);
  run->started = clock_seconds(run->cpu);
  const seat_status_t s = seat_generate(run->ctx, run->body, NULL, &gp, &r);
  const double returned = clock_seconds(run->cpu);
  __atomic_store_n(&run->done, 1, __ATOMIC_RELEASE);
  if (threaded) assert_int_equal(pthread_join(t, NULL), 0);
  assert_int_equal(seat_context_set_progress(run->ctx, NULL, NULL), SEAT_OK);
  seat_result_destroy(r);
  if (!threaded || !run->sent) {
    if (threaded) assert_int_equal(s, SEAT_OK);
    return -1;
  }
  assert_int_equal(s, SEAT_ERR_CANCELLED);
  assert_null(r);
  return returned - run->asked;
}

static double median(double* v, int n) {
  for (int i = 1; i < n; ++i) {
    for (int j = i; j > 0 && v[j] < v[j - 1]; --j) {
      const double x = v[j];
      v[j] = v[j - 1];
      v[j - 1] = x;
    }
  }
  return v[n / 2];
}

/* Each stage's duration in uncancelled calls (medians): its first report to
   the first report of the stage that runs next, or to the return for the
   last. */
static void stage_durations(cancel_run* run, double durations[kStages]) {
  double d[kStages][kRuns];
  run->awaited = -1;
  for (int k = 0; k < kRuns; ++k) {
    generate(run);
    const double total = clock_seconds(run->cpu) - run->started;
    for (int s = 0; s < kStages; ++s) {
      double end = total; /* the next stage to start, in the order they ran */
      for (int u = 0; u < kStages; ++u)
        if (run->first[u] > run->first[s] && run->first[u] < end) end = run->first[u];
      d[s][k] = run->first[s] < 0 ? 0 : end - run->first[s];
    }
  }
  for (int s = 0; s < kStages; ++s) durations[s] = median(d[s], kRuns);
}

static void cancel_is_prompt_in_every_stage(void** state) {
  seat_context_t* ctx = *state;
  seat_manikin_params_t mp;
  seat_manikin_params_init(&mp);
  mp.target_vertices = seat_test_quick() ? 12000 : 50000;
  seat_body_t* body = NULL;
  expect_status(ctx, seat_manikin_create(ctx, &mp, &body), SEAT_OK, NULL);
  cancel_run run;
  memset(&run, 0, sizeof run);
  run.ctx = ctx;
  run.body = body;
  assert_int_equal(pthread_getcpuclockid(pthread_self(), &run.cpu), 0);
  double duration[kStages];
  stage_durations(&run, duration);
  static const double kPoints[] = {0.0, 0.4, 0.8};
  const int points = seat_test_quick() ? 1 : 3;
  for (int32_t stage = 0; stage < kStages; ++stage) {
    for (int p = 0; p < points; ++p) {
      double latency[kRuns];
      int cancelled = 0;
      for (int k = 0; k < kRuns; ++k) {
        run.awaited = stage;
        run.delay = kPoints[p] * duration[stage];
        const double l = generate(&run);
        if (l >= 0) latency[cancelled++] = l;
      }
      if (cancelled == 0) continue; /* the stage ended before the request: nothing to time */
      const double l = median(latency, cancelled);
      const double allowed = kLatencyShare * duration[stage];
      printf("# %s at %.0f%% of %.1f ms: median latency %.2f ms over %d\n", seat_stage_name(stage),
             100 * kPoints[p], 1e3 * duration[stage], 1e3 * l, cancelled);
      /* Under SEAT_TEST_QUICK (memcheck, the sanitizers: .ci/run) the cancel
         paths run for their memory checks, but Valgrind runs one thread at a
         time, so the requesting thread waits for the generating one to yield
         and the latency it measures is the scheduler's; the native runs judge
         it. */
      if (!seat_test_quick() && l > kLatencyFloor && l > allowed) {
        fail_msg("a cancel %.0f%% into the %s stage (%.1f ms) took %.1f ms, over %.0f%% of it",
                 100 * kPoints[p], seat_stage_name(stage), 1e3 * duration[stage], 1e3 * l,
                 100 * kLatencyShare);
      }
    }
  }
  seat_body_destroy(body);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(cancel_is_prompt_in_every_stage),
  };
  return cmocka_run_group_tests(tests, seat_test_setup_ctx, seat_test_teardown_ctx);
}
