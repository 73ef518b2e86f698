// FK of the compact form against two independent chains: the standard DH table of robot.md and
// the URDF joint origins of iiwa14.xacro; the TCP Jacobian against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "kernels/arm_kinematics.hpp"
#include "kernels/urdf_chain.hpp"
#include "robot/robot_kinematics.hpp"
#include "robot/robot_model.hpp"

namespace owb {
namespace {

kern::ArmQ RandomQ(const RobotModel& m, std::mt19937_64& rng) {
  kern::ArmQ q;
  for (int j = 0; j < kern::kArmDof; ++j) {
    q[j] = std::uniform_real_distribution<double>(m.joints[j].q_min, m.joints[j].q_max)(rng);
  }
  return q;
}

Eigen::Isometry3d DhChain(const RobotModel& m, const kern::ArmQ& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kern::kArmDof; ++i) {
    const DhRow& r = m.dh[i];
    Eigen::Isometry3d A = Eigen::Isometry3d::Identity();
    A.rotate(Eigen::AngleAxisd(q[i] + r.theta_offset, Eigen::Vector3d::UnitZ()));
    A.translate(Eigen::Vector3d(0, 0, r.d));
    A.translate(Eigen::Vector3d(r.a, 0, 0));
    A.rotate(Eigen::AngleAxisd(r.alpha, Eigen::Vector3d::UnitX()));
    X = X * A;
  }
  return X;
}

TEST(ArmFk, FlangeMatchesStandardDhTable) {
  const RobotModel m = MakeAnalog1Iiwa14();
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const kern::ArmQ q = RandomQ(m, rng);
    kern::ArmSkeleton sk;
    kern::ForwardSkeleton(m.Arm(), q, &sk);
    const Eigen::Isometry3d X = DhChain(m, q);
    ASSERT_LT((X.translation() - sk.p_MF).norm(), 1e-12);
    ASSERT_LT((X.linear() - sk.R_MF).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ArmFk, FlangeAndJointCentresMatchUrdfChain) {
  const RobotModel m = MakeAnalog1Iiwa14();
  const test::UrdfChain urdf =
      test::LoadUrdfChain(std::string(OWB_SOURCE_DIR) + "/engine/data/iiwa14/iiwa14.xacro");
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    const kern::ArmQ q = RandomQ(m, rng);
    kern::ArmSkeleton sk;
    kern::ForwardSkeleton(m.Arm(), q, &sk);
    std::array<Eigen::Isometry3d, 8> links;
    Eigen::Isometry3d ee;
    urdf.Frames(q, &links, &ee);
    ASSERT_LT((ee.translation() - sk.p_MF).norm(), 1e-12) << "trial " << trial;
    ASSERT_LT((ee.linear() - sk.R_MF).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
    // S, E and W are the origins of link_2, link_4 and link_6 of the URDF.
    ASSERT_LT((links[2].translation() - sk.p_MS).norm(), 1e-12);
    ASSERT_LT((links[4].translation() - sk.p_ME).norm(), 1e-12);
    ASSERT_LT((links[6].translation() - sk.p_MW).norm(), 1e-12);
  }
}

// CompactFrames multiplies by the elementary rotations without their zero terms; that must be
// the full 3×3 product bit for bit (the same terms in the same order), over the whole joint
// range and beyond it.
TEST(ArmFk, CompactFramesAreTheFullRotationProductsBitForBit) {
  auto rz = [](double a) {
    Eigen::Matrix3d r;
    r << std::cos(a), -std::sin(a), 0.0, std::sin(a), std::cos(a), 0.0, 0.0, 0.0, 1.0;
    return r;
  };
  auto ry = [](double c, double s) {
    Eigen::Matrix3d r;
    r << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
    return r;
  };
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int trial = 0; trial < 5000; ++trial) {
    kern::ArmQ q;
    for (double& v : q) v = u(rng);
    if (trial == 0) q.fill(0.0);
    std::array<Eigen::Matrix3d, kern::kArmDof> want;
    want[0] = rz(q[0]);
    want[1] = want[0] * ry(std::cos(q[1]), std::sin(q[1]));
    want[2] = want[1] * rz(q[2]);
    want[3] = want[2] * ry(std::cos(q[3]), -std::sin(q[3]));
    want[4] = want[3] * rz(q[4]);
    want[5] = want[4] * ry(std::cos(q[5]), std::sin(q[5]));
    want[6] = want[5] * rz(q[6]);
    std::array<Eigen::Matrix3d, kern::kArmDof> got;
    kern::CompactFrames(q, &got);
    for (int k = 0; k < kern::kArmDof; ++k) {
      for (int e = 0; e < 9; ++e) {
        // == treats -0 and +0 alike: a zero term dropped may flip the sign of an exact zero.
        ASSERT_EQ(got[k].data()[e], want[k].data()[e]) << "trial " << trial << " frame " << k;
      }
    }
  }
}

// WrapAngle's shortcut for one turn off must return what std::remainder gives, bit for bit.
TEST(ArmFk, WrapAngleMatchesTheRemainderRule) {
  auto reference = [](double a) {
    constexpr double kPi = std::numbers::pi;
    if (a > kPi || a <= -kPi) {
      a = std::remainder(a, 2.0 * kPi);
      if (a <= -kPi) a += 2.0 * kPi;
    }
    return a;
  };
  std::vector<double> a;
  constexpr double kPi = std::numbers::pi;
  for (const double m : {1.0, 2.0, 2.5, 3.0, 4.0}) {
    for (const double sign : {1.0, -1.0}) {
      const double v = sign * m * kPi;
      a.insert(a.end(), {v, std::nextafter(v, 0.0), std::nextafter(v, 10.0 * v)});
    }
  }
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-12.0, 12.0);
  for (int i = 0; i < 200000; ++i) a.push_back(u(rng));
  for (const double v : a) {
    const double got = kern::WrapAngle(v);
    ASSERT_EQ(got, reference(v)) << std::hexfloat << v;
    ASSERT_TRUE(got > -kPi && got <= kPi) << std::hexfloat << v;
  }
}

