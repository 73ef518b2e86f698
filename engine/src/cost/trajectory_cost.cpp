#include "cost/trajectory_cost.hpp"

#include <cmath>

#include "kernels/arm_kinematics.hpp"
#include "robot/robot_kinematics.hpp"

namespace owb {

const std::array<double, 5> GaussLegendre5::kNodes = {
    0.5 - 0.5 * 0.9061798459386640, 0.5 - 0.5 * 0.5384693101056831, 0.5,
    0.5 + 0.5 * 0.5384693101056831, 0.5 + 0.5 * 0.9061798459386640};
const std::array<double, 5> GaussLegendre5::kWeights = {
    0.5 * 0.2369268850561891, 0.5 * 0.4786286704993665, 0.5 * 0.5688888888888889,
    0.5 * 0.4786286704993665, 0.5 * 0.2369268850561891};

double TargetVisibility(const RobotModel& robot, const std::optional<Eigen::Vector3d>& target,
                        double x, double y, double h) {
  if (!target) return 0.0;
  const Eigen::Isometry3d X_WC = CameraPose(robot, x, y, h);
  const Eigen::Vector3d eta = *target - X_WC.translation();
  const double n = eta.norm();
  if (!(n > 0.0)) return 1.0;
  return 1.0 - X_WC.linear().col(0).dot(eta / n);
}

namespace {
double SquaredStep(const std::array<double, 10>& a, const std::array<double, 10>& b) {
  double s = 0.0;
  for (int j = 0; j < 10; ++j) {
    const double d = j == 2 ? kern::WrapAngle(b[j] - a[j]) : b[j] - a[j];
    s += d * d;
  }
  return s;
}

Cost Combine(double sigma, double tv, double snv) {
  return {sigma * tv + (1.0 - sigma) * snv, tv, snv};
}
}  // namespace

Cost DiscreteCost(const Problem& problem, const Trajectory& trajectory) {
  const auto& t = trajectory.t;
  const auto& q = trajectory.q;
  const std::size_t n = t.size();
  if (n < 2) return {};
  const auto& target = problem.environment.target;
  double tv = 0.0;
  double snv = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = i == 0 ? t[1] - t[0] : t[i] - t[i - 1];
    tv += TargetVisibility(problem.robot, target, q[i][0], q[i][1], q[i][2]) * w;
    if (i > 0) snv += SquaredStep(q[i - 1], q[i]) / (t[i] - t[i - 1]);
  }
  return Combine(problem.planner.sigma, tv, snv);
}

Cost LinearContinuousCost(const Problem& problem, const Trajectory& trajectory) {
  const auto& t = trajectory.t;
  const auto& q = trajectory.q;
  const auto& target = problem.environment.target;
  double tv = 0.0;
  double snv = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double dt = t[i] - t[i - 1];
    const double dh = kern::WrapAngle(q[i][2] - q[i - 1][2]);
    for (int g = 0; g < 5; ++g) {
      const double s = GaussLegendre5::kNodes[g];
      const double x = q[i - 1][0] + s * (q[i][0] - q[i - 1][0]);
      const double y = q[i - 1][1] + s * (q[i][1] - q[i - 1][1]);
      const double h = q[i - 1][2] + s * dh;
      tv += GaussLegendre5::kWeights[g] * dt * TargetVisibility(problem.robot, target, x, y, h);
    }
    snv += SquaredStep(q[i - 1], q[i]) / dt;  // q̇ is constant on the interval: exact
  }
  return Combine(problem.planner.sigma, tv, snv);
}

}  // namespace owb
