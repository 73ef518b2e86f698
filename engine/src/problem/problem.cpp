#include "problem/problem.hpp"

#include <algorithm>
#include <cmath>

namespace owb {

Eigen::Isometry3d Waypoint::Pose() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = quat.normalized().toRotationMatrix();
  X.translation() = p;
  return X;
}

Eigen::Vector3d Sun::Direction() const {
  const double c = std::cos(elevation);
  return {c * std::sin(azimuth), c * std::cos(azimuth), std::sin(elevation)};
}

double ArmReachFromBase(const RobotModel& robot) {
  // Farthest TCP: the mount's horizontal offset plus the stretched arm from the shoulder plus
  // the tool (an upper bound on the horizontal reach).
  const kern::SrsArm arm = robot.Arm();
  const Eigen::Vector3d p_BM = robot.X_BM.translation();
  return std::hypot(p_BM.x(), p_BM.y()) + arm.d_se + arm.d_ew + arm.d_wf + robot.tool_length;
}

std::array<double, 4> EffectiveRegion(const Problem& problem) {
  if (problem.planner.lattice.region) return *problem.planner.lattice.region;
  double x_min = INFINITY;
  double x_max = -INFINITY;
  double y_min = INFINITY;
  double y_max = -INFINITY;
  for (const Waypoint& w : problem.task.waypoints) {
    x_min = std::min(x_min, w.p.x());
    x_max = std::max(x_max, w.p.x());
    y_min = std::min(y_min, w.p.y());
    y_max = std::max(y_max, w.p.y());
  }
  const double grow = ArmReachFromBase(problem.robot) + 0.5;
  return {x_min - grow, x_max + grow, y_min - grow, y_max + grow};
}

}  // namespace owb
