// The smoothing stage on the reference scenario (scenarios.md, analog1_paper) seeded by its
// DDP plan. analog1_paper's shadow binds at the last waypoint, and with it the stage does not
// converge (docs/smoothing.md: the plan is then ddp_only); with the shadow switched off for the
// smoothing, the stage must succeed, pass the independent checker, lower both cost terms and
// keep its golden cost (scenarios/analog1_paper/golden.json, "smoothed_shadow_off").
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "check/checker.hpp"
#include "ddp/ddp_solver.hpp"
#include "ddp/node_checks.hpp"
#include "io/scenario_reader.hpp"
#include "smoothing/smoothing.hpp"
#include "smoothing_fixture.hpp"

namespace owb {
namespace {

// Relative tolerance of the golden smoothed cost: Ipopt's path depends on the last bits of
// every evaluation, so a libm or compiler change may move the optimum slightly.
constexpr double kGoldenTolerance = 1e-6;

TEST(SmoothingScenario, Analog1PaperWithoutTheShadowPassesTheCheckerAndLowersBothTerms) {
  const std::string dir = std::string(OWB_SOURCE_DIR) + "/scenarios/analog1_paper/";
  Problem p;
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(dir + "scenario.json", &p, &error)) << error;
  const NodeChecks checks(p);
  DdpControls dc;
  dc.threads = 2;
  const DdpOutcome ddp = SolveDdp(p, checks, dc);
  ASSERT_EQ(ddp.status, PlanStatus::kOptimal) << ddp.message;

  Problem q = p;
  q.planner.constraints.shadow = false;
  SmoothingControls sc = test::TestControls();
  sc.threads = 2;
  const SmoothingOutcome out = SmoothTrajectory(q, ddp.result, sc);
  ASSERT_TRUE(out.success) << out.smoothed.solver.status << ": " << out.smoothed.solver.message;

  CheckOptions co;
  co.kind = TrajectoryKind::kSmoothed;
  const CheckReport report = AnalyzeTrajectory(q, out.smoothed.trajectory, co);
  EXPECT_EQ(report.verdict.verdict, "pass") << FormatCheckReport(report, "smoothed");
  const Cost& c = out.smoothed.cost_continuous;
  EXPECT_LT(c.total, ddp.result.cost_continuous.total);
  EXPECT_LT(c.tv, ddp.result.cost_continuous.tv);
  EXPECT_LT(c.snv, ddp.result.cost_continuous.snv);
  // The checker's own quadrature of the sampled trajectory agrees with the stage's cost.
  EXPECT_NEAR(report.continuous_cost.total, c.total, 1e-3 * c.total);

  std::ifstream in(dir + "golden.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json golden = nlohmann::json::parse(in);
  ASSERT_TRUE(golden.contains("smoothed_shadow_off"));
  const auto& g = golden["smoothed_shadow_off"]["cost_continuous"];
  const auto near = [](double got, double want) {
    return std::abs(got - want) <= kGoldenTolerance * std::max(1.0, std::abs(want));
  };
  EXPECT_TRUE(near(c.total, g["total"])) << c.total;
  EXPECT_TRUE(near(c.tv, g["tv"])) << c.tv;
  EXPECT_TRUE(near(c.snv, g["snv"])) << c.snv;
}

}  // namespace
}  // namespace owb
