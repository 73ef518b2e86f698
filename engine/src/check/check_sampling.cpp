// The checker's interpolant and sample grids (problem.md §5 continuous form, §7 sample times;
// docs/checker.md).
#include "check/check_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace owb::check {
namespace {

constexpr double kSameTime = 1e-12;  // s

bool AllFinite(const std::array<double, 10>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// Tags times with their waypoint interval and waypoint index.
std::vector<DenseSample> Tag(const Problem& problem, std::vector<double> times) {
  const auto& wps = problem.task.waypoints;
  std::sort(times.begin(), times.end());
  std::vector<DenseSample> out;
  out.reserve(times.size());
  std::size_t i = 0;  // waypoint index: first waypoint with t_i ≥ t - kSameTime
  for (double t : times) {
    if (!out.empty() && t - out.back().t <= kSameTime) continue;
    while (i + 1 < wps.size() && wps[i].t < t - kSameTime) ++i;
    DenseSample s;
    s.interval = static_cast<int>(i);
    if (std::abs(wps[i].t - t) <= kSameTime) {
      s.t = wps[i].t;
      s.waypoint = static_cast<int>(i);
    } else {
      s.t = t;
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace

std::string ValidateTrajectory(const Problem& problem, const Trajectory& traj) {
  const auto& wps = problem.task.waypoints;
  if (wps.size() < 2) return "task: fewer than 2 waypoints";
  const std::size_t n = traj.t.size();
  if (n < 2) return "trajectory: fewer than 2 samples";
  if (traj.q.size() != n) return "trajectory.q: not one row per sample time";
  if (!traj.qd.empty() && traj.qd.size() != n) return "trajectory.qd: not one row per sample";
  if (!traj.qdd.empty() && traj.qdd.size() != n) return "trajectory.qdd: not one row per sample";
  if (!traj.qdd.empty() && traj.qd.empty()) return "trajectory.qdd given without qd";
  if (!traj.joint_names.empty()) {
    if (traj.joint_names.size() != 10) return "trajectory.joint_names: not 10 names";
    for (std::size_t j = 0; j < 10; ++j) {
      if (traj.joint_names[j] != problem.robot.joint_names[j]) {
        return "trajectory.joint_names[" + std::to_string(j) + "]: '" + traj.joint_names[j] +
               "' where '" + problem.robot.joint_names[j] + "' is expected";
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(traj.t[k]) || !AllFinite(traj.q[k]) ||
        (!traj.qd.empty() && !AllFinite(traj.qd[k])) ||
        (!traj.qdd.empty() && !AllFinite(traj.qdd[k]))) {
      return "trajectory sample " + std::to_string(k) + ": not a finite number";
    }
    if (k > 0 && !(traj.t[k] > traj.t[k - 1])) {
      return "trajectory.t[" + std::to_string(k) + "]: times not strictly increasing";
    }
  }
  if (traj.t.front() > wps.front().t + 1e-9 || traj.t.back() < wps.back().t - 1e-9) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "trajectory: samples span [%.9g, %.9g] s, not the task's [%.9g, %.9g] s",
                  traj.t.front(), traj.t.back(), wps.front().t, wps.back().t);
    return buf;
  }
  return "";
}

Interpolant::Interpolant(const Trajectory& traj, bool hermite_arm, bool arc_base)
    : traj_(traj), hermite_(hermite_arm && !traj.qd.empty()), arc_(arc_base) {}

void Interpolant::Evaluate(double t, Q* q, Q* qd) const {
  const std::vector<double>& ts = traj_.t;
  const std::size_t n = ts.size();
  std::size_t k = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
  k = std::clamp<std::size_t>(k, 1, n - 1) - 1;  // interval [k, k+1]
  const double dt = ts[k + 1] - ts[k];
  const double s = std::clamp((t - ts[k]) / dt, 0.0, 1.0);
  const auto& q0 = traj_.q[k];
  const auto& q1 = traj_.q[k + 1];
  for (int j = 0; j < kDof; ++j) {
    const double dq = j == 2 ? kern::WrapAngle(q1[j] - q0[j]) : q1[j] - q0[j];
    if (hermite_ && j >= 3) {
      const double m0 = traj_.qd[k][j] * dt;
      const double m1 = traj_.qd[k + 1][j] * dt;
      const double s2 = s * s;
      const double s3 = s2 * s;
      (*q)[j] = (2 * s3 - 3 * s2 + 1) * q0[j] + (s3 - 2 * s2 + s) * m0 +
                (-2 * s3 + 3 * s2) * q1[j] + (s3 - s2) * m1;
      (*qd)[j] = ((6 * s2 - 6 * s) * q0[j] + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * q1[j] +
                  (3 * s2 - 2 * s) * m1) /
                 dt;
    } else {
      (*q)[j] = s == 1.0 ? q1[j] : q0[j] + s * dq;
      (*qd)[j] = dq / dt;
    }
  }
  if (arc_) {
    // The circle through samples k and k+1 with the heading h0 + 2δs (δ: half the wrapped
    // heading change), at constant speed: the chord d turned by δ(s - 1) and scaled by
    // sin(δs)/sin δ gives p(s) - p0, and ṗ = (δ/sin δ)·R(δ(2s - 1))·d/Δt (straight: δ → 0).
    const double delta = 0.5 * kern::WrapAngle(q1[2] - q0[2]);
    const bool straight = std::abs(delta) < 1e-9;
    const double dx = q1[0] - q0[0];
    const double dy = q1[1] - q0[1];
    const double g = straight ? s : std::sin(delta * s) / std::sin(delta);
    const double rate = straight ? 1.0 : delta / std::sin(delta);
    const double a = delta * (s - 1.0);
    const double b = delta * (2.0 * s - 1.0);
    if (s < 1.0) {  // at s = 1 the sample itself
      (*q)[0] = q0[0] + g * (std::cos(a) * dx - std::sin(a) * dy);
      (*q)[1] = q0[1] + g * (std::sin(a) * dx + std::cos(a) * dy);
    }
    (*qd)[0] = rate * (std::cos(b) * dx - std::sin(b) * dy) / dt;
    (*qd)[1] = rate * (std::sin(b) * dx + std::cos(b) * dy) / dt;
  }
}

std::vector<DenseSample> DenseTimes(const Problem& problem, const Trajectory& traj,
                                    int samples_per_interval) {
  const auto& wps = problem.task.waypoints;
  const int m = std::max(1, samples_per_interval);
  std::vector<double> times;
  for (double t : traj.t) {
    if (t >= wps.front().t - kSameTime && t <= wps.back().t + kSameTime) times.push_back(t);
  }
  for (std::size_t i = 0; i < wps.size(); ++i) {
    times.push_back(wps[i].t);
    if (i == 0) continue;
    const double t0 = wps[i - 1].t;
    const double dt = wps[i].t - t0;
    for (int j = 1; j < m; ++j) times.push_back(t0 + dt * j / m);
  }
  return Tag(problem, std::move(times));
}

std::vector<DenseSample> GridTimes(const Problem& problem, const Trajectory& traj,
                                   bool waypoints_only) {
  const auto& wps = problem.task.waypoints;
  std::vector<double> times;
  times.reserve(wps.size() + (waypoints_only ? 0 : traj.t.size()));
  for (const Waypoint& w : wps) times.push_back(w.t);
  if (!waypoints_only) {
    for (double t : traj.t) {
      if (t >= wps.front().t - kSameTime && t <= wps.back().t + kSameTime) times.push_back(t);
    }
  }
  return Tag(problem, std::move(times));
}

}  // namespace owb::check
