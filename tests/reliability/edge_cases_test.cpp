// Numeric edge cases of issue 8 item 5, each with the behaviour decided in docs/reliability.md:
// coincident waypoint times (refused by the reader, exact message), nearly coincident ones
// (accepted, planned without NaN), the sun at or below the horizon (shadow skipped by the DDP and
// by the checker, with a note), huge and tiny coordinates (a task 1e7 m from the origin plans as
// at the origin; 1e-9 m steps plan at the cost of a stationary task), a waypoint exactly at the
// arm's reach boundary and waypoints at singular configurations (planned, the checker passes the
// plan).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reliability_support.hpp"
#include "robot/robot_kinematics.hpp"

namespace owb::reliability {
namespace {

std::string ReadError(const nlohmann::json& j) {
  Problem p;
  std::string error;
  EXPECT_FALSE(ReadScenarioString(j.dump(), "", &p, &error));
  return error;
}

TEST(CoincidentTimes, AreRefusedWithThePathAndBothTimes) {
  EXPECT_EQ(ReadError(LineScenario({0.0, 1.0, 1.0})),
            "task.waypoints[2].t: times must be strictly increasing (1 after 1)");
  EXPECT_EQ(ReadError(LineScenario({0.0, 0.0, 1.0})),
            "task.waypoints[1].t: times must be strictly increasing (0 after 0)");
}

TEST(CoincidentTimes, NearlyCoincidentTimesPlanWithoutNaN) {
  // 1e-12 s apart: accepted (strictly increasing), and a 0.1 m TCP step in 1e-12 s cannot meet
  // the velocity limits: infeasible with a reason, never a NaN velocity.
  Problem p;
  Read(LineScenario({0.0, 1.0, 1.0 + 1e-12}), &p);
  const PlanResult r = Plan(p, Threads(1));
  EXPECT_EQ(r.status, PlanStatus::kInfeasible) << r.message;
  ExpectSound(p, r, "dt = 1e-12 s");
  // The same times with a stationary TCP: nothing has to move, so a plan exists.
  Problem still;
  Read(LineScenario({0.0, 1.0, 1.0 + 1e-12}, 0.0, 0.0, 0.0), &still);
  const PlanResult rs = Plan(still, Threads(1));
  EXPECT_EQ(rs.status, PlanStatus::kDdpOnly) << rs.message;
  ExpectSound(still, rs, "dt = 1e-12 s, stationary");
}

class SunAtOrBelowHorizon : public testing::TestWithParam<double> {};

TEST_P(SunAtOrBelowHorizon, SkipsTheShadowWithANote) {
  nlohmann::json j = LineScenario({0.0, 1.0, 2.0});
  j["environment"] = {{"sun", {{"azimuth_deg", 90.0}, {"elevation_deg", GetParam()}}},
                      {"target", {{"p", {1.3, 0.0, 0.0}}}}};
  Problem p;
  Read(j, &p);
  const PlanResult r = Plan(p, Threads(1));
  ASSERT_EQ(r.status, PlanStatus::kDdpOnly) << r.message;
  ExpectSound(p, r, "sun elevation " + std::to_string(GetParam()));
  EXPECT_NE(
      std::find(r.diagnostics.notes.begin(), r.diagnostics.notes.end(),
                "sun at or below the horizon: the target is unlit, shadow constraint skipped"),
      r.diagnostics.notes.end());
  for (const LayerDiagnostics& d : r.diagnostics.layers) EXPECT_EQ(d.shadow, 0) << d.waypoint;
  const CheckReport report = AnalyzeTrajectory(p, r.ddp.trajectory);
  const CheckRow* shadow = report.Row("shadow");
  ASSERT_NE(shadow, nullptr);
  EXPECT_EQ(shadow->status, RowStatus::kOff);
  EXPECT_EQ(shadow->evaluations, 0);
}

INSTANTIATE_TEST_SUITE_P(Elevations, SunAtOrBelowHorizon, testing::Values(0.0, -10.0, -90.0));

TEST(SunAboveHorizon, IsChecked) {
  // The control of the test above: a sun above the horizon is evaluated.
  nlohmann::json j = LineScenario({0.0, 1.0, 2.0});
  j["environment"] = {{"sun", {{"azimuth_deg", 90.0}, {"elevation_deg", 30.0}}},
                      {"target", {{"p", {1.3, 0.0, 0.0}}}}};
  Problem p;
  Read(j, &p);
  const PlanResult r = Plan(p, Threads(1));
  ExpectSound(p, r, "sun above the horizon");
  ASSERT_TRUE(r.has_ddp) << r.message;
  // The report must outlive the row pointer (a temporary here was a use after free, ASan).
  const CheckReport report = AnalyzeTrajectory(p, r.ddp.trajectory);
  const CheckRow* shadow = report.Row("shadow");
  ASSERT_NE(shadow, nullptr);
  EXPECT_NE(shadow->status, RowStatus::kOff);
  EXPECT_GT(shadow->evaluations, 0);
}

TEST(HugeCoordinates, ATaskFarFromTheOriginPlansAsAtTheOrigin) {
  // 1e7 m: the lattice is anchored at the origin, so the translated lattice holds the same
  // poses (1e7 is a multiple of 0.2 m up to rounding); the plan must be the same one.
  Problem near_p;
  Read(LineScenario({0.0, 1.0, 2.0}), &near_p);
  const PlanResult near_r = Plan(near_p, Threads(1));
  ASSERT_EQ(near_r.status, PlanStatus::kDdpOnly) << near_r.message;
  for (const double offset : {1e7, -1e7}) {
    Problem far_p;
    Read(LineScenario({0.0, 1.0, 2.0}, offset, offset), &far_p);
    const PlanResult far_r = Plan(far_p, Threads(1));
    ASSERT_EQ(far_r.status, near_r.status) << offset << ": " << far_r.message;
    ExpectSound(far_p, far_r, "offset " + std::to_string(offset));
    EXPECT_EQ(far_r.ddp.ik_branch, near_r.ddp.ik_branch);
    EXPECT_NEAR(far_r.ddp.cost.total, near_r.ddp.cost.total,
                1e-6 * std::max(1.0, near_r.ddp.cost.total));
    for (std::size_t k = 0; k < far_r.ddp.trajectory.q.size(); ++k) {
      EXPECT_NEAR(far_r.ddp.trajectory.q[k][0] - offset, near_r.ddp.trajectory.q[k][0], 1e-6);
      EXPECT_NEAR(far_r.ddp.trajectory.q[k][1] - offset, near_r.ddp.trajectory.q[k][1], 1e-6);
    }
  }
}

TEST(HugeCoordinates, BeyondTheMagnitudeLimitAreRefused) {
  nlohmann::json j = LineScenario({0.0, 1.0, 2.0});
  j["task"]["waypoints"][1]["p"][0] = 2e9;
  const std::string error = ReadError(j);
  EXPECT_NE(error.find("task.waypoints[1].p"), std::string::npos) << error;
}

TEST(TinyCoordinates, NanometreStepsPlanAsAStationaryTask) {
  Problem still;
  Read(LineScenario({0.0, 1.0, 2.0}, 0.0, 0.0, 0.0), &still);
  const PlanResult rs = Plan(still, Threads(1));
  ASSERT_EQ(rs.status, PlanStatus::kDdpOnly) << rs.message;
  Problem tiny;
  Read(LineScenario({0.0, 1.0, 2.0}, 0.0, 0.0, 1e-9), &tiny);
  const PlanResult rt = Plan(tiny, Threads(1));
  ASSERT_EQ(rt.status, PlanStatus::kDdpOnly) << rt.message;
  ExpectSound(tiny, rt, "1e-9 m steps");
  // Not the same poses: a stationary task has many base poses of equal cost, and 1e-9 m of TCP
  // motion moves the joints by ~1e-9 rad, which decides ties differently. The cost is the same.
  EXPECT_NEAR(rt.ddp.cost.total, rs.ddp.cost.total, 1e-9);
}

// A stationary task (three waypoints) at the TCP pose of arm configuration q from the lattice
// pose (0, 0, 0): the DDP must find it (that base pose and q are a node) and the plan must pass
// the checker.
void ExpectStationaryTaskPlans(const kern::ArmQ& arm_q, const std::string& what) {
  Problem p0;
  Read(LineScenario({0.0, 1.0, 2.0}), &p0);
  Q q{};
  for (int j = 0; j < kern::kArmDof; ++j) q[3 + static_cast<std::size_t>(j)] = arm_q[j];
  const Eigen::Isometry3d X_WE = TcpPose(p0.robot, q);
  const Eigen::Quaterniond quat(X_WE.linear());
  nlohmann::json j = TinyScenario();
  for (double t : {0.0, 1.0, 2.0})
    j["task"]["waypoints"].push_back(WaypointJson(t, X_WE.translation(), quat, arm_q[2]));
  Problem p;
  Read(j, &p);
  const PlanResult r = Plan(p, Threads(1));
  ASSERT_EQ(r.status, PlanStatus::kDdpOnly) << what << ": " << r.message;
  ExpectSound(p, r, what);
}

constexpr double kHalfPi = std::numbers::pi / 2.0;

TEST(ReachBoundary, StretchedElbowIsPlanned) {
  // q4 = 0: shoulder, elbow and wrist collinear, |SW| = d_se + d_ew exactly (the IK cosine is
  // clamped within kIkCosineTolerance).
  ExpectStationaryTaskPlans({0.0, kHalfPi, 0.0, 0.0, 0.0, kHalfPi, 0.0}, "elbow stretched");
  ExpectStationaryTaskPlans({0.4, 1.0, 0.2, 0.0, 0.3, -1.0, 0.5}, "elbow stretched, skewed");
}

TEST(SingularConfiguration, WristSingularIsPlanned) {
  // q6 = 0: axes 5 and 7 aligned, only q5 + q7 is determined.
  ExpectStationaryTaskPlans({0.0, 0.8, 0.0, -1.2, 0.0, 0.0, 0.0}, "wrist singular");
}

TEST(SingularConfiguration, ShoulderSingularIsPlanned) {
  // q2 = q4 = 0: the wrist centre on axis 1 (and at the reach boundary), q1 undetermined by the
  // wrist position.
  ExpectStationaryTaskPlans({0.3, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0}, "shoulder singular");
}

}  // namespace
}  // namespace owb::reliability
