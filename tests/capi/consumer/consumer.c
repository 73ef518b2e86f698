/* Built against an installed optiwb (find_package(optiwb)): checks that the header and the
 * library it finds agree, plans the scenario given and prints the status. Exit 0 when the plan
 * has a DDP trajectory. */
#include <stdio.h>

#include <optiwb.h>

int main(int argc, char** argv) {
  owb_problem* problem = NULL;
  owb_result* result = NULL;
  owb_options options;
  int plan_status = -1;
  size_t samples = 0, joints = 0;
  if (argc != 2) return 2;
  if (owb_abi_version() != OWB_ABI_VERSION) {
    fprintf(stderr, "ABI %d, header %d\n", owb_abi_version(), OWB_ABI_VERSION);
    return 1;
  }
  if (owb_problem_create_from_file(argv[1], &problem) != OWB_STATUS_OK ||
      owb_options_init(&options, sizeof options) != OWB_STATUS_OK) {
    fprintf(stderr, "%s\n", owb_last_error());
    return 1;
  }
  options.threads = 1;
  if (owb_solve(problem, &options, &result) != OWB_STATUS_OK ||
      owb_result_status(result, &plan_status) != OWB_STATUS_OK ||
      owb_result_trajectory_size(result, OWB_TRAJECTORY_DDP, &samples, &joints) != OWB_STATUS_OK) {
    fprintf(stderr, "%s\n", owb_last_error());
    owb_result_destroy(result);
    owb_problem_destroy(problem);
    return 1;
  }
  printf("optiwb %s: %s, %zu samples x %zu joints\n", owb_version_string(),
         owb_plan_status_string(plan_status), samples, joints);
  owb_result_destroy(result);
  owb_problem_destroy(problem);
  return 0;
}
