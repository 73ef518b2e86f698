// How the checker reads a trajectory between its samples (docs/checker.md, "Sampling"):
// linear in q between consecutive samples (the heading along the wrapped difference; the DDP
// trajectory's continuous form of problem.md §5); for a smoothed trajectory (with qd) the arm
// joints use the cubic Hermite interpolant of (q, qd), which reproduces the smoother's
// piecewise-cubic spline exactly because every waypoint time (knot) is a sample time. Base
// coordinates are linear between samples (`turn_in_place`: the smoothed base is piecewise
// linear with its knots at sample times), or, for a smoothed trajectory with `arc`, on the
// circular arc through the two samples with the heading linear in time (problem.md §4 item 9:
// two consecutive samples lie on one waypoint interval's arc, and so does every point between
// them). Not a Hermite of (q, qd): qd is the outgoing value at a velocity jump (problem.md §7),
// which a Hermite interpolant would misread at the end of each interval.
#pragma once

#include <string>
#include <vector>

#include "problem/problem.hpp"
#include "problem/result.hpp"
#include "robot/robot_kinematics.hpp"

namespace owb::check {

/// Empty when `traj` is well formed for `problem` (sizes, finite values, strictly increasing
/// times covering the task's [t_0, t_{N-1}], joint names); otherwise what is wrong.
std::string ValidateTrajectory(const Problem& problem, const Trajectory& traj);

/// The continuous trajectory the checker judges. The Trajectory must outlive it.
class Interpolant {
 public:
  /// hermite_arm: the arm joints between samples from the cubic Hermite of (q, qd) (smoothed
  /// trajectories; needs qd), else linear (DDP trajectories, also when written with qd: a
  /// linear interpolation's qd jumps at the waypoints). arc_base: the base on arcs between
  /// samples (smoothed trajectories with `arc`), else linear.
  Interpolant(const Trajectory& traj, bool hermite_arm, bool arc_base = false);

  /// q(t) and q̇(t) of the interpolant (t clamped to the sampled range).
  void Evaluate(double t, Q* q, Q* qd) const;
  [[nodiscard]] bool HermiteArm() const { return hermite_; }

 private:
  const Trajectory& traj_;
  bool hermite_ = false;
  bool arc_ = false;
};

/// One dense sample: its time and the waypoint interval it lies in (i: in (t_{i-1}, t_i],
/// i = 0 for t_0 itself); `waypoint` ≥ 0 when t is a waypoint time.
struct DenseSample {
  double t = 0.0;
  int interval = 0;
  int waypoint = -1;
};

/// The dense sampling: every sample time of `traj` in [t_0, t_{N-1}], every waypoint time and
/// samples_per_interval uniform points per waypoint interval, sorted, duplicates (1e-12 s)
/// merged.
std::vector<DenseSample> DenseTimes(const Problem& problem, const Trajectory& traj,
                                    int samples_per_interval);

/// The sample grid of the discrete checks (rolling, secant velocities): the waypoint times
/// when `waypoints_only`, else the trajectory's samples in [t_0, t_{N-1}] and the waypoint
/// times.
std::vector<DenseSample> GridTimes(const Problem& problem, const Trajectory& traj,
                                   bool waypoints_only);

}  // namespace owb::check
