// Smoothing cases found by the random sweep (tools/sweep/random_sweep.py, 2026-12-20), each a
// plan that used to end ddp_only with a feasible, cheaper smoothed trajectory within reach:
// - the Newton start (docs/smoothing.md, "Newton start"): when the limited-memory solve does not
//   converge, the stage solves again from the seed with the finite-difference Hessian, with an
//   iteration cap of its own;
// - the rectangle footprint's forbidden rows keep the perimeter 2·kSweepInflation clear, the
//   margin of the path test that validates them (docs/smoothing.md, "Geometry rows");
// - the forward rows of `arc` without reverse keep ℓ clear of the limit rule's 1e-12 m;
// - the forbidden repair round raises an interval's forbidden clearance where the exact base
//   path entered an area between the rows' samples;
// - the collision repair round raises an interval's collision margin where a pair came inside it
//   between the rows' samples;
// - the denser restart solves again at 10 samples per interval when fewer left the TCP or a
//   collision pair broken between them.
#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include "check/checker.hpp"
#include "collision/collision_model.hpp"
#include "ddp/ddp_solver.hpp"
#include "ddp/node_checks.hpp"
#include "forbidden/forbidden_map.hpp"
#include "io/scenario_reader.hpp"
#include "robot/robot_kinematics.hpp"
#include "smoothing/smoothing.hpp"
#include "smoothing/smoothing_hessian.hpp"
#include "smoothing/smoothing_ipopt.hpp"
#include "smoothing/smoothing_nlp.hpp"
#include "smoothing/smoothing_validate.hpp"
#include "smoothing_fixture.hpp"

