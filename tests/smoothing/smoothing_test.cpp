// The optimal interpolation stage end to end (problem.md §6): convergence on a straight-line
// task from a hand-made feasible seed, the waypoints met to 1e-6, cost no higher than the seed,
// a perturbed seed, both base models, the time limit, cancellation, determinism over threads,
// the output sampling of §7, and an honest failure when the solution breaks a limit.
#include "smoothing/smoothing.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "check/checker.hpp"
#include "cost/trajectory_cost.hpp"
#include "smoothing/smoothing_ipopt.hpp"
#include "smoothing/smoothing_nlp.hpp"
#include "smoothing/smoothing_validate.hpp"
#include "smoothing_fixture.hpp"

namespace owb {
namespace {

/// TCP error at every waypoint time of the output trajectory.
void ExpectWaypointsMet(const Problem& p, const Trajectory& tr) {
  for (const Waypoint& w : p.task.waypoints) {
    const auto it =
        std::find_if(tr.t.begin(), tr.t.end(), [&](double t) { return std::abs(t - w.t) < 1e-12; });
    ASSERT_NE(it, tr.t.end()) << "waypoint time " << w.t << " not sampled";
    const Q& q = tr.q[static_cast<std::size_t>(it - tr.t.begin())];
    const Eigen::Isometry3d X = TcpPose(p.robot, q);
    EXPECT_LE((X.translation() - w.p).norm(), 1e-6);
    EXPECT_LE(Eigen::AngleAxisd(w.quat.toRotationMatrix().transpose() * X.linear()).angle(), 1e-6);
    EXPECT_NEAR(q[5], w.q3, 1e-6);
  }
}

TEST(Smoothing, StraightLineFromAFeasibleSeed) {
  const Problem p = test::LineProblem(8);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, test::LineBases(8), &seed));
  const SmoothingOutcome out = SmoothTrajectory(p, seed, test::TestControls());
  std::printf("N=8: %d iterations, %.4f s total, %.4f s solver, %.4f s in evaluations, %d rows\n",
              out.stats.iterations, out.stats.time_total_s, out.stats.time_solver_s,
              out.stats.time_evaluations_s, out.stats.constraints);
  ASSERT_TRUE(out.success) << out.smoothed.solver.status << ": " << out.smoothed.solver.message;
  EXPECT_EQ(out.smoothed.solver.status, "Solve_Succeeded");
  EXPECT_TRUE(out.violations.empty());
  ExpectWaypointsMet(p, out.smoothed.trajectory);
  const Cost seed_cost = LinearContinuousCost(p, seed.trajectory);
  EXPECT_NEAR(out.seed_cost.total, seed_cost.total, 1e-12);
  EXPECT_LE(out.smoothed.cost_continuous.total, seed_cost.total);
  EXPECT_GT(out.stats.iterations, 0);
  EXPECT_GT(out.stats.time_evaluations_s, 0.0);

  // Output sampling (problem.md §7): grid at 10 Hz ∪ waypoint times, rest to rest.
  const Trajectory& tr = out.smoothed.trajectory;
  EXPECT_EQ(tr.t.size(), 71u);  // 7 s at 10 Hz, both ends included
  EXPECT_EQ(tr.joint_names.size(), 10u);
  for (int a = 3; a < 10; ++a) {
    EXPECT_NEAR(tr.qd.front()[a], 0.0, 1e-9);
    EXPECT_NEAR(tr.qd.back()[a], 0.0, 1e-9);
  }
  for (std::size_t k = 1; k < tr.t.size(); ++k) EXPECT_GT(tr.t[k], tr.t[k - 1]);
}

// planner.base_acceleration: the stage bounds the change of the signed path speed and of the
// heading rate at every interior waypoint (the checker's rule). With a tiny a_max the optimum
// without those rows changes the base speed at some waypoint by more; with them the result
// passes the checker's base_acceleration rows.
TEST(Smoothing, BaseAccelerationRowsMeetTheCheckersRule) {
  Problem p = test::LineProblem(8);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, test::LineBases(8), &seed));
  p.robot.base.a_max = 2e-3;
  p.robot.base.alpha_max = 2e-3;
  p.planner.base_acceleration = true;
  const auto judge = [&](const Trajectory& tr, const char* row) {
    CheckOptions co;
    co.kind = TrajectoryKind::kSmoothed;
    const CheckReport r = AnalyzeTrajectory(p, tr, co);
    const CheckRow* found = r.Row(row);
    return found != nullptr ? found->status : RowStatus::kNotApplicable;
  };
  Problem free_base = p;
  free_base.planner.base_acceleration = false;
  const SmoothingOutcome off = SmoothTrajectory(free_base, seed, test::TestControls());
  ASSERT_TRUE(off.success) << off.smoothed.solver.message;
  EXPECT_EQ(judge(off.smoothed.trajectory, "base_acceleration"), RowStatus::kFail)
      << "the rows would not bind";

  const SmoothingOutcome on = SmoothTrajectory(p, seed, test::TestControls());
  ASSERT_TRUE(on.success) << on.smoothed.solver.status << ": " << on.smoothed.solver.message;
  EXPECT_EQ(judge(on.smoothed.trajectory, "base_acceleration"), RowStatus::kPass);
  EXPECT_EQ(judge(on.smoothed.trajectory, "base_heading_acceleration"), RowStatus::kPass);
  EXPECT_GE(on.smoothed.cost_continuous.total, off.smoothed.cost_continuous.total);
}

