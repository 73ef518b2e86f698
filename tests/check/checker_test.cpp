// The independent checker (engine/src/check/checker.hpp): hand-built trajectories (arm joints
// from SolveTaskIk) that break exactly one constraint each are flagged for exactly it; the
// clean one passes; switched-off constraints read "off"; costs on hand-computable cases.
#include "check/checker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "check/check_sampling.hpp"
#include "robot/robot_kinematics.hpp"
#include "robot/robot_model.hpp"

namespace owb {
namespace {

using Eigen::Vector3d;

const kern::ArmQ kArmNominal = {0.3, 0.5, 0.0, -1.2, 0.4, 0.8, 0.2};

Problem CleanProblem() {
  Problem p;
  p.name = "check_test";
  p.robot = MakeAnalog1Iiwa14();
  Obstacle rock;
  rock.id = "rock";
  rock.shape = ObstacleShape::kSphere;
  rock.radius = 0.3;
  rock.X_WO.translation() = Vector3d(3.0, 3.0, 0.3);
  p.environment.obstacles.push_back(rock);
  p.environment.forbidden.polygons.push_back(
      {{-3.0, -3.0}, {-2.0, -3.0}, {-2.0, -2.0}, {-3.0, -2.0}});
  p.environment.sun = Sun{M_PI / 2, 25.0 * M_PI / 180.0, 50.0};  // from the east
  p.environment.target = Vector3d(4.0, 0.25, 1.2);
  return p;
}

// Waypoints from the FK of (base_i, arm_i); the trajectory's arm joints recovered from those
// task poses by SolveTaskIk (the branch nearest arm_i), as the planner would.
Trajectory Build(Problem* p, const std::vector<double>& t, const std::vector<BasePose2>& base,
                 const std::vector<kern::ArmQ>& arm) {
  Trajectory traj;
  traj.joint_names.assign(p->robot.joint_names.begin(), p->robot.joint_names.end());
  p->task.waypoints.clear();
  for (std::size_t i = 0; i < t.size(); ++i) {
    Q q = {base[i].x, base[i].y, base[i].h};
    for (int j = 0; j < 7; ++j) q[3 + j] = arm[i][j];
    const Eigen::Isometry3d X = TcpPose(p->robot, q);
    Waypoint w;
    w.t = t[i];
    w.p = X.translation();
    w.quat = Eigen::Quaterniond(X.linear());
    w.q3 = arm[i][2];
    p->task.waypoints.push_back(w);
    kern::IkSolutions sol;
    const int n = SolveTaskIk(p->robot, w.Pose(), w.q3, base[i].x, base[i].y, base[i].h, &sol);
    double best = INFINITY;
    for (int k = 0; k < n; ++k) {
      double d = 0.0;
      for (int j = 0; j < 7; ++j) d += std::abs(kern::WrapAngle(sol.q[k][j] - arm[i][j]));
      if (d < best) {
        best = d;
        for (int j = 0; j < 7; ++j) q[3 + j] = sol.q[k][j];
      }
    }
    EXPECT_LT(best, 1e-7) << "IK does not recover waypoint " << i;
    traj.t.push_back(t[i]);
    traj.q.push_back(q);
  }
  return traj;
}

// Four waypoints, 1 s apart; the base drives 0.1 m/s straight ahead, the arm is still.
Trajectory CleanTrajectory(Problem* p) {
  return Build(p, {0, 1, 2, 3}, {{0, 0, 0}, {0.1, 0, 0}, {0.2, 0, 0}, {0.3, 0, 0}},
               {kArmNominal, kArmNominal, kArmNominal, kArmNominal});
}

std::set<std::string> FailedRows(const CheckReport& r) {
  std::set<std::string> out;
  for (const CheckRow& row : r.rows) {
    if (row.status == RowStatus::kFail) out.insert(row.constraint);
  }
  return out;
}

void ExpectOnly(const CheckReport& r, const std::string& constraint) {
  EXPECT_EQ(r.verdict.verdict, "fail");
  EXPECT_EQ(FailedRows(r), std::set<std::string>{constraint}) << FormatCheckReport(r, "report");
  ASSERT_FALSE(r.verdict.violations.empty());
  for (const Violation& v : r.verdict.violations) EXPECT_EQ(v.constraint, constraint);
}

TEST(Checker, CleanTrajectoryPasses) {
  Problem p = CleanProblem();
  const Trajectory traj = CleanTrajectory(&p);
  const CheckReport r = AnalyzeTrajectory(p, traj);
  EXPECT_EQ(r.kind, TrajectoryKind::kDdp);
  EXPECT_EQ(r.verdict.verdict, "pass") << FormatCheckReport(r, "clean");
  EXPECT_TRUE(r.verdict.violations.empty());
  EXPECT_EQ(r.dense_samples, 3 * 20 + 1);
  ASSERT_NE(r.Row("base_speed"), nullptr);
  EXPECT_NEAR(r.Row("base_speed")->worst, 0.1, 1e-12);
  EXPECT_NEAR(r.Row("tcp_position_waypoint")->worst, 0.0, 1e-9);
  EXPECT_EQ(r.Row("shadow")->status, RowStatus::kPass);
  EXPECT_EQ(r.Row("base_acceleration")->status, RowStatus::kOff);  // base_acceleration false
  // Environment: the rock's centre is (3, 3, 0.3); the worst distance is a real number.
  EXPECT_GT(r.Row("environment_collision")->worst, 1.0);
}

TEST(Checker, WaypointOrientationError) {
  Problem p = CleanProblem();
  Trajectory traj = CleanTrajectory(&p);
  traj.q[2][9] += 1e-4;  // a7 turns the tool about its own axis: position unchanged
  ExpectOnly(AnalyzeTrajectory(p, traj), "tcp_orientation_waypoint");
}

TEST(Checker, JointPositionLimit) {
  Problem p = CleanProblem();
  const Trajectory traj = CleanTrajectory(&p);
  p.robot.joints[3].q_min = -1.1;  // a4 = -1.2 is now beyond its limit
  const CheckReport r = AnalyzeTrajectory(p, traj);
  ExpectOnly(r, "joint_position");
  EXPECT_EQ(r.Row("joint_position")->where, "a4");
  p.planner.constraints.joint_limits = false;
  const CheckReport off = AnalyzeTrajectory(p, traj);
  EXPECT_EQ(off.verdict.verdict, "pass");
  EXPECT_EQ(off.Row("joint_position")->status, RowStatus::kOff);
}

TEST(Checker, JointLimitMarginShrinksTheRange) {
  Problem p = CleanProblem();
  const Trajectory traj = CleanTrajectory(&p);
  p.robot.joints[3].q_min = -1.25;
  EXPECT_EQ(CheckTrajectory(p, traj).verdict, "pass");
  p.planner.joint_limit_margin = 0.06;
  ExpectOnly(AnalyzeTrajectory(p, traj), "joint_position");
}

TEST(Checker, JointVelocity) {
  Problem p = CleanProblem();
  kern::ArmQ turned = kArmNominal;
  turned[6] += 2.5;  // a7: 2.5 rad/s > 135 deg/s
  const Trajectory traj =
      Build(&p, {0, 1, 2}, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, {kArmNominal, turned, turned});
  const CheckReport r = AnalyzeTrajectory(p, traj);
  ExpectOnly(r, "joint_velocity");
  EXPECT_NEAR(r.Row("joint_velocity")->worst, 2.5, 1e-9);
  EXPECT_EQ(r.Row("joint_velocity")->where, "a7");
}

TEST(Checker, JointAcceleration) {
  Problem p = CleanProblem();
  kern::ArmQ up = kArmNominal;
  up[6] += 0.2;  // a7 at 2 rad/s then back: q̈ = 4 / 0.1 = 40 rad/s² > 15.72
  const Trajectory traj =
      Build(&p, {0, 0.1, 0.2, 0.3}, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}},
            {kArmNominal, up, kArmNominal, kArmNominal});
  const CheckReport r = AnalyzeTrajectory(p, traj);
  ExpectOnly(r, "joint_acceleration");
  EXPECT_NEAR(r.Row("joint_acceleration")->worst, 40.0, 1e-6);
}

