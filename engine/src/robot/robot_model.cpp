// The built-in model analog1_iiwa14: every number below is a value of shared/spec/robot.md.
#include "robot/robot_model.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace owb {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Body ArmCapsule(std::string name, ArmPoint from, ArmPoint to, double radius, bool vs_ground) {
  Body b;
  b.name = std::move(name);
  b.shape = ShapeKind::kCapsule;
  b.attachment = Attachment::kArm;
  b.from = from;
  b.to = to;
  b.radius = radius;
  b.vs_ground = vs_ground;
  return b;
}

Body ArmSphere(std::string name, ArmPoint at, double radius) {
  Body b = ArmCapsule(std::move(name), at, at, radius, true);
  b.shape = ShapeKind::kSphere;
  return b;
}

Body BaseBox(std::string name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
  Body b;
  b.name = std::move(name);
  b.shape = ShapeKind::kBox;
  b.attachment = Attachment::kBase;
  b.p0_B = centre;
  b.p1_B = centre;
  b.size = size;
  return b;
}

Body BaseCylinder(std::string name, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                  double radius) {
  Body b;
  b.name = std::move(name);
  b.shape = ShapeKind::kCylinder;
  b.attachment = Attachment::kBase;
  b.p0_B = p0;
  b.p1_B = p1;
  b.radius = radius;
  return b;
}

Body Wheel(std::string name, double x, double y) {
  // Cylinder r 0.20, width 0.15, axis along y, centre (x, y, 0.20).
  return BaseCylinder(std::move(name), {x, y - 0.075, 0.20}, {x, y + 0.075, 0.20}, 0.20);
}

}  // namespace

