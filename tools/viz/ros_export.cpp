#include "viz/ros_export.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "viz/arm_frames.hpp"

namespace owb::viz {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string Triple(const Eigen::Vector3d& v) {
  return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z());
}

std::string Origin(const Eigen::Isometry3d& X) {
  // URDF rpy: R = Rz(yaw)·Ry(pitch)·Rx(roll).
  const Eigen::Vector3d ypr = X.linear().eulerAngles(2, 1, 0);
  return "<origin xyz=\"" + Triple(X.translation()) + "\" rpy=\"" + Num(ypr[2]) + " " +
         Num(ypr[1]) + " " + Num(ypr[0]) + "\"/>";
}

Eigen::Isometry3d At(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

// The frame of a cylinder from a to b: centre at the midpoint, z along b - a.
Eigen::Isometry3d SegmentFrame(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const Eigen::Matrix3d R =
      d.norm() > 0.0
          ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix()
          : Eigen::Matrix3d::Identity();
  return At(0.5 * (a + b), R);
}

void Geometry(std::ostringstream& o, const char* element, const std::string& name,
              const Eigen::Isometry3d& X, const std::string& geometry,
              const std::string& material) {
  o << "    <" << element << " name=\"" << name << "\">\n      " << Origin(X)
    << "\n      <geometry>" << geometry << "</geometry>\n";
  if (!material.empty()) o << "      <material name=\"" << material << "\"/>\n";
  o << "    </" << element << ">\n";
}

// A segment body (capsule or cylinder between a and b) as collision (and visual) elements.
void SegmentBody(std::ostringstream& o, const std::string& name, ShapeKind shape,
                 const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, bool visual,
                 const std::string& material) {
  const std::string cyl =
      "<cylinder radius=\"" + Num(r) + "\" length=\"" + Num((b - a).norm()) + "\"/>";
  const std::string sph = "<sphere radius=\"" + Num(r) + "\"/>";
  for (const char* el : {"collision", "visual"}) {
    const bool is_visual = el[0] == 'v';
    if (is_visual && !visual) continue;
    const std::string mat = is_visual ? material : "";
    if ((b - a).norm() > 0.0) Geometry(o, el, name, SegmentFrame(a, b), cyl, mat);
    if (shape == ShapeKind::kCapsule) {
      Geometry(o, el, name + "_end0", At(a, Eigen::Matrix3d::Identity()), sph, mat);
      Geometry(o, el, name + "_end1", At(b, Eigen::Matrix3d::Identity()), sph, mat);
    }
  }
}

// The link whose frame C_k a skeleton point is fixed in, from the last joint it depends on
// (S, E, W lie on the axes that follow them: robot.md's compact form).
int PointLink(ArmPoint p) {
  switch (p) {
    case ArmPoint::kMount:
    case ArmPoint::kShoulder:
      return 0;
    case ArmPoint::kElbow:
      return 2;
    case ArmPoint::kWrist:
      return 4;
    case ArmPoint::kFlange:
    case ArmPoint::kTcp:
      return 6;
  }
  return 0;
}

}  // namespace

