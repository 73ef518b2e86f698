// The relaxation i-1 → i of the DP (paper eq. dp_optimization_problem; problem.md §4 items
// 6–9 and §5): for every target node the best admissible source node among the lattice poses
// the stencil allows, with the transition cost (1-σ)·q̇ᵀq̇·Δt_i = (1-σ)·|Δq|²/Δt_i. Pull
// formulation: each target pose is owned by one task, so the result is bit-identical for any
// number of threads; ties go to the lowest source node index.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "ddp/layer.hpp"
#include "ddp/node_checks.hpp"
#include "parallel/executor.hpp"
#include "parallel/stop_token.hpp"

namespace owb {

/// What the relaxation of one interval needs beyond the two layers.
struct IntervalRules {
  double dt = 1.0;      ///< Δt_i, s
  double dt_bar = 1.0;  ///< (Δt_i + Δt_{i-1})/2, s (acceleration)
  double sigma = 0.95;
  bool velocity = true;
  bool acceleration = false;       ///< arm acceleration limits apply to this interval
  bool base_acceleration = false;  ///< base acceleration limits apply to this interval
  bool forbidden_path = true;      ///< check the base path between the poses
  std::array<double, 7> v_lim{};  ///< |Δq_j| ≤ v_lim_j (already multiplied by Δt and rounded up)
  std::array<double, 7> a_max{};  ///< rad/s²
  double base_a_max = 0.0;        ///< m/s²
  double base_alpha_max = 0.0;    ///< rad/s²
  BaseRules base;                 ///< for off-lattice poses and the dense stencil
  double lattice_dx = 0.1;        ///< m, Δx of the lattice (moves between lattice poses)
};

/// The rules of interval i-1 → i (i ≥ 1) from the problem's times, limits and switches.
IntervalRules MakeIntervalRules(const Problem& problem, int i);

struct RelaxStats {
  /// (reachable source node, target node) pairs of the pose pairs the stencil admits (and whose
  /// base path is allowed): every candidate edge of the interval, including those the cost bound
  /// decided without testing them pair by pair.
  std::int64_t transitions = 0;
  /// Of those, the pairs decided by the cost bound without a pair test: the source node's (or its
  /// pose's cheapest node's) best plus the move's base cost already exceeds the target node's
  /// (or every target node's) best so far, so they can neither win nor tie.
  std::int64_t bounded = 0;
};

/// One admitted source pose of a target pose, with the lower bound of every transition from it:
/// the cheapest reachable node's cost plus the move's base cost.
struct RelaxCandidate {
  double bound = 0.0;
  std::int32_t sp = 0;     ///< source pose
  std::int32_t entry = 0;  ///< stencil entry
};

/// Per-target-pose scratch (transition counts), sized by the caller before the loops.
struct RelaxScratch {
  std::vector<std::int64_t> pose_transitions;
  /// Per source node: the velocity limits imply the acceleration limits (their test skipped;
  /// RelaxReference always runs it, and the tests compare the two bit for bit).
  std::vector<std::uint8_t> implied;
  /// Per source pose: the cheapest reachable node's best cost (kUnreachable if none) and the
  /// number of reachable nodes.
  std::vector<double> pose_from;
  std::vector<std::int32_t> pose_reachable;
  /// Per executor slot: a target pose's admitted source poses (capacity: the stencil's largest
  /// row, reserved before the loops), each slot's list on a cache line of its own: the list's
  /// header is written for every admitted source pose, and with the headers side by side every
  /// push_back moved the line between the cores (the per-target-pose loop took twice its CPU
  /// time at 2 threads; docs/ddp.md).
  struct alignas(64) SlotCandidates {
    std::vector<RelaxCandidate> list;
  };
  std::vector<SlotCandidates> candidates;
  std::vector<std::int64_t> pose_bounded;
};

/// Relaxes `dst` from `src`. src.best must be set; fills dst.best, pred, qd, base_speed/rate.
RelaxStats Relax(const IntervalRules& rules, const Stencil& stencil, const Layer& src,
                 const PoseGrid& src_grid, const NodeChecks& checks, const Executor& exec,
                 const StopToken& stop, RelaxScratch* scratch, Layer* dst);

/// The serial reference of Relax: every source node against every target node with
/// EvaluateMove, no stencil, no grid (tests compare the two bit for bit).
RelaxStats RelaxReference(const IntervalRules& rules, const Layer& src, const NodeChecks& checks,
                          Layer* dst);

}  // namespace owb
