// The pipeline of architecture.md, one way: Problem → DDP → smoothing → checker → PlanResult.
#include "planner/planner.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>

#include "check/checker.hpp"
#include "ddp/ddp_solver.hpp"
#include "ddp/lattice_estimate.hpp"
#include "ddp/node_checks.hpp"
#include "planner/linear_sampling.hpp"
#include "smoothing/smoothing.hpp"

namespace owb {
namespace {

// The first violation with its numbers (ViolationPhrase), so that a user sees how far off and
// where without re-running, and how many there are: "...; 3 violations".
std::string VerdictPhrase(const CheckVerdict& v) {
  if (v.violations.empty()) return "no violation listed";
  std::string out = ViolationPhrase(v.violations.front());
  if (v.violations.size() > 1) out += "; " + std::to_string(v.violations.size()) + " violations";
  return out;
}

using Clock = std::chrono::steady_clock;

std::string MemoryMessage(const LatticeEstimate& e, std::int64_t budget) {
  std::ostringstream os;
  if (!e.enumerated) {
    os << "planner.lattice: a layer would have more than " << e.max_layer_poses
       << " candidate poses, far beyond the memory budget of " << budget / kBytesPerMiB
       << " MiB (planner.memory_budget_mb); use a coarser xy_step or heading_step";
    return os.str();
  }
  os << "planner.lattice: the DDP needs an estimated " << e.peak_bytes / kBytesPerMiB << " MiB ("
     << e.candidate_poses << " candidate poses, " << e.nodes_upper_bound << " nodes at most";
  if (e.stencil_entries > 0)
    os << ", base-move stencils of up to " << e.stencil_entries << " moves";
  os << ") but the memory budget is " << budget / kBytesPerMiB << " MiB (planner.memory_budget_mb)";
  return os.str();
}

}  // namespace

PlanResult Plan(const Problem& problem, const PlanControls& controls) {
  const auto t_start = Clock::now();
  PlanResult result;
  result.scenario = problem.name;
  const int threads = controls.threads >= 0 ? controls.threads : problem.planner.threads;
  const double limit =
      controls.time_limit_s >= 0.0 ? controls.time_limit_s : problem.planner.time_limit_s;

  const LatticeEstimate estimate = EstimateLattice(problem);
  const std::int64_t budget = MemoryBudgetBytes(problem);
  if (estimate.peak_bytes > budget) {
    result.status = PlanStatus::kInvalidInput;
    result.message = MemoryMessage(estimate, budget);
    return result;
  }

  const NodeChecks checks(problem);
  DdpControls dc;
  dc.threads = threads;
  if (limit > 0.0) {
    dc.deadline =
        t_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit));
  }
  dc.cancel = controls.cancel;
  const bool smoothing = problem.planner.smoothing.enabled;
  const double ddp_share = smoothing ? 0.7 : 1.0;
  if (controls.progress) {
    dc.progress = [&](double f) { return controls.progress(f * ddp_share); };
  }
  DdpOutcome ddp = SolveDdp(problem, checks, dc);
  result.stats = ddp.stats;
  result.diagnostics = std::move(ddp.diagnostics);
  if (ddp.status != PlanStatus::kOptimal) {
    result.status = ddp.status;
    result.message = ddp.message;
    result.stats.time_s.total = std::chrono::duration<double>(Clock::now() - t_start).count();
    if (controls.progress) controls.progress(1.0);  // the plan is over, whatever its status
    return result;
  }
  result.has_ddp = true;
  result.ddp = std::move(ddp.result);

  // The checker's verdict on the DDP trajectory, taken before the smoothing: a smoothing that is
  // cancelled or cut by the time limit then returns at once with it (the 100 ms reaction of
  // problem.md §7 would not leave room for a check of the whole trajectory after the cut).
  CheckReport ddp_report;  // also the DDP part of the smoothed plan's check below
  {
    const auto t_check = Clock::now();
    CheckOptions co;
    co.kind = TrajectoryKind::kDdp;
    ddp_report = AnalyzeTrajectory(problem, result.ddp.trajectory, co);
    result.stats.time_s.check += std::chrono::duration<double>(Clock::now() - t_check).count();
  }

  // Smoothing (problem.md §6). Success needs Ipopt's convergence, the stage's own dense
  // validation and then the independent checker; otherwise the result carries the DDP
  // trajectory, linearly interpolated, with status ddp_only and the reason.
  const auto t_smooth = Clock::now();
  bool smoothed_ok = false;
  std::string why_not;
  SolverInfo solver_info;
  if (smoothing) {
    SmoothingControls sc;
    sc.threads = threads;
    sc.cancel = controls.cancel;
    sc.time_limit_s =
        limit > 0.0
            ? std::max(0.0, limit - std::chrono::duration<double>(t_smooth - t_start).count())
            : 1e9;
    if (controls.progress) {
      sc.progress = [&](double f) { return controls.progress(ddp_share + 0.25 * f); };
    }
    SmoothingOutcome so = SmoothTrajectory(problem, result.ddp, sc);
    solver_info = so.smoothed.solver;
    result.stats.time_s.smoothing = std::chrono::duration<double>(Clock::now() - t_smooth).count();
    if (so.cancelled) {
      result.status = PlanStatus::kCancelled;
      why_not = "cancelled during smoothing";
    } else if (so.time_limit) {
      why_not = "time limit reached during smoothing";
    } else if (!so.success) {
      // The stage's message says why (validation, cost, Ipopt) and what earlier rounds ended with.
      why_not = "smoothing did not succeed (Ipopt: " + so.smoothed.solver.status + ")";
      if (!so.smoothed.solver.message.empty()) why_not += ": " + so.smoothed.solver.message;
    } else {
      result.smoothed = std::move(so.smoothed);
      const auto t_check = Clock::now();
      // What `optiwb check` will say of this result if it is written as optimal: both
      // trajectories and every cost recomputed from them (CheckPlanResult).
      result.status = PlanStatus::kOptimal;
      result.has_smoothed = true;
      const CheckVerdict v = CheckPlanResult(problem, result, ddp_report).verdict;
      result.stats.time_s.check += std::chrono::duration<double>(Clock::now() - t_check).count();
      if (v.verdict == "pass") {
        smoothed_ok = true;
        result.check = v;
      } else {
        // (The DDP trajectory's own violations, if any, come first and carry "ddp: ".)
        why_not =
            "the plan with the smoothed trajectory failed the checker (" + VerdictPhrase(v) + ")";
      }
    }
  }
  result.has_smoothed = true;
  if (smoothed_ok) {
    result.status = PlanStatus::kOptimal;
    result.message.clear();
  } else {
    result.smoothed = SmoothedResult{};
    result.smoothed.trajectory =
        SampleLinear(result.ddp.trajectory, problem.planner.output_rate_hz);
    result.smoothed.cost_continuous = result.ddp.cost_continuous;
    result.smoothed.solver = solver_info;
    if (!smoothing) result.smoothed.solver.status = "disabled";
    if (result.status != PlanStatus::kCancelled) result.status = PlanStatus::kDdpOnly;
    result.message = smoothing ? why_not + ": DDP trajectory, linearly interpolated"
                               : "smoothing disabled: DDP trajectory, linearly interpolated";
    result.check = std::move(ddp_report.verdict);
  }
  if (controls.progress) controls.progress(1.0);
  result.stats.time_s.total = std::chrono::duration<double>(Clock::now() - t_start).count();
  return result;
}

}  // namespace owb
