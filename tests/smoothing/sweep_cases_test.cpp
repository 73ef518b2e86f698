// Smoothing cases found by the random sweep (tools/sweep/random_sweep.py, 2026-12-20), each a
// plan that used to end ddp_only with a feasible, cheaper smoothed trajectory within reach:
// - the Newton start (docs/smoothing.md, "Newton start"): when the limited-memory solve does not
//   converge, the stage solves again from the seed with the finite-difference Hessian, within a
//   budget of its own that is not the caller's time limit;
// - the rectangle footprint's forbidden rows keep the perimeter 2·kSweepInflation clear, the
//   margin of the path test that validates them (docs/smoothing.md, "Geometry rows").
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "check/checker.hpp"
#include "ddp/ddp_solver.hpp"
#include "ddp/node_checks.hpp"
#include "io/scenario_reader.hpp"
#include "smoothing/smoothing.hpp"
#include "smoothing/smoothing_ipopt.hpp"
#include "smoothing/smoothing_nlp.hpp"
#include "smoothing_fixture.hpp"

namespace owb {
namespace {

// A scenario of tests/data/smoothing/ with its DDP plan (1 thread), smoothed; the outcome must
// succeed, cost less than the seed and pass the independent checker.
SmoothingOutcome SmoothSweepCase(const std::string& file) {
  Problem p;
  std::string error;
  EXPECT_TRUE(
      ReadScenarioFile(std::string(OWB_SOURCE_DIR) + "/tests/data/smoothing/" + file, &p, &error))
      << error;
  const NodeChecks checks(p);
  const DdpOutcome ddp = SolveDdp(p, checks, DdpControls{});
  EXPECT_EQ(ddp.status, PlanStatus::kOptimal) << ddp.message;
  SmoothingOutcome out = SmoothTrajectory(p, ddp.result, test::TestControls());
  EXPECT_TRUE(out.success) << out.smoothed.solver.status << ": " << out.smoothed.solver.message;
  if (!out.success) return out;
  EXPECT_LT(out.smoothed.cost_continuous.total, out.seed_cost.total);
  test::ExpectCheckerPasses(p, out.smoothed.trajectory);
  return out;
}

// Sweep seed 162: three waypoints, the TCP beside the rover, free ends. L-BFGS reaches a
// feasible point cheaper than the seed by iteration ~200, then its dual infeasibility oscillates
// around 1e-6 (tol 1e-8) until the 500-iteration cap; the plan used to be ddp_only. Newton steps
// converge in about 20 iterations.
TEST(NewtonStart, ConvergesWhereTheLimitedMemoryStartDoesNot) {
  const SmoothingOutcome out = SmoothSweepCase("lbfgs_stall.json");
  ASSERT_TRUE(out.success);
  EXPECT_EQ(out.smoothed.solver.status, "Solve_Succeeded");
  // The premise: the limited-memory start alone fails here (if it converges one day, pick
  // another scenario from the sweep for this test).
  EXPECT_NE(
      out.smoothed.solver.message.find("limited-memory start ended Maximum_Iterations_Exceeded"),
      std::string::npos)
      << out.smoothed.solver.message;
  EXPECT_NE(out.smoothed.solver.message.find("solved by the Newton start"), std::string::npos);
}

// Sweep seed 173: rectangle footprint beside a forbidden polygon. With the perimeter points kept
// only 1e-6 m clear (the point footprint's clearance), the optimum pressed the rover against the
// polygon and the validation's path test, which grows the envelope by kSweepInflation, rejected
// interval 4 ("forbidden_area"): ddp_only.
TEST(RectangleFootprint, ForbiddenRowsKeepThePathTestsMargin) {
  EXPECT_EQ(ForbiddenClearance(Footprint::kRectangle), 2.0 * kSweepInflation);
  EXPECT_EQ(ForbiddenClearance(Footprint::kPoint), kForbiddenClearance);
  const SmoothingOutcome out = SmoothSweepCase("rectangle_near_forbidden.json");
  ASSERT_TRUE(out.success);
  EXPECT_TRUE(out.smoothed.solver.message.empty()) << out.smoothed.solver.message;
}

// The budget stops a solve with a status of its own: the caller's time limit is not reported.
TEST(NewtonStart, BudgetStopsASolveWithoutCallingItTheTimeLimit) {
  const Problem p = test::LineProblem(6);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, test::LineBases(6), &seed));
  const SmoothingNlp nlp(p, seed);
  IpoptRunOptions opt;
  opt.hessian = SmoothingHessian::kFiniteDifference;
  opt.budget = std::chrono::steady_clock::now();
  const IpoptRun run = RunIpopt(nlp, nlp.StartPoint(), opt);
  EXPECT_TRUE(run.budget_exceeded);
  EXPECT_FALSE(run.time_limit);
  EXPECT_FALSE(run.converged);
  EXPECT_EQ(run.status, "Budget_Exceeded");
  // Without a budget the same solve converges.
  opt.budget = std::chrono::steady_clock::time_point::max();
  const IpoptRun free_run = RunIpopt(nlp, nlp.StartPoint(), opt);
  EXPECT_TRUE(free_run.converged) << free_run.status << ": " << free_run.message;
  EXPECT_FALSE(free_run.budget_exceeded);
}

}  // namespace
}  // namespace owb
