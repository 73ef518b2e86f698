// `optiwb plan` is a client of the C API like any embedding application: it links liboptiwb and
// includes optiwb.h only, so the command exercises the library users get.
#include "plan_command.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "optiwb.h"

namespace owb::cli {
namespace {

struct PlanOptions {
  std::string scenario;
  std::string output;
  std::string csv_prefix;
  int threads = -1;
  double time_limit_s = -1.0;
  bool quiet = false;
  bool json = false;
};

// Ctrl-C cancels the plan cleanly (status "cancelled", exit 5) instead of killing the process.
std::atomic<bool> g_cancel{false};
extern "C" void OnSigint(int /*signal*/) { g_cancel.store(true); }

struct ProblemDeleter {
  void operator()(owb_problem* p) const { owb_problem_destroy(p); }
};
struct ResultDeleter {
  void operator()(owb_result* r) const { owb_result_destroy(r); }
};
using ProblemPtr = std::unique_ptr<owb_problem, ProblemDeleter>;
using ResultPtr = std::unique_ptr<owb_result, ResultDeleter>;

// Progress on stderr: a bar redrawn in place on a terminal, a plain line per 10 % otherwise.
class ProgressDisplay {
 public:
  ProgressDisplay(bool enabled, bool terminal)
      : enabled_(enabled), terminal_(terminal), start_(std::chrono::steady_clock::now()) {}

  static int Callback(double fraction, void* self) {
    static_cast<ProgressDisplay*>(self)->Show(fraction);
    return g_cancel.load() ? 0 : 1;
  }

  // Ends the bar's line.
  void Finish() const {
    if (enabled_ && terminal_ && percent_ >= 0) std::fputc('\n', stderr);
  }

 private:
  void Show(double fraction) {
    if (!enabled_) return;
    const int percent = static_cast<int>(fraction * 100.0 + 1e-9);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (terminal_) {
      if (percent == percent_) return;
      constexpr int kWidth = 40;
      const int filled = percent * kWidth / 100;
      std::fprintf(stderr, "\r[%s%s] %3d%%  %.1f s", std::string(filled, '#').c_str(),
                   std::string(kWidth - filled, '.').c_str(), percent, elapsed);
      std::fflush(stderr);
    } else {
      if (percent / 10 == percent_ / 10 && percent_ >= 0) return;
      std::fprintf(stderr, "progress %3d%%  %.2f s\n", percent / 10 * 10, elapsed);
    }
    percent_ = percent;
  }

