// Closed-form q3-fixed IK: round trips, branch-id stability, degenerate poses, batched form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "kernels/arm_kinematics.hpp"
#include "kernels/ik_batch.hpp"
#include "robot/robot_kinematics.hpp"
#include "robot/robot_model.hpp"

namespace owb {
namespace {

using kern::ArmQ;

ArmQ RandomQ(const kern::SrsArm& arm, std::mt19937_64& rng) {
  ArmQ q;
  for (int j = 0; j < kern::kArmDof; ++j) {
    q[j] = std::uniform_real_distribution<double>(arm.q_min[j], arm.q_max[j])(rng);
  }
  return q;
}

double JointDistance(const ArmQ& a, const ArmQ& b) {
  double d = 0.0;
  for (int j = 0; j < kern::kArmDof; ++j) d = std::max(d, std::abs(kern::WrapAngle(a[j] - b[j])));
  return d;
}

struct PoseError {
  double position;
  double orientation;
};

PoseError Reproduce(const kern::SrsArm& arm, const ArmQ& q, const kern::ArmSkeleton& want) {
  kern::ArmSkeleton got;
  kern::ForwardSkeleton(arm, q, &got);
  const double ang = Eigen::AngleAxisd(got.R_MF.transpose() * want.R_MF).angle();
  return {(got.p_MF - want.p_MF).norm(), ang};
}

void ExpectFinite(const kern::IkSolutions& s) {
  for (int k = 0; k < s.count; ++k) {
    for (double v : s.q[k]) ASSERT_TRUE(std::isfinite(v));
  }
}

TEST(ArmIk, RoundTripOnTenThousandRandomConfigurations) {
  const kern::SrsArm arm = MakeAnalog1Iiwa14().Arm();
  std::mt19937_64 rng(20261214);
  int found = 0;
  double worst_p = 0.0;
  double worst_r = 0.0;
  for (int trial = 0; trial < 10000; ++trial) {
    const ArmQ q = RandomQ(arm, rng);
    kern::ArmSkeleton sk;
    kern::ForwardSkeleton(arm, q, &sk);
    kern::IkSolutions sol;
    const int n = kern::SolveIkFixedQ3(arm, sk.R_MF, sk.p_MF, q[2], true, &sol);
    ASSERT_GE(n, 1) << "trial " << trial;
    ExpectFinite(sol);
    int match = -1;
    for (int k = 0; k < n; ++k) {
      const PoseError e = Reproduce(arm, sol.q[k], sk);
      worst_p = std::max(worst_p, e.position);
      worst_r = std::max(worst_r, e.orientation);
      ASSERT_LT(e.position, 1e-10) << "trial " << trial << " branch " << int(sol.branch[k]);
      ASSERT_LT(e.orientation, 1e-10) << "trial " << trial << " branch " << int(sol.branch[k]);
      ASSERT_EQ(sol.q[k][2], q[2]);
      if (k > 0) {
        ASSERT_LT(sol.branch[k - 1], sol.branch[k]);
      }
      if (JointDistance(sol.q[k], q) < 1e-7) match = k;
    }
    ASSERT_GE(match, 0) << "trial " << trial << ": the original is not among the " << n;
    // The branch bits of the match agree with the signs of the original's q4 and q6.
    EXPECT_EQ((sol.branch[match] & 4) != 0, q[3] < 0.0);
    EXPECT_EQ((sol.branch[match] & 1) != 0, q[5] < 0.0);
    ++found;
  }
  EXPECT_EQ(found, 10000);
  RecordProperty("worst_position_error_m", std::to_string(worst_p));
  RecordProperty("worst_orientation_error_rad", std::to_string(worst_r));
}

TEST(ArmIk, GenericPoseHasEightBranchesWithoutLimits) {
  kern::SrsArm arm = MakeAnalog1Iiwa14().Arm();
  const ArmQ q = {0.3, 0.5, 0.2, -1.1, 0.4, 0.9, -0.3};
  kern::ArmSkeleton sk;
  kern::ForwardSkeleton(arm, q, &sk);
  kern::IkSolutions sol;
  ASSERT_EQ(kern::SolveIkFixedQ3(arm, sk.R_MF, sk.p_MF, q[2], false, &sol), 8);
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(sol.branch[k], k);
    EXPECT_EQ((sol.branch[k] & 4) != 0, sol.q[k][3] < 0.0);
    EXPECT_EQ((sol.branch[k] & 1) != 0, sol.q[k][5] < 0.0);
  }
}

// Distance of q from the singular sets of the q3-fixed IK, as the smallest of |sin q4|,
// |sin q6|, |sin(q2 + φ)| (double q2 root) and the wrist centre's distance to the a1 axis (m).
double SingularDistance(const kern::SrsArm& arm, const ArmQ& q) {
  const double s4 = std::sin(q[3]);
  const double vx = -arm.d_ew * s4 * std::cos(q[2]);
  const double vz = arm.d_se + arm.d_ew * std::cos(q[3]);
  const double phi = std::atan2(vx, vz);
  kern::ArmSkeleton sk;
  kern::ForwardSkeleton(arm, q, &sk);
  return std::min({std::abs(s4), std::abs(std::sin(q[5])), std::abs(std::sin(q[1] + phi)),
                   std::hypot(sk.p_MW.x(), sk.p_MW.y())});
}

TEST(ArmIk, BranchIdsAreStableAlongContinuousMotions) {
  const kern::SrsArm arm = MakeAnalog1Iiwa14().Arm();
  std::mt19937_64 rng(5);
  int paths = 0;
  for (int attempt = 0; attempt < 2000 && paths < 200; ++attempt) {
    // A straight joint-space segment, sampled densely, that stays away from every singular set.
    const ArmQ a = RandomQ(arm, rng);
    ArmQ b = RandomQ(arm, rng);
    b[2] = a[2];
    std::vector<ArmQ> samples;
    bool clear = true;
    for (int s = 0; s <= 200 && clear; ++s) {
      ArmQ q;
      for (int j = 0; j < kern::kArmDof; ++j) q[j] = a[j] + (b[j] - a[j]) * s / 200.0;
      clear = SingularDistance(arm, q) > 0.05;
      samples.push_back(q);
    }
    if (!clear) continue;
    ++paths;
    int branch = -1;
    ArmQ prev{};
    for (std::size_t s = 0; s < samples.size(); ++s) {
      const ArmQ& q = samples[s];
      kern::ArmSkeleton sk;
      kern::ForwardSkeleton(arm, q, &sk);
      kern::IkSolutions sol;
      const int n = kern::SolveIkFixedQ3(arm, sk.R_MF, sk.p_MF, q[2], false, &sol);
      int match = -1;
      for (int k = 0; k < n; ++k) {
        if (JointDistance(sol.q[k], q) < 1e-7) match = k;
      }
      ASSERT_GE(match, 0);
      if (branch < 0) {
        branch = sol.branch[match];
      } else {
        // The solution that continues the motion keeps its branch id.
        ASSERT_EQ(sol.branch[match], branch) << "path " << paths << " step " << s;
        ASSERT_LT(JointDistance(sol.q[match], prev), 0.1);
      }
      prev = sol.q[match];
    }
  }
  EXPECT_GE(paths, 100);
}

TEST(ArmIk, StretchedElbowReturnsCleanly) {
  const kern::SrsArm arm = MakeAnalog1Iiwa14().Arm();
  const ArmQ q = {0.4, 0.7, 0.3, 0.0, 0.5, 0.6, 0.1};
  kern::ArmSkeleton sk;
  kern::ForwardSkeleton(arm, q, &sk);
  kern::IkSolutions sol;
  const int n = kern::SolveIkFixedQ3(arm, sk.R_MF, sk.p_MF, q[2], true, &sol);
  ASSERT_GE(n, 1);
  ExpectFinite(sol);
  bool found = false;
  for (int k = 0; k < n; ++k) {
    EXPECT_LT(Reproduce(arm, sol.q[k], sk).position, 1e-9);
    EXPECT_EQ(sol.branch[k] & 4, 0) << "a stretched elbow has a single q4 = 0";
    found = found || JointDistance(sol.q[k], q) < 1e-6;
  }
  EXPECT_TRUE(found);
}

TEST(ArmIk, WristSingularityReturnsOneWristSolution) {
  const kern::SrsArm arm = MakeAnalog1Iiwa14().Arm();
  const ArmQ q = {0.4, 0.7, 0.3, -1.0, 0.5, 0.0, 0.1};
  kern::ArmSkeleton sk;
  kern::ForwardSkeleton(arm, q, &sk);
  kern::IkSolutions sol;
  const int n = kern::SolveIkFixedQ3(arm, sk.R_MF, sk.p_MF, q[2], true, &sol);
  ASSERT_GE(n, 1);
  ExpectFinite(sol);
  int singular_wrists = 0;
  for (int k = 0; k < n; ++k) {
    const PoseError e = Reproduce(arm, sol.q[k], sk);
    EXPECT_LT(e.position, 1e-10);
    EXPECT_LT(e.orientation, 1e-9);
    // The arm-position branch of the original reaches the wrist singularity: one wrist
    // solution with q6 = 0 and branch bit 0 (q5 is the chosen value, q7 takes q5 + q7).
    if (std::abs(kern::WrapAngle(sol.q[k][0] - q[0])) < 1e-9 &&
        std::abs(sol.q[k][1] - q[1]) < 1e-9 && std::abs(sol.q[k][3] - q[3]) < 1e-9) {
      ++singular_wrists;
      EXPECT_EQ(sol.branch[k] & 1, 0);
      EXPECT_EQ(sol.q[k][5], 0.0);
      EXPECT_NEAR(kern::WrapAngle(sol.q[k][4] + sol.q[k][6] - q[4] - q[6]), 0.0, 1e-9);
    }
  }
  EXPECT_EQ(singular_wrists, 1);
}

TEST(ArmIk, WristCentreOnTheFirstAxisChoosesQ1) {
  const kern::SrsArm arm = MakeAnalog1Iiwa14().Arm();
  // q2 = 0 and q4 = 0 put the wrist centre on the a1 axis.
  const ArmQ q = {0.0, 0.0, 0.3, 0.0, 0.5, 0.6, 0.1};
  kern::ArmSkeleton sk;
  kern::ForwardSkeleton(arm, q, &sk);
  kern::IkSolutions sol;
  kern::IkSingularChoice choice;
  choice.q1 = 0.25;
  const int n = kern::SolveIkFixedQ3(arm, sk.R_MF, sk.p_MF, q[2], true, &sol, choice);
  ASSERT_GE(n, 1);
  ExpectFinite(sol);
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(sol.q[k][0], 0.25);
    const PoseError e = Reproduce(arm, sol.q[k], sk);
    EXPECT_LT(e.position, 1e-10);
    EXPECT_LT(e.orientation, 1e-9);
  }
}

