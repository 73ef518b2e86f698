// Cancellation and the time limit (issue 8 item 3, problem.md §7) at many points of a plan, in
// both stages: whatever the point, Plan() returns (no crash, no hang), the status is the one of
// the stage that was cut (DDP: `cancelled` / `time_limit` and no plan; smoothing: `cancelled`
// or `ddp_only` with the uncut DDP trajectory, never a smoothed trajectory claimed solved), or
// the plan finished first with the uncut plan's outcome and is sound. The 100 ms reaction itself is
// measured by bench/cancel_benchmark.cpp, not here (no timed tests).
//
// The points are fractions of the duration of an uncut plan measured first on the same build
// and machine, so they land in the DDP's phases and in the smoothing also under the sanitizers.
// Last, a smoothing stage cancelled while it waits for another stage's Ipopt solve (one solve at
// a time per process) returns before that solve ends.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

#include "../smoothing/smoothing_fixture.hpp"
#include "reliability_support.hpp"
#include "smoothing/smoothing.hpp"

namespace owb::reliability {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kFractions[] = {0.03, 0.15, 0.4, 0.75};

// analog1_paper on the coarse lattice (0.2 m / 0.4 rad) with the shadow off and at most 40 Ipopt
// iterations per round: the plan ends ddp_only, and both stages take a good share of it.
Problem Analog1Coarse() {
  Problem p;
  std::string error;
  const std::string path = std::string(OWB_SOURCE_DIR) + "/scenarios/analog1_paper/scenario.json";
  EXPECT_TRUE(ReadScenarioFile(path, &p, &error)) << error;
  p.planner.lattice.xy_step = 0.2;
  p.planner.lattice.heading_step = 0.4;
  p.planner.rolling_tolerance.reset();
  p.planner.constraints.shadow = false;
  p.planner.smoothing.ipopt.max_iter = 40;  // a short stage: the sweep runs under TSan too
  return p;
}

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

/// Counts of where the runs of a sweep ended.
struct Where {
  int ddp = 0, smoothing = 0, finished = 0;
};

/// What every run of a sweep must look like: cut in the DDP (`why` is "cancelled" or "time
/// limit"), cut in the smoothing, or not cut and then the same outcome as the uncut plan `full`.
void ExpectCutOrFinished(const Problem& p, const PlanResult& full, const PlanResult& r,
                         const std::string& why, Where* where) {
  const bool cancelled = why == "cancelled";
  if (Contains(r.message, "during the DDP")) {
    ++where->ddp;
    EXPECT_EQ(r.status, cancelled ? PlanStatus::kCancelled : PlanStatus::kTimeLimit);
    EXPECT_TRUE(Contains(r.message, why)) << r.message;
    EXPECT_FALSE(r.has_ddp);
    EXPECT_FALSE(r.has_smoothed);
    return;
  }
  if (Contains(r.message,
               cancelled ? "cancelled during smoothing" : "time limit reached during smoothing")) {
    ++where->smoothing;
    EXPECT_EQ(r.status, cancelled ? PlanStatus::kCancelled : PlanStatus::kDdpOnly);
    EXPECT_TRUE(Contains(r.message, "DDP trajectory, linearly interpolated")) << r.message;
    EXPECT_NE(r.smoothed.solver.status, "Solve_Succeeded");
    EXPECT_NE(r.smoothed.solver.status, "Solved_To_Acceptable_Level");
    ASSERT_TRUE(r.has_ddp);
    EXPECT_EQ(r.ddp.trajectory.q, full.ddp.trajectory.q) << "the DDP plan is the uncut one";
    if (r.status == PlanStatus::kDdpOnly) {
      ExpectSound(p, r, "time limit during smoothing");
    } else {
      // Cancelled with the DDP plan kept: the checker's verdict on the DDP trajectory.
      CheckOptions o;
      o.kind = TrajectoryKind::kDdp;
      EXPECT_EQ(r.check.verdict, CheckTrajectory(p, r.ddp.trajectory, o).verdict);
      EXPECT_TRUE(DdpViolationsAtWaypoints(p, r.ddp.trajectory).empty());
    }
    return;
  }
  ++where->finished;  // done before the cut was seen (a loaded machine)
  EXPECT_EQ(r.status, full.status) << r.message;
  EXPECT_EQ(r.message, full.message);
  ExpectSound(p, r, "not cut");
}

/// The uncut plan and its wall time.
PlanResult Full(const Problem& p, const PlanControls& c, double* seconds) {
  const auto t0 = Clock::now();
  PlanResult full = Plan(p, c);
  *seconds = Seconds(Clock::now() - t0);
  EXPECT_TRUE(full.status == PlanStatus::kOptimal || full.status == PlanStatus::kDdpOnly)
      << full.message;
  EXPECT_TRUE(full.has_ddp);
  return full;
}

/// Runs the plan uncut, then once per fraction f of its duration d with `run(controls, f·d)`
/// (which cuts it at that time), and checks every run; `why` names the cut.
void Sweep(int threads, const std::string& why,
           const std::function<PlanResult(const Problem&, PlanControls, double)>& run) {
  const Problem p = Analog1Coarse();
  const PlanControls c = Threads(threads);
  double d = 0.0;
  const PlanResult full = Full(p, c, &d);
  Where where;
  for (const double f : kFractions) {
    SCOPED_TRACE(why + " at " + std::to_string(f) + " of " + std::to_string(d) + " s");
    ExpectCutOrFinished(p, full, run(p, c, f * d), why, &where);
  }
  std::printf("%s: %d in the DDP, %d in smoothing, %d finished first (uncut plan %.2f s)\n",
              why.c_str(), where.ddp, where.smoothing, where.finished, d);
  EXPECT_GT(where.ddp + where.smoothing, 0) << "no run was cut";
}

// The sweeps use 2 threads (the TBB path; the serial twin polls at the same points) and the
// plans that are cut at once both.
TEST(CutPlanSweep, CancelFlagAtFractionsOfThePlan) {
  Sweep(2, "cancelled", [](const Problem& p, PlanControls c, double at_s) {
    std::atomic<bool> cancel{false};
    c.cancel = &cancel;
    std::thread canceller([&] {
      std::this_thread::sleep_for(std::chrono::duration<double>(at_s));
      cancel.store(true);
    });
    PlanResult r = Plan(p, c);
    canceller.join();
    return r;
  });
}

TEST(CutPlanSweep, TimeLimitAtFractionsOfThePlan) {
  Sweep(2, "time limit", [](const Problem& p, PlanControls c, double at_s) {
    c.time_limit_s = at_s;
    return Plan(p, c);
  });
}

class CutPlan : public testing::TestWithParam<int> {};

TEST_P(CutPlan, AlreadyCancelledOrExpiredPlansNothing) {
  const Problem p = Analog1Coarse();
  PlanControls c = Threads(GetParam());
  std::atomic<bool> cancel{true};
  c.cancel = &cancel;
  const PlanResult none;  // never compared: both runs are cut in the DDP
  Where where;
  ExpectCutOrFinished(p, none, Plan(p, c), "cancelled", &where);
  c.cancel = nullptr;
  c.time_limit_s = 1e-9;
  ExpectCutOrFinished(p, none, Plan(p, c), "time limit", &where);
  EXPECT_EQ(where.ddp, 2);
}

INSTANTIATE_TEST_SUITE_P(Threads, CutPlan, testing::Values(1, 2),
                         [](const testing::TestParamInfo<int>& i) {
                           return std::to_string(i.param);
                         });

TEST(CutSmoothing, CancelWhileWaitingForAnotherStagesIpoptSolve) {
  // Ipopt solves one at a time in a process (MUMPS's global state, smoothing_ipopt.cpp): a stage
  // waiting for another stage's solve must still see its cancel flag. A holds the solver (its
  // progress callback, called from inside Ipopt's iterations, waits until B has returned); B is
  // cancelled after it started. When the wait did not poll the flag, B returned only after A's
  // solve, i.e. only once A's wait below had given up.
  const Problem p = test::LineProblem(6);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, test::LineBases(6), &seed));
  std::atomic<bool> a_in_ipopt{false};
  std::atomic<bool> b_returned{false};
  bool a_saw_b = false;
  std::thread a([&] {
    SmoothingControls c = test::TestControls();
    c.progress = [&](double) {
      a_in_ipopt = true;
      const auto give_up = Clock::now() + std::chrono::seconds(120);
      while (!b_returned && Clock::now() < give_up) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      a_saw_b = b_returned;
      return false;  // A is cancelled once B is done
    };
    SmoothTrajectory(p, seed, c);
  });
  while (!a_in_ipopt) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::atomic<bool> cancel_b{false};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // B is waiting by then
    cancel_b = true;
  });
  SmoothingControls cb = test::TestControls();
  cb.cancel = &cancel_b;
  const SmoothingOutcome b = SmoothTrajectory(p, seed, cb);
  b_returned = true;
  canceller.join();
  a.join();
  EXPECT_TRUE(b.cancelled);
  EXPECT_FALSE(b.success);
  EXPECT_EQ(b.smoothed.solver.status, "User_Requested_Stop");
  EXPECT_TRUE(a_saw_b) << "B returned only after A's solve had ended";
}

}  // namespace
}  // namespace owb::reliability
