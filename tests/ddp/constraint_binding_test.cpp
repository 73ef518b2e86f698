// Every constraint is binding: planned with it switched off, the DDP plan violates it; with it
// on, the plan meets it and the optimum is higher. Judged by the independent checker
// (engine/src/check), which shares no constraint code with the planner. On analog1_paper for
// the constraints the paper's task makes binding (forbidden areas, shadow, environment and self
// collision, joint limits, rolling); on one small scenario per constraint (scenarios/bind_*,
// tools/make_scenarios/make_small_scenarios.py) for all of them, including arm velocity and
// acceleration and the base limits, which analog1_paper does not bind (docs/ddp.md).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "check/checker.hpp"
#include "ddp/ddp_solver.hpp"
#include "ddp/lattice.hpp"
#include "ddp/node_checks.hpp"
#include "tiny_problems.hpp"

namespace owb {
namespace {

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
  const char* scenario;
  const char* name;
  bool ConstraintSwitches::*flag;
  std::vector<const char*> rows;  ///< checker rows that the constraint governs
};

// The plan of a scenario with every constraint on, computed once per scenario.
const DdpOutcome& PlanAllOn(const std::string& scenario, const Problem& full) {
  static std::map<std::string, DdpOutcome> plans;
  auto it = plans.find(scenario);
  if (it == plans.end()) it = plans.emplace(scenario, PlanDdp(full)).first;
  return it->second;
}

class ConstraintBinding : public testing::TestWithParam<Binding> {};

TEST_P(ConstraintBinding, OffViolatesOnMeets) {
  const Binding b = GetParam();
  const Problem full = test::LoadScenario(b.scenario);
  const DdpOutcome& on = PlanAllOn(b.scenario, full);
  ASSERT_EQ(on.status, PlanStatus::kOptimal) << on.message;
  for (const char* row : b.rows) {
    EXPECT_EQ(Judge(full, on, row), RowStatus::kPass) << b.name << " on: " << row;
  }

  Problem relaxed = full;
  relaxed.planner.constraints.*(b.flag) = false;
  const DdpOutcome off = PlanDdp(relaxed);
  ASSERT_EQ(off.status, PlanStatus::kOptimal) << off.message;
  for (const char* row : b.rows) {
    EXPECT_EQ(Judge(full, off, row), RowStatus::kFail)
        << b.name << " off: the plan should break " << row;
  }
  EXPECT_LT(off.dp_cost, on.dp_cost) << "switching a binding constraint off lowers the optimum";
}

// The small scenarios are built for one constraint each: with every constraint on, their plan
// passes the whole checker (waypoints, limits, collisions on the dense samples), not only the
// constraint's own row.
class SmallBindingScenario : public testing::TestWithParam<Binding> {};

TEST_P(SmallBindingScenario, PlanWithEverythingOnPassesTheChecker) {
  const Binding b = GetParam();
  const Problem full = test::LoadScenario(b.scenario);
  const DdpOutcome& on = PlanAllOn(b.scenario, full);
  ASSERT_EQ(on.status, PlanStatus::kOptimal) << on.message;
  CheckOptions o;
  o.kind = TrajectoryKind::kDdp;
  const CheckReport r = AnalyzeTrajectory(full, on.result.trajectory, o);
  EXPECT_EQ(r.verdict.verdict, "pass") << FormatCheckReport(r, b.scenario);
}

using C = ConstraintSwitches;

const Binding kAnalog1[] = {
    {"analog1_paper", "forbidden_areas", &C::forbidden_areas, {"forbidden_area"}},
    {"analog1_paper", "shadow", &C::shadow, {"shadow"}},
    {"analog1_paper",
     "environment_collision",
     &C::environment_collision,
     {"environment_collision"}},
    {"analog1_paper", "self_collision", &C::self_collision, {"self_collision"}},
    {"analog1_paper", "joint_limits", &C::joint_limits, {"joint_position"}},
    {"analog1_paper", "rolling", &C::rolling, {"rolling_lateral", "rolling_turn_in_place"}},
};

const Binding kSmall[] = {
    {"bind_joint_limits", "joint_limits", &C::joint_limits, {"joint_position"}},
    {"bind_self_collision", "self_collision", &C::self_collision, {"self_collision"}},
    {"bind_velocity", "velocity", &C::velocity, {"joint_velocity"}},
    {"bind_acceleration", "acceleration", &C::acceleration, {"joint_acceleration"}},
    {"bind_base_speed", "base_speed", &C::base_limits, {"base_speed"}},
    {"bind_turn_rate", "turn_rate", &C::base_limits, {"base_heading_rate"}},
    {"bind_rolling", "rolling", &C::rolling, {"rolling_lateral", "rolling_turn_in_place"}},
};

// reverse_drive: the TCP backs away faster than the rover could turn round, so the optimal plan
// drives backwards (a translation with negative longitudinal displacement), passes the checker,
// and without allow_reverse the task is infeasible.
TEST(ReverseDrive, ThePlanReversesAndWithoutReverseItIsInfeasible) {
  Problem p = test::LoadScenario("reverse_drive");
  ASSERT_TRUE(p.planner.allow_reverse);
  const DdpOutcome on = PlanDdp(p);
  ASSERT_EQ(on.status, PlanStatus::kOptimal) << on.message;
  CheckOptions o;
  o.kind = TrajectoryKind::kDdp;
  const CheckReport r = AnalyzeTrajectory(p, on.result.trajectory, o);
  EXPECT_EQ(r.verdict.verdict, "pass") << FormatCheckReport(r, "reverse_drive");
  const auto& q = on.result.trajectory.q;
  int backwards = 0;
  for (std::size_t i = 1; i < q.size(); ++i) {
    const double along = std::cos(q[i - 1][2]) * (q[i][0] - q[i - 1][0]) +
                         std::sin(q[i - 1][2]) * (q[i][1] - q[i - 1][1]);
    backwards += along < -1e-9 ? 1 : 0;
  }
  EXPECT_GT(backwards, 0) << "no interval drives backwards";

  p.planner.allow_reverse = false;
  const DdpOutcome off = PlanDdp(p);
  EXPECT_EQ(off.status, PlanStatus::kInfeasible) << off.message;
  // Dead by its transitions; the waypoints after it are still counted (problem.md §7).
  const int dead = off.diagnostics.first_dead_waypoint;
  ASSERT_GE(dead, 1);
  ASSERT_EQ(off.diagnostics.layers.size(), p.task.waypoints.size());
  EXPECT_GT(off.diagnostics.layers[dead].feasible, 0);
  for (std::size_t i = dead; i < off.diagnostics.layers.size(); ++i) {
    EXPECT_EQ(off.diagnostics.layers[i].waypoint, static_cast<int>(i));
    EXPECT_EQ(off.diagnostics.layers[i].reachable, 0) << i;
  }
}

// Base acceleration (planner.base_acceleration, off by default) on analog1_paper: the optimum
// without it reverses the base at waypoints 30 and 31 (0.18 m/s forward to 0.18 m/s back, a
// change of 0.365 m/s² against a_max = 0.3); with it the plan meets the checker's signed-speed
// rule. The DDP once compared unsigned path speeds, so a reversal at constant speed passed it.
TEST(BaseAcceleration, BindsOnAnalog1PaperAndThePlanMeetsTheSignedSpeedRule) {
  Problem on = test::LoadScenario("analog1_paper");
  on.planner.base_acceleration = true;
  const DdpOutcome with = PlanDdp(on);
  ASSERT_EQ(with.status, PlanStatus::kOptimal) << with.message;
  for (const char* row : {"base_acceleration", "base_heading_acceleration"}) {
    EXPECT_EQ(Judge(on, with, row), RowStatus::kPass) << row;
  }
  Problem off = on;
  off.planner.base_acceleration = false;
  const DdpOutcome without = PlanDdp(off);
  ASSERT_EQ(without.status, PlanStatus::kOptimal) << without.message;
  EXPECT_EQ(Judge(on, without, "base_acceleration"), RowStatus::kFail);
  EXPECT_LT(without.dp_cost, with.dp_cost);
}

// A move's speed is signed by the direction of travel along the model's reference heading.
TEST(BaseAcceleration, MoveSpeedIsNegativeWhenReversing) {
  Problem p = test::LoadScenario("analog1_paper");
  const BaseRules r = MakeBaseRules(p);
  const BaseMove fwd = EvaluateMove(r, 0.0, 0.0, 0.0, 0.2, 0.0, 0.0, 1.0);
  const BaseMove back = EvaluateMove(r, 0.0, 0.0, 0.0, -0.2, 0.0, 0.0, 1.0);
  ASSERT_TRUE(fwd.admissible && back.admissible);
  EXPECT_DOUBLE_EQ(fwd.speed, 0.2);
  EXPECT_DOUBLE_EQ(back.speed, -0.2);
  p.planner.base_motion = BaseMotion::kArc;
  const BaseRules ra = MakeBaseRules(p);
  // An arc from heading π/2 turning by -0.2 rad, driven backwards: h_r = π/2 - 0.1.
  const double h_r = std::numbers::pi / 2 - 0.1;
  const BaseMove arc_back = EvaluateMove(ra, 0.0, 0.0, std::numbers::pi / 2, -0.1 * std::cos(h_r),
                                         -0.1 * std::sin(h_r), std::numbers::pi / 2 - 0.2, 1.0);
  ASSERT_TRUE(arc_back.admissible);
  EXPECT_LT(arc_back.speed, 0.0);
  EXPECT_NEAR(arc_back.speed, -arc_back.path_length, 1e-15);
}

// unreachable_waypoint: waypoint 2 has no candidate; waypoint 3 after it still gets its counts,
// feasible nodes and none reachable.
TEST(InfeasibleDiagnostics, EveryWaypointIsCountedAfterTheDeadOne) {
  const Problem p = test::LoadScenario("unreachable_waypoint");
  const DdpOutcome out = PlanDdp(p);
  ASSERT_EQ(out.status, PlanStatus::kInfeasible) << out.message;
  EXPECT_EQ(out.diagnostics.first_dead_waypoint, 2);
  EXPECT_NE(out.message.find("no candidate"), std::string::npos) << out.message;
  ASSERT_EQ(out.diagnostics.layers.size(), 4U);
  EXPECT_EQ(out.diagnostics.layers[2].candidates, 0);
  const LayerDiagnostics& after = out.diagnostics.layers[3];
  EXPECT_EQ(after.waypoint, 3);
  EXPECT_GT(after.candidates, 0);
  EXPECT_GT(after.feasible, 0);
  EXPECT_EQ(after.reachable, 0);
  EXPECT_EQ(after.candidates, after.no_ik + after.joint_limits + after.forbidden_area +
                                  after.self_collision + after.environment_collision +
                                  after.shadow + after.feasible);
}

std::string Name(const testing::TestParamInfo<Binding>& i) { return std::string(i.param.name); }

INSTANTIATE_TEST_SUITE_P(Analog1, ConstraintBinding, testing::ValuesIn(kAnalog1), Name);
INSTANTIATE_TEST_SUITE_P(Small, ConstraintBinding, testing::ValuesIn(kSmall), Name);
INSTANTIATE_TEST_SUITE_P(Small, SmallBindingScenario, testing::ValuesIn(kSmall), Name);

}  // namespace
}  // namespace owb