TEST(Checker, BaseSpeedAndHeadingRate) {
  Problem p = CleanProblem();
  const Trajectory fast = Build(&p, {0, 1}, {{0, 0, 0}, {0.4, 0, 0}}, {kArmNominal, kArmNominal});
  const CheckReport r = AnalyzeTrajectory(p, fast);
  ExpectOnly(r, "base_speed");
  EXPECT_NEAR(r.Row("base_speed")->worst, 0.4, 1e-12);
  Problem p2 = CleanProblem();
  const Trajectory turn = Build(&p2, {0, 1}, {{0, 0, 0}, {0, 0, 0.8}}, {kArmNominal, kArmNominal});
  const CheckReport r2 = AnalyzeTrajectory(p2, turn);
  ExpectOnly(r2, "base_heading_rate");
  // The DDP's linear interpolation leaves the task between waypoints: reported, not binding.
  EXPECT_EQ(r2.Row("tcp_position_between")->status, RowStatus::kInfo);
}

TEST(Checker, BaseAccelerationOnlyWhenSwitchedOn) {
  Problem p = CleanProblem();
  const Trajectory traj = Build(&p, {0, 1, 2}, {{0, 0, 0}, {0.25, 0, 0}, {0.25, 0, 0}},
                                {kArmNominal, kArmNominal, kArmNominal});
  EXPECT_EQ(CheckTrajectory(p, traj).verdict, "pass");
  p.planner.base_acceleration = true;  // 0.25 m/s to 0 in Δt̄ = 1 s: 0.25 ≤ 0.3
  EXPECT_EQ(CheckTrajectory(p, traj).verdict, "pass");
  p.robot.base.a_max = 0.2;
  ExpectOnly(AnalyzeTrajectory(p, traj), "base_acceleration");
}

