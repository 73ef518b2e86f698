#include "robot/robot_kinematics.hpp"

#include <cmath>

namespace owb {

Eigen::Isometry3d BasePose(double x, double y, double h) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(h, Eigen::Vector3d::UnitZ()).matrix();
  X.translation() = Eigen::Vector3d(x, y, 0.0);
  return X;
}

namespace {
kern::ArmQ ArmPart(const Q& q) { return {q[3], q[4], q[5], q[6], q[7], q[8], q[9]}; }
}  // namespace

void RobotForward(const RobotModel& model, const Q& q, RobotPoints* out) {
  kern::ArmSkeleton sk;
  kern::ForwardSkeleton(model.Arm(), ArmPart(q), &sk);
  out->X_WB = BasePose(q[0], q[1], q[2]);
  const Eigen::Isometry3d X_WM = out->X_WB * model.X_BM;
  const Eigen::Vector3d p_MT = sk.p_MF + model.tool_length * sk.R_MF.col(2);
  out->p_W[static_cast<int>(ArmPoint::kMount)] = X_WM.translation();
  out->p_W[static_cast<int>(ArmPoint::kShoulder)] = X_WM * sk.p_MS;
  out->p_W[static_cast<int>(ArmPoint::kElbow)] = X_WM * sk.p_ME;
  out->p_W[static_cast<int>(ArmPoint::kWrist)] = X_WM * sk.p_MW;
  out->p_W[static_cast<int>(ArmPoint::kFlange)] = X_WM * sk.p_MF;
  out->p_W[static_cast<int>(ArmPoint::kTcp)] = X_WM * p_MT;
  out->R_WE = X_WM.linear() * sk.R_MF;
}

Eigen::Isometry3d TcpPose(const RobotModel& model, const Q& q) {
  RobotPoints pts;
  RobotForward(model, q, &pts);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = pts.R_WE;
  X.translation() = pts.p_W[static_cast<int>(ArmPoint::kTcp)];
  return X;
}

Eigen::Isometry3d CameraPose(const RobotModel& model, double x, double y, double h) {
  return BasePose(x, y, h) * model.camera.X_BC;
}

Eigen::Matrix<double, 6, kDof> TcpJacobian(const RobotModel& model, const Q& q) {
  const kern::SrsArm arm = model.Arm();
  const kern::ArmQ qa = ArmPart(q);
  kern::ArmSkeleton sk;
  kern::ForwardSkeleton(arm, qa, &sk);
  const Eigen::Vector3d p_MT = sk.p_MF + model.tool_length * sk.R_MF.col(2);
  Eigen::Matrix<double, 6, kern::kArmDof> J_M;
  kern::ArmPointJacobian(arm, qa, p_MT, &J_M);

  const Eigen::Isometry3d X_WB = BasePose(q[0], q[1], q[2]);
  const Eigen::Matrix3d R_WM = X_WB.linear() * model.X_BM.linear();
  const Eigen::Vector3d p_WT = X_WB * (model.X_BM * p_MT);
  Eigen::Matrix<double, 6, kDof> J = Eigen::Matrix<double, 6, kDof>::Zero();
  J(0, 0) = 1.0;  // base x
  J(1, 1) = 1.0;  // base y
  // Heading: rotation about the world z axis through the base origin.
  J.block<3, 1>(0, 2) = Eigen::Vector3d::UnitZ().cross(p_WT - X_WB.translation());
  J(5, 2) = 1.0;
  J.block<3, kern::kArmDof>(0, 3) = R_WM * J_M.topRows<3>();
  J.block<3, kern::kArmDof>(3, 3) = R_WM * J_M.bottomRows<3>();
  return J;
}

void FlangeInMount(const RobotModel& model, const Eigen::Isometry3d& X_WE, double x, double y,
                   double h, Eigen::Matrix3d* R_MF, Eigen::Vector3d* p_MF) {
  const Eigen::Isometry3d X_WM = BasePose(x, y, h) * model.X_BM;
  const Eigen::Matrix3d R_MW = X_WM.linear().transpose();
  const Eigen::Vector3d p_WF = X_WE.translation() - model.tool_length * X_WE.linear().col(2);
  *R_MF = R_MW * X_WE.linear();
  *p_MF = R_MW * (p_WF - X_WM.translation());
}

int SolveTaskIk(const RobotModel& model, const Eigen::Isometry3d& X_WE, double q3, double x,
                double y, double h, kern::IkSolutions* out) {
  Eigen::Matrix3d R_MF;
  Eigen::Vector3d p_MF;
  FlangeInMount(model, X_WE, x, y, h, &R_MF, &p_MF);
  return kern::SolveIkFixedQ3(model.Arm(), R_MF, p_MF, q3, true, out);
}

}  // namespace owb