std::string MakeUrdf(const RobotModel& model, const UrdfOptions& options) {
  const kern::SrsArm arm = model.Arm();
  // Skeleton points at q = 0 in M (every C_k has M's orientation there).
  ArmFrames frames0;
  ComputeArmFrames(model, kern::ArmQ{}, &frames0);
  kern::ArmSkeleton sk;
  kern::ForwardSkeleton(arm, kern::ArmQ{}, &sk);
  const std::array<Eigen::Vector3d, kArmPointCount> p0_M = {
      Eigen::Vector3d::Zero(),
      sk.p_MS,
      sk.p_ME,
      sk.p_MW,
      sk.p_MF,
      sk.p_MF + model.tool_length * sk.R_MF.col(2)};

  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<!-- The built-in model " << model.id
    << " of optiwb (shared/spec/robot.md), written by `optiwb export`. Arm visual meshes: "
       "iiwa_stack (BSD-2). Collision elements: optiwb's simplified bodies. -->\n"
    << "<robot name=\"" << model.id << "\">\n"
    << "  <material name=\"rover\"><color rgba=\"0.85 0.85 0.8 1\"/></material>\n"
    << "  <material name=\"wheel\"><color rgba=\"0.2 0.2 0.2 1\"/></material>\n"
    << "  <material name=\"iiwa\"><color rgba=\"1.0 0.45 0.0 1\"/></material>\n"
    << "  <material name=\"tool\"><color rgba=\"0.3 0.5 0.9 1\"/></material>\n";
  // The planar base as two prismatic joints and a continuous heading.
  o << "  <link name=\"odom\"/>\n  <link name=\"base_x_link\"/>\n  <link name=\"base_y_link\"/>\n";
  const std::string vel_lin = Num(model.base.v_max);
  const std::string vel_ang = Num(model.base.omega_max);
  o << "  <joint name=\"" << model.joint_names[0] << "\" type=\"prismatic\">\n"
    << "    <parent link=\"odom\"/><child link=\"base_x_link\"/><axis xyz=\"1 0 0\"/>\n"
    << "    <limit lower=\"-1000\" upper=\"1000\" effort=\"1000\" velocity=\"" << vel_lin
    << "\"/>\n  </joint>\n";
  o << "  <joint name=\"" << model.joint_names[1] << "\" type=\"prismatic\">\n"
    << "    <parent link=\"base_x_link\"/><child link=\"base_y_link\"/><axis xyz=\"0 1 0\"/>\n"
    << "    <limit lower=\"-1000\" upper=\"1000\" effort=\"1000\" velocity=\"" << vel_lin
    << "\"/>\n  </joint>\n";
  o << "  <joint name=\"" << model.joint_names[2] << "\" type=\"continuous\">\n"
    << "    <parent link=\"base_y_link\"/><child link=\"base_link\"/><axis xyz=\"0 0 1\"/>\n"
    << "    <limit effort=\"1000\" velocity=\"" << vel_ang << "\"/>\n  </joint>\n";

  // Rover bodies in B.
  o << "  <link name=\"base_link\">\n";
  for (const Body& b : model.bodies) {
    if (b.attachment != Attachment::kBase) continue;
    const std::string mat = b.name.rfind("wheel", 0) == 0 ? "wheel" : "rover";
    switch (b.shape) {
      case ShapeKind::kBox: {
        const std::string g = "<box size=\"" + Triple(b.size) + "\"/>";
        Geometry(o, "visual", b.name, At(b.p0_B, b.R_B), g, mat);
        Geometry(o, "collision", b.name, At(b.p0_B, b.R_B), g, "");
        break;
      }
      case ShapeKind::kSphere: {
        const std::string g = "<sphere radius=\"" + Num(b.radius) + "\"/>";
        Geometry(o, "visual", b.name, At(b.p0_B, Eigen::Matrix3d::Identity()), g, mat);
        Geometry(o, "collision", b.name, At(b.p0_B, Eigen::Matrix3d::Identity()), g, "");
        break;
      }
      case ShapeKind::kCapsule:
      case ShapeKind::kCylinder:
        SegmentBody(o, b.name, b.shape, b.p0_B, b.p1_B, b.radius, true, mat);
        break;
    }
  }
  o << "  </link>\n";
  o << "  <link name=\"camera_link\"/>\n"
    << "  <joint name=\"camera_joint\" type=\"fixed\">\n    <parent link=\"base_link\"/><child "
       "link=\"camera_link\"/>\n    "
    << Origin(model.camera.X_BC) << "\n  </joint>\n";

  // The arm: links C_0..C_7 with the iiwa meshes and the arm bodies of each link.
  const auto& offsets = IiwaMeshOffsets();
  for (int k = 0; k < kArmLinks; ++k) {
    o << "  <link name=\"iiwa_link_" << k << "\">\n";
    if (!options.mesh_uri.empty()) {
      Geometry(o, "visual", "iiwa_link_" + std::to_string(k), offsets[k],
               "<mesh filename=\"" + options.mesh_uri + "/link_" + std::to_string(k) + ".stl\"/>",
               "iiwa");
    }
    for (const Body& b : model.bodies) {
      if (b.attachment != Attachment::kArm) continue;
      const int link = std::max(PointLink(b.from), PointLink(b.to));
      if (link != k) continue;
      const Eigen::Isometry3d X_CM = frames0.X_MC[k].inverse();
      const Eigen::Vector3d a = X_CM * p0_M[static_cast<int>(b.from)];
      const Eigen::Vector3d c = X_CM * p0_M[static_cast<int>(b.to)];
      if (b.shape == ShapeKind::kSphere) {
        Geometry(o, "collision", b.name, At(a, Eigen::Matrix3d::Identity()),
                 "<sphere radius=\"" + Num(b.radius) + "\"/>", "");
      } else {
        SegmentBody(o, b.name, b.shape, a, c, b.radius, b.is_tool, "tool");
      }
    }
    o << "  </link>\n";
  }
  o << "  <joint name=\"arm_mount\" type=\"fixed\">\n    <parent link=\"base_link\"/><child "
       "link=\"iiwa_link_0\"/>\n    "
    << Origin(model.X_BM) << "\n  </joint>\n";
  for (int k = 1; k < kArmLinks; ++k) {
    const ArmJointLimits& l = model.joints[k - 1];
    o << "  <joint name=\"" << model.joint_names[2 + k] << "\" type=\"revolute\">\n"
      << "    <parent link=\"iiwa_link_" << k - 1 << "\"/><child link=\"iiwa_link_" << k << "\"/>\n"
      << "    <origin xyz=\"" << Triple(JointOffset(arm, k)) << "\" rpy=\"0 0 0\"/>\n"
      << "    <axis xyz=\"" << Triple(kJointAxis[k - 1]) << "\"/>\n"
      << "    <limit lower=\"" << Num(l.q_min) << "\" upper=\"" << Num(l.q_max)
      << "\" effort=\"300\" velocity=\"" << Num(l.v_max) << "\"/>\n  </joint>\n";
  }
  o << "  <link name=\"flange\"/>\n  <link name=\"tcp\"/>\n"
    << "  <joint name=\"flange_joint\" type=\"fixed\">\n    <parent link=\"iiwa_link_7\"/><child "
       "link=\"flange\"/>\n    <origin xyz=\"0 0 "
    << Num(arm.d_wf) << "\" rpy=\"0 0 0\"/>\n  </joint>\n"
    << "  <joint name=\"tcp_joint\" type=\"fixed\">\n    <parent link=\"flange\"/><child "
       "link=\"tcp\"/>\n    <origin xyz=\"0 0 "
    << Num(model.tool_length) << "\" rpy=\"0 0 0\"/>\n  </joint>\n";
  o << "</robot>\n";
  return o.str();
}

