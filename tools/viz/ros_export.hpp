// ROS interop (docs/viz.md): the robot model as a URDF and a plan as a
// trajectory_msgs/JointTrajectory message in YAML, so RViz users can replay a plan.
//
// URDF tree: odom →(base_x, prismatic x)→ base_x_link →(base_y, prismatic y)→ base_y_link
// →(base_heading, continuous z)→ base_link (rover bodies) → camera_link (fixed, X_BC; x is the
// optical axis) and iiwa_link_0 (fixed, X_BM) →(a1..a7, revolute)→ iiwa_link_1..7 → flange →
// tcp. Link frames of the arm are the C_k of viz/arm_frames.hpp, so the URDF's kinematics is
// ours for any DH override; the iiwa visual meshes are placed by the constant X_CkUk. Collision
// elements are the model's simplified bodies (a capsule as a cylinder and two spheres: URDF has
// no capsule).
#pragma once

#include <string>

#include "problem/result.hpp"
#include "robot/robot_model.hpp"

namespace owb::viz {

struct UrdfOptions {
  /// Prefix of the visual mesh file names: "<prefix>/link_k.stl" (e.g. "file:///abs/path" or
  /// "package://iiwa_description/meshes/iiwa14/visual"); empty: no visual meshes for the arm.
  std::string mesh_uri;
};

std::string MakeUrdf(const RobotModel& model, const UrdfOptions& options);

enum class RosVersion { kRos1, kRos2 };

/// The trajectory as one JointTrajectory message in YAML (time_from_start relative to the first
/// sample; header.frame_id "odom"); velocities and accelerations when the trajectory has them.
std::string MakeJointTrajectoryYaml(const Trajectory& trajectory, RosVersion version,
                                    const std::string& comment);

}  // namespace owb::viz