TEST(Checker, RollingLateralTurnInPlaceAndReverse) {
  Problem p = CleanProblem();
  const Trajectory side = Build(&p, {0, 1}, {{0, 0, 0}, {0, 0.1, 0}}, {kArmNominal, kArmNominal});
  const CheckReport r = AnalyzeTrajectory(p, side);
  ExpectOnly(r, "rolling_lateral");
  EXPECT_NEAR(r.Row("rolling_lateral")->worst, 0.1, 1e-12);
  EXPECT_NEAR(r.Row("rolling_lateral")->limit, 0.05, 1e-15);  // xy_step / 2

  Problem p2 = CleanProblem();
  const Trajectory mixed =
      Build(&p2, {0, 1}, {{0, 0, 0}, {0.03, 0, 0.1}}, {kArmNominal, kArmNominal});
  ExpectOnly(AnalyzeTrajectory(p2, mixed), "rolling_turn_in_place");
  p2.planner.base_motion = BaseMotion::kArc;  // an arc may turn while it drives
  EXPECT_EQ(CheckTrajectory(p2, mixed).verdict, "pass");

  Problem p3 = CleanProblem();
  const Trajectory back = Build(&p3, {0, 1}, {{0, 0, 0}, {-0.1, 0, 0}}, {kArmNominal, kArmNominal});
  EXPECT_EQ(CheckTrajectory(p3, back).verdict, "pass");
  p3.planner.allow_reverse = false;
  ExpectOnly(AnalyzeTrajectory(p3, back), "reverse");
}

TEST(Checker, SelfCollisionUsesOnlyTheCheckedPairs) {
  Problem p = CleanProblem();
  const Trajectory traj = CleanTrajectory(&p);
  // tool and wrist_centre overlap by construction (0.126 m apart, radii 0.15): not a checked
  // pair, so the clean trajectory passes; once listed, it is flagged.
  p.robot.self_pairs.emplace_back(p.robot.BodyIndex("tool"), p.robot.BodyIndex("wrist_centre"));
  const CheckReport r = AnalyzeTrajectory(p, traj);
  ExpectOnly(r, "self_collision");
  EXPECT_NEAR(r.Row("self_collision")->worst, 0.126 - 0.15, 1e-9);
  EXPECT_EQ(r.Row("self_collision")->where, "tool / wrist_centre");
}

TEST(Checker, EnvironmentCollisionDistanceIsExact) {
  Problem p = CleanProblem();
  const Trajectory traj =
      Build(&p, {0, 1}, {{0, 0, 0}, {0, 0, 0}}, {kArmNominal, kArmNominal});  // standing still
  // A small sphere 0.01 m outside the elbow sphere (r 0.125), beside the arm's plane.
  RobotPoints pts;
  RobotForward(p.robot, traj.q[0], &pts);
  const Vector3d e = pts.p_W[static_cast<int>(ArmPoint::kElbow)];
  const Vector3d u = (pts.p_W[static_cast<int>(ArmPoint::kShoulder)] - e)
                         .cross(pts.p_W[static_cast<int>(ArmPoint::kWrist)] - e)
                         .normalized();
  Obstacle pebble;
  pebble.id = "pebble";
  pebble.shape = ObstacleShape::kSphere;
  pebble.radius = 0.05;
  pebble.X_WO.translation() = e + (0.125 + 0.05 + 0.01) * u;
  p.environment.obstacles.push_back(pebble);
  const CheckReport r = AnalyzeTrajectory(p, traj);
  ExpectOnly(r, "environment_collision");
  EXPECT_NEAR(r.Row("environment_collision")->worst, 0.01, 1e-9);
  EXPECT_EQ(r.Row("environment_collision")->where, "elbow / pebble");
  EXPECT_NEAR(r.Row("environment_collision")->t, 0.0, 1e-12);
}

