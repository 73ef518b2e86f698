// Small smoothing problems built in code: a straight TCP line in front of a rover that
// translates along its heading (problem.md §6 tests), and seeds made with SolveTaskIk.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "check/checker.hpp"
#include "problem/problem.hpp"
#include "problem/result.hpp"
#include "robot/robot_kinematics.hpp"
#include "smoothing/smoothing.hpp"

namespace owb::test {

/// The stage's controls with its default guard limit (60 s) multiplied by OWB_TEST_TIME_SCALE
/// (tests/CMakeLists.txt: > 1 only under the sanitizers, where a loaded machine can take longer).
inline SmoothingControls TestControls() {
  SmoothingControls c;
  c.time_limit_s *= OWB_TEST_TIME_SCALE;
  return c;
}

/// A comfortable arm configuration reaching forward and down in front of the rover.
inline kern::ArmQ NominalArm() { return {0.0, 0.7, 0.0, -1.3, 0.0, 0.9, 0.0}; }

inline Q Compose(const BasePose2& b, const kern::ArmQ& a) {
  return {b.x, b.y, b.h, a[0], a[1], a[2], a[3], a[4], a[5], a[6]};
}

/// N waypoints, Δt = dt: the TCP of the nominal arm on a base moving along +x at `speed`, with
/// a small vertical wave so that the arm has to move. Target ahead and to the left.
inline Problem LineProblem(int n, double dt = 1.0, double speed = 0.1, double wave = 0.03) {
  Problem p;
  p.name = "line";
  p.robot = MakeAnalog1Iiwa14();
  for (int i = 0; i < n; ++i) {
    const Q q = Compose({speed * dt * i, 0.0, 0.0}, NominalArm());
    const Eigen::Isometry3d X = TcpPose(p.robot, q);
    Waypoint w;
    w.t = dt * i;
    w.p = X.translation() + Eigen::Vector3d(0.0, 0.0, wave * std::sin(0.7 * i));
    w.quat = Eigen::Quaterniond(X.linear());
    w.q3 = 0.0;
    p.task.waypoints.push_back(w);
  }
  p.environment.target = Eigen::Vector3d(4.0, 1.5, 0.0);
  return p;
}

/// Motion kind of each interval from the base poses (turn_in_place or arc model).
inline std::vector<BaseMotionKind> Kinds(const std::vector<BasePose2>& bases, BaseMotion model) {
  std::vector<BaseMotionKind> k = {BaseMotionKind::kStart};
  for (std::size_t i = 1; i < bases.size(); ++i) {
    const bool moves = std::hypot(bases[i].x - bases[i - 1].x, bases[i].y - bases[i - 1].y) > 1e-12;
    const bool turns = std::abs(kern::WrapAngle(bases[i].h - bases[i - 1].h)) > 1e-12;
    if (moves && turns && model == BaseMotion::kArc)
      k.push_back(BaseMotionKind::kArc);
    else if (moves)
      k.push_back(BaseMotionKind::kTranslate);
    else if (turns)
      k.push_back(BaseMotionKind::kRotate);
    else
      k.push_back(BaseMotionKind::kStay);
  }
  return k;
}

/// A seed with the given base poses and the nominal arm (not IK-consistent; for derivative
/// checks only).
inline DdpResult RawSeed(const Problem& p, const std::vector<BasePose2>& bases) {
  DdpResult d;
  for (std::size_t i = 0; i < bases.size(); ++i) {
    d.trajectory.t.push_back(p.task.waypoints[i].t);
    d.trajectory.q.push_back(Compose(bases[i], NominalArm()));
    d.ik_branch.push_back(0);
  }
  d.base_motion = Kinds(bases, p.planner.base_motion);
  return d;
}

/// A feasible seed: at each base pose the IK branch closest to the nominal arm. Returns false
/// when some waypoint has no IK solution.
inline bool IkSeed(const Problem& p, const std::vector<BasePose2>& bases, DdpResult* d) {
  *d = DdpResult{};
  const kern::ArmQ nom = NominalArm();
  for (std::size_t i = 0; i < bases.size(); ++i) {
    const Waypoint& w = p.task.waypoints[i];
    kern::IkSolutions sol;
    const int count =
        SolveTaskIk(p.robot, w.Pose(), w.q3, bases[i].x, bases[i].y, bases[i].h, &sol);
    if (count == 0) return false;
    int best = 0;
    double best_d = 1e300;
    for (int s = 0; s < count; ++s) {
      double dist = 0.0;
      for (int j = 0; j < 7; ++j) dist += (sol.q[s][j] - nom[j]) * (sol.q[s][j] - nom[j]);
      if (dist < best_d) {
        best_d = dist;
        best = s;
      }
    }
    d->trajectory.t.push_back(w.t);
    d->trajectory.q.push_back(Compose(bases[i], sol.q[best]));
    d->ik_branch.push_back(sol.branch[best]);
  }
  d->base_motion = Kinds(bases, p.planner.base_motion);
  return true;
}

/// The base translating along its heading (h = 0) at `speed`, like the task's nominal base.
inline std::vector<BasePose2> LineBases(int n, double dt = 1.0, double speed = 0.1) {
  std::vector<BasePose2> b;
  b.reserve(static_cast<std::size_t>(std::max(n, 0)));
  for (int i = 0; i < n; ++i) b.push_back({speed * dt * i, 0.0, 0.0});
  return b;
}

/// The independent checker judges `t` as a smoothed trajectory of `p`: it must pass.
inline void ExpectCheckerPasses(const Problem& p, const Trajectory& t) {
  CheckOptions co;
  co.kind = TrajectoryKind::kSmoothed;
  const CheckReport report = AnalyzeTrajectory(p, t, co);
  EXPECT_EQ(report.verdict.verdict, "pass") << FormatCheckReport(report, "smoothed");
}

}  // namespace owb::test
