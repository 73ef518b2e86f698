// The checker's kinematic checks: the task (TCP at the waypoints within 1e-6 m / 1e-6 rad and
// q3, problem.md §6; between them within tcp_tolerance of the linear/slerp task), joint and
// base limits (§4 items 1, 6, 7, 8) and rolling (§4 item 9), on the samples of check_sampling.
// DDP trajectories are judged at the waypoint level (the definitions of §4 verbatim), smoothed
// ones on every sample pair and, for derivatives, the interpolant and the written qd/qdd.
#include <algorithm>
#include <cmath>
#include <string>

#include "check/check_context.hpp"

namespace owb::check {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kStill = 1e-9;  // m or rad: "unchanged" for the turn_in_place kinds

std::string WaypointName(int i) { return "waypoint " + std::to_string(i); }

double RotationAngle(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

Eigen::Vector3d TcpPosition(const RobotModel& robot, const Q& q, Eigen::Matrix3d* R) {
  RobotPoints pts;
  RobotForward(robot, q, &pts);
  *R = pts.R_WE;
  return pts.p_W[static_cast<int>(ArmPoint::kTcp)];
}

// One base move between two grid samples, in the definitions of problem.md §4 items 8–9.
struct BaseMove {
  double dt = 0.0;
  double dist = 0.0;          // |d|
  double dh = 0.0;            // wrapped heading change
  double path = 0.0;          // path length
  double lateral = 0.0;       // e
  double longitudinal = 0.0;  // ℓ
};

BaseMove MoveBetween(const Problem& problem, const Q& q0, const Q& q1, double dt) {
  BaseMove m;
  m.dt = dt;
  const double dx = q1[0] - q0[0];
  const double dy = q1[1] - q0[1];
  m.dist = std::hypot(dx, dy);
  m.dh = kern::WrapAngle(q1[2] - q0[2]);
  double h_r = q0[2];
  m.path = m.dist;
  if (problem.planner.base_motion == BaseMotion::kArc) {
    const double delta = m.dh / 2.0;
    h_r = q0[2] + delta;
    if (std::abs(delta) > 1e-12) m.path = m.dist * delta / std::sin(delta);
  }
  m.longitudinal = std::cos(h_r) * dx + std::sin(h_r) * dy;
  m.lateral = -std::sin(h_r) * dx + std::cos(h_r) * dy;
  return m;
}

std::vector<BaseMove> GridMoves(const Sampled& s) {
  std::vector<BaseMove> moves;
  for (std::size_t k = 1; k < s.grid.size(); ++k) {
    moves.push_back(
        MoveBetween(s.problem, s.grid_q[k - 1], s.grid_q[k], s.grid[k].t - s.grid[k - 1].t));
  }
  return moves;
}

}  // namespace

void CheckTask(const Sampled& s, CheckReport* report) {
  const Problem& p = s.problem;
  const auto& wps = p.task.waypoints;
  {
    TableRow pos(report, s.options, "tcp_position_waypoint", "m", true, RowStatus::kPass);
    TableRow rot(report, s.options, "tcp_orientation_waypoint", "rad", true, RowStatus::kPass);
    TableRow q3(report, s.options, "q3_waypoint", "rad", true, RowStatus::kPass);
    for (std::size_t i = 0; i < wps.size(); ++i) {
      Eigen::Matrix3d R;
      const Eigen::Vector3d tcp = TcpPosition(p.robot, s.waypoint_q[i], &R);
      const Eigen::Isometry3d X = wps[i].Pose();
      const std::string where = WaypointName(static_cast<int>(i));
      pos.Add((tcp - X.translation()).norm(), s.options.waypoint_position_tolerance, wps[i].t,
              where);
      rot.Add(RotationAngle(X.linear().transpose() * R), s.options.waypoint_orientation_tolerance,
              wps[i].t, where);
      q3.Add(std::abs(s.waypoint_q[i][5] - wps[i].q3), s.options.waypoint_orientation_tolerance,
             wps[i].t, where);
    }
  }
  const bool binding = s.options.tcp_between_binding.value_or(s.kind == TrajectoryKind::kSmoothed);
  TableRow pos(report, s.options, "tcp_position_between", "m", true,
               binding ? RowStatus::kPass : RowStatus::kInfo);
  TableRow rot(report, s.options, "tcp_orientation_between", "rad", true, RowStatus::kInfo);
  for (std::size_t k = 0; k < s.dense.size(); ++k) {
    const DenseSample& d = s.dense[k];
    if (d.waypoint >= 0 || d.interval <= 0) continue;
    const Waypoint& w0 = wps[static_cast<std::size_t>(d.interval) - 1];
    const Waypoint& w1 = wps[static_cast<std::size_t>(d.interval)];
    const double u = (d.t - w0.t) / (w1.t - w0.t);
    const Eigen::Vector3d p_task = (1.0 - u) * w0.p + u * w1.p;
    const Eigen::Quaterniond r_task = w0.quat.normalized().slerp(u, w1.quat.normalized());
    Eigen::Matrix3d R;
    const Eigen::Vector3d tcp = TcpPosition(p.robot, s.dense_q[k], &R);
    const std::string where = "interval " + std::to_string(d.interval);
    pos.Add((tcp - p_task).norm(), p.planner.smoothing.tcp_tolerance, d.t, where);
    rot.Add(RotationAngle(r_task.toRotationMatrix().transpose() * R), kNaN, d.t, where);
  }
}

void CheckLimits(const Sampled& s, CheckReport* report) {
  const Problem& p = s.problem;
  const auto& sw = p.planner.constraints;
  const bool ddp = s.kind == TrajectoryKind::kDdp;
  const double margin = p.planner.joint_limit_margin;
  {
    TableRow row(report, s.options, "joint_position", "rad", true, ModeOf(sw.joint_limits));
    for (std::size_t k = 0; k < s.dense.size(); ++k) {
      for (int j = 0; j < kern::kArmDof; ++j) {
        const ArmJointLimits& lim = p.robot.joints[static_cast<std::size_t>(j)];
        const double q = s.dense_q[k][3 + j];
        // The nearer bound decides (both are checked).
        const bool upper = q - (lim.q_max - margin) >= (lim.q_min + margin) - q;
        row.Add(q, upper ? lim.q_max - margin : lim.q_min + margin, s.dense[k].t,
                JointName(p, 3 + j), upper);
      }
    }
  }
  const std::vector<BaseMove> moves = GridMoves(s);
  {
    TableRow row(report, s.options, "joint_velocity", "rad/s", true, ModeOf(sw.velocity));
    for (std::size_t k = 1; k < s.grid.size(); ++k) {
      for (int j = 3; j < kDof; ++j) {
        const double v = (s.grid_q[k][j] - s.grid_q[k - 1][j]) / moves[k - 1].dt;
        row.Add(std::abs(v), p.robot.joints[static_cast<std::size_t>(j - 3)].v_max, s.grid[k - 1].t,
                JointName(p, j));
      }
    }
    if (!ddp && s.interpolant.HermiteArm()) {
      for (std::size_t k = 0; k < s.dense.size(); ++k) {
        for (int j = 3; j < kDof; ++j) {
          row.Add(std::abs(s.dense_qd[k][j]), p.robot.joints[static_cast<std::size_t>(j - 3)].v_max,
                  s.dense[k].t, JointName(p, j) + " (qd)");
        }
      }
    }
  }
  {
    TableRow row(report, s.options, "joint_acceleration", "rad/s^2", true, ModeOf(sw.acceleration));
    // Second divided differences of the grid: the DDP's q̈_i of §4 item 7 (from i = 2) on
    // the waypoint grid; for a smooth trajectory each equals q̈ somewhere in its window.
    for (std::size_t k = 1; k + 1 < s.grid.size(); ++k) {
      const double dt0 = moves[k - 1].dt;
      const double dt1 = moves[k].dt;
      for (int j = 3; j < kDof; ++j) {
        const double v0 = (s.grid_q[k][j] - s.grid_q[k - 1][j]) / dt0;
        const double v1 = (s.grid_q[k + 1][j] - s.grid_q[k][j]) / dt1;
        row.Add(std::abs(v1 - v0) / (0.5 * (dt0 + dt1)),
                p.robot.joints[static_cast<std::size_t>(j - 3)].a_max, s.grid[k].t,
                JointName(p, j));
      }
    }
    if (!ddp && !s.traj.qdd.empty()) {
      for (std::size_t k = 0; k < s.traj.t.size(); ++k) {
        const double t = s.traj.t[k];
        if (t < p.task.waypoints.front().t - 1e-12 || t > p.task.waypoints.back().t + 1e-12) {
          continue;
        }
        for (int j = 3; j < kDof; ++j) {
          row.Add(std::abs(s.traj.qdd[k][static_cast<std::size_t>(j)]),
                  p.robot.joints[static_cast<std::size_t>(j - 3)].a_max, t,
                  JointName(p, j) + " (qdd)");
        }
      }
    }
  }
  {
    TableRow speed(report, s.options, "base_speed", "m/s", true, ModeOf(sw.base_limits));
    TableRow rate(report, s.options, "base_heading_rate", "rad/s", true, ModeOf(sw.base_limits));
    for (std::size_t k = 0; k < moves.size(); ++k) {
      speed.Add(moves[k].path / moves[k].dt, p.robot.base.v_max, s.grid[k].t, "path speed");
      rate.Add(std::abs(moves[k].dh) / moves[k].dt, p.robot.base.omega_max, s.grid[k].t,
               "heading rate");
    }
    if (!ddp && !s.traj.qd.empty()) {
      for (std::size_t k = 0; k < s.traj.t.size(); ++k) {
        const auto& qd = s.traj.qd[k];
        speed.Add(std::hypot(qd[0], qd[1]), p.robot.base.v_max, s.traj.t[k], "qd");
        rate.Add(std::abs(qd[2]), p.robot.base.omega_max, s.traj.t[k], "qd");
      }
    }
  }
  {
    // Waypoint level for both kinds: a piecewise-linear base jumps in velocity at waypoints.
    const RowStatus mode =
        sw.base_limits && p.planner.base_acceleration ? RowStatus::kPass : RowStatus::kOff;
    TableRow acc(report, s.options, "base_acceleration", "m/s^2", true, mode);
    TableRow alpha(report, s.options, "base_heading_acceleration", "rad/s^2", true, mode);
    const auto& wps = p.task.waypoints;
    for (std::size_t i = 2; i < wps.size(); ++i) {
      const BaseMove m0 =
          MoveBetween(p, s.waypoint_q[i - 2], s.waypoint_q[i - 1], wps[i - 1].t - wps[i - 2].t);
      const BaseMove m1 =
          MoveBetween(p, s.waypoint_q[i - 1], s.waypoint_q[i], wps[i].t - wps[i - 1].t);
      const double dt_bar = 0.5 * (m0.dt + m1.dt);
      const double v0 = std::copysign(m0.path, m0.longitudinal) / m0.dt;
      const double v1 = std::copysign(m1.path, m1.longitudinal) / m1.dt;
      const std::string where = WaypointName(static_cast<int>(i - 1));
      acc.Add(std::abs(v1 - v0) / dt_bar, p.robot.base.a_max, wps[i - 1].t, where);
      alpha.Add(std::abs(m1.dh / m1.dt - m0.dh / m0.dt) / dt_bar, p.robot.base.alpha_max,
                wps[i - 1].t, where);
    }
  }
  if (!s.traj.qd.empty()) {
    // Smoothed: q, qd (and qdd) of a piecewise cubic obey Δq = Δt(v0+v1)/2 - Δt²(a1-a0)/12
    // exactly. DDP (linear interpolation): qd is the outgoing secant.
    TableRow row(report, s.options, "arm_qd_consistency", "rad/s", true, RowStatus::kInfo);
    for (std::size_t k = 1; k < s.traj.t.size(); ++k) {
      const double dt = s.traj.t[k] - s.traj.t[k - 1];
      for (int j = 3; j < kDof; ++j) {
        const auto jj = static_cast<std::size_t>(j);
        double pred = dt * s.traj.qd[k - 1][jj];
        if (!ddp) {
          pred = 0.5 * dt * (s.traj.qd[k - 1][jj] + s.traj.qd[k][jj]);
          if (!s.traj.qdd.empty()) {
            pred -= dt * dt * (s.traj.qdd[k][jj] - s.traj.qdd[k - 1][jj]) / 12;
          }
        }
        row.Add(std::abs(s.traj.q[k][jj] - s.traj.q[k - 1][jj] - pred) / dt, kNaN, s.traj.t[k - 1],
                JointName(p, j));
      }
    }
  }
}

void CheckRolling(const Sampled& s, CheckReport* report) {
  const Problem& p = s.problem;
  const RowStatus mode = ModeOf(p.planner.constraints.rolling);
  const std::vector<BaseMove> moves = GridMoves(s);
  const bool turn_in_place = p.planner.base_motion == BaseMotion::kTurnInPlace;
  TableRow lateral(report, s.options, "rolling_lateral", "m", true, mode);
  TableRow reverse(report, s.options, "reverse", "m", false,
                   p.planner.allow_reverse ? RowStatus::kInfo : mode);
  TableRow lateral_v(report, s.options, "lateral_velocity", "m/s", true, RowStatus::kInfo);
  for (std::size_t k = 0; k < moves.size(); ++k) {
    const BaseMove& m = moves[k];
    const double t = s.grid[k].t;
    const std::string where = "interval " + std::to_string(s.grid[k + 1].interval);
    lateral.Add(std::abs(m.lateral), p.planner.RollingTolerance(), t, where);
    reverse.Add(m.longitudinal, 0.0, t, where);
    lateral_v.Add(std::abs(m.lateral) / m.dt, kNaN, t, where);
  }
  if (turn_in_place) {
    // Each interval translates (h unchanged) or turns in place (d = 0), never both.
    TableRow mixed(report, s.options, "rolling_turn_in_place", "m", true, mode);
    for (std::size_t k = 0; k < moves.size(); ++k) {
      if (std::abs(moves[k].dh) <= kStill) continue;
      mixed.Add(moves[k].dist, kStill, s.grid[k].t,
                "turning in interval " + std::to_string(s.grid[k + 1].interval));
    }
  }
}

}  // namespace owb::check
