// The optimal interpolation stage of problem.md §6 (paper §II-B): from the DDP solution to a
// smooth trajectory (base piecewise linear or on arcs, arm a clamped cubic B-spline) that meets
// every task waypoint exactly, keeps every §4 constraint on a dense sampling and minimises the
// continuous cost of §5. Solved by Ipopt; this header does not expose Ipopt.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "problem/problem.hpp"
#include "problem/result.hpp"

namespace owb {

/// Hessian of the Lagrangian given to Ipopt.
enum class SmoothingHessian : std::uint8_t {
  kLimitedMemory,     ///< Ipopt's L-BFGS (default: cheapest per iteration, robust)
  kFiniteDifference,  ///< exact-gradient finite differences, column groups by colouring
};

/// Run-time controls of one smoothing solve (not part of the scenario).
struct SmoothingControls {
  double time_limit_s = 60.0;                 ///< s, wall clock; honoured within 100 ms
  const std::atomic<bool>* cancel = nullptr;  ///< set to true from any thread to cancel
  /// Called once per Ipopt iteration from the calling thread with the fraction of the
  /// iteration budget used, in [0, 1]; return false to cancel.
  std::function<bool(double fraction)> progress;
  int threads = 1;  ///< evaluation threads (1: serial; results are identical for any count)
  SmoothingHessian hessian = SmoothingHessian::kLimitedMemory;
  int print_level = 0;  ///< Ipopt's print_level (0: silent)
};

struct SmoothingStats {
  int iterations = 0;                 ///< Ipopt iterations over all rounds
  int rounds = 0;                     ///< Ipopt solves (validation may add rows and re-solve)
  double time_total_s = 0.0;          ///< s, the whole stage
  double time_solver_s = 0.0;         ///< s, inside IpoptApplication::OptimizeTNLP
  double time_evaluations_s = 0.0;    ///< s, in f, ∇f, g, ∇g (and the FD Hessian)
  double time_per_iteration_s = 0.0;  ///< s, time_solver_s / iterations
  int evaluations = 0;                ///< calls of f, ∇f, g, ∇g
  /// Intervals whose forbidden clearance a repair round raised (the exact base path entered an
  /// area between the rows' samples), counted once per raise.
  int forbidden_repairs = 0;
  /// Collision rows (interval, pair) whose margin a repair round raised (the pair came inside
  /// the margin between the rows' samples), counted once per raise.
  int collision_repairs = 0;
  /// Warm rounds that did not converge from a point where a pair overlapped and were solved
  /// again cold from the seed.
  int cold_resolves = 0;
  /// Rounds that stopped without converging at a point the validation accepts and were solved
  /// again warm from it.
  int valid_point_resolves = 0;
  int variables = 0;
  int constraints = 0;
  int jacobian_nonzeros = 0;
};

struct SmoothingOutcome {
  /// True only when Ipopt converged, the solution passed this stage's own dense validation, and
  /// it costs no more than the seed (the DDP trajectory's continuous cost).
  bool success = false;
  bool cancelled = false;             ///< stopped by the cancel flag or the progress callback
  bool time_limit = false;            ///< stopped by the time limit
  SmoothedResult smoothed;            ///< the trajectory (filled whenever Ipopt returned a point)
  Cost seed_cost;                     ///< continuous cost of the DDP seed (linear interpolation)
  std::vector<Violation> violations;  ///< what the dense validation found (empty on success)
  /// Converged and validated, but costlier than the seed, without the shadow fallback (then a
  /// second start is tried).
  bool lost_to_seed = false;
  /// A rover body shaded the target and the shadow fallback ran (rover planes, fixed end).
  bool shadow_fallback = false;
  /// A start (the first, or a restart after it) converged, but the validation found only the
  /// TCP tolerance broken (with no slack left in the elastic rows; at the rows' samples it
  /// holds) or collision pairs inside the margin (between the rows' samples, or pairs without a
  /// row when the rounds ran out): then, below kDenseRestartSamples samples per interval, the
  /// stage solves once more at that density.
  bool failed_between_samples = false;
  /// Ipopt's statuses of the rounds that did not converge and were solved again (a warm round
  /// from a point where a pair overlapped, cold; a round that stopped at a point the validation
  /// accepts, warm from it): the restarts after a failed start follow them too, as they would
  /// have without those re-solves.
  std::vector<std::string> resolved_failures;
  SmoothingStats stats;
};

/// The samples per interval of the denser restart (problem.md §6: at least 10 samples per
/// interval; the option allows fewer).
inline constexpr int kDenseRestartSamples = 10;

/// The Newton start's iteration cap (docs/smoothing.md, "Newton start"): min(max_iter,
/// max(20, 1500 / waypoints)). Deterministic, unlike a time budget; the finite-difference
/// Hessian's cost per iteration grows with the number of waypoints.
int NewtonStartIterations(int max_iter, int waypoints);

/// Smooths the DDP solution `seed` (one q per waypoint, unwrapped or not, with its base_motion
/// kinds). Never throws for infeasibility or limits: they are in the outcome. With fewer than
/// kDenseRestartSamples samples per interval, an outcome that failed_between_samples is solved
/// once more with kDenseRestartSamples (the denser restart, docs/smoothing.md), and that result
/// is kept when it succeeds.
SmoothingOutcome SmoothTrajectory(const Problem& problem, const DdpResult& seed,
                                  const SmoothingControls& controls = {});

}  // namespace owb
