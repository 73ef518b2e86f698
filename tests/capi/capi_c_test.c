/* The C API from C (C99, -Wpedantic): compiling this file proves optiwb.h is C. Every function is
 * called with bad arguments (NULL pointers, short buffers, wrong struct_size, out-of-range enums
 * and indices) and checked for its status, its last-error message and untouched outputs; then
 * the accessors of a solved plan (straight_line) and of an infeasible one (unreachable_waypoint)
 * are checked against each other. Usage: capi_c_test SCENARIOS_DIR TEMP_DIR */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "optiwb.h"

static int g_failures = 0;

#define CHECK(cond)                                                            \
  do {                                                                         \
    if (!(cond)) {                                                             \
      ++g_failures;                                                            \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                          \
  } while (0)

/* The call returns `expected`; an error leaves a message, success an empty one. */
#define CHECK_STATUS(call, expected)                                                              \
  do {                                                                                            \
    const int s_ = (call);                                                                        \
    if (s_ != (expected)) {                                                                       \
      ++g_failures;                                                                               \
      fprintf(stderr, "%s:%d: %s returned %d (%s), expected %d (%s); last error: %s\n", __FILE__, \
              __LINE__, #call, s_, owb_status_string(s_), (int)(expected),                        \
              owb_status_string(expected), owb_last_error());                                     \
    } else if ((expected) == OWB_STATUS_OK ? owb_last_error()[0] != '\0'                          \
                                           : owb_last_error()[0] == '\0') {                       \
      ++g_failures;                                                                               \
      fprintf(stderr, "%s:%d: %s: wrong last error \"%s\"\n", __FILE__, __LINE__, #call,          \
              owb_last_error());                                                                  \
    }                                                                                             \
  } while (0)

static char g_scenarios[1024];
static char g_temp[1024];

static void ScenarioPath(const char* name, char* out, size_t capacity) {
  snprintf(out, capacity, "%s/%s/scenario.json", g_scenarios, name);
}

static char* ReadFile(const char* path) {
  FILE* f = fopen(path, "rb");
  long n;
  char* text;
  if (f == NULL) return NULL;
  fseek(f, 0, SEEK_END);
  n = ftell(f);
  fseek(f, 0, SEEK_SET);
  text = (char*)malloc((size_t)n + 1);
  if (text != NULL && fread(text, 1, (size_t)n, f) == (size_t)n) {
    text[n] = '\0';
  } else {
    free(text);
    text = NULL;
  }
  fclose(f);
  return text;
}

static owb_problem* Load(const char* name) {
  char path[1200];
  owb_problem* p = NULL;
  ScenarioPath(name, path, sizeof path);
  CHECK_STATUS(owb_problem_create_from_file(path, &p), OWB_STATUS_OK);
  CHECK(p != NULL);
  return p;
}

static owb_result* Solve(const owb_problem* p) {
  owb_options o;
  owb_result* r = NULL;
  CHECK_STATUS(owb_options_init(&o, sizeof o), OWB_STATUS_OK);
  o.threads = 1;
  CHECK_STATUS(owb_solve(p, &o, &r), OWB_STATUS_OK);
  CHECK(r != NULL);
  return r;
}

static void TestStrings(void) {
  const int codes[] = {OWB_STATUS_OK,
                       OWB_STATUS_NULL_ARGUMENT,
                       OWB_STATUS_INVALID_ARGUMENT,
                       OWB_STATUS_STRUCT_SIZE,
                       OWB_STATUS_BUFFER_TOO_SMALL,
                       OWB_STATUS_NOT_AVAILABLE,
                       OWB_STATUS_INVALID_INPUT,
                       OWB_STATUS_IO_ERROR,
                       OWB_STATUS_OUT_OF_MEMORY,
                       OWB_STATUS_INTERNAL_ERROR};
  const char* plans[] = {"optimal",    "ddp_only",  "infeasible",
                         "time_limit", "cancelled", "invalid_input"};
  size_t i, j;
  CHECK(owb_abi_version() == OWB_ABI_VERSION);
  CHECK(owb_version_string() != NULL && strlen(owb_version_string()) >= 5);
  for (i = 0; i < sizeof codes / sizeof codes[0]; ++i) {
    CHECK(strcmp(owb_status_string(codes[i]), "unknown status") != 0);
    for (j = 0; j < i; ++j)
      CHECK(strcmp(owb_status_string(codes[i]), owb_status_string(codes[j])) != 0);
  }
  CHECK(strcmp(owb_status_string(1), "unknown status") == 0);
  CHECK(strcmp(owb_status_string(-12345), "unknown status") == 0);
  for (i = 0; i < 6; ++i) CHECK(strcmp(owb_plan_status_string((int)i), plans[i]) == 0);
  CHECK(strcmp(owb_plan_status_string(-1), "unknown") == 0);
  CHECK(strcmp(owb_plan_status_string(6), "unknown") == 0);
  CHECK(owb_last_error() != NULL);
}

static void TestProblem(void) {
  char path[1200];
  char name[64];
  char* json;
  size_t n = 99, count = 0;
  owb_problem* p = (owb_problem*)&n; /* any non-NULL value: failures must set NULL */
  CHECK_STATUS(owb_problem_create_from_file(NULL, &p), OWB_STATUS_NULL_ARGUMENT);
  CHECK(p == NULL);
  CHECK(strstr(owb_last_error(), "path") != NULL);
  CHECK_STATUS(owb_problem_create_from_file("x.json", NULL), OWB_STATUS_NULL_ARGUMENT);
  snprintf(path, sizeof path, "%s/no_such_scenario.json", g_temp);
  p = (owb_problem*)&n;
  CHECK_STATUS(owb_problem_create_from_file(path, &p), OWB_STATUS_INVALID_INPUT);
  CHECK(p == NULL);
  CHECK(strstr(owb_last_error(), "no_such_scenario.json") != NULL);

  p = (owb_problem*)&n;
  CHECK_STATUS(owb_problem_create_from_json(NULL, NULL, &p), OWB_STATUS_NULL_ARGUMENT);
  CHECK(p == NULL);
  CHECK_STATUS(owb_problem_create_from_json("{}", NULL, NULL), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_problem_create_from_json("{", NULL, &p), OWB_STATUS_INVALID_INPUT);
  CHECK(p == NULL);
  CHECK_STATUS(owb_problem_create_from_json("{\"format\": \"optiwb-scenario/1\"}", "", &p),
               OWB_STATUS_INVALID_INPUT);
  CHECK(p == NULL);

  ScenarioPath("straight_line", path, sizeof path);
  json = ReadFile(path);
  CHECK(json != NULL);
  if (json == NULL) return;
  CHECK_STATUS(owb_problem_create_from_json(json, g_scenarios, &p), OWB_STATUS_OK);
  free(json);
  CHECK(p != NULL);

  CHECK_STATUS(owb_problem_name(NULL, name, sizeof name, &n), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_problem_name(p, NULL, 0, NULL), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_problem_name(p, NULL, 4, &n), OWB_STATUS_NULL_ARGUMENT);
  n = 0;
  CHECK_STATUS(owb_problem_name(p, NULL, 0, &n), OWB_STATUS_OK);
  CHECK(n == strlen("straight_line"));
  memset(name, 'X', sizeof name);
  CHECK_STATUS(owb_problem_name(p, name, n, &count), OWB_STATUS_BUFFER_TOO_SMALL);
  CHECK(count == n);
  CHECK(name[0] == 'X' && name[n - 1] == 'X');
  CHECK_STATUS(owb_problem_name(p, name, n + 1, &count), OWB_STATUS_OK);
  CHECK(strcmp(name, "straight_line") == 0);
  CHECK_STATUS(owb_problem_name(p, name, sizeof name, NULL), OWB_STATUS_OK);

  CHECK_STATUS(owb_problem_waypoint_count(NULL, &count), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_problem_waypoint_count(p, NULL), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_problem_waypoint_count(p, &count), OWB_STATUS_OK);
  CHECK(count >= 2);
  owb_problem_destroy(p);
  owb_problem_destroy(NULL);
}

static void TestOptionsAndSolve(const owb_problem* p) {
  owb_options o;
  owb_result* r = (owb_result*)&o;
  memset(&o, 0xab, sizeof o);
  CHECK_STATUS(owb_options_init(NULL, sizeof o), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_options_init(&o, 0), OWB_STATUS_STRUCT_SIZE);
  CHECK_STATUS(owb_options_init(&o, sizeof o - 1), OWB_STATUS_STRUCT_SIZE);
  CHECK_STATUS(owb_options_init(&o, sizeof o + 8), OWB_STATUS_STRUCT_SIZE);
  CHECK(strstr(owb_last_error(), "struct_size") != NULL);
  CHECK(o.threads != -1); /* untouched on failure */
  CHECK_STATUS(owb_options_init(&o, sizeof o), OWB_STATUS_OK);
  CHECK(o.struct_size == sizeof o && o.threads == -1 && o.time_limit_s == -1.0);
  CHECK(o.progress == NULL && o.user_data == NULL);

  CHECK_STATUS(owb_solve(NULL, &o, &r), OWB_STATUS_NULL_ARGUMENT);
  CHECK(r == NULL);
  CHECK_STATUS(owb_solve(p, &o, NULL), OWB_STATUS_NULL_ARGUMENT);
  r = (owb_result*)&o;
  o.struct_size = sizeof o - 8;
  CHECK_STATUS(owb_solve(p, &o, &r), OWB_STATUS_STRUCT_SIZE);
  CHECK(r == NULL);
  CHECK_STATUS(owb_options_init(&o, sizeof o), OWB_STATUS_OK);
  o.threads = -2;
  CHECK_STATUS(owb_solve(p, &o, &r), OWB_STATUS_INVALID_ARGUMENT);
  CHECK(r == NULL);
  o.threads = 1;
  o.time_limit_s = NAN;
  CHECK_STATUS(owb_solve(p, &o, &r), OWB_STATUS_INVALID_ARGUMENT);
  CHECK(r == NULL);
  /* NULL options: the defaults (the scenario's threads and time limit) */
  CHECK_STATUS(owb_solve(p, NULL, &r), OWB_STATUS_OK);
  CHECK(r != NULL);
  owb_result_destroy(r);
  owb_result_destroy(NULL);
}

/* Bad arguments to every accessor, on a result with both trajectories. */
static void TestAccessorArguments(const owb_result* r) {
  int i = 0;
  size_t n = 0, m = 0;
  double d[4];
  int branches[2];
  char text[4];
  owb_cost c;
  owb_stats st;
  owb_violation v;
  owb_diagnostics dg;
  owb_layer_diagnostics l;

  CHECK_STATUS(owb_result_status(NULL, &i), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_status(r, NULL), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_cost(NULL, OWB_COST_DDP, &c), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_cost(r, OWB_COST_DDP, NULL), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_cost(r, 3, &c), OWB_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(owb_result_cost(r, -1, &c), OWB_STATUS_INVALID_ARGUMENT);

  st.struct_size = sizeof st;
  CHECK_STATUS(owb_result_stats(NULL, &st), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_stats(r, NULL), OWB_STATUS_NULL_ARGUMENT);
  st.struct_size = sizeof st - 4;
  CHECK_STATUS(owb_result_stats(r, &st), OWB_STATUS_STRUCT_SIZE);
  st.struct_size = 0;
  CHECK_STATUS(owb_result_stats(r, &st), OWB_STATUS_STRUCT_SIZE);

  CHECK_STATUS(owb_result_trajectory_size(NULL, OWB_TRAJECTORY_DDP, &n, &m),
               OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_trajectory_size(r, OWB_TRAJECTORY_DDP, NULL, &m),
               OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_trajectory_size(r, OWB_TRAJECTORY_DDP, &n, NULL),
               OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_trajectory_size(r, 2, &n, &m), OWB_STATUS_INVALID_ARGUMENT);

  CHECK_STATUS(owb_result_trajectory(NULL, OWB_TRAJECTORY_DDP, OWB_QUANTITY_TIME, d, 4, &n),
               OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_trajectory(r, 7, OWB_QUANTITY_TIME, d, 4, &n),
               OWB_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_DDP, 4, d, 4, &n),
               OWB_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_DDP, -1, d, 4, &n),
               OWB_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_DDP, OWB_QUANTITY_TIME, NULL, 0, NULL),
               OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_DDP, OWB_QUANTITY_TIME, NULL, 3, &n),
               OWB_STATUS_NULL_ARGUMENT);
  d[0] = d[1] = -7.0;
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_DDP, OWB_QUANTITY_POSITION, d, 4, &n),
               OWB_STATUS_BUFFER_TOO_SMALL);
  CHECK(n >= 20 && d[0] == -7.0 && d[1] == -7.0);
  CHECK(strstr(owb_last_error(), "capacity 4") != NULL);
  /* the DDP trajectory has positions only */
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_DDP, OWB_QUANTITY_VELOCITY, NULL, 0, &n),
               OWB_STATUS_NOT_AVAILABLE);
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_DDP, OWB_QUANTITY_ACCELERATION, NULL, 0, &n),
               OWB_STATUS_NOT_AVAILABLE);

  CHECK_STATUS(owb_result_joint_name(NULL, OWB_TRAJECTORY_DDP, 0, text, sizeof text, &n),
               OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_joint_name(r, 5, 0, text, sizeof text, &n), OWB_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(owb_result_joint_name(r, OWB_TRAJECTORY_DDP, 10, text, sizeof text, &n),
               OWB_STATUS_INVALID_ARGUMENT);
  memset(text, 'X', sizeof text);
  CHECK_STATUS(owb_result_joint_name(r, OWB_TRAJECTORY_DDP, 0, text, sizeof text, &n),
               OWB_STATUS_BUFFER_TOO_SMALL); /* "base_x" */
  CHECK(n == 6 && text[0] == 'X');
  CHECK_STATUS(owb_result_joint_name(r, OWB_TRAJECTORY_DDP, 3, text, sizeof text, &n),
               OWB_STATUS_OK);
  CHECK(strcmp(text, "a1") == 0 && n == 2);

  CHECK_STATUS(owb_result_ik_branches(NULL, branches, 2, &n), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_ik_branches(r, NULL, 0, NULL), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_ik_branches(r, branches, 1, &n), OWB_STATUS_BUFFER_TOO_SMALL);
  CHECK_STATUS(owb_result_base_motions(NULL, branches, 2, &n), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_base_motions(r, NULL, 1, &n), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_base_motions(r, branches, 1, &n), OWB_STATUS_BUFFER_TOO_SMALL);

  CHECK_STATUS(owb_result_check(NULL, &i, &n), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_check(r, NULL, &n), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_check(r, &i, NULL), OWB_STATUS_NULL_ARGUMENT);
  v.struct_size = sizeof v;
  CHECK_STATUS(owb_result_violation(NULL, 0, &v), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_violation(r, 0, NULL), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_violation(r, (size_t)-1, &v), OWB_STATUS_INVALID_ARGUMENT);
  v.struct_size = 1;
  CHECK_STATUS(owb_result_violation(r, 0, &v), OWB_STATUS_STRUCT_SIZE);

  dg.struct_size = sizeof dg;
  CHECK_STATUS(owb_result_diagnostics(NULL, &dg), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_diagnostics(r, NULL), OWB_STATUS_NULL_ARGUMENT);
  dg.struct_size = sizeof dg + 1;
  CHECK_STATUS(owb_result_diagnostics(r, &dg), OWB_STATUS_STRUCT_SIZE);
  l.struct_size = sizeof l;
  CHECK_STATUS(owb_result_layer(NULL, 0, &l), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_layer(r, 0, NULL), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_layer(r, 100000, &l), OWB_STATUS_INVALID_ARGUMENT);
  l.struct_size = sizeof l / 2;
  CHECK_STATUS(owb_result_layer(r, 0, &l), OWB_STATUS_STRUCT_SIZE);

  CHECK_STATUS(owb_result_text(NULL, OWB_TEXT_SCENARIO, 0, text, sizeof text, &n),
               OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_text(r, 8, 0, text, sizeof text, &n), OWB_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(owb_result_text(r, -1, 0, text, sizeof text, &n), OWB_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(owb_result_text(r, OWB_TEXT_SCENARIO, 1, text, sizeof text, &n),
               OWB_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(owb_result_text(r, OWB_TEXT_NOTE, 100000, text, sizeof text, &n),
               OWB_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(owb_result_text(r, OWB_TEXT_VIOLATION_DETAIL, 100000, text, sizeof text, &n),
               OWB_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(owb_result_text(r, OWB_TEXT_SCENARIO, 0, text, sizeof text, &n),
               OWB_STATUS_BUFFER_TOO_SMALL);
  CHECK(n == strlen("straight_line"));

  CHECK_STATUS(owb_result_json(NULL, NULL, 0, &n), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_json(r, NULL, 0, NULL), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_json(r, text, sizeof text, &n), OWB_STATUS_BUFFER_TOO_SMALL);
  CHECK(n > 100);

  CHECK_STATUS(owb_result_write_json(NULL, "x.json"), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_write_json(r, NULL), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_write_json(r, "/nonexistent-dir/x/y.json"), OWB_STATUS_IO_ERROR);
  CHECK_STATUS(owb_result_write_csv(NULL, OWB_TRAJECTORY_DDP, "x.csv"), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_write_csv(r, OWB_TRAJECTORY_DDP, NULL), OWB_STATUS_NULL_ARGUMENT);
  CHECK_STATUS(owb_result_write_csv(r, 9, "x.csv"), OWB_STATUS_INVALID_ARGUMENT);
  CHECK_STATUS(owb_result_write_csv(r, OWB_TRAJECTORY_DDP, "/nonexistent-dir/x/y.csv"),
               OWB_STATUS_IO_ERROR);
}

/* A plan of straight_line: every accessor agrees with the others and with the problem. */
static void TestSolvedResult(const owb_problem* p, const owb_result* r) {
  int status = -1, verdict = -1;
  size_t waypoints = 0, samples = 0, joints = 0, n = 0, k, j, violations = 9;
  double *t, *q, *qd;
  int* branches;
  int* motions;
  char* json;
  char* file;
  char path[1200];
  owb_cost ddp, ddp_cont, smoothed;
  owb_stats st;
  owb_diagnostics dg;
  owb_layer_diagnostics l;

  CHECK_STATUS(owb_problem_waypoint_count(p, &waypoints), OWB_STATUS_OK);
  CHECK_STATUS(owb_result_status(r, &status), OWB_STATUS_OK);
  CHECK(status == OWB_PLAN_OPTIMAL || status == OWB_PLAN_DDP_ONLY);

  CHECK_STATUS(owb_result_cost(r, OWB_COST_DDP, &ddp), OWB_STATUS_OK);
  CHECK_STATUS(owb_result_cost(r, OWB_COST_DDP_CONTINUOUS, &ddp_cont), OWB_STATUS_OK);
  CHECK_STATUS(owb_result_cost(r, OWB_COST_SMOOTHED, &smoothed), OWB_STATUS_OK);
  CHECK(ddp.total > 0.0 && isfinite(ddp.total) && ddp.tv >= 0.0 && ddp.snv >= 0.0);
  CHECK(ddp_cont.total > 0.0 && smoothed.total > 0.0);

  memset(&st, 0, sizeof st);
  st.struct_size = sizeof st;
  CHECK_STATUS(owb_result_stats(r, &st), OWB_STATUS_OK);
  CHECK(st.threads == 1 && st.nodes > 0 && st.transitions > 0);
  CHECK(st.time_total_s > 0.0 && st.time_total_s >= st.time_relaxation_s);
  CHECK(st.time_ik_s >= 0.0 && st.time_feasibility_s >= 0.0 && st.time_check_s >= 0.0);

  /* DDP: one sample per waypoint */
  CHECK_STATUS(owb_result_trajectory_size(r, OWB_TRAJECTORY_DDP, &samples, &joints), OWB_STATUS_OK);
  CHECK(samples == waypoints && joints == 10);
  t = (double*)malloc(samples * sizeof *t);
  q = (double*)malloc(samples * joints * sizeof *q);
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_DDP, OWB_QUANTITY_TIME, NULL, 0, &n),
               OWB_STATUS_OK);
  CHECK(n == samples);
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_DDP, OWB_QUANTITY_TIME, t, samples, &n),
               OWB_STATUS_OK);
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_DDP, OWB_QUANTITY_POSITION, q,
                                     samples * joints, NULL),
               OWB_STATUS_OK);
  for (k = 1; k < samples; ++k) CHECK(t[k] > t[k - 1]);
  for (k = 0; k < samples * joints; ++k) CHECK(isfinite(q[k]));
  branches = (int*)malloc(samples * sizeof *branches);
  motions = (int*)malloc(samples * sizeof *motions);
  CHECK_STATUS(owb_result_ik_branches(r, NULL, 0, &n), OWB_STATUS_OK);
  CHECK(n == waypoints);
  CHECK_STATUS(owb_result_ik_branches(r, branches, samples, &n), OWB_STATUS_OK);
  CHECK_STATUS(owb_result_base_motions(r, motions, samples, &n), OWB_STATUS_OK);
  CHECK(n == waypoints && motions[0] == OWB_BASE_MOTION_START);
  for (k = 0; k < samples; ++k) {
    CHECK(branches[k] >= 0 && branches[k] < 8);
    CHECK(motions[k] >= OWB_BASE_MOTION_START && motions[k] <= OWB_BASE_MOTION_ARC);
    CHECK((k == 0) == (motions[k] == OWB_BASE_MOTION_START));
  }
  free(t);
  free(q);
  free(branches);
  free(motions);

  /* smoothed: sampled densely, with velocities that are those of its positions */
  CHECK_STATUS(owb_result_trajectory_size(r, OWB_TRAJECTORY_SMOOTHED, &samples, &joints),
               OWB_STATUS_OK);
  CHECK(samples > waypoints && joints == 10);
  t = (double*)malloc(samples * sizeof *t);
  q = (double*)malloc(samples * joints * sizeof *q);
  qd = (double*)malloc(samples * joints * sizeof *qd);
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_SMOOTHED, OWB_QUANTITY_TIME, t, samples, &n),
               OWB_STATUS_OK);
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_SMOOTHED, OWB_QUANTITY_POSITION, q,
                                     samples * joints, &n),
               OWB_STATUS_OK);
  CHECK(n == samples * joints);
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_SMOOTHED, OWB_QUANTITY_VELOCITY, qd,
                                     samples * joints, &n),
               OWB_STATUS_OK);
  for (k = 1; k + 1 < samples; ++k) {
    for (j = 0; j < joints; ++j) {
      const double fd = (q[(k + 1) * joints + j] - q[(k - 1) * joints + j]) / (t[k + 1] - t[k - 1]);
      CHECK(fabs(fd - qd[k * joints + j]) < 0.05 + 0.2 * fabs(fd));
    }
  }
  free(t);
  free(q);
  free(qd);
  CHECK_STATUS(owb_result_joint_name(r, OWB_TRAJECTORY_SMOOTHED, 9, path, sizeof path, &n),
               OWB_STATUS_OK);
  CHECK(strcmp(path, "a7") == 0);

  CHECK_STATUS(owb_result_check(r, &verdict, &violations), OWB_STATUS_OK);
  CHECK(verdict == OWB_CHECK_PASS && violations == 0);

  dg.struct_size = sizeof dg;
  CHECK_STATUS(owb_result_diagnostics(r, &dg), OWB_STATUS_OK);
  CHECK(dg.layer_count == waypoints && dg.first_dead_waypoint == -1);
  l.struct_size = sizeof l;
  CHECK_STATUS(owb_result_layer(r, waypoints - 1, &l), OWB_STATUS_OK);
  CHECK(l.waypoint == (int)waypoints - 1 && l.candidates >= l.feasible &&
        l.feasible >= l.reachable && l.reachable > 0);

  CHECK_STATUS(owb_result_text(r, OWB_TEXT_SCENARIO, 0, path, sizeof path, &n), OWB_STATUS_OK);
  CHECK(strcmp(path, "straight_line") == 0);
  CHECK_STATUS(owb_result_text(r, OWB_TEXT_MESSAGE, 0, path, sizeof path, &n), OWB_STATUS_OK);
  CHECK((status == OWB_PLAN_OPTIMAL) == (n == 0));

  /* the JSON text and the written file are the same bytes */
  CHECK_STATUS(owb_result_json(r, NULL, 0, &n), OWB_STATUS_OK);
  json = (char*)malloc(n + 1);
  CHECK_STATUS(owb_result_json(r, json, n + 1, &k), OWB_STATUS_OK);
  CHECK(k == n && strlen(json) == n && strstr(json, "\"optiwb-result/1\"") != NULL);
  snprintf(path, sizeof path, "%s/capi_c_test.result.json", g_temp);
  CHECK_STATUS(owb_result_write_json(r, path), OWB_STATUS_OK);
  file = ReadFile(path);
  CHECK(file != NULL && strcmp(file, json) == 0);
  free(file);
  free(json);
  snprintf(path, sizeof path, "%s/capi_c_test_smoothed.csv", g_temp);
  CHECK_STATUS(owb_result_write_csv(r, OWB_TRAJECTORY_SMOOTHED, path), OWB_STATUS_OK);
  file = ReadFile(path);
  CHECK(file != NULL && strncmp(file, "t,base_x,", 9) == 0 && strstr(file, "qdd_a7") != NULL);
  free(file);
}