namespace owb {
namespace {

// A scenario of tests/data/smoothing/ and its DDP plan (1 thread), which must be optimal.
DdpOutcome LoadSweepCase(const std::string& file, Problem* p) {
  std::string error;
  EXPECT_TRUE(
      ReadScenarioFile(std::string(OWB_SOURCE_DIR) + "/tests/data/smoothing/" + file, p, &error))
      << error;
  const NodeChecks checks(*p);
  DdpOutcome ddp = SolveDdp(*p, checks, DdpControls{});
  EXPECT_EQ(ddp.status, PlanStatus::kOptimal) << ddp.message;
  return ddp;
}

// That case smoothed; the outcome must succeed, cost less than the seed and pass the
// independent checker.
SmoothingOutcome SmoothSweepCase(const std::string& file,
                                 const SmoothingControls& controls = test::TestControls()) {
  Problem p;
  const DdpOutcome ddp = LoadSweepCase(file, &p);
  SmoothingOutcome out = SmoothTrajectory(p, ddp.result, controls);
  EXPECT_TRUE(out.success) << out.smoothed.solver.status << ": " << out.smoothed.solver.message;
  if (!out.success) return out;
  EXPECT_LT(out.smoothed.cost_continuous.total, out.seed_cost.total);
  test::ExpectCheckerPasses(p, out.smoothed.trajectory);
  return out;
}

// A rest-to-rest sweep case: with rest_to_rest on the stage fails and its message says each of
// `says`; with rest_to_rest false the same DDP plan smooths and passes the checker.
void ExpectRestToRestCase(const std::string& file, std::initializer_list<const char*> says) {
  Problem p;
  const DdpOutcome ddp = LoadSweepCase(file, &p);
  ASSERT_EQ(ddp.status, PlanStatus::kOptimal);
  ASSERT_TRUE(p.planner.smoothing.rest_to_rest);
  const SmoothingOutcome out = SmoothTrajectory(p, ddp.result, test::TestControls());
  EXPECT_FALSE(out.success);
  const std::string& m = out.smoothed.solver.message;
  for (const char* s : says) EXPECT_NE(m.find(s), std::string::npos) << s << " in: " << m;
  p.planner.smoothing.rest_to_rest = false;
  const SmoothingOutcome free_ends = SmoothTrajectory(p, ddp.result, test::TestControls());
  EXPECT_TRUE(free_ends.success) << free_ends.smoothed.solver.message;
  if (free_ends.success) test::ExpectCheckerPasses(p, free_ends.smoothed.trajectory);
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

// The Newton start's iteration cap: deterministic (a wall-clock budget made the same plan
// optimal or ddp_only depending on the machine's load: sweep seed 591), about the same work for
// any number of waypoints, never above the scenario's max_iter.
TEST(NewtonStart, IterationCapScalesWithTheWaypoints) {
  EXPECT_EQ(NewtonStartIterations(500, 3), 500);
  EXPECT_EQ(NewtonStartIterations(500, 7), 214);
  EXPECT_EQ(NewtonStartIterations(500, 40), 37);
  EXPECT_EQ(NewtonStartIterations(500, 1000), 20);
  EXPECT_EQ(NewtonStartIterations(40, 3), 40);
  EXPECT_EQ(NewtonStartIterations(10, 1000), 10);
}

// The finite-difference Hessian asks for a stop before each gradient difference, so a cancel or
// a time limit during the Newton start is seen within one gradient evaluation.
TEST(NewtonStart, FdHessianStopsBetweenGradientDifferences) {
  const Problem p = test::LineProblem(6);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, test::LineBases(6), &seed));
  const SmoothingNlp nlp(p, seed);
  FdHessian h(nlp);
  const std::vector<double>& x = nlp.StartPoint();
  const std::vector<double> lambda(static_cast<std::size_t>(nlp.ConstraintCount()), 0.1);
  std::vector<double> values(static_cast<std::size_t>(h.Nonzeros()), -7.0);
  int asked = 0;
  EXPECT_TRUE(h.Values(x.data(), 1.0, lambda.data(), values.data(), [&] {
    ++asked;
    return false;
  }));
  EXPECT_GT(asked, 3);
  const int full = asked;
  asked = 0;
  std::vector<double> stopped(values.size(), -7.0);
  EXPECT_FALSE(
      h.Values(x.data(), 1.0, lambda.data(), stopped.data(), [&] { return ++asked == 3; }));
  EXPECT_EQ(asked, 3);
  EXPECT_LT(asked, full);
  // Without a stop the values are those of the run that was asked and never stopped.
  std::vector<double> plain(values.size(), 0.0);
  EXPECT_TRUE(h.Values(x.data(), 1.0, lambda.data(), plain.data()));
  EXPECT_EQ(plain, values);
}

// A fixed base pose is a constant sample of the forbidden rows' soft minimum and is left out:
// the rectangle's perimeter 7 mm from a polygon at a fixed start pose (the DDP accepts it; the
// rows ask for 1 cm) would otherwise make the row an infeasible constant. The base drives away
// from the polygon, so the interval's other samples are clear by more than 1 cm.
TEST(RectangleFootprint, ForbiddenRowsLeaveAFixedPoseOut) {
  Problem p = test::LineProblem(4);
  p.planner.footprint = Footprint::kRectangle;
  const std::vector<BasePose2> bases = test::LineBases(4, 1.0, 0.15);
  DdpResult seed;
  ASSERT_TRUE(test::IkSeed(p, bases, &seed));
  const Envelope& e = p.robot.envelope;
  const double rear = bases[0].x + e.x_min - 0.007;  // 7 mm behind the rear edge at waypoint 0
  ForbiddenAreas areas;
  areas.polygons.push_back({{rear - 0.3, -0.1}, {rear, -0.1}, {rear, 0.1}, {rear - 0.3, 0.1}});
  const ForbiddenMap map(areas);
  // The footprint point on the rear edge nearest y = 0.
  const std::vector<Eigen::Vector2d> points = FootprintPoints(p);
  int index = -1;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (points[i].x() == e.x_min &&
        (index < 0 || std::abs(points[i].y()) < std::abs(points[index].y()))) {
      index = i;
    }
  }
  ASSERT_GE(index, 0);
  SmoothingGeometry g;
  g.forbidden = &map;
  g.forbidden_rows = {{1, index}};
  const auto row_value = [&](bool fixed_start) {
    Problem q = p;
    if (fixed_start) q.task.start_base = bases[0];
    const SmoothingNlp nlp(q, seed, g);
    std::vector<double> c(static_cast<std::size_t>(nlp.ConstraintCount()));
    std::vector<double> xl(static_cast<std::size_t>(nlp.VariableCount()));
    std::vector<double> xu(xl.size());
    std::vector<double> gl(c.size());
    std::vector<double> gu(c.size());
    nlp.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
    nlp.Constraints(nlp.StartPoint().data(), c.data());
    for (int r = 0; r < nlp.ConstraintCount(); ++r) {
      if (nlp.KindOfRow(r) == RowKind::kForbidden) return std::make_pair(c[r], gl[r]);
    }
    ADD_FAILURE() << "no forbidden row";
    return std::make_pair(0.0, 0.0);
  };
  const auto [free_value, free_lo] = row_value(false);
  const auto [fixed_value, fixed_lo] = row_value(true);
  EXPECT_NEAR(free_lo, kRectangleForbiddenClearance, 1e-4);
  EXPECT_LT(free_value, free_lo);    // the 7 mm sample counts: the seed breaks the row
  EXPECT_GT(fixed_value, fixed_lo);  // left out at the fixed pose: the row is met
}