TEST(ArmIk, UnreachableAndNonFinitePosesGiveNoSolution) {
  const kern::SrsArm arm = MakeAnalog1Iiwa14().Arm();
  kern::IkSolutions sol;
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  EXPECT_EQ(kern::SolveIkFixedQ3(arm, R, Eigen::Vector3d(2.0, 0.0, 0.5), 0.0, false, &sol), 0);
  EXPECT_EQ(kern::SolveIkFixedQ3(arm, R, Eigen::Vector3d(0.0, 0.0, 0.36 + 0.126), 0.0, false, &sol),
            0);  // wrist centre on the shoulder: closer than |d_se - d_ew|
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(kern::SolveIkFixedQ3(arm, R, Eigen::Vector3d(nan, 0.0, 0.5), 0.0, false, &sol), 0);
  EXPECT_EQ(kern::SolveIkFixedQ3(arm, R, Eigen::Vector3d(1e300, 0.0, 0.5), 0.0, false, &sol), 0);
}

TEST(ArmIk, ReachBoundaryIsClampedNotRejected) {
  const kern::SrsArm arm = MakeAnalog1Iiwa14().Arm();
  // Fully stretched straight up, pushed outward by 1e-12 m.
  kern::IkSolutions sol;
  const Eigen::Vector3d p(0.0, 0.0, 0.36 + 0.42 + 0.40 + 0.126 + 1e-12);
  EXPECT_GE(kern::SolveIkFixedQ3(arm, Eigen::Matrix3d::Identity(), p, 0.0, true, &sol), 1);
  ExpectFinite(sol);
}