std::string MakeJointTrajectoryYaml(const Trajectory& trajectory, RosVersion version,
                                    const std::string& comment) {
  const bool ros2 = version == RosVersion::kRos2;
  const char* sec = ros2 ? "sec" : "secs";
  const char* nsec = ros2 ? "nanosec" : "nsecs";
  auto list = [](const std::array<double, 10>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + Num(v[i]);
    return s + "]";
  };
  std::ostringstream o;
  o << "# trajectory_msgs/" << (ros2 ? "msg/" : "") << "JointTrajectory";
  if (!comment.empty()) o << ": " << comment;
  o << "\nheader:\n"
    << (ros2 ? "" : "  seq: 0\n") << "  stamp:\n    " << sec << ": 0\n    " << nsec
    << ": 0\n  frame_id: \"odom\"\njoint_names: [";
  for (std::size_t i = 0; i < trajectory.joint_names.size(); ++i) {
    o << (i ? ", " : "") << '"' << trajectory.joint_names[i] << '"';
  }
  o << "]\npoints:\n";
  const double t0 = trajectory.t.empty() ? 0.0 : trajectory.t.front();
  for (std::size_t k = 0; k < trajectory.t.size(); ++k) {
    // Whole nanoseconds, rounded once, so seconds and nanoseconds never disagree.
    const auto ns = static_cast<long long>(std::llround((trajectory.t[k] - t0) * 1e9));
    o << "  - positions: " << list(trajectory.q[k]) << "\n";
    o << "    velocities: " << (k < trajectory.qd.size() ? list(trajectory.qd[k]) : "[]") << "\n";
    o << "    accelerations: " << (k < trajectory.qdd.size() ? list(trajectory.qdd[k]) : "[]")
      << "\n";
    o << "    effort: []\n    time_from_start:\n      " << sec << ": " << ns / 1000000000LL
      << "\n      " << nsec << ": " << ns % 1000000000LL << "\n";
  }
  return o.str();
}

}  // namespace owb::viz
