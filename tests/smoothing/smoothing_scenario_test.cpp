// The smoothing stage on the reference scenario (scenarios.md, analog1_paper) seeded by its
// DDP plan. analog1_paper's shadow binds at the last waypoint, and with it the stage does not
// converge (docs/smoothing.md: the plan is then ddp_only); with the shadow switched off for the
// smoothing, the stage must succeed, pass the independent checker, lower both cost terms and
// keep its golden cost (scenarios/analog1_paper/golden.json, "smoothed_shadow_off").
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>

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

const std::string kDir = std::string(OWB_SOURCE_DIR) + "/scenarios/analog1_paper/";

// analog1_paper and its DDP plan at 2 threads.
void PlanAnalog1PaperDdp(Problem* p, DdpOutcome* ddp) {
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(kDir + "scenario.json", p, &error)) << error;
  const NodeChecks checks(*p);
  DdpControls dc;
  dc.threads = 2;
  *ddp = SolveDdp(*p, checks, dc);
  ASSERT_EQ(ddp->status, PlanStatus::kOptimal) << ddp->message;
}

// The change of a variant that moves the sun (degrees).
std::function<void(Problem*)> SunAt(double azimuth_deg, double elevation_deg) {
  return [=](Problem* p) {
    p->environment.sun->azimuth = azimuth_deg * std::numbers::pi / 180.0;
    p->environment.sun->elevation = elevation_deg * std::numbers::pi / 180.0;
  };
}

// A variant of analog1_paper planned with every constraint of the variant (DDP at 2 threads)
// and smoothed at 2 threads; the smoothed trajectory must succeed and pass the checker.
SmoothingOutcome SmoothVariant(const std::function<void(Problem*)>& change, DdpOutcome* ddp) {
  Problem p;
  std::string error;
  EXPECT_TRUE(ReadScenarioFile(kDir + "scenario.json", &p, &error)) << error;
  change(&p);
  const NodeChecks checks(p);
  DdpControls dc;
  dc.threads = 2;
  *ddp = SolveDdp(p, checks, dc);
  EXPECT_EQ(ddp->status, PlanStatus::kOptimal) << ddp->message;
  SmoothingControls sc = test::TestControls();
  sc.threads = 2;
  // Several rounds, each counting its iterations from 0: the reported progress never goes back.
  double last = 0.0;
  int back = 0;
  sc.progress = [&](double f) {
    back += f < last ? 1 : 0;
    last = f;
    return true;
  };
  SmoothingOutcome out = SmoothTrajectory(p, ddp->result, sc);
  EXPECT_EQ(back, 0) << "progress went back";
  EXPECT_TRUE(out.success) << out.smoothed.solver.status << ": " << out.smoothed.solver.message;
  if (out.success) test::ExpectCheckerPasses(p, out.smoothed.trajectory);
  return out;
}

