// The independent trajectory checker (issue 5 item 4; docs/checker.md). Given a problem and
// any trajectory (t, q[, qd, qdd]), it recomputes on a dense sampling every quantity that
// problem.md §4–§6 constrains — TCP at and between the waypoints, joint and base limits,
// rolling, self and environment collision, forbidden areas, the shadow at the end — and both
// costs of §5, with the comparison rule v ≤ L·(1+1e-9)+1e-12. It shares the kinematics
// (robot/robot_kinematics.hpp) and nothing of the planner's constraint code.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "problem/problem.hpp"
#include "problem/result.hpp"

namespace owb {

/// How a trajectory is judged: a DDP trajectory (lattice tolerances: velocities and
/// accelerations at the waypoint level, the TCP between waypoints for information only) or a
/// smoothed one (dense limits, the TCP between waypoints binding).
enum class TrajectoryKind : std::uint8_t {
  kAuto,  ///< kDdp when the trajectory has no qd, else kSmoothed
  kDdp,
  kSmoothed,
};
const char* TrajectoryKindName(TrajectoryKind k);

struct CheckOptions {
  int samples_per_interval = 20;  ///< dense samples per waypoint interval, ≥ 1
  TrajectoryKind kind = TrajectoryKind::kAuto;
  /// Whether the TCP distance from the task between waypoints (≤ tcp_tolerance) is binding;
  /// default: binding for kSmoothed, information for kDdp.
  std::optional<bool> tcp_between_binding;
  /// For kDdp: false splits the collision rows (self, environment, ground) into the waypoints'
  /// (binding) and rows `<row>_between` for the dense samples between them (information): the
  /// DDP's collision constraints hold at the waypoints (problem.md §4), and CheckPlanResult
  /// judges an optimal plan's DDP trajectory so, the smoothed trajectory being the one to run.
  /// Default (unset or true): every dense sample binding in the one row.
  std::optional<bool> collision_between_binding;
  double waypoint_position_tolerance = 1e-6;     ///< m, TCP at the waypoints
  double waypoint_orientation_tolerance = 1e-6;  ///< rad, TCP at the waypoints (and q3)
  int max_violations_per_constraint = 20;        ///< listed per constraint; the table counts all
};

/// The state of one row of the table.
enum class RowStatus : std::uint8_t {
  kPass,           ///< every evaluation meets the limit
  kFail,           ///< some evaluation breaks it
  kOff,            ///< switched off (planner.constraints) or skipped (sun below the horizon)
  kInfo,           ///< reported, not binding
  kNotApplicable,  ///< nothing to evaluate (no obstacles, no sun, ...)
};
const char* RowStatusName(RowStatus s);

/// One constraint (or reported quantity) of the table: its worst evaluation.
struct CheckRow {
  std::string constraint;  ///< e.g. "joint_velocity", "environment_collision"
  std::string unit;        ///< "m", "rad/s", ...
  bool upper = true;       ///< value ≤ limit (true) or value ≥ limit (false)
  RowStatus status = RowStatus::kNotApplicable;
  double worst = std::numeric_limits<double>::quiet_NaN();  ///< the value closest to (or
                                                            ///< farthest past) its limit
  double limit = std::numeric_limits<double>::quiet_NaN();  ///< the limit of that evaluation
  double t = std::numeric_limits<double>::quiet_NaN();      ///< s, where
  std::string where;  ///< joint / body pair / obstacle of the worst value
  std::int64_t evaluations = 0;
  std::int64_t violations = 0;  ///< evaluations that break the limit
};

struct CheckReport {
  CheckVerdict verdict;                         ///< "pass" or "fail" and the listed violations
  TrajectoryKind kind = TrajectoryKind::kAuto;  ///< as judged (never kAuto)
  std::vector<CheckRow> rows;
  std::int64_t dense_samples = 0;
  bool has_discrete_cost = false;  ///< for kDdp
  Cost discrete_cost;              ///< rectangle rule on the waypoint samples (problem.md §5)
  Cost continuous_cost;            ///< Gauss–Legendre on the interpolant
  std::vector<std::string> notes;  ///< e.g. "sun below the horizon: shadow skipped"
  std::string input_error;         ///< non-empty when the trajectory is malformed

  /// The row called `constraint`, or nullptr.
  [[nodiscard]] const CheckRow* Row(std::string_view constraint) const;
};

/// Every check of the table on `traj`. A malformed trajectory yields verdict "fail", one
/// violation "trajectory" and input_error set.
CheckReport AnalyzeTrajectory(const Problem& problem, const Trajectory& traj,
                              const CheckOptions& options = {});

/// The verdict of AnalyzeTrajectory.
CheckVerdict CheckTrajectory(const Problem& problem, const Trajectory& traj,
                             const CheckOptions& options = {});

/// Recomputed against written cost, one line of the cost comparison.
struct CostComparison {
  std::string name;  ///< e.g. "ddp.cost.total"
  double recomputed = 0.0;
  double written = 0.0;
  double relative_difference = 0.0;  ///< |recomputed - written| / max(|written|, 1e-12)
  double tolerance = 0.0;            ///< flagged above it
  bool flagged = false;
};

/// Both trajectories of a result, checked, and the costs written in it compared.
struct PlanCheckReport {
  bool has_ddp = false;
  CheckReport ddp;  ///< kDdp
  bool has_smoothed = false;
  CheckReport smoothed;  ///< kSmoothed when status optimal, kDdp when ddp_only
  std::vector<CostComparison> costs;
  CheckVerdict verdict;  ///< fail when any trajectory fails or a cost comparison is flagged
};

/// Tolerances of the cost comparison (relative).
struct CostTolerances {
  double ddp_discrete = 1e-9;    ///< the DDP's discrete costs: the same sums, rounding only
  double ddp_continuous = 1e-9;  ///< Gauss–Legendre on the same linear interpolation
  double smoothed = 1e-6;        ///< the smoother integrates its spline, we the samples' Hermite
};

/// The whole result: result.ddp.trajectory by AnalyzeDdpOfPlan, result.smoothed.trajectory as
/// smoothed when the status is optimal and as a DDP trajectory otherwise, and every written
/// cost against the recomputed one.
PlanCheckReport CheckPlanResult(const Problem& problem, const PlanResult& result,
                                const CheckOptions& options = {},
                                const CostTolerances& tolerances = {});
/// The same, with the DDP trajectory's report already computed (AnalyzeTrajectory of
/// result.ddp.trajectory, kind kDdp, with `options`): the planner analyses it once. For an
/// optimal plan a failed report is taken again by AnalyzeDdpOfPlan.
PlanCheckReport CheckPlanResult(const Problem& problem, const PlanResult& result,
                                const CheckReport& ddp_report, const CheckOptions& options = {},
                                const CostTolerances& tolerances = {});

/// The DDP trajectory of a result (kind kDdp): for an optimal plan with its collisions judged
/// at the waypoints only (CheckOptions::collision_between_binding = false; the smoothed
/// trajectory is the one to run, and it is judged on every sample), else every sample binding.
CheckReport AnalyzeDdpOfPlan(const Problem& problem, const PlanResult& result,
                             const CheckOptions& options = {});

/// The report as an aligned text table (one line per row, violations listed after it).
std::string FormatCheckReport(const CheckReport& report, std::string_view title);

}  // namespace owb