// Sweep seed 587: `arc` without reverse; the DDP holds the base still in intervals 1 and 2. The
// forward rows (ℓ ≥ 0) came out -1.4e-11 m there, within Ipopt's constraint tolerance and the
// validation's old 1e-6 m, but not the limit rule's 1e-12 m that the checker applies: the plan
// failed its check and was ddp_only. The rows now ask for ℓ ≥ 1e-7 m and the validation
// applies the limit rule.
TEST(ArcModel, ForwardRowsMeetTheLimitRule) {
  const SmoothingOutcome out = SmoothSweepCase("arc_no_reverse_held_still.json");
  ASSERT_TRUE(out.success);
}

// Sweep seed 309: the base stays, the arm moves a little, no target: the cost is the velocity
// energy alone, and a spline from rest to rest costs more than the seed's linear start and stop
// (at least 1.2× for one interval). The stage keeps the seed (problem.md §6), and the message
// says why and what frees the ends; with rest_to_rest false the same task smooths.
TEST(RestToRest, CostlierThanTheSeedSaysWhy) {
  ExpectRestToRestCase("rest_to_rest_costs_more.json",
                       {"costs more than the DDP seed", "rest_to_rest false frees the ends"});
}

// Random sweep --wide seed 4016 (2026-12-24): rest_to_rest, and the task's TCP moves at 0.22 m/s
// over interval 1. The first start stops Infeasible_Problem_Detected with the TCP 2.4 cm off the
// task there, and no restart converges to a validated plan. The message says, once, that
// rest_to_rest holds the arm still at the start (it said so only for a converged start, and
// then once per start); with rest_to_rest false the plan smooths.
TEST(RestToRest, AStartThatStopsSaysWhyOnce) {
  Problem p;
  const DdpOutcome ddp = LoadSweepCase("rest_to_rest_unconverged.json", &p);
  ASSERT_EQ(ddp.status, PlanStatus::kOptimal);
  const SmoothingOutcome out = SmoothTrajectory(p, ddp.result, test::TestControls());
  EXPECT_FALSE(out.success);
  const std::string& m = out.smoothed.solver.message;
  const std::string hint =
      "Infeasible_Problem_Detected; rest_to_rest holds the arm still at the start while the "
      "task's TCP moves at 0.2198812 m/s over interval 1 (rest_to_rest false frees the ends)";
  EXPECT_NE(m.find(hint), std::string::npos) << m;
  EXPECT_EQ(m.find("rest_to_rest holds"), m.rfind("rest_to_rest holds")) << m;
  p.planner.smoothing.rest_to_rest = false;
  const SmoothingOutcome free_ends = SmoothTrajectory(p, ddp.result, test::TestControls());
  EXPECT_TRUE(free_ends.success) << free_ends.smoothed.solver.message;
  if (free_ends.success) test::ExpectCheckerPasses(p, free_ends.smoothed.trajectory);
}

// Random sweep --wide seed 1166: three waypoints, `arc` without reverse. The default L-BFGS
// (initial matrix sᵀy/sᵀs) stops at the iteration cap and the Newton start fails too; L-BFGS with
// the initial matrix scaled by yᵀy/sᵀy converges to a validated plan cheaper than the seed.
// (Until 2026-12-23 this was seed 1067, which the 10 stored L-BFGS pairs now solve at once.)
TEST(NewtonStart, ThenAScaledLimitedMemoryStartWhenItFailsToo) {
  const SmoothingOutcome out = SmoothSweepCase("lbfgs_scaled_restart.json");
  const std::string& m = out.smoothed.solver.message;
  EXPECT_NE(m.find("the Newton start (finite-difference Hessian) did not succeed ("),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("solved by the limited-memory restart with the initial matrix scaled by"),
            std::string::npos)
      << m;
}