TEST(SmoothingScenario, Analog1PaperWithoutTheShadowPassesTheCheckerAndLowersBothTerms) {
  Problem p;
  DdpOutcome ddp;
  ASSERT_NO_FATAL_FAILURE(PlanAnalog1PaperDdp(&p, &ddp));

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

  std::ifstream in(kDir + "golden.json");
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

// analog1_paper with the sun in the east (azimuth 90°, elevation 30°: the shadow does not bind).
// Round 0 converges, and its TCP stays within the tolerance at the rows' 10 samples per interval
// but leaves it between them (0.0200347 m in interval 27 at t = 26.65 s, which the checker's 20
// samples see). The validation checks 4 × 10 samples, and the repair round tightens that
// interval's rows and solves again: the plan then passes the independent checker. Without the
// repair the planner reported ddp_only ("the smoothed trajectory failed the checker").
TEST(SmoothingScenario, TcpBetweenTheRowsSamplesIsRepairedAndPassesTheChecker) {
  DdpOutcome ddp;
  const SmoothingOutcome out = SmoothVariant(SunAt(90.0, 30.0), &ddp);
  ASSERT_TRUE(out.success);
  EXPECT_GE(out.stats.rounds, 2) << "the first round's TCP was within the tolerance everywhere";
  EXPECT_LT(out.smoothed.cost_continuous.total, ddp.result.cost_continuous.total);
}

// analog1_paper with the shadow off for the whole plan: the DDP then finds a cheaper plan (1.811)
// than with it, and the first start (adaptive barrier) converges to a worse local optimum
// (1.890, costlier than the seed: the stage used to give up, ddp_only). The second start with
// the monotone barrier strategy reaches 1.648, below the seed in both terms.
TEST(SmoothingScenario, SecondStartBeatsTheSeedWhenTheFirstDoesNot) {
  DdpOutcome ddp;
  const SmoothingOutcome out =
      SmoothVariant([](Problem* p) { p->planner.constraints.shadow = false; }, &ddp);
  ASSERT_TRUE(out.success);
  EXPECT_GE(out.stats.rounds, 2);
  const Cost& c = out.smoothed.cost_continuous;
  EXPECT_LT(c.total, ddp.result.cost_continuous.total);
  EXPECT_LT(c.tv, ddp.result.cost_continuous.tv);
  EXPECT_LT(c.snv, ddp.result.cost_continuous.snv);
}

// A low sun from the south-west (215°, 27°): the DDP's last pose is lit, round 0's is not
// (the chassis and a wheel in the ray). The re-solve with the rover's shadow planes keeps the
// target lit and passes the checker, below the DDP's cost. Before the planes, the fallback was
// the DDP's last configuration fixed, and that round kept TCP slack: ddp_only.
TEST(SmoothingScenario, RoverShadowPlanesKeepTheTargetLit) {
  DdpOutcome ddp;
  const SmoothingOutcome out = SmoothVariant(SunAt(215.0, 27.0), &ddp);
  ASSERT_TRUE(out.success) << out.smoothed.solver.message;
  EXPECT_GE(out.stats.rounds, 2) << "round 0 kept the target lit by itself";
  const Cost& c = out.smoothed.cost_continuous;
  EXPECT_LT(c.total, ddp.result.cost_continuous.total);
}

// With the shadow on, round 0's chassis shades the target; the re-solve with the rover's shadow
// planes and then the one with the DDP's last configuration fixed are locally infeasible
// (docs/smoothing.md): their restoration phases stall and are stopped then, well before the
// iteration cap (the fixed end used to run into it: 568 iterations, about 9 s), and the outcome
// says so.
TEST(SmoothingScenario, Analog1PaperWithTheShadowStopsAStalledRestoration) {
  Problem p;
  DdpOutcome ddp;
  ASSERT_NO_FATAL_FAILURE(PlanAnalog1PaperDdp(&p, &ddp));

  SmoothingControls sc = test::TestControls();
  sc.threads = 2;
  // About 250 Ipopt iterations: 17 s alone on a slow host, over 60 s beside a parallel build.
  // The guard limit must not decide this test's outcome.
  sc.time_limit_s *= 5.0;
  const SmoothingOutcome out = SmoothTrajectory(p, ddp.result, sc);
  EXPECT_FALSE(out.success);
  EXPECT_EQ(out.smoothed.solver.status, "Restoration_Stalled") << out.smoothed.solver.message;
  const std::string& m = out.smoothed.solver.message;
  EXPECT_NE(m.find("shades the target"), std::string::npos) << m;
  // The message names the body in the ray (round 0's chassis, about 0.2 m deep).
  EXPECT_NE(m.find("(chassis 0."), std::string::npos) << m;
  EXPECT_NE(m.find(" m inside the ray"), std::string::npos) << m;
  EXPECT_NE(m.find("shadow planes"), std::string::npos) << m;
  EXPECT_NE(m.find("restoration phase stalled"), std::string::npos) << m;
  EXPECT_EQ(out.stats.rounds, 3);
  // Round 0 takes about 70 iterations; each stalled re-solve stops after its restoration phase
  // made no progress for 50, far from round 0 + max_iter.
  EXPECT_LT(out.stats.iterations, p.planner.smoothing.ipopt.max_iter);
}

}  // namespace
}  // namespace owb
