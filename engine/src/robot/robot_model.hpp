// The robot model as data (shared/spec/robot.md): arm DH table and limits, tool, mount, camera,
// base limits, collision bodies and the checked self-collision pairs. A RobotModel is immutable
// once built and shared by const reference between threads; every value can be overridden from
// a scenario file (robot.overrides) before it is frozen.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "kernels/arm_kinematics.hpp"

namespace owb {

/// One row of the standard DH table: θ_i = q_i + theta_offset.
struct DhRow {
  double a = 0.0;             ///< link length, m
  double alpha = 0.0;         ///< link twist, rad
  double d = 0.0;             ///< link offset, m
  double theta_offset = 0.0;  ///< joint angle offset, rad
};

/// Limits of one arm joint.
struct ArmJointLimits {
  double q_min = 0.0;  ///< lower position limit, rad
  double q_max = 0.0;  ///< upper position limit, rad
  double v_max = 0.0;  ///< velocity limit |q̇| ≤ v_max, rad/s
  double a_max = 0.0;  ///< acceleration limit |q̈| ≤ a_max, rad/s²
};

/// Base (differential drive) limits.
struct BaseLimits {
  double v_max = 0.3;      ///< path speed, m/s
  double omega_max = 0.6;  ///< heading rate, rad/s
  double a_max = 0.3;      ///< path acceleration, m/s² (only with planner.base_acceleration)
  double alpha_max = 0.6;  ///< heading acceleration, rad/s² (only with base_acceleration)
};

/// The navigation camera: pose in B (x axis = optical axis) and pinhole optics for image plots.
struct CameraModel {
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  double focal_length = 0.008;    ///< m
  double sensor_width = 0.0064;   ///< m
  double sensor_height = 0.0048;  ///< m
};

/// Axis-aligned rover envelope in B (footprint "rectangle").
struct Envelope {
  double x_min = -0.65;
  double x_max = 0.65;
  double y_min = -0.55;
  double y_max = 0.55;
};

enum class ShapeKind : std::uint8_t { kSphere, kCapsule, kCylinder, kBox };
enum class Attachment : std::uint8_t { kArm, kBase };
/// Skeleton points of the arm that arm bodies are spanned between (robot.md).
enum class ArmPoint : std::uint8_t { kMount, kShoulder, kElbow, kWrist, kFlange, kTcp };
inline constexpr int kArmPointCount = 6;

/// One simplified collision body. Arm bodies are spheres (at `from`) or capsules (from → to)
/// on skeleton points; base bodies are fixed in B: spheres/capsules/cylinders between p0_B and
/// p1_B (a sphere at p0_B), boxes with centre p0_B, full extents `size` and orientation R_B.
struct Body {
  std::string name;
  ShapeKind shape = ShapeKind::kSphere;
  Attachment attachment = Attachment::kArm;
  ArmPoint from = ArmPoint::kMount;
  ArmPoint to = ArmPoint::kMount;
  Eigen::Vector3d p0_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_B = Eigen::Matrix3d::Identity();
  double radius = 0.0;     ///< m (sphere, capsule, cylinder)
  bool vs_ground = false;  ///< checked against the ground plane z = 0
  bool is_tool = false;    ///< the sampling tool (ground exemption, shadow_ignore_tool)
};

struct RobotModel {
  std::string id;                           ///< e.g. "analog1_iiwa14"
  std::array<std::string, 10> joint_names;  ///< base_x base_y base_heading a1..a7
  std::array<DhRow, kern::kArmDof> dh{};
  std::array<ArmJointLimits, kern::kArmDof> joints{};
  double tool_length = 0.15;  ///< TCP = flange + tool_length along flange z, m (the tool's
                              ///< radius is that of the body "tool")
  Eigen::Isometry3d X_BM = Eigen::Isometry3d::Identity();  ///< arm mount (link_0) in B
  CameraModel camera;
  BaseLimits base;
  Envelope envelope;
  std::vector<Body> bodies;
  std::vector<std::pair<int, int>> self_pairs;  ///< indices into bodies, checked pairs only

  /// Index of the body called `name`, or -1.
  [[nodiscard]] int BodyIndex(std::string_view name) const;
  /// The arm geometry and limits for the kinematics kernels (derived from dh and joints).
  [[nodiscard]] kern::SrsArm Arm() const;
  /// Empty when the model is usable; otherwise a sentence saying what is wrong (e.g. a DH table
  /// that is not of the spherical-shoulder/spherical-wrist form the closed-form IK needs).
  [[nodiscard]] std::string Validate() const;
};

/// The built-in rover + KUKA LBR iiwa 14 R820 of robot.md.
RobotModel MakeAnalog1Iiwa14();

/// Built-in models by id; returns false when the id is unknown.
bool MakeBuiltinRobot(std::string_view id, RobotModel* out);

}  // namespace owb
