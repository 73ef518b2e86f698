// Link frames of the arm for drawing and for export, from our kinematics only (the compact form
// of shared/spec/robot.md, kernels/arm_kinematics.hpp): frame C_k of link k (k = 1..7) has the
// orientation R_M,k of kern::CompactFrames and its origin on joint k's axis at a point fixed in
// link k: C_1 at M, C_2 and C_3 at the shoulder S, C_4 and C_5 at the elbow E, C_6 and C_7 at
// the wrist centre W; C_0 = M. At q = 0 every C_k has the orientation of M, so joint k is a
// pure translation along M's z followed by a rotation about kJointAxis[k-1].
//
// The iiwa visual meshes live in the iiwa_stack link frames U_k (iiwa14.xacro). U_k and C_k are
// both rigid with link k, so X_CkUk is a constant of the arm, computed here from the xacro's
// joint origins (tests/viz/arm_frames_test.cpp checks it is constant over random q).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "kernels/arm_kinematics.hpp"
#include "robot/robot_model.hpp"

namespace owb::viz {

inline constexpr int kArmLinks = 8;  ///< link_0 (the mount) .. link_7

/// Rotation axis of joint k (index k-1) in the frame C_{k-1} (= in C_k): the compact form's
/// Rz Ry Rz Ry(-·) Rz Ry Rz.
inline const std::array<Eigen::Vector3d, kern::kArmDof> kJointAxis = {
    Eigen::Vector3d::UnitZ(),  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
    -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
    Eigen::Vector3d::UnitZ()};

/// Origin of joint k (index k-1) in C_{k-1}: a translation along z (the arm's d values).
Eigen::Vector3d JointOffset(const kern::SrsArm& arm, int k);

/// Frames C_0..C_7 in M, and the flange X_MF (orientation R_MF, origin F).
struct ArmFrames {
  std::array<Eigen::Isometry3d, kArmLinks> X_MC;
  Eigen::Isometry3d X_MF;
};
void ComputeArmFrames(const RobotModel& model, const kern::ArmQ& q, ArmFrames* out);

/// X_CkUk for k = 0..7: where the iiwa_stack link frame (and its meshes) sits in our link frame.
const std::array<Eigen::Isometry3d, kArmLinks>& IiwaMeshOffsets();

/// The arm coordinates q[3..9] of a 10-vector.
kern::ArmQ ArmCoordinates(const std::array<double, 10>& q);

}  // namespace owb::viz