TEST(Checker, GroundForVsGroundBodies) {
  Problem p = CleanProblem();
  const Trajectory traj = CleanTrajectory(&p);
  p.robot.bodies[static_cast<std::size_t>(p.robot.BodyIndex("wheel_fl"))].vs_ground = true;
  const CheckReport r = AnalyzeTrajectory(p, traj);
  ExpectOnly(r, "ground_collision");
  EXPECT_NEAR(r.Row("ground_collision")->worst, 0.0, 1e-12);  // the wheel stands on z = 0
}

TEST(Checker, ForbiddenAreaCrossedBetweenSamples) {
  Problem p = CleanProblem();
  const Trajectory traj = CleanTrajectory(&p);
  // A strip no waypoint lies in, crossed by the path from x = 0.1 to 0.2.
  p.environment.forbidden.polygons.push_back(
      {{0.14, -1.0}, {0.16, -1.0}, {0.16, 1.0}, {0.14, 1.0}});
  ExpectOnly(AnalyzeTrajectory(p, traj), "forbidden_area");
  p.planner.constraints.forbidden_areas = false;
  EXPECT_EQ(CheckTrajectory(p, traj).verdict, "pass");
}

TEST(Checker, ForbiddenGridCellByCell) {
  Problem p = CleanProblem();
  const Trajectory traj = CleanTrajectory(&p);
  ForbiddenGrid g;
  g.resolution = 0.01;
  g.origin_x = 0.2501;  // one cell [0.2501, 0.2601) × [-0.005, 0.005), between two samples
  g.origin_y = -0.005;
  g.width = 1;
  g.height = 1;
  g.forbidden = {1};
  g.source = "inline";
  p.environment.forbidden.grids.push_back(g);
  ExpectOnly(AnalyzeTrajectory(p, traj), "forbidden_cells");
}

TEST(Checker, RectangleFootprint) {
  Problem p = CleanProblem();
  const Trajectory traj = CleanTrajectory(&p);
  // Under the rover's front-left corner at the start, far from the base point.
  p.environment.forbidden.polygons.push_back({{0.5, 0.4}, {0.6, 0.4}, {0.6, 0.5}, {0.5, 0.5}});
  EXPECT_EQ(CheckTrajectory(p, traj).verdict, "pass");
  p.planner.footprint = Footprint::kRectangle;
  ExpectOnly(AnalyzeTrajectory(p, traj), "footprint_forbidden_area");
}

TEST(Checker, ShadowAtTheFinalTime) {
  Problem p = CleanProblem();
  const Trajectory traj = CleanTrajectory(&p);
  // Target ahead of the rover, sun low in the west behind it: the ray meets the chassis.
  p.environment.target = Vector3d(2.0, 0.0, 0.0);
  p.environment.sun = Sun{1.5 * M_PI, 20.0 * M_PI / 180.0, 50.0};
  const CheckReport r = AnalyzeTrajectory(p, traj);
  ExpectOnly(r, "shadow");
  EXPECT_NEAR(r.Row("shadow")->t, 3.0, 1e-12);
  p.environment.sun->elevation = -0.1;
  const CheckReport below = AnalyzeTrajectory(p, traj);
  EXPECT_EQ(below.verdict.verdict, "pass");
  EXPECT_EQ(below.Row("shadow")->status, RowStatus::kOff);
}

TEST(Checker, TcpBetweenWaypointsBindingForSmoothed) {
  Problem p = CleanProblem();
  // Turning in place by 0.5 rad: the linear-in-q TCP cuts the task's chord by ~ R(1-cos .25).
  const Trajectory traj = Build(&p, {0, 1}, {{0, 0, 0}, {0, 0, 0.5}}, {kArmNominal, kArmNominal});
  const CheckReport info = AnalyzeTrajectory(p, traj);
  EXPECT_EQ(info.verdict.verdict, "pass");
  EXPECT_EQ(info.Row("tcp_position_between")->status, RowStatus::kInfo);
  EXPECT_GT(info.Row("tcp_position_between")->worst, 0.02);
  CheckOptions binding;
  binding.tcp_between_binding = true;
  ExpectOnly(AnalyzeTrajectory(p, traj, binding), "tcp_position_between");
}