TEST(RobotFk, CameraAndMountFollowTheBase) {
  const RobotModel m = MakeAnalog1Iiwa14();
  const Eigen::Isometry3d X_WC = CameraPose(m, 1.0, 2.0, std::numbers::pi / 2);
  // Camera at (0.40, 0.25, 1.20) in B; B rotated by 90°: x_B = +y_W.
  EXPECT_NEAR(X_WC.translation().x(), 1.0 - 0.25, 1e-15);
  EXPECT_NEAR(X_WC.translation().y(), 2.0 + 0.40, 1e-15);
  EXPECT_NEAR(X_WC.translation().z(), 1.20, 1e-15);
  // Optical axis pitched 30° down, pointing along +y_W.
  const Eigen::Vector3d x_C = X_WC.linear().col(0);
  EXPECT_NEAR(x_C.x(), 0.0, 1e-15);
  EXPECT_NEAR(x_C.y(), std::cos(30.0 * std::numbers::pi / 180), 1e-15);
  EXPECT_NEAR(x_C.z(), -0.5, 1e-15);

  Q q{};
  q[0] = 1.0;
  q[1] = 2.0;
  q[2] = std::numbers::pi / 2;
  RobotPoints pts;
  RobotForward(m, q, &pts);
  // All arm joints zero: the arm stands straight up from the mount.
  const Eigen::Vector3d p_WM = pts.p_W[static_cast<int>(ArmPoint::kMount)];
  EXPECT_NEAR(p_WM.x(), 1.0 + 0.15, 1e-15);
  EXPECT_NEAR(p_WM.y(), 2.0 + 0.50, 1e-15);
  EXPECT_NEAR(p_WM.z(), 0.55, 1e-15);
  EXPECT_NEAR(pts.p_W[static_cast<int>(ArmPoint::kTcp)].z(), 0.55 + 1.306 + 0.15, 1e-12);
}

TEST(RobotFk, TcpJacobianMatchesFiniteDifferences) {
  const RobotModel m = MakeAnalog1Iiwa14();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    Q q{};
    q[0] = u(rng);
    q[1] = u(rng);
    q[2] = u(rng);
    const kern::ArmQ qa = RandomQ(m, rng);
    for (int j = 0; j < kern::kArmDof; ++j) q[3 + j] = qa[j];
    const Eigen::Matrix<double, 6, kDof> J = TcpJacobian(m, q);
    const Eigen::Isometry3d X0 = TcpPose(m, q);
    constexpr double kH = 1e-6;
    for (int c = 0; c < kDof; ++c) {
      Q qp = q;
      Q qm = q;
      qp[c] += kH;
      qm[c] -= kH;
      const Eigen::Isometry3d Xp = TcpPose(m, qp);
      const Eigen::Isometry3d Xm = TcpPose(m, qm);
      const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * kH);
      // ω from the skew part of dR·Rᵀ.
      const Eigen::Matrix3d dR = (Xp.linear() - Xm.linear()) / (2 * kH) * X0.linear().transpose();
      const Eigen::Vector3d w(dR(2, 1), dR(0, 2), dR(1, 0));
      ASSERT_LT((J.block<3, 1>(0, c) - v).norm(), 1e-7) << "column " << c;
      ASSERT_LT((J.block<3, 1>(3, c) - w).norm(), 1e-7) << "column " << c;
    }
  }
}

TEST(RobotModel, BuiltinIsValidAndHasTheCheckedPairsOfRobotMd) {
  const RobotModel m = MakeAnalog1Iiwa14();
  EXPECT_EQ(m.Validate(), "");
  EXPECT_EQ(m.bodies.size(), 14u);
  EXPECT_EQ(m.self_pairs.size(), 4u + 1u + 6u * 7u);
  for (const auto& [a, b] : m.self_pairs) {
    EXPECT_GE(a, 0);
    EXPECT_GE(b, 0);
  }
  RobotModel bad = m;
  bad.dh[1].a = 0.1;
  EXPECT_NE(bad.Validate(), "");
}

}  // namespace
}  // namespace owb
