// A whole result judged (issue 5 item 4): the DDP trajectory at lattice tolerances, the
// smoothed one (at lattice tolerances when the status is ddp_only: it is then the DDP's linear
// interpolation, problem.md §6), and the costs written in the result against the recomputed
// ones of problem.md §5.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "check/checker.hpp"

namespace owb {
namespace {

void Compare(const std::string& name, double recomputed, double written, double tolerance,
             PlanCheckReport* out) {
  CostComparison c;
  c.name = name;
  c.recomputed = recomputed;
  c.written = written;
  c.relative_difference = std::abs(recomputed - written) / std::max(std::abs(written), 1e-12);
  c.tolerance = tolerance;
  c.flagged = !(c.relative_difference <= tolerance);
  out->costs.push_back(c);
}

void CompareCost(const std::string& prefix, const Cost& recomputed, const Cost& written,
                 double tolerance, PlanCheckReport* out) {
  Compare(prefix + ".total", recomputed.total, written.total, tolerance, out);
  Compare(prefix + ".tv", recomputed.tv, written.tv, tolerance, out);
  Compare(prefix + ".snv", recomputed.snv, written.snv, tolerance, out);
}

}  // namespace

PlanCheckReport CheckPlanResult(const Problem& problem, const PlanResult& result,
                                const CheckOptions& options, const CostTolerances& tolerances) {
  CheckReport ddp_report;
  if (result.has_ddp) ddp_report = AnalyzeDdpOfPlan(problem, result, options);
  return CheckPlanResult(problem, result, ddp_report, options, tolerances);
}

CheckReport AnalyzeDdpOfPlan(const Problem& problem, const PlanResult& result,
                             const CheckOptions& options) {
  CheckOptions o = options;
  o.kind = TrajectoryKind::kDdp;
  // Only for a trajectory that holds exactly the waypoints (the DDP's form): written samples
  // between waypoints would otherwise be judged as information.
  const auto& wps = problem.task.waypoints;
  const auto& t = result.ddp.trajectory.t;
  bool at_waypoints = t.size() == wps.size();
  for (std::size_t i = 0; at_waypoints && i < t.size(); ++i) at_waypoints = t[i] == wps[i].t;
  if (result.status == PlanStatus::kOptimal && at_waypoints && !o.collision_between_binding) {
    o.collision_between_binding = false;
  }
  return AnalyzeTrajectory(problem, result.ddp.trajectory, o);
}

PlanCheckReport CheckPlanResult(const Problem& problem, const PlanResult& result,
                                const CheckReport& ddp_report, const CheckOptions& options,
                                const CostTolerances& tolerances) {
  PlanCheckReport out;
  out.has_ddp = result.has_ddp;
  out.has_smoothed = result.has_smoothed;
  if (result.has_ddp) {
    // An optimal plan's DDP trajectory is judged by its collisions at the waypoints only
    // (AnalyzeDdpOfPlan): a given report that failed (it may have had every sample binding) is
    // taken again so.
    const bool again = result.status == PlanStatus::kOptimal &&
                       ddp_report.verdict.verdict != "pass" && ddp_report.input_error.empty();
    out.ddp = again ? AnalyzeDdpOfPlan(problem, result, options) : ddp_report;
    if (out.ddp.input_error.empty()) {
      CompareCost("ddp.cost", out.ddp.discrete_cost, result.ddp.cost, tolerances.ddp_discrete,
                  &out);
      CompareCost("ddp.cost_continuous", out.ddp.continuous_cost, result.ddp.cost_continuous,
                  tolerances.ddp_continuous, &out);
    }
  }
  if (result.has_smoothed) {
    CheckOptions o = options;
    const bool smoothed = result.status == PlanStatus::kOptimal;
    o.kind = smoothed ? TrajectoryKind::kSmoothed : TrajectoryKind::kDdp;
    out.smoothed = AnalyzeTrajectory(problem, result.smoothed.trajectory, o);
    if (out.smoothed.input_error.empty()) {
      CompareCost("smoothed.cost_continuous", out.smoothed.continuous_cost,
                  result.smoothed.cost_continuous,
                  smoothed ? tolerances.smoothed : tolerances.ddp_continuous, &out);
    }
  }
  std::vector<std::pair<const CheckReport*, const char*>> parts;
  if (out.has_ddp) parts.emplace_back(&out.ddp, "ddp: ");
  if (out.has_smoothed) parts.emplace_back(&out.smoothed, "smoothed: ");
  bool failed = false;
  for (const auto& [r, label] : parts) {
    failed = failed || r->verdict.verdict != "pass";
    for (Violation v : r->verdict.violations) {
      v.detail = label + v.detail;
      out.verdict.violations.push_back(std::move(v));
    }
  }
  for (const CostComparison& c : out.costs) {
    if (!c.flagged) continue;
    failed = true;
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s: recomputed %.15g, written %.15g", c.name.c_str(),
                  c.recomputed, c.written);
    out.verdict.violations.push_back(
        Violation{"cost_mismatch", 0.0, c.relative_difference, c.tolerance, buf});
  }
  out.verdict.verdict = parts.empty() ? "not_run" : (failed ? "fail" : "pass");
  return out;
}

}  // namespace owb
