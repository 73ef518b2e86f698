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

TEST(CheckCli, ExitCodes) {
  Problem problem;
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(kScenario, &problem, &error)) << error;
  PlanControls controls;
  controls.threads = 1;
  const PlanResult plan = Plan(problem, controls);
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
  PlanControls controls;
  controls.threads = 1;
  const PlanResult plan = Plan(problem, controls);
  ASSERT_EQ(plan.status, PlanStatus::kOptimal) << plan.message;
  PlanResult back;
  ASSERT_TRUE(ReadResultFile(Write(plan, "check_cli_arc.json"), &back, &error)) << error;
  const PlanCheckReport report = CheckPlanResult(problem, back);
  EXPECT_EQ(report.verdict.verdict, "pass");
  for (const CostComparison& c : report.costs) {
    EXPECT_NEAR(c.recomputed, c.written, 1e-12 * std::max(1.0, std::abs(c.written))) << c.name;
  }
}

}  // namespace
}  // namespace owb
