// paper eq. dp_optimization_problem: I_opt(0) = l(q(0)), I_opt(i) = min over admissible
// predecessors of [φ·Δt + I_opt(i-1)]; problem.md §§3–5.
#include "ddp/ddp_solver.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <sstream>

#include "cost/trajectory_cost.hpp"
#include "ddp/feasibility.hpp"
#include "ddp/lattice.hpp"
#include "ddp/layer.hpp"
#include "ddp/relaxation.hpp"
#include "kernels/ik_batch.hpp"
#include "parallel/executor.hpp"
#include "parallel/stop_token.hpp"

namespace owb {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Process CPU time (every thread), s.
double CpuNow() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string DescribeDeadLayer(const LayerDiagnostics& d, bool no_transition, int waypoint) {
  std::ostringstream os;
  if (no_transition) {
    os << "waypoint " << waypoint << ": " << d.feasible
       << " feasible nodes but no admissible transition from waypoint " << waypoint - 1
       << " (arm velocity/acceleration, base speed/turn rate, rolling or forbidden path)";
    return os.str();
  }
  if (d.candidates == 0) {
    // problem.md §3: only lattice poses whose wrist-centre reach annulus holds the waypoint are
    // candidates, so no candidate means no base pose in the region can reach it at all.
    os << "waypoint " << waypoint
       << ": no candidate: no lattice pose in the base region is within the arm's reach of the "
          "waypoint (too high, too low or too far from the region for the wrist centre)";
    return os.str();
  }
  os << "waypoint " << waypoint << ": no feasible node among " << d.candidates
     << " candidates (no_ik " << d.no_ik << ", joint_limits " << d.joint_limits
     << ", forbidden_area " << d.forbidden_area << ", self_collision " << d.self_collision
     << ", environment_collision " << d.environment_collision << ", shadow " << d.shadow << ")";
  return os.str();
}

}  // namespace

