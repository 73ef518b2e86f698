// `optiwb check SCENARIO RESULT` end to end: a plan of `straight_line` written by the result
// writer passes (exit 0); a written cost changed by 1e-8 relative is flagged (exit 1); a
// trajectory moved off the task fails (exit 1); unreadable input is exit 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include "check/checker.hpp"
#include "io/result_writer.hpp"
#include "io/scenario_reader.hpp"
#include "planner/linear_sampling.hpp"
#include "planner/planner.hpp"

namespace owb {
namespace {

const std::string kScenario =
    std::string(OWB_SOURCE_DIR) + "/scenarios/straight_line/scenario.json";

int RunCheck(const std::string& scenario, const std::string& result) {
  const std::string cmd =
      std::string(OWB_OPTIWB) + " check " + scenario + " " + result + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Write(const PlanResult& r, const std::string& name) {
  std::string path = ::testing::TempDir() + name;  // not const: returned
  std::string error;
  EXPECT_TRUE(WriteResultFile(path, r, &error)) << error;
  return path;
}

PlanResult PlanAtOneThread(const Problem& problem) {
  PlanControls controls;
  controls.threads = 1;
  return Plan(problem, controls);
}

TEST(CheckCli, ExitCodes) {
  Problem problem;
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(kScenario, &problem, &error)) << error;
  const PlanResult plan = PlanAtOneThread(problem);
  ASSERT_TRUE(plan.has_ddp) << plan.message;
  EXPECT_EQ(RunCheck(kScenario, Write(plan, "check_cli_ok.json")), 0);

  PlanResult cost = plan;
  cost.ddp.cost.total *= 1.0 + 1e-8;
  EXPECT_EQ(RunCheck(kScenario, Write(cost, "check_cli_cost.json")), 1);

  PlanResult moved = plan;
  for (auto& q : moved.ddp.trajectory.q) q[0] += 0.01;  // the TCP leaves its waypoints
  EXPECT_EQ(RunCheck(kScenario, Write(moved, "check_cli_moved.json")), 1);

  EXPECT_EQ(RunCheck(kScenario, ::testing::TempDir() + "no_such_result.json"), 2);
  EXPECT_EQ(
      RunCheck(::testing::TempDir() + "no_such_scenario.json", Write(plan, "check_cli_ok2.json")),
      2);
}

// With `arc` the smoothed base moves on arcs between the output samples. The checker used to
// read it as linear between them, recomputed I_TV 1.3e-6 relative off the written value, and
// `optiwb check` failed an `optimal` plan whose own verdict was pass (the planner did not
// compare costs). Now the checker follows the arc, and the planner's verdict on a smoothed
// plan is CheckPlanResult's: the plan read back from its file passes with costs equal to 1e-12.
TEST(CheckCli, ArcPlanPassesAsWritten) {
  Problem problem;
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(kScenario, &problem, &error)) << error;
  problem.planner.base_motion = BaseMotion::kArc;
  const Eigen::Vector3d last = problem.task.waypoints.back().p;
  problem.environment.target = Eigen::Vector3d(last.x() + 0.3, last.y() + 0.2, 0.0);
  const PlanResult plan = PlanAtOneThread(problem);
  ASSERT_EQ(plan.status, PlanStatus::kOptimal) << plan.message;
  PlanResult back;
  ASSERT_TRUE(ReadResultFile(Write(plan, "check_cli_arc.json"), &back, &error)) << error;
  const PlanCheckReport report = CheckPlanResult(problem, back);
  EXPECT_EQ(report.verdict.verdict, "pass");
  for (const CostComparison& c : report.costs) {
    EXPECT_NEAR(c.recomputed, c.written, 1e-12 * std::max(1.0, std::abs(c.written))) << c.name;
  }
}

// Random sweep seed 136 (tools/sweep/random_sweep.py): the DDP meets every constraint at the
// waypoints, but its linear interpolation takes wheel_fl 7 mm into obstacle o1 between waypoints
// 0 and 1 (problem.md §4 checks collisions at the waypoints). The smoothed trajectory passes
// everywhere. The plan's check used to fail on the DDP trajectory ("ddp: environment_collision"),
// so the plan was ddp_only and delivered the colliding interpolation. An optimal plan's DDP
// trajectory is now judged at its waypoints, with the samples between them in information
// rows; a ddp_only plan, whose delivered trajectory is that interpolation, is still judged on
// every sample.
TEST(CheckCli, OptimalPlanJudgesItsDdpTrajectoryAtTheWaypoints) {
  const std::string scenario =
      std::string(OWB_SOURCE_DIR) + "/tests/data/check/ddp_collides_between_waypoints.json";
  Problem problem;
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(scenario, &problem, &error)) << error;
  const PlanResult plan = PlanAtOneThread(problem);
  ASSERT_EQ(plan.status, PlanStatus::kOptimal) << plan.message;
  EXPECT_EQ(RunCheck(scenario, Write(plan, "check_cli_between.json")), 0);

  // The premise: the DDP's interpolation collides between the waypoints.
  CheckOptions every;
  every.kind = TrajectoryKind::kDdp;
  const CheckReport strict = AnalyzeTrajectory(problem, plan.ddp.trajectory, every);
  EXPECT_EQ(strict.verdict.verdict, "fail");
  const CheckReport relaxed = AnalyzeDdpOfPlan(problem, plan);
  EXPECT_EQ(relaxed.verdict.verdict, "pass");
  const auto row = std::find_if(relaxed.rows.begin(), relaxed.rows.end(), [](const CheckRow& r) {
    return r.constraint == "environment_collision_between";
  });
  ASSERT_NE(row, relaxed.rows.end());
  EXPECT_EQ(row->status, RowStatus::kInfo);
  EXPECT_GT(row->violations, 0);
  EXPECT_LT(row->worst, 0.0);  // penetration

  // The same DDP trajectory delivered as a ddp_only plan fails.
  PlanResult fallback = plan;
  fallback.status = PlanStatus::kDdpOnly;
  fallback.smoothed.trajectory = SampleLinear(plan.ddp.trajectory, problem.planner.output_rate_hz);
  fallback.smoothed.cost_continuous = plan.ddp.cost_continuous;
  EXPECT_EQ(CheckPlanResult(problem, fallback).verdict.verdict, "fail");
  EXPECT_EQ(RunCheck(scenario, Write(fallback, "check_cli_between_fallback.json")), 1);
}

}  // namespace
}  // namespace owb