TEST(Checker, CostsOfAStationaryRobot) {
  Problem p = CleanProblem();
  const Trajectory traj = Build(&p, {0, 1, 3}, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}},
                                {kArmNominal, kArmNominal, kArmNominal});
  const CheckReport r = AnalyzeTrajectory(p, traj);
  ASSERT_TRUE(r.has_discrete_cost);
  // Camera at (0.40, 0.25, 1.20), optical axis Ry(30°)·x; target straight ahead at its height.
  const double zeta = 1.0 - std::cos(30.0 * M_PI / 180.0);
  EXPECT_NEAR(r.discrete_cost.snv, 0.0, 1e-15);
  EXPECT_NEAR(r.discrete_cost.tv, zeta * (1.0 + 1.0 + 2.0), 1e-12);  // w_0 = Δt_1
  EXPECT_NEAR(r.continuous_cost.tv, zeta * 3.0, 1e-12);
  EXPECT_NEAR(r.continuous_cost.total, 0.95 * zeta * 3.0, 1e-12);
}

TEST(Checker, SnvOfALinearAndAHermiteTrajectory) {
  Problem p = CleanProblem();
  p.environment.target.reset();
  const Trajectory lin = CleanTrajectory(&p);  // 0.1 m/s for 3 s
  const CheckReport r = AnalyzeTrajectory(p, lin);
  EXPECT_NEAR(r.discrete_cost.snv, 0.01 * 3.0, 1e-14);
  EXPECT_NEAR(r.continuous_cost.snv, 0.01 * 3.0, 1e-14);
  EXPECT_EQ(r.discrete_cost.tv, 0.0);

  // a7(t) = q0 + a(3t² - 2t³) on [0, 1] (rest to rest), sampled at 10 Hz with exact qd, qdd:
  // ∫ q̇² = 1.2 a² exactly through the Hermite interpolant.
  const double a = 0.5;
  kern::ArmQ end = kArmNominal;
  end[6] += a;
  Trajectory smooth = Build(&p, {0, 1}, {{0, 0, 0}, {0, 0, 0}}, {kArmNominal, end});
  const Q q0 = smooth.q[0];
  smooth.t.clear();
  smooth.q.clear();
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.1 * k;
    Q q = q0;
    Q qd{};
    Q qdd{};
    q[9] += a * (3 * t * t - 2 * t * t * t);
    qd[9] = a * (6 * t - 6 * t * t);
    qdd[9] = a * (6 - 12 * t);
    smooth.t.push_back(t);
    smooth.q.push_back(q);
    smooth.qd.push_back(qd);
    smooth.qdd.push_back(qdd);
  }
  const CheckReport rs = AnalyzeTrajectory(p, smooth);
  EXPECT_EQ(rs.kind, TrajectoryKind::kSmoothed);
  EXPECT_EQ(rs.verdict.verdict, "pass") << FormatCheckReport(rs, "smooth");
  EXPECT_FALSE(rs.has_discrete_cost);
  EXPECT_NEAR(rs.continuous_cost.snv, 1.2 * a * a, 1e-13);
  EXPECT_NEAR(rs.Row("arm_qd_consistency")->worst, 0.0, 1e-13);
  // The a7 peak 1.5 a at t = 0.5 is found on the interpolant (the secants stay below it).
  p.robot.joints[6].v_max = 1.5 * a + 0.01;
  const CheckReport tight = AnalyzeTrajectory(p, smooth);
  EXPECT_EQ(tight.verdict.verdict, "pass");
  EXPECT_NEAR(tight.Row("joint_velocity")->worst, 1.5 * a, 1e-12);
  EXPECT_EQ(tight.Row("joint_velocity")->where, "a7 (qd)");
  p.robot.joints[6].v_max = 1.5 * a - 0.01;
  ExpectOnly(AnalyzeTrajectory(p, smooth), "joint_velocity");
}