// Random sweep --wide seed 1139: the default L-BFGS start's restoration phase stalls (stopped as
// Restoration_Stalled), which gets no Newton start; the scaled restart converges. (Until
// 2026-12-23 this was seed 1288, whose start ended Restoration_Failed with 6 stored L-BFGS pairs;
// with 10 it stops at the iteration cap and the Newton start solves it.)
TEST(NewtonStart, ARestorationFailureGetsTheScaledRestart) {
  const SmoothingOutcome out = SmoothSweepCase("restoration_stalled_restart.json");
  const std::string& m = out.smoothed.solver.message;
  EXPECT_NE(m.find("the limited-memory start ended Restoration_Stalled"), std::string::npos) << m;
  EXPECT_NE(m.find("solved by the limited-memory restart"), std::string::npos) << m;
  EXPECT_EQ(m.find("Newton"), std::string::npos) << m;
}

// Random sweep --wide seed 1116: the task's TCP moves at 0.17 m/s from t_0 (a linear path between
// waypoints, no time law), while rest_to_rest holds the arm still at t_0 and the DDP's base
// translates only in interval 1. The TCP misses its tolerance there (0.0202 vs 0.02 m) and the
// plan is ddp_only; the message says why and what frees the ends, and with them free it smooths.
TEST(RestToRest, TcpMissingItsToleranceOnTheFirstIntervalSaysWhy) {
  ExpectRestToRestCase(
      "rest_to_rest_tcp_start.json",
      {"fails validation: tcp_tolerance 0.020", "(limit 0.02) at t = ", "s (interval 1);",
       "rest_to_rest holds the arm still at the start while the task's TCP moves "
       "at 0.1697186 m/s over interval 1 (rest_to_rest false frees the ends)"});
}

// Random sweep --wide seed 1021: `arc`, rectangle footprint, a polygon beside the path. The
// forbidden rows hold the clearance at their samples, but the optimum's arc on interval 1
// bulged into the polygon between two of them, the validation's exact path test rejected it
// and the plan was ddp_only. The repair round raises that interval's clearance (1e-4 m, then
// ×3 per round) with rows for every footprint point, warm, until the exact path is clear.
TEST(ForbiddenRepair, AnArcThatEntersAnAreaBetweenTheSamplesIsRepaired) {
  const SmoothingOutcome out = SmoothSweepCase("forbidden_arc_bulge.json");
  EXPECT_GE(out.stats.forbidden_repairs, 1);
}

// fuzz_capi_solve (2026-12-23): three waypoints 0.5 s apart, samples_per_interval 2, a 5 mm TCP
// tolerance. The validation checked the TCP on 4 × 2 samples per interval, which hold few of the
// checker's 20: the stage's solution passed, the checker found the TCP 6 µm beyond the
// tolerance at s = 0.65 of interval 2, and the plan was ddp_only. On TcpValidationSamples (20
// here) the validation sees it and the repair round tightens that interval's rows; the result
// passes the checker (SmoothSweepCase), which it does not with 4 × 2 samples.
TEST(SweepCases, TcpValidatedOnTheCheckersSamples) {
  EXPECT_EQ(TcpValidationSamples(2), 20);
  EXPECT_EQ(TcpValidationSamples(6), 40);
  EXPECT_EQ(TcpValidationSamples(10), 40);
  const SmoothingOutcome out = SmoothSweepCase("tcp_checker_samples.json");
  EXPECT_TRUE(out.success);
}

// Random sweep --wide seed 3064 (2026-12-24): turn_in_place with rolling off (a holonomic base)
// and v_max 0.15 m/s. The DDP's interval 4 moves and turns at once (kind arc, 0.21 m and 0.39 rad
// in 1.5 s); the stage gave speed rows to translations only, so its optimum drove that interval
// at 0.157 m/s, the validation rejected it and the plan was ddp_only. Every interval that moves
// now has its speed row.
TEST(SweepCases, HolonomicArcIntervalKeepsTheBaseSpeed) {
  Problem p;
  const DdpOutcome ddp = LoadSweepCase("holonomic_arc_speed.json", &p);
  ASSERT_EQ(ddp.status, PlanStatus::kOptimal);
  ASSERT_FALSE(p.planner.constraints.rolling);
  const SmoothingNlp nlp(p, ddp.result);
  std::set<int> arcs;
  for (int i = 1; i < nlp.WaypointCount(); ++i) {
    if (nlp.IntervalKind(i) == BaseMotionKind::kArc) arcs.insert(i);
  }
  ASSERT_FALSE(arcs.empty()) << "the scenario no longer has an interval that moves and turns";
  std::set<int> speed_rows;
  for (const RowKey& k : nlp.RowKeys()) {
    if (k.kind == RowKind::kBaseSpeed) speed_rows.insert(k.a);
  }
  for (int i : arcs) EXPECT_EQ(speed_rows.count(i), 1U) << "no base speed row on interval " << i;
  SmoothSweepCase("holonomic_arc_speed.json");
}