  bool enabled_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  int percent_ = -1;
};

std::string Text(const owb_result* r, int key) {
  size_t n = 0;
  if (owb_result_text(r, key, 0, nullptr, 0, &n) != OWB_STATUS_OK) return {};
  std::string s(n, '\0');
  owb_result_text(r, key, 0, s.data(), n + 1, &n);
  return s;
}

// One plan as the C API reports it.
struct Summary {
  int status = -1;
  std::string scenario, message, solver_status, dead_reason;
  bool has[3] = {false, false, false};  // per owb_cost_kind
  owb_cost cost[3] = {};
  owb_stats stats{};
  int verdict = OWB_CHECK_NOT_RUN;
  size_t violations = 0;
  owb_diagnostics diagnostics{};
};

Summary Summarise(const owb_result* r) {
  Summary s;
  owb_result_status(r, &s.status);
  s.scenario = Text(r, OWB_TEXT_SCENARIO);
  s.message = Text(r, OWB_TEXT_MESSAGE);
  s.solver_status = Text(r, OWB_TEXT_SOLVER_STATUS);
  s.dead_reason = Text(r, OWB_TEXT_DEAD_REASON);
  for (int k = OWB_COST_DDP; k <= OWB_COST_SMOOTHED; ++k) {
    s.has[k] = owb_result_cost(r, k, &s.cost[k]) == OWB_STATUS_OK;
  }
  s.stats.struct_size = sizeof s.stats;
  owb_result_stats(r, &s.stats);
  owb_result_check(r, &s.verdict, &s.violations);
  s.diagnostics.struct_size = sizeof s.diagnostics;
  owb_result_diagnostics(r, &s.diagnostics);
  return s;
}

const char* VerdictName(int verdict) {
  switch (verdict) {
    case OWB_CHECK_PASS:
      return "pass";
    case OWB_CHECK_FAIL:
      return "fail";
    default:
      return "not_run";
  }
}

constexpr const char* kCostNames[3] = {"ddp", "ddp_continuous", "smoothed"};

void PrintTable(const Summary& s, const std::string& output) {
  std::printf("%-13s %s\n", "scenario", s.scenario.c_str());
  std::printf("%-13s %s\n", "status", owb_plan_status_string(s.status));
  if (!s.message.empty()) std::printf("%-13s %s\n", "message", s.message.c_str());
  if (s.diagnostics.first_dead_waypoint >= 0) {
    // The reason begins with "waypoint <first_dead_waypoint>: ".
    std::printf("%-13s %s\n", "dead at", s.dead_reason.c_str());
  }
  std::printf("%-18s %14s %14s %14s\n", "cost", "total", "tv", "snv");
  for (int k = 0; k < 3; ++k) {
    if (s.has[k]) {
      std::printf("  %-16s %14.6f %14.6f %14.6f\n", kCostNames[k], s.cost[k].total, s.cost[k].tv,
                  s.cost[k].snv);
    } else {
      std::printf("  %-16s %14s %14s %14s\n", kCostNames[k], "-", "-", "-");
    }
  }
  const owb_stats& t = s.stats;
  std::printf("time (s)\n");
  const std::pair<const char*, double> phases[] = {{"ik", t.time_ik_s},
                                                   {"feasibility", t.time_feasibility_s},
                                                   {"relaxation", t.time_relaxation_s},
                                                   {"smoothing", t.time_smoothing_s},
                                                   {"check", t.time_check_s},
                                                   {"total", t.time_total_s}};
  for (const auto& [name, seconds] : phases) std::printf("  %-16s %14.3f\n", name, seconds);
  std::printf("%-18s %14lld\n", "nodes", static_cast<long long>(t.nodes));
  std::printf("%-18s %14lld\n", "transitions", static_cast<long long>(t.transitions));
  std::printf("%-18s %14lld\n", "narrow phase", static_cast<long long>(t.narrow_phase_calls));
  std::printf("%-18s %14d\n", "threads", t.threads);
  std::printf("%-18s %s, %d iteration(s)\n", "smoothing solver",
              s.solver_status.empty() ? "-" : s.solver_status.c_str(), t.solver_iterations);
  std::printf("%-18s %s, %zu violation(s)\n", "checker", VerdictName(s.verdict), s.violations);
  std::printf("%-18s %s\n", "result", output.c_str());
}

void PrintJson(const Summary& s, const std::string& output) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["status"] = owb_plan_status_string(s.status);
  j["message"] = s.message;
  j["exit_code"] = ExitCodeOf(s.status);
  nlohmann::ordered_json costs = nlohmann::ordered_json::object();
  for (int k = 0; k < 3; ++k) {
    costs[kCostNames[k]] = s.has[k] ? nlohmann::ordered_json{{"total", s.cost[k].total},
                                                             {"tv", s.cost[k].tv},
                                                             {"snv", s.cost[k].snv}}
                                    : nlohmann::ordered_json(nullptr);
  }
  j["cost"] = costs;
  const owb_stats& t = s.stats;
  j["time_s"] = {{"ik", t.time_ik_s},
                 {"feasibility", t.time_feasibility_s},
                 {"relaxation", t.time_relaxation_s},
                 {"smoothing", t.time_smoothing_s},
                 {"check", t.time_check_s},
                 {"total", t.time_total_s}};
  j["threads"] = t.threads;
  j["nodes"] = t.nodes;
  j["transitions"] = t.transitions;
  j["narrow_phase_calls"] = t.narrow_phase_calls;
  j["solver"] = {{"status", s.solver_status}, {"iterations", t.solver_iterations}};
  j["check"] = {{"verdict", VerdictName(s.verdict)}, {"violations", s.violations}};
  j["first_dead_waypoint"] = s.diagnostics.first_dead_waypoint;
  j["dead_reason"] = s.dead_reason;
  j["result"] = output;
  std::printf("%s\n", j.dump(2).c_str());
}

int RunPlan(const PlanOptions& opt) {
  owb_problem* raw_problem = nullptr;
  if (owb_problem_create_from_file(opt.scenario.c_str(), &raw_problem) != OWB_STATUS_OK) {
    std::fprintf(stderr, "%s\n", owb_last_error());
    return 2;
  }
  const ProblemPtr problem(raw_problem);
  owb_options options;
  owb_options_init(&options, sizeof options);
  options.threads = opt.threads;
  options.time_limit_s = opt.time_limit_s;
  ProgressDisplay progress(!opt.quiet, isatty(fileno(stderr)) == 1);
  options.progress = &ProgressDisplay::Callback;  // also how Ctrl-C cancels
  options.user_data = &progress;

  owb_result* raw_result = nullptr;
  g_cancel.store(false);
  std::signal(SIGINT, OnSigint);
  const int solved = owb_solve(problem.get(), &options, &raw_result);
  std::signal(SIGINT, SIG_DFL);
  progress.Finish();
  if (solved != OWB_STATUS_OK) {
    std::fprintf(stderr, "optiwb plan: %s: %s\n", owb_status_string(solved), owb_last_error());
    return solved == OWB_STATUS_INVALID_ARGUMENT ? 2 : 3;
  }
  const ResultPtr result(raw_result);
  if (owb_result_write_json(result.get(), opt.output.c_str()) != OWB_STATUS_OK) {
    std::fprintf(stderr, "%s\n", owb_last_error());
    return 3;
  }
  if (!opt.csv_prefix.empty()) {
    const std::pair<int, const char*> files[] = {{OWB_TRAJECTORY_DDP, "_ddp.csv"},
                                                 {OWB_TRAJECTORY_SMOOTHED, "_smoothed.csv"}};
    for (const auto& [kind, suffix] : files) {
      const int s = owb_result_write_csv(result.get(), kind, (opt.csv_prefix + suffix).c_str());
      if (s != OWB_STATUS_OK && s != OWB_STATUS_NOT_AVAILABLE) {
        std::fprintf(stderr, "%s\n", owb_last_error());
        return 3;
      }
    }
  }
  const Summary summary = Summarise(result.get());
  if (opt.json) {
    PrintJson(summary, opt.output);
  } else if (!opt.quiet) {
    PrintTable(summary, opt.output);
  }
  return ExitCodeOf(summary.status);
}

}  // namespace

