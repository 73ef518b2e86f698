// Whole-robot kinematics in the world frame W for the 10-DOF configuration
// q = (x, y, h, q1..q7) of problem.md §2: base pose X_WB = Trans(x, y, 0)·Rz(h), mount X_BM,
// arm compact form (kernels/arm_kinematics.hpp), tool X_FE = Trans(0, 0, tool_length).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "kernels/arm_kinematics.hpp"
#include "robot/robot_model.hpp"

namespace owb {

inline constexpr int kDof = 10;
using Q = std::array<double, kDof>;

/// Base pose X_WB of (x, y, h).
Eigen::Isometry3d BasePose(double x, double y, double h);

/// World positions of the arm's skeleton points (index = ArmPoint) and the TCP orientation.
struct RobotPoints {
  std::array<Eigen::Vector3d, kArmPointCount> p_W;
  Eigen::Matrix3d R_WE;  ///< TCP (= flange) orientation in W
  Eigen::Isometry3d X_WB;
};

/// Forward kinematics of every skeleton point of the arm, in W.
void RobotForward(const RobotModel& model, const Q& q, RobotPoints* out);

/// TCP pose X_WE.
Eigen::Isometry3d TcpPose(const RobotModel& model, const Q& q);

/// Camera pose X_WC (x axis = optical axis).
Eigen::Isometry3d CameraPose(const RobotModel& model, double x, double y, double h);

/// Geometric Jacobian of the TCP in W (rows: v, ω; columns: the 10 coordinates of q).
Eigen::Matrix<double, 6, kDof> TcpJacobian(const RobotModel& model, const Q& q);

/// Flange pose in the mount frame M for a TCP pose X_WE and a base pose (x, y, h).
void FlangeInMount(const RobotModel& model, const Eigen::Isometry3d& X_WE, double x, double y,
                   double h, Eigen::Matrix3d* R_MF, Eigen::Vector3d* p_MF);

/// Every q3-fixed IK branch of the TCP pose X_WE from base pose (x, y, h), within limits.
int SolveTaskIk(const RobotModel& model, const Eigen::Isometry3d& X_WE, double q3, double x,
                double y, double h, kern::IkSolutions* out);

}  // namespace owb