TEST(IkBatch, MatchesThePerPoseSolver) {
  const RobotModel m = MakeAnalog1Iiwa14();
  const kern::SrsArm arm = m.Arm();
  Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();
  X_WE.translation() = Eigen::Vector3d(1.2, 0.1, 0.6);
  X_WE.linear() = Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).matrix();
  std::vector<double> x, y, h;
  for (int k = -8; k <= 8; ++k) {
    for (int l = -8; l <= 8; ++l) {
      for (int mh = 0; mh < 31; ++mh) {
        x.push_back(0.1 * k);
        y.push_back(0.1 * l);
        h.push_back(kern::WrapAngle(mh * 2 * std::numbers::pi / 31));
      }
    }
  }
  const int n = static_cast<int>(x.size());
  const auto slots = static_cast<std::size_t>(n) * 8;
  std::vector<std::vector<double>> q(7, std::vector<double>(slots));
  std::vector<std::uint8_t> branch(slots), count(static_cast<std::size_t>(n));
  kern::IkTableView view;
  for (int j = 0; j < 7; ++j) view.q[j] = q[j].data();
  view.branch = branch.data();
  view.count = count.data();
  kern::IkBatchTask task;
  task.R_WF = X_WE.linear();
  task.p_WF = X_WE.translation() - m.tool_length * X_WE.linear().col(2);
  task.q3 = 0.1;
  task.R_BM = m.X_BM.linear();
  task.p_BM = m.X_BM.translation();
  const int total = kern::SolveIkBatch(arm, task, x.data(), y.data(), h.data(), 0, n, view);
  int expect_total = 0;
  for (int p = 0; p < n; ++p) {
    kern::IkSolutions sol;
    const int c = SolveTaskIk(m, X_WE, 0.1, x[p], y[p], h[p], &sol);
    expect_total += c;
    ASSERT_EQ(count[p], c);
    for (int k = 0; k < c; ++k) {
      ASSERT_EQ(branch[p * 8 + k], sol.branch[k]);
      for (int j = 0; j < 7; ++j) ASSERT_NEAR(q[j][p * 8 + k], sol.q[k][j], 1e-12);
    }
  }
  EXPECT_EQ(total, expect_total);
  EXPECT_GT(total, 0);
}

}  // namespace
}  // namespace owb
