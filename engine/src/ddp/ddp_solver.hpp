// The DDP stage (paper §II-A): layers built and relaxed one waypoint after the other, then the
// backtrack from the cheapest reachable node of the last layer.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <optional>

#include "ddp/node_checks.hpp"
#include "problem/problem.hpp"
#include "problem/result.hpp"

namespace owb {

struct DdpControls {
  int threads = 1;  ///< 1: the serial twin; 0: all cores
  std::optional<std::chrono::steady_clock::time_point> deadline;
  const std::atomic<bool>* cancel = nullptr;
  /// Fraction of layers done; return false to cancel.
  std::function<bool(double)> progress;
};

struct DdpOutcome {
  PlanStatus status = PlanStatus::kInfeasible;  ///< kOptimal when a plan was found
  std::string message;
  DdpResult result;      ///< valid when status == kOptimal
  double dp_cost = 0.0;  ///< the DP's accumulated optimal value I_opt(N)
  Diagnostics diagnostics;
  Stats stats;  ///< ik, feasibility, relaxation times; nodes; transitions; narrow-phase calls
  /// Process CPU time per phase (all threads, s): robust to a loaded machine, unlike the wall
  /// times of stats.time_s (benchmarks report ns per transition from it).
  struct CpuTimes {
    double ik = 0.0, feasibility = 0.0, relaxation = 0.0, total = 0.0;
  } cpu_s;
  /// Wall time inside the executor's parallel loops, s; stats.time_s.total minus this is the
  /// serial part (at 1 thread its share f bounds the 2-thread speed-up by 1/(f + (1-f)/2)).
  double parallel_wall_s = 0.0;
  /// Of stats.transitions, those the relaxation's cost bound decided without a pair test.
  std::int64_t transitions_bounded = 0;
};

DdpOutcome SolveDdp(const Problem& problem, const NodeChecks& checks, const DdpControls& controls);

}  // namespace owb
