// The whole pipeline of architecture.md: Problem → lattice + IK tables → feasibility →
// relaxation → backtrack → DDP plan → smoothing → checker → PlanResult.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "problem/problem.hpp"
#include "problem/result.hpp"

namespace owb {

/// Run-time controls that are not part of the scenario.
struct PlanControls {
  int threads = -1;            ///< worker threads; -1: the scenario's planner.threads (0 = all)
  double time_limit_s = -1.0;  ///< s; < 0: the scenario's planner.time_limit_s
  /// Called with the fraction of work done in [0, 1], at least once per DP layer and per
  /// smoothing iteration, from the calling thread; return false to cancel.
  std::function<bool(double fraction)> progress;
  /// Set to true from any thread to cancel (checked at least once per layer / iteration).
  const std::atomic<bool>* cancel = nullptr;
};

/// Plans `problem`. Never throws for infeasibility, cancellation or limits: they are
/// statuses in the result. Throws only on internal errors (std::exception).
PlanResult Plan(const Problem& problem, const PlanControls& controls = {});

}  // namespace owb