int RobotModel::BodyIndex(std::string_view name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

kern::SrsArm RobotModel::Arm() const {
  kern::SrsArm arm;
  arm.d_bs = dh[0].d;
  arm.d_se = dh[2].d;
  arm.d_ew = dh[4].d;
  arm.d_wf = dh[6].d;
  for (int j = 0; j < kern::kArmDof; ++j) {
    arm.q_min[j] = joints[j].q_min;
    arm.q_max[j] = joints[j].q_max;
  }
  return arm;
}

std::string RobotModel::Validate() const {
  std::ostringstream err;
  // The closed-form IK of robot.md needs the iiwa structure: no link lengths, offsets only on
  // the odd joints, twists (-,+,+,-,-,+,0)·π/2 and no joint-angle offsets.
  constexpr std::array<double, kern::kArmDof> kAlpha = {-kPi / 2, kPi / 2, kPi / 2, -kPi / 2,
                                                        -kPi / 2, kPi / 2, 0.0};
  for (int j = 0; j < kern::kArmDof; ++j) {
    const DhRow& r = dh[j];
    const bool even = (j % 2) == 1;  // joints 2, 4, 6
    if (r.a != 0.0 || std::abs(r.alpha - kAlpha[j]) > 1e-12 || r.theta_offset != 0.0 ||
        (even && r.d != 0.0) || (!even && !(r.d > 0.0))) {
      err << "arm.dh[" << j << "]: the closed-form IK needs a = 0, alpha = " << kAlpha[j]
          << ", theta_offset = 0 and d " << (even ? "= 0" : "> 0");
      return err.str();
    }
    const ArmJointLimits& l = joints[j];
    if (!(l.q_min < l.q_max) || !(l.v_max > 0.0) || !(l.a_max > 0.0)) {
      err << "arm.joints[" << j << "]: needs q_min < q_max and positive v_max, a_max";
      return err.str();
    }
  }
  if (!(tool_length >= 0.0)) return "tool: length must be >= 0";
  if (!(base.v_max > 0.0) || !(base.omega_max > 0.0) || !(base.a_max > 0.0) ||
      !(base.alpha_max > 0.0)) {
    return "base: v_max, omega_max, a_max, alpha_max must be positive";
  }
  for (const auto& [a, b] : self_pairs) {
    if (a < 0 || b < 0 || a >= static_cast<int>(bodies.size()) ||
        b >= static_cast<int>(bodies.size()) || a == b) {
      return "self-collision pair with an unknown body";
    }
  }
  for (const Body& b : bodies) {
    if (!(b.radius >= 0.0) || (b.shape == ShapeKind::kBox && !(b.size.minCoeff() > 0.0))) {
      return "bodies." + b.name + ": radius must be >= 0 and box sizes > 0";
    }
  }
  return {};
}

RobotModel MakeAnalog1Iiwa14() {
  RobotModel m;
  m.id = "analog1_iiwa14";
  m.joint_names = {"base_x", "base_y", "base_heading", "a1", "a2", "a3", "a4", "a5", "a6", "a7"};
  m.dh = {DhRow{0.0, -kPi / 2, 0.36}, DhRow{0.0, kPi / 2, 0.0},   DhRow{0.0, kPi / 2, 0.42},
          DhRow{0.0, -kPi / 2, 0.0},  DhRow{0.0, -kPi / 2, 0.40}, DhRow{0.0, kPi / 2, 0.0},
          DhRow{0.0, 0.0, 0.126}};
  constexpr std::array<double, kern::kArmDof> kLimitDeg = {170, 120, 170, 120, 170, 120, 175};
  constexpr std::array<double, kern::kArmDof> kVelDeg = {85, 85, 100, 75, 130, 135, 135};
  constexpr std::array<double, kern::kArmDof> kAcc = {8.57, 8.57, 8.74, 11.36, 12.23, 15.72, 15.72};
  for (int j = 0; j < kern::kArmDof; ++j) {
    m.joints[j] = {-kLimitDeg[j] * kDeg, kLimitDeg[j] * kDeg, kVelDeg[j] * kDeg, kAcc[j]};
  }
  m.tool_length = 0.15;
  m.X_BM = Eigen::Isometry3d::Identity();
  m.X_BM.translation() = Eigen::Vector3d(0.50, -0.15, 0.55);
  m.camera.X_BC = Eigen::Isometry3d::Identity();
  m.camera.X_BC.translation() = Eigen::Vector3d(0.40, 0.25, 1.20);
  m.camera.X_BC.linear() = Eigen::AngleAxisd(30.0 * kDeg, Eigen::Vector3d::UnitY()).matrix();
  m.base = BaseLimits{};
  m.envelope = Envelope{};

  using P = ArmPoint;
  m.bodies = {
      ArmCapsule("link01", P::kMount, P::kShoulder, 0.155, false),
      ArmCapsule("upper_arm", P::kShoulder, P::kElbow, 0.105, true),
      ArmSphere("elbow", P::kElbow, 0.125),
      ArmCapsule("forearm", P::kElbow, P::kWrist, 0.10, true),
      ArmSphere("wrist_centre", P::kWrist, 0.10),
      ArmCapsule("wrist", P::kWrist, P::kFlange, 0.09, true),
      ArmCapsule("tool", P::kFlange, P::kTcp, 0.05, false),
      BaseBox("chassis", {0.0, 0.0, 0.35}, {1.20, 0.80, 0.40}),
      Wheel("wheel_fl", 0.45, 0.475),
      Wheel("wheel_fr", 0.45, -0.475),
      Wheel("wheel_rl", -0.45, 0.475),
      Wheel("wheel_rr", -0.45, -0.475),
      BaseCylinder("mast", {0.40, 0.25, 0.55}, {0.40, 0.25, 1.15}, 0.04),
      BaseBox("camera_head", {0.40, 0.25, 1.20}, {0.10, 0.20, 0.10}),
  };
  m.bodies[6].is_tool = true;

  auto pair = [&m](std::string_view a, std::string_view b) {
    m.self_pairs.emplace_back(m.BodyIndex(a), m.BodyIndex(b));
  };
  for (const char* a : {"forearm", "wrist_centre", "wrist", "tool"}) pair(a, "link01");
  pair("tool", "upper_arm");
  for (const char* a : {"upper_arm", "elbow", "forearm", "wrist_centre", "wrist", "tool"}) {
    for (const char* r :
         {"chassis", "wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr", "mast", "camera_head"}) {
      pair(a, r);
    }
  }
  return m;
}

bool MakeBuiltinRobot(std::string_view id, RobotModel* out) {
  if (id == "analog1_iiwa14") {
    *out = MakeAnalog1Iiwa14();
    return true;
  }
  return false;
}

}  // namespace owb
