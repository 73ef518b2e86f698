// The pipeline of architecture.md, one way: Problem → DDP → smoothing → checker → PlanResult.
#include "planner/planner.hpp"

#include <chrono>
#include <sstream>

#include "ddp/ddp_solver.hpp"
#include "ddp/lattice_estimate.hpp"
#include "ddp/node_checks.hpp"
#include "planner/linear_sampling.hpp"

namespace owb {
namespace {

using Clock = std::chrono::steady_clock;

std::string MemoryMessage(const LatticeEstimate& e, std::int64_t budget) {
  std::ostringstream os;
  os << "planner.lattice: the DDP needs an estimated " << e.peak_bytes / (1024 * 1024)
     << " MiB (" << e.candidate_poses << " candidate poses, " << e.nodes_upper_bound
     << " nodes at most) but the memory budget is " << budget / (1024 * 1024)
     << " MiB (planner.memory_budget_mb)";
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
    dc.deadline = t_start + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(limit));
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
    return result;
  }
  result.has_ddp = true;
  result.ddp = std::move(ddp.result);

  // Smoothing (problem.md §6) is not part of this build yet: the result carries the DDP
  // trajectory's linear interpolation with status ddp_only (files.md).
  result.has_smoothed = true;
  result.smoothed.trajectory = SampleLinear(result.ddp.trajectory, problem.planner.output_rate_hz);
  result.smoothed.cost_continuous = result.ddp.cost_continuous;
  result.smoothed.solver.status = smoothing ? "not_available" : "disabled";
  result.status = PlanStatus::kDdpOnly;
  result.message = smoothing ? "smoothing stage not available in this build: DDP trajectory, "
                               "linearly interpolated"
                             : "smoothing disabled: DDP trajectory, linearly interpolated";
  if (controls.progress) controls.progress(1.0);
  result.stats.time_s.total = std::chrono::duration<double>(Clock::now() - t_start).count();
  return result;
}

}  // namespace owb
