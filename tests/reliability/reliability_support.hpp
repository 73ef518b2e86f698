// Helpers of the reliability tests (issue 8): small scenarios built as JSON (so every case also
// goes through the reader), a plan, and the properties every outcome must have whatever the
// input: no NaN anywhere in a returned trajectory or cost, and a plan reported optimal or
// ddp_only that passes the independent checker.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "check/checker.hpp"
#include "io/scenario_reader.hpp"
#include "planner/planner.hpp"

namespace owb::reliability {

/// A waypoint {t, p, quat_wxyz, q3}.
inline nlohmann::json WaypointJson(double t, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                                   double q3) {
  return {{"t", t},
          {"p", {p.x(), p.y(), p.z()}},
          {"quat_wxyz", {q.w(), q.x(), q.y(), q.z()}},
          {"q3", q3}};
}

/// The frame of tiny_lattice_line: a coarse lattice (0.2 m, 8 headings) over a 1.2 m square
/// region, smoothing off; callers fill task.waypoints and change what they test.
inline nlohmann::json TinyScenario(double x0 = 0.0, double y0 = 0.0) {
  return {{"format", "optiwb-scenario/1"},
          {"name", "reliability"},
          {"task", {{"waypoints", nlohmann::json::array()}}},
          {"planner",
           {{"lattice",
             {{"xy_step", 0.2},
              {"heading_step", 0.8},
              {"region", {{"x", {x0 - 0.4, x0 + 0.8}}, {"y", {y0 - 0.6, y0 + 0.6}}}}}},
            {"smoothing", {{"enabled", false}}}}}};
}

inline const Eigen::Quaterniond kDown{0.0, 0.0, 1.0, 0.0};  // the tiny scenarios' TCP orientation

/// TinyScenario with a TCP line along x at `times` (z 0.8 m, pointing down), `step` m apart.
inline nlohmann::json LineScenario(const std::vector<double>& times, double x0 = 0.0,
                                   double y0 = 0.0, double step = 0.1) {
  nlohmann::json j = TinyScenario(x0, y0);
  for (std::size_t i = 0; i < times.size(); ++i) {
    j["task"]["waypoints"].push_back(WaypointJson(
        times[i], Eigen::Vector3d(x0 + 1.0 + step * static_cast<double>(i), y0, 0.8), kDown, 0.0));
  }
  return j;
}

/// Controls with `threads` worker threads and no time limit (a loaded machine must not turn a
/// test into a time-limit case).
inline PlanControls Threads(int threads) {
  PlanControls c;
  c.threads = threads;
  c.time_limit_s = 0.0;
  return c;
}

/// Reads `j` (asserting success) into *p.
inline void Read(const nlohmann::json& j, Problem* p) {
  std::string error;
  ASSERT_TRUE(ReadScenarioString(j.dump(), "", p, &error)) << error;
}

inline bool AllFinite(const Trajectory& traj) {
  for (double t : traj.t) {
    if (!std::isfinite(t)) return false;
  }
  for (const auto* series : {&traj.q, &traj.qd, &traj.qdd}) {
    for (const auto& row : *series) {
      for (double v : row) {
        if (!std::isfinite(v)) return false;
      }
    }
  }
  return true;
}

inline bool Finite(const Cost& c) {
  return std::isfinite(c.total) && std::isfinite(c.tv) && std::isfinite(c.snv);
}

inline std::string FirstViolation(const CheckVerdict& v) {
  if (v.violations.empty()) return "?";
  const Violation& f = v.violations.front();
  return f.constraint + " at t " + std::to_string(f.t) + " " + f.detail;
}

/// Violations of the DDP trajectory (judged as kDdp) at the waypoint times. The DDP enforces
/// every node constraint of problem.md §4 at the waypoints only, so its linear interpolation may
/// break a clearance between waypoints (docs/reliability.md, "DDP between waypoints"), but never
/// at a waypoint.
inline std::vector<Violation> DdpViolationsAtWaypoints(const Problem& p, const Trajectory& ddp) {
  CheckOptions options;
  options.kind = TrajectoryKind::kDdp;
  options.max_violations_per_constraint = 1 << 20;
  std::vector<Violation> at;
  for (const Violation& v : CheckTrajectory(p, ddp, options).violations) {
    for (const Waypoint& w : p.task.waypoints) {
      if (std::abs(v.t - w.t) <= 1e-12) at.push_back(v);
    }
  }
  return at;
}

/// True when the DDP trajectory (kDdp) has any checker violation (then all between waypoints).
inline bool DdpFailsBetweenWaypoints(const Problem& p, const Trajectory& ddp) {
  CheckOptions options;
  options.kind = TrajectoryKind::kDdp;
  return CheckTrajectory(p, ddp, options).verdict != "pass";
}

/// The properties of every plan, whatever the input: finite numbers in whatever is returned; a
/// plan reported optimal whose smoothed trajectory passes the independent checker
/// (CheckPlanResult: dense limits and the written costs); a DDP trajectory that meets every
/// constraint at the waypoints; for ddp_only, the verdict written in the result equal to the
/// checker's. Anything else must come with a reason. `what` names the case in messages.
inline void ExpectSound(const Problem& p, const PlanResult& r, const std::string& what) {
  SCOPED_TRACE(what);
  if (r.has_ddp) {
    EXPECT_TRUE(AllFinite(r.ddp.trajectory)) << "NaN/inf in the DDP trajectory";
    EXPECT_TRUE(Finite(r.ddp.cost)) << "NaN/inf in the DDP cost";
    EXPECT_TRUE(Finite(r.ddp.cost_continuous)) << "NaN/inf in the DDP continuous cost";
  }
  if (r.has_smoothed) {
    EXPECT_TRUE(AllFinite(r.smoothed.trajectory)) << "NaN/inf in the smoothed trajectory";
    EXPECT_TRUE(Finite(r.smoothed.cost_continuous)) << "NaN/inf in the smoothed cost";
  }
  if (r.status == PlanStatus::kOptimal || r.status == PlanStatus::kDdpOnly) {
    ASSERT_TRUE(r.has_ddp);
    ASSERT_TRUE(r.has_smoothed);
    const std::vector<Violation> at = DdpViolationsAtWaypoints(p, r.ddp.trajectory);
    EXPECT_TRUE(at.empty()) << "the DDP breaks " << at.front().constraint << " at waypoint time "
                            << at.front().t << " (" << at.front().detail << ")";
    const PlanCheckReport report = CheckPlanResult(p, r);
    for (const CostComparison& c : report.costs) {
      EXPECT_FALSE(c.flagged) << c.name << ": recomputed " << c.recomputed << ", written "
                              << c.written;
    }
    if (r.status == PlanStatus::kOptimal) {
      EXPECT_EQ(r.check.verdict, "pass") << "the planner's own verdict";
      ASSERT_TRUE(report.has_smoothed);
      EXPECT_EQ(report.smoothed.kind, TrajectoryKind::kSmoothed);
      EXPECT_EQ(report.smoothed.verdict.verdict, "pass")
          << "optimal, but the checker says: " << FirstViolation(report.smoothed.verdict);
    } else {
      EXPECT_EQ(r.check.verdict, report.smoothed.verdict.verdict)
          << "ddp_only: the written verdict is not the checker's";
    }
  } else {
    EXPECT_FALSE(r.has_ddp);
    EXPECT_FALSE(r.message.empty()) << "status " << PlanStatusName(r.status) << " without a reason";
  }
}

}  // namespace owb::reliability
