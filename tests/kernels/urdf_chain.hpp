// An independent kinematic chain of the iiwa 14 built from the URDF joint origins of
// iiwa14.xacro (iiwa_stack), used to check our compact-form FK and to place the link meshes.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

namespace owb::test {

struct UrdfJoint {
  Eigen::Vector3d xyz;
  Eigen::Vector3d rpy;
};

/// The 7 revolute joints (link_{i-1} → link_i) and the fixed ee joint, parsed from the file.
struct UrdfChain {
  std::array<UrdfJoint, 7> joints;
  UrdfJoint ee;
  /// Frames of link_0..link_7 (index 0 = identity) relative to link_0, and link_ee.
  void Frames(const std::array<double, 7>& q, std::array<Eigen::Isometry3d, 8>* links,
              Eigen::Isometry3d* ee_frame) const;
};

/// Parses `<joint name="..._joint_k">` origins from the xacro; throws on a malformed file.
UrdfChain LoadUrdfChain(const std::string& xacro_path);

}  // namespace owb::test
