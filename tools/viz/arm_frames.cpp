#include "viz/arm_frames.hpp"

#include <numbers>

namespace owb::viz {
namespace {

// Joint origins of iiwa14.xacro (iiwa_stack, BSD-2): link_{k-1} → link_k, xyz and rpy with the
// URDF convention R = Rz(yaw)·Ry(pitch)·Rx(roll).
struct XacroOrigin {
  double x, y, z, roll, pitch, yaw;
};
constexpr double kPi = std::numbers::pi;
constexpr std::array<XacroOrigin, kern::kArmDof> kIiwaJoints = {{
    {0, 0, 0.1575, 0, 0, 0},
    {0, 0, 0.2025, kPi / 2, 0, kPi},
    {0, 0.2045, 0, kPi / 2, 0, kPi},
    {0, 0, 0.2155, kPi / 2, 0, 0},
    {0, 0.1845, 0, -kPi / 2, kPi, 0},
    {0, 0, 0.2155, kPi / 2, 0, 0},
    {0, 0.081, 0, -kPi / 2, kPi, 0},
}};

Eigen::Isometry3d OriginTransform(const XacroOrigin& o) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(o.pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(o.roll, Eigen::Vector3d::UnitX()))
                   .matrix();
  X.translation() = Eigen::Vector3d(o.x, o.y, o.z);
  return X;
}

std::array<Eigen::Isometry3d, kArmLinks> MakeIiwaMeshOffsets() {
  // At q = 0 both chains are evaluated from the same link_0 = M; X_CkUk = X_MCk(0)⁻¹·X_MUk(0).
  const RobotModel iiwa = MakeAnalog1Iiwa14();
  ArmFrames frames;
  ComputeArmFrames(iiwa, kern::ArmQ{}, &frames);
  std::array<Eigen::Isometry3d, kArmLinks> out;
  Eigen::Isometry3d X_MU = Eigen::Isometry3d::Identity();
  out[0] = Eigen::Isometry3d::Identity();
  for (int k = 1; k < kArmLinks; ++k) {
    X_MU = X_MU * OriginTransform(kIiwaJoints[k - 1]);
    out[k] = frames.X_MC[k].inverse() * X_MU;
  }
  return out;
}

}  // namespace

Eigen::Vector3d JointOffset(const kern::SrsArm& arm, int k) {
  // Joint k's origin in C_{k-1}: S above M, E above S, W above E (all along the previous z).
  switch (k) {
    case 2:
      return {0.0, 0.0, arm.d_bs};
    case 4:
      return {0.0, 0.0, arm.d_se};
    case 6:
      return {0.0, 0.0, arm.d_ew};
    default:
      return Eigen::Vector3d::Zero();
  }
}

void ComputeArmFrames(const RobotModel& model, const kern::ArmQ& q, ArmFrames* out) {
  const kern::SrsArm arm = model.Arm();
  kern::ArmSkeleton sk;
  kern::ForwardSkeleton(arm, q, &sk);
  std::array<Eigen::Matrix3d, kern::kArmDof> R;
  kern::CompactFrames(q, &R);
  const std::array<Eigen::Vector3d, kern::kArmDof> origin = {
      Eigen::Vector3d::Zero(), sk.p_MS, sk.p_MS, sk.p_ME, sk.p_ME, sk.p_MW, sk.p_MW};
  out->X_MC[0] = Eigen::Isometry3d::Identity();
  for (int k = 1; k < kArmLinks; ++k) {
    out->X_MC[k] = Eigen::Isometry3d::Identity();
    out->X_MC[k].linear() = R[k - 1];
    out->X_MC[k].translation() = origin[k - 1];
  }
  out->X_MF = Eigen::Isometry3d::Identity();
  out->X_MF.linear() = sk.R_MF;
  out->X_MF.translation() = sk.p_MF;
}

const std::array<Eigen::Isometry3d, kArmLinks>& IiwaMeshOffsets() {
  static const std::array<Eigen::Isometry3d, kArmLinks> offsets = MakeIiwaMeshOffsets();
  return offsets;
}

kern::ArmQ ArmCoordinates(const std::array<double, 10>& q) {
  return {q[3], q[4], q[5], q[6], q[7], q[8], q[9]};
}

}  // namespace owb::viz