// Random sweep --wide seed 3030 (2026-12-24): `arc` on a coarse lattice. No row watched the
// chassis against the cylinder o0 (far from the seed); round 0 drove the chassis 0.318 m into it,
// and round 1, warm from there with the pair's rows, stalled in restoration; the scaled restart
// failed too (ddp_only). A warm round that fails after a round whose point overlapped a pair is
// solved again cold from the seed, which is clear of o0; here that round ends locally
// infeasible, and the restarts that follow (they now see that status too) solve the plan.
TEST(SweepCases, AWarmRoundFromInsideAnObstacleIsSolvedAgainCold) {
  const SmoothingOutcome out = SmoothSweepCase("warm_inside_obstacle.json");
  EXPECT_GE(out.stats.cold_resolves, 1);
}

// Random sweep --wide seed 2012 (2026-12-24): the first start's warm round 1 began where the
// chassis overlapped o1 by 0.157 m and stalled in restoration; its cold re-solve converged to a
// point the validation rejects (the base path enters a forbidden area), so the start ended
// Solve_Succeeded. The restarts follow the stalled round's status too: the scaled restart, which
// a stall asks for, solves the plan, as it did before the cold re-solve existed.
TEST(SweepCases, TheRestartsFollowTheStatusOfAReSolvedRound) {
  const SmoothingOutcome out = SmoothSweepCase("cold_resolve_then_restart.json");
  EXPECT_GE(out.stats.cold_resolves, 1);
  EXPECT_NE(out.smoothed.solver.message.find(
                "solved by the limited-memory restart with the initial matrix scaled by"),
            std::string::npos)
      << out.smoothed.solver.message;
}

// Random sweep seed 997 (2026-12-24): turn_in_place, rest_to_rest, a sun and three obstacles.
// The first start ended Infeasible_Problem_Detected at a point that meets every constraint of the
// stage's validation, the Newton start at its cap, the scaled restart infeasible again
// (ddp_only). A round that stops without converging at a validated point is solved again warm
// from it: Ipopt then converges (24 iterations).
TEST(SweepCases, ARoundThatStopsAtAValidatedPointIsSolvedAgainWarm) {
  const SmoothingOutcome out = SmoothSweepCase("valid_point_resolve.json");
  EXPECT_EQ(out.stats.valid_point_resolves, 1);
}

// Random sweep --wide seed 3013 (2026-12-24): `arc`, v_max 0.15 m/s, rest_to_rest, a sun. Every
// start ended Infeasible_Problem_Detected at a point that meets every row of the NLP to 1e-9 and
// every constraint of the validation (ddp_only). Warm from that point with its multipliers Ipopt
// stops so again; from the point alone, with Ipopt's own initial multipliers, it converges.
TEST(SweepCases, ARoundThatStopsAtAValidatedPointTwiceIsSolvedWithFreshMultipliers) {
  const SmoothingOutcome out = SmoothSweepCase("valid_point_fresh_multipliers.json");
  EXPECT_EQ(out.stats.valid_point_resolves, 2);
}

// A fuzzed scenario (fuzz_capi_solve corpus, 2026-12-24): samples_per_interval 2, collision
// margin 0, a thin capsule o0 beside the chassis' path. The collision rows hold the margin at
// their samples (s = 0, ½, 1) only, and the stage's solution took the chassis 2.5 cm into o0
// between them (t = 0.8 s); the validation checked the NLP's samples only and called it a
// success, and the planner's checker then rejected the plan (ddp_only). The validation now also
// checks the distances on TcpValidationSamples (the checker's among them), and the repair round
// raises the interval's margin; the result passes the checker (SmoothSweepCase).
TEST(CollisionRepair, APairInsideTheMarginBetweenTheSamplesIsRepaired) {
  const SmoothingOutcome out = SmoothSweepCase("chassis_between_samples.json");
  EXPECT_GE(out.stats.collision_repairs, 1);
  // Repaired at the scenario's 2 samples per interval, not by the denser restart.
  EXPECT_EQ(out.smoothed.solver.message.find("samples per interval"), std::string::npos)
      << out.smoothed.solver.message;
}

