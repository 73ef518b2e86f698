// Every constraint of analog1_paper that scenarios.md names is binding: planned with it
// switched off, the plan violates it; with it on, the plan meets it. Judged by the independent
// checker (engine/src/check), which shares no constraint code with the planner.
#include <gtest/gtest.h>

#include <string>

#include "check/checker.hpp"
#include "ddp/ddp_solver.hpp"
#include "ddp/node_checks.hpp"
#include "io/scenario_reader.hpp"

namespace owb {
namespace {

Problem LoadScenario(const std::string& name) {
  Problem p;
  std::string error;
  const std::string path = std::string(OWB_SOURCE_DIR) + "/scenarios/" + name + "/scenario.json";
  EXPECT_TRUE(ReadScenarioFile(path, &p, &error)) << error;
  return p;
}

DdpOutcome PlanDdp(const Problem& p) {
  const NodeChecks checks(p);
  DdpControls c;
  c.threads = 2;
  return SolveDdp(p, checks, c);
}

// The checker's row for `row` on the plan of `planned`, judged against the full `reference`.
RowStatus Judge(const Problem& reference, const DdpOutcome& plan, const std::string& row) {
  CheckOptions o;
  o.kind = TrajectoryKind::kDdp;
  const CheckReport r = AnalyzeTrajectory(reference, plan.result.trajectory, o);
  const CheckRow* found = r.Row(row);
  EXPECT_NE(found, nullptr) << row;
  return found != nullptr ? found->status : RowStatus::kNotApplicable;
}

struct Binding {
  const char* name;
  bool ConstraintSwitches::*flag;
  const char* row;
};

class Analog1Binding : public testing::TestWithParam<Binding> {};

TEST_P(Analog1Binding, OffViolatesOnMeets) {
  const Binding b = GetParam();
  const Problem full = LoadScenario("analog1_paper");
  const DdpOutcome on = PlanDdp(full);
  ASSERT_EQ(on.status, PlanStatus::kOptimal) << on.message;
  EXPECT_EQ(Judge(full, on, b.row), RowStatus::kPass) << b.name << " on";

  Problem relaxed = full;
  relaxed.planner.constraints.*(b.flag) = false;
  const DdpOutcome off = PlanDdp(relaxed);
  ASSERT_EQ(off.status, PlanStatus::kOptimal) << off.message;
  EXPECT_EQ(Judge(full, off, b.row), RowStatus::kFail)
      << b.name << " off: the plan should cross it";
  EXPECT_LT(off.dp_cost, on.dp_cost) << "switching a binding constraint off lowers the optimum";
}

INSTANTIATE_TEST_SUITE_P(
    Scenario, Analog1Binding,
    testing::Values(Binding{"forbidden_areas", &ConstraintSwitches::forbidden_areas,
                            "forbidden_area"},
                    Binding{"shadow", &ConstraintSwitches::shadow, "shadow"},
                    Binding{"environment_collision", &ConstraintSwitches::environment_collision,
                            "environment_collision"}),
    [](const testing::TestParamInfo<Binding>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace owb
