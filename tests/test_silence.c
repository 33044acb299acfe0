/* The library never writes to the host's stdout or stderr, whatever the
   environment tells the logging inside it (docs/dependencies.md): the program
   runs itself again with glog's variables set before the library is loaded
   (glog reads them when it is loaded), sends both streams to files, builds a
   body, its importance map and an optimised seat on the calling thread and on
   two more at once, and expects both files and glog's log folder empty.
   Through seat.h only. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, setenv, fork, dup2 */
#include <dirent.h>
#include <pthread.h>
#include <stdio.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/expect.h"

#define CHILD_MARK "SEAT_TEST_SILENCE_LOG_DIR"

static seat_status_t body_map_and_seat(int32_t pose) {
  seat_context_t* ctx = NULL;
  seat_status_t s = seat_context_create(NULL, &ctx);
  seat_manikin_params_t mp;
  seat_manikin_params_init(&mp);
  mp.pose = pose;
  mp.target_vertices = 6000;
  seat_body_t* body = NULL;
  seat_importance_t* map = NULL;
  seat_result_t* r = NULL;
  seat_generate_params_t gp;
  seat_generate_params_init(&gp);
  gp.flags = SEAT_GENERATE_ALLOW_INVALID; /* the streams matter here, not validity */
  if (s == SEAT_OK) s = seat_manikin_create(ctx, &mp, &body);
  if (s == SEAT_OK) s = seat_importance_compute(ctx, body, NULL, &map);
  if (s == SEAT_OK) s = seat_generate(ctx, body, map, &gp, &r);
  seat_result_destroy(r);
  seat_importance_destroy(map);
  seat_body_destroy(body);
  seat_context_destroy(ctx);
  return s;
}

typedef struct {
  int32_t pose;
  seat_status_t status;
} job;

static void* on_thread(void* arg) {
  job* j = arg;
  j->status = body_map_and_seat(j->pose);
  return NULL;
}

static long file_size(FILE* f) {
  fflush(f);
  fseek(f, 0, SEEK_END);
  return ftell(f);
}

static void show_start(FILE* f, const char* name) {
  char text[200] = {0};
  rewind(f);
  const size_t n = fread(text, 1, sizeof text - 1, f);
  fprintf(stderr, "%s starts with %zu bytes: %s\n", name, n, text);
}

static int count_entries(const char* dir) {
  DIR* d = opendir(dir);
  if (d == NULL) return -1;
  int n = 0;
  for (struct dirent* e; (e = readdir(d)) != NULL;) n += e->d_name[0] != '.';
  closedir(d);
  return n;
}

static void nothing_reaches_stdout_or_stderr(void** state) {
  (void)state;
  FILE* out = tmpfile();
  FILE* err = tmpfile();
  assert_non_null(out);
  assert_non_null(err);
  fflush(stdout);
  fflush(stderr);
  const int saved_out = dup(1), saved_err = dup(2);
  assert_true(saved_out >= 0 && saved_err >= 0);
  dup2(fileno(out), 1);
  dup2(fileno(err), 2);
  seat_status_t alone = body_map_and_seat(SEAT_POSE_RECLINED_110);
  job pair[2] = {{SEAT_POSE_UPRIGHT, SEAT_ERR_INTERNAL}, {SEAT_POSE_SLOUCHED, SEAT_ERR_INTERNAL}};
  pthread_t t[2];
  int started = 0;
  for (int i = 0; i < 2; ++i) started += pthread_create(&t[i], NULL, on_thread, &pair[i]) == 0;
  for (int i = 0; i < started; ++i) pthread_join(t[i], NULL);
  fflush(stdout);
  fflush(stderr);
  dup2(saved_out, 1);
  dup2(saved_err, 2);
  close(saved_out);
  close(saved_err);
  const long out_bytes = file_size(out), err_bytes = file_size(err);
  if (out_bytes != 0) show_start(out, "stdout");
  if (err_bytes != 0) show_start(err, "stderr");
  fclose(out);
  fclose(err);
  assert_int_equal(started, 2);
  assert_int_equal(alone, SEAT_OK);
  assert_int_equal(pair[0].status, SEAT_OK);
  assert_int_equal(pair[1].status, SEAT_OK);
  assert_int_equal(out_bytes, 0);
  assert_int_equal(err_bytes, 0);
  assert_int_equal(count_entries(getenv(CHILD_MARK)), 0);
}

/* Runs this program again with every variable that makes glog talk, and a
   fresh folder for its log files; returns the child's exit status. */
static int run_again_with_glog_talking(char** argv) {
  char dir[] = "/tmp/seat_silence_XXXXXX";
  if (mkdtemp(dir) == NULL) return 1;
  setenv("GLOG_v", "3", 1);
  setenv("GLOG_vmodule", "*=3", 1);
  setenv("GLOG_logtostderr", "1", 1);
  setenv("GLOG_alsologtostderr", "1", 1);
  setenv("GLOG_stderrthreshold", "0", 1);
  setenv("GLOG_minloglevel", "0", 1);
  setenv("GLOG_log_dir", dir, 1);
  setenv(CHILD_MARK, dir, 1);
  fflush(stdout);
  const pid_t child = fork();
  if (child == 0) {
    execv(argv[0], argv);
    _exit(127);
  }
  int status = 1;
  if (child < 0 || waitpid(child, &status, 0) != child) status = 1;
  char cmd[64];
  snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
  if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

int main(int argc, char** argv) {
  (void)argc;
  if (getenv(CHILD_MARK) == NULL) return run_again_with_glog_talking(argv);
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(nothing_reaches_stdout_or_stderr),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