TEST(Checker, ArcBaseBetweenSamplesFollowsTheArc) {
  // A base on a circle of radius 0.3125 m (heading 0.3 + 0.8 t, 0.25 m/s, backwards too),
  // sampled at 5 Hz: between samples the `arc` interpolant is the circle to rounding; read
  // linearly the chord sags up to R(1 - cos(0.08)) = 1.0 mm.
  for (const double v : {0.25, -0.25}) {
    const double w = 0.8;
    const auto base = [&](double t, Q* q, Q* qd) {
      const double h = 0.3 + w * t;
      (*q)[0] = v / w * (std::sin(h) - std::sin(0.3));
      (*q)[1] = v / w * (std::cos(0.3) - std::cos(h));
      (*q)[2] = h;
      (*qd)[0] = v * std::cos(h);
      (*qd)[1] = v * std::sin(h);
      (*qd)[2] = w;
    };
    Trajectory traj;
    for (int k = 0; k <= 5; ++k) {
      Q q{};
      Q qd{};
      base(0.2 * k, &q, &qd);
      traj.t.push_back(0.2 * k);
      traj.q.push_back(q);
      traj.qd.push_back(qd);
      traj.qdd.push_back(Q{});
    }
    const check::Interpolant arc(traj, true, true);
    const check::Interpolant linear(traj, true, false);
    double arc_error = 0.0;
    double linear_error = 0.0;
    for (int k = 0; k <= 100; ++k) {
      const double t = 0.01 * k;
      Q exact{};
      Q exact_qd{};
      base(t, &exact, &exact_qd);
      Q q{};
      Q qd{};
      arc.Evaluate(t, &q, &qd);
      for (int j = 0; j < 3; ++j) {
        arc_error = std::max(arc_error, std::abs(q[j] - exact[j]));
        arc_error = std::max(arc_error, std::abs(qd[j] - exact_qd[j]));
      }
      linear.Evaluate(t, &q, &qd);
      linear_error = std::max(linear_error, std::hypot(q[0] - exact[0], q[1] - exact[1]));
    }
    EXPECT_LT(arc_error, 1e-12);
    EXPECT_GT(linear_error, 5e-4);
  }
}

TEST(Checker, MalformedTrajectoryIsAnInputError) {
  Problem p = CleanProblem();
  Trajectory traj = CleanTrajectory(&p);
  traj.t[2] = traj.t[1];
  const CheckReport r = AnalyzeTrajectory(p, traj);
  EXPECT_EQ(r.verdict.verdict, "fail");
  EXPECT_FALSE(r.input_error.empty());
  Trajectory short_traj = CleanTrajectory(&p);
  short_traj.t.pop_back();
  short_traj.q.pop_back();
  EXPECT_NE(AnalyzeTrajectory(p, short_traj).input_error.find("span"), std::string::npos);
}

TEST(Checker, PlanResultComparesWrittenCosts) {
  Problem p = CleanProblem();
  PlanResult result;
  result.status = PlanStatus::kDdpOnly;
  result.has_ddp = true;
  result.ddp.trajectory = CleanTrajectory(&p);
  const CheckReport r = AnalyzeTrajectory(p, result.ddp.trajectory);
  result.ddp.cost = r.discrete_cost;
  result.ddp.cost_continuous = r.continuous_cost;
  // ddp_only: `smoothed` holds the DDP's linear interpolation at 10 Hz, qd the outgoing secant
  // (problem.md §7); read linearly, its continuous cost is the DDP's.
  result.has_smoothed = true;
  Trajectory& lin = result.smoothed.trajectory;
  lin.joint_names = result.ddp.trajectory.joint_names;
  const auto& ddp = result.ddp.trajectory;
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.1 * k;
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(k / 10), 2);
    const double u = t - ddp.t[i];
    Q q;
    Q qd;
    for (int j = 0; j < kDof; ++j) {
      qd[j] = ddp.q[i + 1][j] - ddp.q[i][j];  // Δt = 1 s
      q[j] = ddp.q[i][j] + u * qd[j];
    }
    lin.t.push_back(t);
    lin.q.push_back(q);
    lin.qd.push_back(qd);
  }
  result.smoothed.cost_continuous = r.continuous_cost;
  const PlanCheckReport ok = CheckPlanResult(p, result);
  EXPECT_EQ(ok.verdict.verdict, "pass");
  EXPECT_EQ(ok.smoothed.kind, TrajectoryKind::kDdp);
  EXPECT_NEAR(ok.smoothed.continuous_cost.total, r.continuous_cost.total, 1e-14);
  result.ddp.cost.total *= 1.0 + 1e-8;
  const PlanCheckReport bad = CheckPlanResult(p, result);
  EXPECT_EQ(bad.verdict.verdict, "fail");
  ASSERT_EQ(bad.verdict.violations.size(), 1u);
  EXPECT_EQ(bad.verdict.violations[0].constraint, "cost_mismatch");
}

}  // namespace
}  // namespace owb