DdpOutcome SolveDdp(const Problem& problem, const NodeChecks& checks, const DdpControls& controls) {
  const auto t_start = Clock::now();
  const double c_start = CpuNow();
  DdpOutcome out;
  const int n_wp = static_cast<int>(problem.task.waypoints.size());
  const Executor exec(controls.threads);
  out.stats.threads = exec.threads();
  const StopToken stop(controls.cancel, controls.deadline);

  const Lattice lattice = MakeLattice(problem);
  const BaseRules base_rules = MakeBaseRules(problem);
  std::map<double, Stencil> stencils;

  if (problem.planner.constraints.shadow && problem.environment.target && problem.environment.sun &&
      !(problem.environment.sun->elevation > 0.0)) {
    out.diagnostics.notes.push_back(
        "sun at or below the horizon: the target is unlit, shadow constraint skipped");
  }

  LayerScratch scratch;
  scratch.check_data.clear();
  for (int t = 0; t < exec.threads(); ++t) scratch.check_data.push_back(checks.MakeData());
  RelaxScratch relax_scratch;
  std::vector<Layer> layers(static_cast<std::size_t>(n_wp));
  PoseGrid src_grid;

  // Where a stop was seen (for the message): the waypoint and the phase.
  int stop_waypoint = 0;
  const char* stop_phase = "ik";
  // After the first dead layer the remaining waypoints still get their node counts (problem.md
  // §7: counts for each waypoint), without relaxation: nothing there is reachable.
  for (int i = 0; i < n_wp; ++i) {
    stop_waypoint = i;
    stop_phase = "ik";
    if (stop.StopRequested()) break;
    LayerSpec spec;
    spec.waypoint = i;
    spec.last = i == n_wp - 1;
    const auto& w = problem.task.waypoints;
    spec.weight = i == 0 ? w[1].t - w[0].t : w[i].t - w[i - 1].t;

    const auto t0 = Clock::now();
    const double c0 = CpuNow();
    SetCandidates(problem, lattice, spec, &scratch);
    SolveLayerIk(problem, spec, exec, &scratch, &stop);
    const auto t1 = Clock::now();
    const double c1 = CpuNow();
    out.stats.time_s.ik += Seconds(t0, t1);
    out.cpu_s.ik += c1 - c0;
    if (stop.StopRequested()) break;
    stop_phase = "feasibility";
    LayerDiagnostics diag;
    CheckLayerNodes(problem, checks, spec, exec, &scratch, &layers[i], &diag, &stop);
    const auto t2 = Clock::now();
    const double c2 = CpuNow();
    out.stats.time_s.feasibility += Seconds(t1, t2);
    out.cpu_s.feasibility += c2 - c1;
    if (stop.StopRequested()) break;
    stop_phase = "relaxation";
    Layer& layer = layers[i];
    out.stats.nodes += layer.size();
    if (out.diagnostics.first_dead_waypoint >= 0) {
      out.diagnostics.layers.push_back(diag);  // after the dead layer: reachable stays 0
      layer.ReleaseHeavy();
    } else {
      if (i == 0) {
        for (int n = 0; n < layer.size(); ++n) layer.best[n] = layer.node_cost[n];
      } else {
        const IntervalRules rules = MakeIntervalRules(problem, i);
        auto it = stencils.find(rules.dt);
        if (it == stencils.end()) {
          it = stencils.emplace(rules.dt, BuildStencil(lattice, base_rules, rules.dt, &stop)).first;
        }
        if (stop.StopRequested()) break;  // the stencil may be incomplete
        src_grid.Build(layers[i - 1].poses, lattice.n_headings);
        const RelaxStats rs = Relax(rules, it->second, layers[i - 1], src_grid, checks, exec, stop,
                                    &relax_scratch, &layer);
        out.stats.transitions += rs.transitions;
        out.transitions_bounded += rs.bounded;
        layers[i - 1].ReleaseHeavy();
        out.stats.time_s.relaxation += Seconds(t2, Clock::now());
        out.cpu_s.relaxation += CpuNow() - c2;
      }
      if (stop.StopRequested()) break;
      for (int n = 0; n < layer.size(); ++n) diag.reachable += layer.best[n] < kUnreachable ? 1 : 0;
      out.diagnostics.layers.push_back(diag);
      if (diag.reachable == 0) {
        out.diagnostics.first_dead_waypoint = i;
        out.diagnostics.dead_reason = DescribeDeadLayer(diag, diag.feasible > 0, i);
        layer.ReleaseHeavy();
        if (i > 0) layers[i - 1].ReleaseHeavy();
      }
    }
    if (controls.progress && !controls.progress(static_cast<double>(i + 1) / n_wp)) {
      stop_phase = "progress callback";
      stop.Cancel();
      break;
    }
  }
  for (const NodeCheckData& d : scratch.check_data)
    out.stats.narrow_phase_calls += d.narrow_phase_calls();

  const auto finish = [&] {
    out.stats.time_s.total = Seconds(t_start, Clock::now());
    out.parallel_wall_s = exec.parallel_seconds();
    out.cpu_s.total = CpuNow() - c_start;
  };
  // A stop while counting the waypoints after the dead one does not change the verdict.
  const bool dead = out.diagnostics.first_dead_waypoint >= 0;
  if (dead && stop.reason() != StopReason::kNone) {
    out.diagnostics.notes.push_back(
        std::string("node counts end at waypoint ") +
        std::to_string(static_cast<int>(out.diagnostics.layers.size()) - 1) + ": " +
        (stop.reason() == StopReason::kCancelled ? "cancelled" : "time limit") +
        " while counting after the dead waypoint");
  }
  if (stop.reason() != StopReason::kNone && !dead) {
    out.status =
        stop.reason() == StopReason::kCancelled ? PlanStatus::kCancelled : PlanStatus::kTimeLimit;
    out.message =
        std::string(stop.reason() == StopReason::kCancelled ? "cancelled during the DDP"
                                                            : "time limit reached during the DDP") +
        " at waypoint " + std::to_string(stop_waypoint) + " (" + stop_phase + ")";
    finish();
    return out;
  }
  if (dead) {
    out.status = PlanStatus::kInfeasible;
    out.message = out.diagnostics.dead_reason;
    finish();
    return out;
  }

  // Backtrack from the cheapest node of the last layer (ties: lowest index).
  const Layer& last = layers[n_wp - 1];
  int node = -1;
  for (int n = 0; n < last.size(); ++n) {
    if (last.best[n] < kUnreachable && (node < 0 || last.best[n] < last.best[node])) node = n;
  }
  out.dp_cost = last.best[node];
  std::vector<int> chosen(static_cast<std::size_t>(n_wp));
  for (int i = n_wp - 1; i >= 0; --i) {
    chosen[i] = node;
    node = layers[i].pred[node];
  }

  // The joint values of the chosen nodes, recomputed with the same batched kernel (bit-identical
  // to the DP's), and the trajectory in the result's conventions (unwrapped heading).
  DdpResult& res = out.result;
  res.trajectory.joint_names.assign(problem.robot.joint_names.begin(),
                                    problem.robot.joint_names.end());
  double prev_h = 0.0;
  for (int i = 0; i < n_wp; ++i) {
    const Layer& L = layers[i];
    const int n = chosen[i];
    const int p = L.pose[n];
    LayerSpec spec;
    spec.waypoint = i;
    scratch.candidates.assign(1, L.poses.lattice[p]);
    scratch.x.assign(1, L.poses.x[p]);
    scratch.y.assign(1, L.poses.y[p]);
    scratch.h.assign(1, L.poses.h[p]);
    for (auto& v : scratch.q) v.assign(kern::kMaxIkBranches, 0.0);
    scratch.branch.assign(kern::kMaxIkBranches, 0);
    scratch.count.assign(1, 0);
    SolveLayerIk(problem, spec, Executor(1), &scratch);
    std::array<double, 10> q{};
    q[0] = L.poses.x[p];
    q[1] = L.poses.y[p];
    q[2] = i == 0 ? L.poses.h[p] : prev_h + kern::WrapAngle(L.poses.h[p] - prev_h);
    prev_h = q[2];
    int k = 0;
    while (k < scratch.count[0] && scratch.branch[k] != L.branch[n]) ++k;
    for (int j = 0; j < kern::kArmDof; ++j) q[3 + j] = scratch.q[j][k];
    res.trajectory.t.push_back(problem.task.waypoints[i].t);
    res.trajectory.q.push_back(q);
    res.ik_branch.push_back(L.branch[n]);
    if (i == 0) {
      res.base_motion.push_back(BaseMotionKind::kStart);
    } else {
      const auto& a = res.trajectory.q[i - 1];
      const BaseMove mv =
          EvaluateMove(base_rules, a[0], a[1], a[2], q[0], q[1], q[2],
                       problem.task.waypoints[i].t - problem.task.waypoints[i - 1].t);
      res.base_motion.push_back(mv.kind);
    }
  }
  res.cost = DiscreteCost(problem, res.trajectory);
  res.cost_continuous = LinearContinuousCost(problem, res.trajectory);
  out.status = PlanStatus::kOptimal;
  finish();
  return out;
}

}  // namespace owb