TEST(Smoothing, PerturbedFeasibleSeedCostsNoMore) {
  const Problem p = test::LineProblem(10);
  std::vector<BasePose2> bases = test::LineBases(10);
  for (int i = 1; i < 10; ++i) bases[i].x += 0.03 * std::sin(1.3 * i);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, bases, &seed));
  const SmoothingOutcome out = SmoothTrajectory(p, seed, test::TestControls());
  ASSERT_TRUE(out.success) << out.smoothed.solver.status << ": " << out.smoothed.solver.message;
  ExpectWaypointsMet(p, out.smoothed.trajectory);
  EXPECT_LE(out.smoothed.cost_continuous.total, LinearContinuousCost(p, seed.trajectory).total);
  // Both terms of the paper's result fall here too: the base no longer jerks back and forth.
  EXPECT_LT(out.smoothed.cost_continuous.snv, out.seed_cost.snv);
}

// The NLP of the shadow fallback (SmoothingGeometry::fix_last, used when a rover body shades
// the target): the last waypoint's configuration stays the seed's, which the DDP checked, while
// the rest is optimised to a trajectory that passes the validation and costs less.
TEST(Smoothing, FixLastKeepsTheSeedsLastConfigurationAndOptimisesTheRest) {
  constexpr int kN = 10;
  const Problem p = test::LineProblem(kN);
  std::vector<BasePose2> bases = test::LineBases(kN);
  for (int i = 1; i < kN; ++i) bases[i].x += 0.03 * std::sin(1.3 * i);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, bases, &seed));
  SmoothingGeometry g;
  g.fix_last = true;
  g.elastic_tcp = 10.0;
  const SmoothingNlp nlp(p, seed, g);
  SmoothingGeometry free_g = g;
  free_g.fix_last = false;
  const SmoothingNlp free_end(p, seed, free_g);
  // The last waypoint's pose and q3 rows are constants with its configuration fixed.
  EXPECT_EQ(nlp.ConstraintCount(), free_end.ConstraintCount() - 7);

  const IpoptRun run = RunIpopt(nlp, nlp.StartPoint(), IpoptRunOptions{});
  ASSERT_TRUE(run.converged) << run.status << ": " << run.message;
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(run.x[3 * (kN - 1) + r], nlp.StartPoint()[3 * (kN - 1) + r]) << "base " << r;
  }
  Q q_end{};
  nlp.Sample(run.x.data(), kN - 1, p.task.waypoints.back().t, &q_end, nullptr, nullptr);
  for (int a = 0; a < kDof; ++a) EXPECT_NEAR(q_end[a], seed.trajectory.q.back()[a], 1e-12) << a;

  const ValidationReport report = ValidateSmoothed(p, nlp, run.x, g);
  EXPECT_TRUE(report.violations.empty())
      << report.violations.front().constraint << ": " << report.violations.front().detail;
  EXPECT_LE(nlp.Penalty(run.x.data()), 1e-6);
  const Cost seed_cost = LinearContinuousCost(p, seed.trajectory);
  const Cost smoothed = nlp.CostParts(run.x.data());
  EXPECT_LT(smoothed.total, seed_cost.total);
  // Something other than the end moved: the interior base poses are optimised.
  double moved = 0.0;
  for (std::size_t i = 1; i + 1 < bases.size(); ++i) {
    moved = std::max(moved, std::abs(run.x[3 * i] - bases[i].x));
  }
  EXPECT_GT(moved, 1e-4);
}

TEST(Smoothing, ArcModel) {
  Problem p = test::LineProblem(8);
  p.planner.base_motion = BaseMotion::kArc;
  p.planner.allow_reverse = false;
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, test::LineBases(8), &seed));
  const SmoothingOutcome out = SmoothTrajectory(p, seed, test::TestControls());
  ASSERT_TRUE(out.success) << out.smoothed.solver.status << ": " << out.smoothed.solver.message;
  ExpectWaypointsMet(p, out.smoothed.trajectory);
  EXPECT_LE(out.smoothed.cost_continuous.total, out.seed_cost.total);
}