int ExitCodeOf(int plan_status) {
  switch (plan_status) {
    case OWB_PLAN_OPTIMAL:
      return 0;
    case OWB_PLAN_INFEASIBLE:
      return 1;
    case OWB_PLAN_INVALID_INPUT:
      return 2;
    case OWB_PLAN_DDP_ONLY:
      return 4;
    case OWB_PLAN_TIME_LIMIT:
    case OWB_PLAN_CANCELLED:
      return 5;
    default:
      return 3;
  }
}

void AddPlanCommand(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Plan a scenario and write the result (optiwb-result/1). Progress goes to stderr, a summary "
      "table to stdout. Exit codes: 0 optimal, 1 infeasible, 2 bad input, 3 internal error, 4 "
      "ddp_only, 5 time_limit or cancelled (Ctrl-C cancels).");
  cmd->add_option("FILE", opt->scenario, "scenario file (optiwb-scenario/1)")->required();
  cmd->add_option("-o,--output", opt->output, "result file to write")->required();
  cmd->add_option("--csv", opt->csv_prefix,
                  "also write PREFIX_ddp.csv and PREFIX_smoothed.csv (t, joints, qd, qdd)");
  cmd->add_option("--threads", opt->threads, "worker threads (0: all cores; default: scenario)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--time-limit", opt->time_limit_s, "time limit in s (default: scenario)")
      ->check(CLI::PositiveNumber);
  CLI::Option* quiet = cmd->add_flag("-q,--quiet", opt->quiet, "print nothing but errors");
  cmd->add_flag("--json", opt->json,
                "print the summary as one JSON object on stdout instead of the table")
      ->excludes(quiet);
  cmd->callback([opt, exit_code] { *exit_code = RunPlan(*opt); });
}

}  // namespace owb::cli
