// Costs of problem.md §5, recomputed by the checker from the trajectory alone.
#include "check/check_cost.hpp"

#include <array>
#include <cmath>

namespace owb::check {
namespace {

double SquaredVelocity(const Q& qd) {
  double s = 0.0;
  for (double v : qd) s += v * v;
  return s;
}

Cost Combine(const Problem& problem, double tv, double snv) {
  const double sigma = problem.planner.sigma;
  return Cost{sigma * tv + (1.0 - sigma) * snv, tv, snv};
}

}  // namespace

double ViewCost(const Problem& problem, double x, double y, double h) {
  if (!problem.environment.target) return 0.0;
  const Eigen::Isometry3d X_WC = CameraPose(problem.robot, x, y, h);
  const Eigen::Vector3d eta = *problem.environment.target - X_WC.translation();
  const double n = eta.norm();
  if (!(n > 0.0)) return 1.0;  // target in the camera's origin: no direction, count as unseen
  return 1.0 - X_WC.linear().col(0).dot(eta / n);
}

Cost DiscreteCost(const Problem& problem, const std::vector<Q>& q) {
  const auto& wps = problem.task.waypoints;
  const std::size_t n = wps.size();
  double tv = 0.0;
  double snv = 0.0;
  for (std::size_t i = 0; i < n && i < q.size(); ++i) {
    const double w = i == 0 ? wps[1].t - wps[0].t : wps[i].t - wps[i - 1].t;
    tv += ViewCost(problem, q[i][0], q[i][1], q[i][2]) * w;
    if (i == 0) continue;
    const double dt = wps[i].t - wps[i - 1].t;
    double s = 0.0;
    for (int j = 0; j < kDof; ++j) {
      const double dq = j == 2 ? kern::WrapAngle(q[i][j] - q[i - 1][j]) : q[i][j] - q[i - 1][j];
      s += (dq / dt) * (dq / dt);
    }
    snv += s * dt;
  }
  return Combine(problem, tv, snv);
}

Cost ContinuousCost(const Problem& problem, const Interpolant& interpolant) {
  // 5-point Gauss–Legendre on [-1, 1]: exact for polynomials of degree ≤ 9.
  const double a = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double b = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double wa = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0;
  const double wb = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
  const std::array<double, 5> nodes = {-b, -a, 0.0, a, b};
  const std::array<double, 5> weights = {wb, wa, 128.0 / 225.0, wa, wb};
  const auto& wps = problem.task.waypoints;
  double tv = 0.0;
  double snv = 0.0;
  Q q;
  Q qd;
  for (std::size_t i = 1; i < wps.size(); ++i) {
    const double t0 = wps[i - 1].t;
    const double half = 0.5 * (wps[i].t - t0);
    for (int k = 0; k < 5; ++k) {
      interpolant.Evaluate(t0 + half * (1.0 + nodes[k]), &q, &qd);
      tv += half * weights[k] * ViewCost(problem, q[0], q[1], q[2]);
      snv += half * weights[k] * SquaredVelocity(qd);
    }
  }
  return Combine(problem, tv, snv);
}

}  // namespace owb::check