TEST(Smoothing, TimeLimitIsHonoured) {
  // 20 waypoints: the limit is checked every Ipopt iteration, and one iteration (MUMPS) must
  // itself stay well below 100 ms, also on a loaded test machine.
  const Problem p = test::LineProblem(20);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, test::LineBases(20), &seed));
  SmoothingControls c = test::TestControls();
  c.time_limit_s = 0.05;
  const auto t0 = std::chrono::steady_clock::now();
  const SmoothingOutcome out = SmoothTrajectory(p, seed, c);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(out.success);
  EXPECT_TRUE(out.time_limit);
  EXPECT_EQ(out.smoothed.solver.status, "User_Requested_Stop");
  // A loose bound: the 100 ms reaction figure belongs in a benchmark, not in a timed test
  // (the suite also runs under the sanitizers and on a loaded machine). This only proves the
  // stage stopped at the limit instead of running its full iteration budget. The margin scales
  // under the sanitizers (OWB_TEST_TIME_SCALE, tests/CMakeLists.txt; 1 otherwise).
  EXPECT_LT(wall, c.time_limit_s + 2.0 * OWB_TEST_TIME_SCALE)
      << "solver " << out.stats.time_solver_s << " s, stage " << out.stats.time_total_s << " s";
}

TEST(Smoothing, CancelFlagAndProgressCallback) {
  const Problem p = test::LineProblem(6);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, test::LineBases(6), &seed));
  std::atomic<bool> cancel{true};
  SmoothingControls c = test::TestControls();
  c.cancel = &cancel;
  SmoothingOutcome out = SmoothTrajectory(p, seed, c);
  EXPECT_FALSE(out.success);
  EXPECT_TRUE(out.cancelled);

  SmoothingControls c2 = test::TestControls();
  int calls = 0;
  c2.progress = [&](double f) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    return ++calls < 3;
  };
  out = SmoothTrajectory(p, seed, c2);
  EXPECT_FALSE(out.success);
  EXPECT_TRUE(out.cancelled);
  EXPECT_EQ(calls, 3);
}

TEST(Smoothing, SameResultForOneAndTwoThreads) {
  const Problem p = test::LineProblem(8);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, test::LineBases(8), &seed));
  SmoothingControls c1 = test::TestControls();
  SmoothingControls c2 = test::TestControls();
  c2.threads = 2;
  const SmoothingOutcome a = SmoothTrajectory(p, seed, c1);
  const SmoothingOutcome b = SmoothTrajectory(p, seed, c2);
  ASSERT_EQ(a.smoothed.trajectory.q.size(), b.smoothed.trajectory.q.size());
  EXPECT_EQ(a.smoothed.cost_continuous.total, b.smoothed.cost_continuous.total);
  EXPECT_EQ(a.stats.iterations, b.stats.iterations);
  for (std::size_t k = 0; k < a.smoothed.trajectory.q.size(); ++k) {
    EXPECT_EQ(a.smoothed.trajectory.q[k], b.smoothed.trajectory.q[k]);
  }
}

// Ipopt's Initialize() reads ./ipopt.opt, whose options override the stage's; the stage must
// ignore such a file in the caller's working directory. (Each test runs in its own process
// under ctest, so the chdir stays inside this test.)
TEST(Smoothing, IgnoresAnIpoptOptFileInTheWorkingDirectory) {
  const Problem p = test::LineProblem(8);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, test::LineBases(8), &seed));
  const SmoothingOutcome reference = SmoothTrajectory(p, seed, test::TestControls());
  ASSERT_TRUE(reference.success) << reference.smoothed.solver.message;
  ASSERT_GT(reference.stats.iterations, 2);

  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("owb_ipopt_opt_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "max_iter 1\ntol 1e-1\n";
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  const SmoothingOutcome out = SmoothTrajectory(p, seed, test::TestControls());
  std::filesystem::current_path(before);
  std::filesystem::remove_all(dir);

  EXPECT_TRUE(out.success) << out.smoothed.solver.message;
  EXPECT_EQ(out.stats.iterations, reference.stats.iterations);
  EXPECT_EQ(out.smoothed.cost_continuous.total, reference.smoothed.cost_continuous.total);
}

TEST(Smoothing, ValidationCatchesABrokenLimit) {
  // A trajectory that breaks a joint velocity limit must be reported, whatever its origin.
  const Problem p = test::LineProblem(5);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, test::LineBases(5), &seed));
  const SmoothingNlp nlp(p, seed);
  std::vector<double> x = nlp.StartPoint();
  x[nlp.ControlIndex(3, 0)] += 4.0;  // a1 swings by far more than 85°/s allows
  const ValidationReport r = ValidateSmoothed(p, nlp, x, {});
  bool velocity = false;
  for (const Violation& v : r.violations) velocity = velocity || v.constraint == "joint_velocity";
  EXPECT_TRUE(velocity);
  EXPECT_FALSE(r.violations.empty());
}

TEST(Smoothing, InvalidSeedIsAnOutcomeNotAnException) {
  const Problem p = test::LineProblem(4);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, test::LineBases(4), &seed));
  seed.trajectory.q.pop_back();
  const SmoothingOutcome out = SmoothTrajectory(p, seed, test::TestControls());
  EXPECT_FALSE(out.success);
  EXPECT_EQ(out.smoothed.solver.status, "Invalid_Problem_Definition");
}

}  // namespace
}  // namespace owb
