#include "plan_command.hpp"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

#include "check_scenario_command.hpp"
#include "io/result_writer.hpp"
#include "io/scenario_reader.hpp"
#include "planner/planner.hpp"

namespace owb::cli {
namespace {

struct PlanOptions {
  std::string scenario;
  std::string output;
  std::string csv_prefix;
  int threads = -1;
  double time_limit_s = -1.0;
  bool quiet = false;
};

// Ctrl-C cancels the plan cleanly (status "cancelled", exit 5) instead of killing the process.
std::atomic<bool> g_cancel{false};
extern "C" void OnSigint(int /*signal*/) { g_cancel.store(true); }

int RunPlan(const PlanOptions& opt) {
  Problem problem;
  std::string error;
  if (!ReadScenarioFile(opt.scenario, &problem, &error)) {
    std::fprintf(
        stderr, "%s\n",
        error.rfind(opt.scenario, 0) == 0 ? error.c_str() : (opt.scenario + ": " + error).c_str());
    return 2;
  }
  if (!opt.quiet) std::fputs(ScenarioSummary(problem).c_str(), stdout);
  PlanControls controls;
  controls.threads = opt.threads;
  controls.time_limit_s = opt.time_limit_s;
  controls.cancel = &g_cancel;
  std::signal(SIGINT, OnSigint);
  const PlanResult result = Plan(problem, controls);
  std::signal(SIGINT, SIG_DFL);
  if (!WriteResultFile(opt.output, result, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 3;
  }
  if (!opt.csv_prefix.empty()) {
    if (result.has_ddp &&
        !WriteTrajectoryCsv(opt.csv_prefix + "_ddp.csv", result.ddp.trajectory, false, &error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 3;
    }
    if (result.has_smoothed && !WriteTrajectoryCsv(opt.csv_prefix + "_smoothed.csv",
                                                   result.smoothed.trajectory, true, &error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 3;
    }
  }
  if (!opt.quiet) {
    std::printf("status     %s%s%s\n", PlanStatusName(result.status),
                result.message.empty() ? "" : ": ", result.message.c_str());
    if (result.has_ddp) {
      std::printf("ddp cost   %.6f (tv %.6f, snv %.6f), continuous %.6f\n", result.ddp.cost.total,
                  result.ddp.cost.tv, result.ddp.cost.snv, result.ddp.cost_continuous.total);
    }
    if (result.has_smoothed) {
      std::printf("smoothed   %.6f (tv %.6f, snv %.6f), solver %s\n",
                  result.smoothed.cost_continuous.total, result.smoothed.cost_continuous.tv,
                  result.smoothed.cost_continuous.snv, result.smoothed.solver.status.c_str());
    }
    if (result.diagnostics.first_dead_waypoint >= 0) {
      std::printf("dead at    waypoint %d: %s\n", result.diagnostics.first_dead_waypoint,
                  result.diagnostics.dead_reason.c_str());
    }
    std::printf("check      %s, %zu violation(s)\n", result.check.verdict.c_str(),
                result.check.violations.size());
    std::printf("time       %.3f s on %d thread(s); result in %s\n", result.stats.time_s.total,
                result.stats.threads, opt.output.c_str());
  }
  return ExitCodeOf(result.status);
}

}  // namespace

int ExitCodeOf(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOptimal:
      return 0;
    case PlanStatus::kInfeasible:
      return 1;
    case PlanStatus::kInvalidInput:
      return 2;
    case PlanStatus::kDdpOnly:
      return 4;
    case PlanStatus::kTimeLimit:
    case PlanStatus::kCancelled:
      return 5;
  }
  return 3;
}

void AddPlanCommand(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Plan a scenario and write the result (optiwb-result/1). Exit codes: 0 optimal, 1 "
      "infeasible, 2 bad input, 3 internal error, 4 ddp_only, 5 time_limit or cancelled.");
  cmd->add_option("FILE", opt->scenario, "scenario file (optiwb-scenario/1)")->required();
  cmd->add_option("-o,--output", opt->output, "result file to write")->required();
  cmd->add_option("--csv", opt->csv_prefix,
                  "also write PREFIX_ddp.csv and PREFIX_smoothed.csv (t, joints, qd, qdd)");
  cmd->add_option("--threads", opt->threads, "worker threads (0: all cores; default: scenario)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--time-limit", opt->time_limit_s, "time limit in s (default: scenario)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("-q,--quiet", opt->quiet, "print nothing but errors");
  cmd->callback([opt, exit_code] { *exit_code = RunPlan(*opt); });
}

}  // namespace owb::cli