// Random sweep --wide seed 4154 (2026-12-24): one mesh obstacle o0 beside the start. The smoothed
// start held wheel_fl 0.0200029 m from o0 by FCL's GJK distance, which the collision rows and the
// validation use for a cylinder against a mesh, and 0.0199997 m by the checker's exact distance:
// the stage called it a success and the planner's checker rejected the plan (ddp_only). Pairs
// that FCL measures are validated kFclDistanceError beyond the margin, and the repair round
// raises the pair's row; the result passes the checker (SmoothSweepCase).
TEST(CollisionRepair, AnFclPairAtTheMarginIsRepairedBeyondFclsError) {
  Problem p;
  const DdpOutcome ddp = LoadSweepCase("fcl_distance_error.json", &p);
  const CollisionModel model(p.robot, p.environment, p.planner);
  CollisionData data(model);
  RobotPoints pts;
  RobotForward(p.robot, ddp.result.trajectory.q.front(), &pts);
  int fcl_pairs = 0;
  for (int i = 0; i < static_cast<int>(model.Pairs().size()); ++i) {
    fcl_pairs += model.PairUsesFcl(i) ? 1 : 0;
    // The ground has analytic distances for every shape.
    if (model.Pairs()[static_cast<std::size_t>(i)].kind == PairKind::kGround) {
      EXPECT_FALSE(model.PairUsesFcl(i));
    }
    // PairUsesFcl says what the distance computation does: it calls FCL exactly for those.
    const std::int64_t before = data.counters.fcl_calls;
    PairDistance d;
    model.PairSignedDistance(i, pts.X_WB, pts.p_W, &data, &d);
    EXPECT_EQ(data.counters.fcl_calls > before, model.PairUsesFcl(i)) << "pair " << i;
  }
  EXPECT_GT(fcl_pairs, 0);
  const SmoothingOutcome out = SmoothSweepCase("fcl_distance_error.json");
  EXPECT_GE(out.stats.collision_repairs, 1);
}

// A fuzzed scenario (fuzz_capi_solve corpus with smoothing turned on, 2026-12-24): 2 samples per
// interval and a 5 mm TCP tolerance. The TCP rows sit at mid-interval only; the solution left the
// tolerance at s = 0.3 of interval 3 (5.2 mm), tightening that interval's rows (the TCP repair
// round) did not mend it, and the plan was ddp_only. The denser restart solves it again at
// kDenseRestartSamples per interval; the result passes the checker (SmoothSweepCase) and the
// message says what happened at 2 samples.
TEST(DenseRestart, TcpBetweenTwoSamplesIsSolvedAtTenSamples) {
  SmoothingControls controls = test::TestControls();
  std::vector<double> reported;
  controls.progress = [&reported](double f) {
    reported.push_back(f);
    return true;
  };
  const SmoothingOutcome out = SmoothSweepCase("tcp_dense_restart.json", controls);
  // The progress never goes back, and the restart moves it over what the first attempt left
  // of the bar (2026-12-24: 47 iterations at 2 samples, reaching 0.313 of it, then one rise per
  // restart iteration: 162 rises over 178 iterations; before, the bar stayed at 0.313 until the
  // restart passed its 47th iteration: 115 rises).
  int rises = 0;
  for (std::size_t i = 1; i < reported.size(); ++i) {
    EXPECT_GE(reported[i], reported[i - 1]) << "progress went back at report " << i;
    rises += reported[i] > reported[i - 1] ? 1 : 0;
  }
  ASSERT_FALSE(reported.empty());
  EXPECT_LE(reported.back(), 1.0);
  EXPECT_GE(rises, 3 * out.stats.iterations / 4)
      << rises << " rises over " << out.stats.iterations << " iterations";
  const std::string& m = out.smoothed.solver.message;
  EXPECT_NE(m.find("at 2 samples per interval: smoothed trajectory fails validation: "
                   "tcp_tolerance"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("; solved at 10 samples per interval"), std::string::npos) << m;
}

}  // namespace
}  // namespace owb
