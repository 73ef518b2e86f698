#include "check_command.hpp"

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "check/checker.hpp"
#include "io/result_writer.hpp"
#include "io/scenario_reader.hpp"

namespace owb::cli {
namespace {

struct CheckCliOptions {
  std::string scenario;
  std::string result;
  int samples = 20;
  bool json = false;
};

nlohmann::ordered_json ViolationJson(const Violation& v) {
  return {{"constraint", v.constraint},
          {"t", v.t},
          {"value", v.value},
          {"limit", v.limit},
          {"detail", v.detail}};
}

nlohmann::ordered_json CostJson(const Cost& c) {
  return {{"total", c.total}, {"tv", c.tv}, {"snv", c.snv}};
}

nlohmann::ordered_json ReportJson(const CheckReport& r) {
  nlohmann::ordered_json j;
  j["verdict"] = r.verdict.verdict;
  j["kind"] = TrajectoryKindName(r.kind);
  if (!r.input_error.empty()) j["input_error"] = r.input_error;
  j["dense_samples"] = r.dense_samples;
  j["table"] = nlohmann::ordered_json::array();
  for (const CheckRow& row : r.rows) {
    j["table"].push_back({{"constraint", row.constraint},
                          {"status", RowStatusName(row.status)},
                          {"worst", row.worst},
                          {"sense", row.upper ? "<=" : ">="},
                          {"limit", row.limit},
                          {"unit", row.unit},
                          {"t", row.t},
                          {"where", row.where},
                          {"evaluations", row.evaluations},
                          {"violations", row.violations}});
  }
  if (r.has_discrete_cost) j["cost"] = CostJson(r.discrete_cost);
  j["cost_continuous"] = CostJson(r.continuous_cost);
  j["notes"] = r.notes;
  j["violations"] = nlohmann::ordered_json::array();
  for (const Violation& v : r.verdict.violations) j["violations"].push_back(ViolationJson(v));
  return j;
}

int RunCheck(const CheckCliOptions& opt) {
  Problem problem;
  std::string error;
  if (!ReadScenarioFile(opt.scenario, &problem, &error)) {
    // The reader names the file itself when the error is about the file.
    std::fprintf(
        stderr, "optiwb check: %s\n",
        error.rfind(opt.scenario, 0) == 0 ? error.c_str() : (opt.scenario + ": " + error).c_str());
    return 2;
  }
  PlanResult result;
  if (!ReadResultFile(opt.result, &result, &error)) {
    std::fprintf(stderr, "optiwb check: %s: %s\n", opt.result.c_str(), error.c_str());
    return 2;
  }
  if (opt.samples < 1) {
    std::fprintf(stderr, "optiwb check: --samples must be >= 1\n");
    return 2;
  }
  CheckOptions options;
  options.samples_per_interval = opt.samples;
  const PlanCheckReport report = CheckPlanResult(problem, result, options);
  const bool bad_input = (report.has_ddp && !report.ddp.input_error.empty()) ||
                         (report.has_smoothed && !report.smoothed.input_error.empty());
  if (opt.json) {
    nlohmann::ordered_json j;
    j["scenario"] = opt.scenario;
    j["result"] = opt.result;
    j["status"] = PlanStatusName(result.status);
    j["verdict"] = report.verdict.verdict;
    if (report.has_ddp) j["ddp"] = ReportJson(report.ddp);
    if (report.has_smoothed) j["smoothed"] = ReportJson(report.smoothed);
    j["costs"] = nlohmann::ordered_json::array();
    for (const CostComparison& c : report.costs) {
      j["costs"].push_back({{"name", c.name},
                            {"recomputed", c.recomputed},
                            {"written", c.written},
                            {"relative_difference", c.relative_difference},
                            {"tolerance", c.tolerance},
                            {"flagged", c.flagged}});
    }
    j["violations"] = nlohmann::ordered_json::array();
    for (const Violation& v : report.verdict.violations)
      j["violations"].push_back(ViolationJson(v));
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("optiwb check %s %s (status %s)\n", opt.scenario.c_str(), opt.result.c_str(),
                PlanStatusName(result.status));
    if (report.has_ddp) std::printf("%s", FormatCheckReport(report.ddp, "ddp").c_str());
    if (report.has_smoothed) {
      std::printf("%s", FormatCheckReport(report.smoothed, "smoothed").c_str());
    }
    if (!report.costs.empty()) {
      std::printf("costs (recomputed vs written)\n");
      for (const CostComparison& c : report.costs) {
        std::printf("  %-32s %-7s %.15g vs %.15g  rel %.2e (tol %.0e)\n", c.name.c_str(),
                    c.flagged ? "FLAGGED" : "ok", c.recomputed, c.written, c.relative_difference,
                    c.tolerance);
      }
    }
    if (!report.has_ddp && !report.has_smoothed) {
      std::printf("no trajectory in the result: nothing to check\n");
    }
    std::printf("verdict: %s\n", report.verdict.verdict.c_str());
  }
  if (bad_input) return 2;
  return report.verdict.verdict == "fail" ? 1 : 0;
}

}  // namespace

void AddCheckCommand(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<CheckCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check", "independent check of a result file against its scenario (exit 1 on violation)");
  cmd->add_option("scenario", opt->scenario, "scenario file (optiwb-scenario/1)")->required();
  cmd->add_option("result", opt->result, "result file (optiwb-result/1)")->required();
  cmd->add_option("--samples", opt->samples, "dense samples per waypoint interval (default 20)");
  cmd->add_flag("--json", opt->json, "print the report as JSON");
  cmd->callback([opt, exit_code] { *exit_code = RunCheck(*opt); });
}

}  // namespace owb::cli
