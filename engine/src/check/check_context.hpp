// Internals of the checker shared by its parts: the comparison rule of problem.md, one row of
// the table being filled, and the sampled trajectory every part reads.
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "check/check_sampling.hpp"
#include "check/checker.hpp"
#include "robot/robot_kinematics.hpp"

namespace owb::check {

/// problem.md: v meets an upper limit L when v ≤ L·(1 + 1e-9) + 1e-12 (|L| for negative L,
/// so that the rule always widens the limit).
inline bool MeetsUpper(double v, double limit) {
  return v <= limit + 1e-9 * std::abs(limit) + 1e-12;
}
/// The same rule for a lower limit (v ≥ L, e.g. a distance ≥ collision_margin).
inline bool MeetsLower(double v, double limit) {
  return v >= limit - 1e-9 * std::abs(limit) - 1e-12;
}

/// One row of the table being filled: every evaluation is Add()ed; the worst is the one with
/// the least slack (limit - value for upper limits). Violations are listed only when the row
/// is binding (mode kPass), at most max_violations_per_constraint of them.
class TableRow {
 public:
  /// mode: kPass (binding), kOff (switched off: evaluated, not binding), kInfo.
  TableRow(CheckReport* report, const CheckOptions& options, std::string constraint,
           std::string unit, bool upper, RowStatus mode);
  TableRow(const TableRow&) = delete;
  TableRow& operator=(const TableRow&) = delete;
  ~TableRow();  ///< writes the row into its slot of the report

  /// One evaluation against the row's sense; a NaN limit (information rows) ranks by value.
  void Add(double value, double limit, double t, std::string_view where) {
    Add(value, limit, t, where, default_upper_);
  }
  /// One evaluation with its own sense (joint positions have both bounds).
  void Add(double value, double limit, double t, std::string_view where, bool upper);

 private:
  CheckReport* report_;
  std::size_t slot_;  ///< the row's place in the table: the order of construction
  int cap_;
  RowStatus mode_;
  bool default_upper_;
  CheckRow row_;
  double worst_slack_ = std::numeric_limits<double>::infinity();
};

/// Binding mode of a switchable constraint.
inline RowStatus ModeOf(bool switched_on) {
  return switched_on ? RowStatus::kPass : RowStatus::kOff;
}

/// The sampled trajectory: the interpolant at every dense sample, and at the grid of the
/// discrete checks.
struct Sampled {
  const Problem& problem;
  const Trajectory& traj;
  const CheckOptions& options;
  TrajectoryKind kind;
  Interpolant interpolant;
  std::vector<DenseSample> dense;
  std::vector<Q> dense_q;
  std::vector<Q> dense_qd;
  std::vector<DenseSample> grid;  ///< waypoints (kDdp) or samples ∪ waypoints (kSmoothed)
  std::vector<Q> grid_q;
  std::vector<Q> waypoint_q;  ///< q at each waypoint time

  Sampled(const Problem& p, const Trajectory& t, const CheckOptions& o, TrajectoryKind k);
};

/// TCP at and between the waypoints, q3.
void CheckTask(const Sampled& s, CheckReport* report);
/// Arm position, velocity, acceleration limits; base speed, heading rate, acceleration.
void CheckLimits(const Sampled& s, CheckReport* report);
/// Rolling (lateral motion) and reverse driving.
void CheckRolling(const Sampled& s, CheckReport* report);
/// Self and environment collision (obstacles and ground).
void CheckCollision(const Sampled& s, CheckReport* report);
/// Forbidden areas along the base path (point, and rectangle footprint when set).
void CheckForbidden(const Sampled& s, CheckReport* report);
/// Shadow at the final time.
void CheckShadow(const Sampled& s, CheckReport* report);

/// Joint names for the table ("a1".."a7", "base_x", ...).
const std::string& JointName(const Problem& problem, int j);

}  // namespace owb::check
