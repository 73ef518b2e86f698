/* Example: plan a scenario with the optiwb C API and print the smoothed trajectory.
 *
 *   cc plan.c $(pkg-config ...) or, with CMake: find_package(optiwb), link optiwb::optiwb
 *   ./plan SCENARIO.json [THREADS]
 *
 * Every call returns an owb_status; owb_last_error() says why a call failed. How the plan ended
 * is a separate value: owb_result_status. Exit codes: 0 a plan (optimal or ddp_only), 1 no plan,
 * 2 a failed call. */
#include <stdio.h>
#include <stdlib.h>

#include "optiwb.h"

static int Fail(const char* what, int status) {
  fprintf(stderr, "%s: %s: %s\n", what, owb_status_string(status), owb_last_error());
  return 2;
}

/* Progress on stderr, every 10 %; returning 0 would cancel the plan. */
static int Progress(double fraction, void* user_data) {
  int* next_decile = (int*)user_data;
  while (fraction * 10.0 >= *next_decile && *next_decile <= 10) {
    fprintf(stderr, "progress %3d%%\n", *next_decile * 10);
    ++*next_decile;
  }
  return 1;
}

int main(int argc, char** argv) {
  owb_problem* problem = NULL;
  owb_result* result = NULL;
  owb_options options;
  owb_cost cost;
  int status, plan_status, next_decile = 0, exit_code = 0;
  size_t samples = 0, joints = 0, k, j;
  double *t = NULL, *q = NULL;

  if (argc < 2) {
    fprintf(stderr, "usage: %s SCENARIO.json [THREADS]\n", argv[0]);
    return 2;
  }
  if ((status = owb_problem_create_from_file(argv[1], &problem)) != OWB_STATUS_OK) {
    return Fail("owb_problem_create_from_file", status);
  }
  owb_options_init(&options, sizeof options);
  options.threads = argc > 2 ? atoi(argv[2]) : 1;
  options.progress = Progress;
  options.user_data = &next_decile;
  if ((status = owb_solve(problem, &options, &result)) != OWB_STATUS_OK) {
    owb_problem_destroy(problem);
    return Fail("owb_solve", status);
  }
  owb_result_status(result, &plan_status);
  printf("status %s\n", owb_plan_status_string(plan_status));

  /* Sizes first, then copy into our own arrays. */
  status = owb_result_trajectory_size(result, OWB_TRAJECTORY_SMOOTHED, &samples, &joints);
  if (status == OWB_STATUS_NOT_AVAILABLE) {
    printf("no trajectory\n");
    exit_code = 1;
  } else if (status != OWB_STATUS_OK) {
    exit_code = Fail("owb_result_trajectory_size", status);
  } else {
    t = (double*)malloc(samples * sizeof *t);
    q = (double*)malloc(samples * joints * sizeof *q);
    if (t == NULL || q == NULL) {
      exit_code = 2;
    } else if ((status = owb_result_trajectory(result, OWB_TRAJECTORY_SMOOTHED, OWB_QUANTITY_TIME,
                                               t, samples, NULL)) != OWB_STATUS_OK ||
               (status = owb_result_trajectory(result, OWB_TRAJECTORY_SMOOTHED,
                                               OWB_QUANTITY_POSITION, q, samples * joints, NULL)) !=
                   OWB_STATUS_OK) {
      exit_code = Fail("owb_result_trajectory", status);
    } else {
      owb_result_cost(result, OWB_COST_SMOOTHED, &cost);
      printf("cost %.6f (tv %.6f, snv %.6f), %zu samples\n", cost.total, cost.tv, cost.snv,
             samples);
      for (k = 0; k<samples; k += samples> 5 ? samples / 5 : 1) {
        printf("t %7.3f  q", t[k]);
        for (j = 0; j < joints; ++j) printf(" %8.4f", q[k * joints + j]);
        printf("\n");
      }
    }
    free(t);
    free(q);
  }
  owb_result_destroy(result);
  owb_problem_destroy(problem);
  return exit_code;
}