/* An infeasible plan: no trajectories, the dead waypoint and its reason. */
static void TestInfeasibleResult(const owb_result* r) {
  int status = -1, verdict = -1;
  size_t n = 0, m = 0;
  char reason[512];
  owb_cost c;
  owb_diagnostics dg;
  CHECK_STATUS(owb_result_status(r, &status), OWB_STATUS_OK);
  CHECK(status == OWB_PLAN_INFEASIBLE);
  CHECK_STATUS(owb_result_cost(r, OWB_COST_DDP, &c), OWB_STATUS_NOT_AVAILABLE);
  CHECK_STATUS(owb_result_cost(r, OWB_COST_SMOOTHED, &c), OWB_STATUS_NOT_AVAILABLE);
  CHECK_STATUS(owb_result_trajectory_size(r, OWB_TRAJECTORY_DDP, &n, &m), OWB_STATUS_NOT_AVAILABLE);
  CHECK(strstr(owb_last_error(), "infeasible") != NULL);
  CHECK_STATUS(owb_result_trajectory_size(r, OWB_TRAJECTORY_SMOOTHED, &n, &m),
               OWB_STATUS_NOT_AVAILABLE);
  CHECK_STATUS(owb_result_trajectory(r, OWB_TRAJECTORY_SMOOTHED, OWB_QUANTITY_TIME, NULL, 0, &n),
               OWB_STATUS_NOT_AVAILABLE);
  CHECK_STATUS(owb_result_joint_name(r, OWB_TRAJECTORY_DDP, 0, reason, sizeof reason, &n),
               OWB_STATUS_NOT_AVAILABLE);
  CHECK_STATUS(owb_result_ik_branches(r, NULL, 0, &n), OWB_STATUS_NOT_AVAILABLE);
  CHECK_STATUS(owb_result_base_motions(r, NULL, 0, &n), OWB_STATUS_NOT_AVAILABLE);
  CHECK_STATUS(owb_result_write_csv(r, OWB_TRAJECTORY_DDP, "never.csv"), OWB_STATUS_NOT_AVAILABLE);
  CHECK_STATUS(owb_result_check(r, &verdict, &n), OWB_STATUS_OK);
  CHECK(verdict == OWB_CHECK_NOT_RUN);
  dg.struct_size = sizeof dg;
  CHECK_STATUS(owb_result_diagnostics(r, &dg), OWB_STATUS_OK);
  CHECK(dg.first_dead_waypoint >= 0);
  CHECK_STATUS(owb_result_text(r, OWB_TEXT_DEAD_REASON, 0, reason, sizeof reason, &n),
               OWB_STATUS_OK);
  CHECK(n > 0);
  CHECK_STATUS(owb_result_json(r, NULL, 0, &n), OWB_STATUS_OK);
  CHECK(n > 0);
}

int main(int argc, char** argv) {
  owb_problem* p;
  owb_result* r;
  if (argc != 3) {
    fprintf(stderr, "usage: %s SCENARIOS_DIR TEMP_DIR\n", argv[0]);
    return 2;
  }
  snprintf(g_scenarios, sizeof g_scenarios, "%s", argv[1]);
  snprintf(g_temp, sizeof g_temp, "%s", argv[2]);
  TestStrings();
  TestProblem();
  p = Load("straight_line");
  if (p != NULL) {
    TestOptionsAndSolve(p);
    r = Solve(p);
    if (r != NULL) {
      TestAccessorArguments(r);
      TestSolvedResult(p, r);
    }
    owb_result_destroy(r);
    owb_problem_destroy(p);
  }
  p = Load("unreachable_waypoint");
  if (p != NULL) {
    r = Solve(p);
    if (r != NULL) TestInfeasibleResult(r);
    owb_result_destroy(r);
    owb_problem_destroy(p);
  }
  if (g_failures != 0) {
    fprintf(stderr, "%d check(s) failed\n", g_failures);
    return 1;
  }
  printf("capi_c_test: all checks passed\n");
  return 0;
}
