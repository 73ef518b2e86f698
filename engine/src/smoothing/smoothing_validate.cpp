// Dense validation of a smoothed trajectory (problem.md §4, §6). Shares the trajectory
// evaluation (SmoothingNlp::Sample) and the kinematics, but none of the NLP's row code: every
// quantity is recomputed from q(t), q̇(t), q̈(t) and the base variables.
#include "smoothing/smoothing_validate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <string>

#include "check/checker.hpp"
#include "collision/collision_model.hpp"
#include "forbidden/forbidden_map.hpp"

namespace owb {

int TcpValidationSamples(int nlp_samples) {
  const int checker = CheckOptions{}.samples_per_interval;
  const int s = kTcpValidationFactor * std::max(1, nlp_samples);
  return (s + checker - 1) / checker * checker;
}

namespace {

bool Meets(double v, double limit) { return v <= limit * (1.0 + 1e-9) + 1e-12; }

/// Activation distance beyond the margin within which a found pair becomes an NLP row.
constexpr double kNearContact = 0.05;  // m
/// Between the NLP's samples only pairs whose bounding volumes come this near the margin are
/// computed exactly (the others are farther from it than this, so they meet it).
constexpr double kBetweenCutoff = 1e-3;  // m

class Collector {
 public:
  explicit Collector(ValidationReport* r) : r_(r) {}
  void Add(const char* constraint, double t, double value, double limit, std::string detail) {
    // One violation per (constraint, detail) is enough to say what broke; keep the worst.
    const std::string key = std::string(constraint) + "/" + detail;
    for (Violation& v : r_->violations) {
      if (v.constraint + "/" + v.detail == key) {
        if (std::abs(value) > std::abs(v.value)) {
          v.value = value;
          v.t = t;
        }
        return;
      }
    }
    r_->violations.push_back({constraint, t, value, limit, std::move(detail)});
  }

 private:
  ValidationReport* r_;
};

}  // namespace

std::string ShadowPhrase(const ValidationReport& report) {
  if (report.shadow_bodies.empty()) return "";
  char depth[32];
  std::snprintf(depth, sizeof depth, "%.3f", report.shadow_depth);
  return report.shadow_bodies + " " + depth + " m inside the ray";
}

ValidationReport ValidateSmoothed(const Problem& problem, const SmoothingNlp& nlp,
                                  const std::vector<double>& xv,
                                  const SmoothingGeometry& geometry) {
  ValidationReport report;
  Collector out(&report);
  const double* x = xv.data();
  const PlannerSettings& ps = problem.planner;
  const RobotModel& robot = problem.robot;
  const auto& wps = problem.task.waypoints;
  const int n = static_cast<int>(wps.size());
  const int s_nlp = nlp.SamplesPerInterval();
  // The NLP's dense sampling (problem.md §6: samples_per_interval): the convex-hull bounds make
  // joint positions, velocities and accelerations hold for all t; the geometry and the TCP
  // tolerance are required on these samples, and are also checked on TcpValidationSamples (the
  // rows hold them at the NLP's samples only).
  const int s_dense = s_nlp;
  const BaseMotion motion = ps.base_motion;

  // Task: pose and q3 at the waypoint times.
  for (int i = 0; i < n; ++i) {
    Q q;
    nlp.Sample(x, std::max(1, i), wps[i].t, &q, nullptr, nullptr);
    const Eigen::Isometry3d X = TcpPose(robot, q);
    const double dp = (X.translation() - wps[i].p).norm();
    const double da =
        Eigen::AngleAxisd(wps[i].quat.normalized().toRotationMatrix().transpose() * X.linear())
            .angle();
    const std::string w = "waypoint " + std::to_string(i);
    if (!(dp <= kWaypointTolerance))
      out.Add("tcp_waypoint_position", wps[i].t, dp, kWaypointTolerance, w);
    if (!(da <= kWaypointTolerance))
      out.Add("tcp_waypoint_orientation", wps[i].t, da, kWaypointTolerance, w);
    const double dq3 = std::abs(q[5] - wps[i].q3);
    if (!(dq3 <= kWaypointTolerance)) out.Add("q3", wps[i].t, dq3, kWaypointTolerance, w);
  }

  std::unique_ptr<CollisionData> cdata;
  std::vector<PairDistance> dist;
  if (geometry.collision != nullptr) {
    cdata = std::make_unique<CollisionData>(*geometry.collision);
    dist.resize(geometry.collision->Pairs().size());
  }
  const std::vector<Eigen::Vector2d> footprint = FootprintPoints(problem);
  // Geometry rows cover a (interval, pair) or (interval, footprint point) at every sample.
  const std::set<GeometryRowSpec> have_c(geometry.collision_rows.begin(),
                                         geometry.collision_rows.end());
  const std::set<GeometryRowSpec> have_f(geometry.forbidden_rows.begin(),
                                         geometry.forbidden_rows.end());
  std::set<GeometryRowSpec> add_c, add_f;
  const double margin = ps.collision_margin;

  // Collision distances at q (time t of interval i): a pair below the margin is a violation; a
  // pair without a row in the interval becomes a missing row, and for a pair with one the
  // shortfall is its row's collision_shortfall. With `rows`, also a pair within kNearContact of
  // the margin without a row becomes one. Pairs farther than `cutoff` are not computed exactly.
  const auto check_collision = [&](int i, double t, const Q& q, double cutoff, bool rows) {
    RobotPoints pts;
    RobotForward(robot, q, &pts);
    geometry.collision->SignedDistances(pts.X_WB, pts.p_W, cutoff, cdata.get(), dist);
    const auto& pairs = geometry.collision->Pairs();
    for (std::size_t p = 0; p < dist.size(); ++p) {
      const double d = dist[p].distance;
      const int pi = static_cast<int>(p);
      // A pair FCL measures must clear the margin by FCL's error too: the checker's distance is
      // exact (random sweep --wide seed 4154: 0.0200029 here, 0.0199997 there). The repair round
      // then raises the pair's row; the violation names this stricter limit.
      const bool fcl = geometry.collision->PairUsesFcl(pi);
      const double limit = fcl ? margin + kFclDistanceError : margin;
      if (!(d >= (fcl ? limit : margin * (1.0 - 1e-9) - 1e-12))) {  // NaN too
        std::string detail = robot.bodies[pairs[p].a].name + " vs ";
        if (pairs[p].kind == PairKind::kSelf)
          detail += robot.bodies[pairs[p].b].name;
        else if (pairs[p].kind == PairKind::kGround)
          detail += "ground";
        else
          detail += problem.environment.obstacles[pairs[p].b].id;
        out.Add(pairs[p].kind == PairKind::kSelf ? "self_collision" : "environment_collision", t, d,
                limit, detail);
        if (have_c.count({i, pi}) != 0) {
          // The pair's row held the margin at its samples (a soft minimum over them): the
          // shortfall is between them, for the repair round.
          double& worst = report.collision_shortfall[{i, pi}];
          worst = std::max(worst, std::isnan(d) ? margin : limit - d);
        } else {
          add_c.insert({i, pi});
        }
      }
      if (rows && d < margin + kNearContact && !have_c.count({i, pi})) add_c.insert({i, pi});
    }
  };
  // The TCP tolerance between waypoints, on TcpValidationSamples (the checker's among them).
  const double tol = ps.smoothing.tcp_tolerance;
  const int s_between = TcpValidationSamples(s_nlp);
  for (int i = 1; i < n && tol > 0.0; ++i) {
    const double t0 = wps[i - 1].t;
    const double dt = wps[i].t - t0;
    double worst = 0.0;
    double worst_t = t0;
    for (int k = 1; k < s_between; ++k) {
      const double s = static_cast<double>(k) / s_between;
      const double t = t0 + s * dt;
      Q q;
      nlp.Sample(x, i, t, &q, nullptr, nullptr);
      const Eigen::Vector3d p_task = (1.0 - s) * wps[i - 1].p + s * wps[i].p;
      const double e = (TcpPose(robot, q).translation() - p_task).norm();
      if (e > worst || std::isnan(e)) {  // a NaN error sticks and fails Meets below
        worst = e;
        worst_t = t;
      }
    }
    if (!Meets(worst, tol)) {
      out.Add("tcp_tolerance", worst_t, worst, tol, "interval " + std::to_string(i));
      report.tcp_excess.resize(static_cast<std::size_t>(n), 0.0);
      report.tcp_excess[static_cast<std::size_t>(i)] = worst / tol;
    }
  }

  for (int i = 1; i < n; ++i) {
    const double t0 = wps[i - 1].t;
    const double dt = wps[i].t - t0;
    for (int k = 0; k <= s_dense; ++k) {
      const double s = static_cast<double>(k) / s_dense;
      const double t = k == s_dense ? wps[i].t : t0 + s * dt;
      Q q, qd, qdd;
      nlp.Sample(x, i, t, &q, &qd, &qdd);
      for (int a = 0; a < 7; ++a) {
        const ArmJointLimits& l = robot.joints[a];
        const std::string j = robot.joint_names[3 + a];
        if (ps.constraints.joint_limits) {
          const double m = ps.joint_limit_margin;
          if (!Meets(q[3 + a], l.q_max - m)) out.Add("joint_position", t, q[3 + a], l.q_max - m, j);
          if (!Meets(-q[3 + a], -(l.q_min + m)))
            out.Add("joint_position", t, q[3 + a], l.q_min + m, j);
        }
        if (ps.constraints.velocity && !Meets(std::abs(qd[3 + a]), l.v_max)) {
          out.Add("joint_velocity", t, qd[3 + a], l.v_max, j);
        }
        if (ps.constraints.acceleration && !Meets(std::abs(qdd[3 + a]), l.a_max)) {
          out.Add("joint_acceleration", t, qdd[3 + a], l.a_max, j);
        }
      }
      if (geometry.collision != nullptr) check_collision(i, t, q, margin + kNearContact, true);
      if (geometry.forbidden != nullptr) {
        const double c = std::cos(q[2]);
        const double sn = std::sin(q[2]);
        for (std::size_t f = 0; f < footprint.size(); ++f) {
          const Eigen::Vector2d& b = footprint[f];
          const double d = geometry.forbidden->SignedDistance(
              q[0] + c * b.x() - sn * b.y(), q[1] + sn * b.x() + c * b.y(), nullptr);
          if (d < ForbiddenClearance(ps.footprint) + kNearContact) {
            if (!have_f.count({i, static_cast<int>(f)})) add_f.insert({i, static_cast<int>(f)});
          }
        }
      }
    }
    // Base, per interval: the base path is exact between waypoints (linear or arc).
    double z[6];
    nlp.IntervalBase(x, i, z);
    const std::string iv = "interval " + std::to_string(i);
    const double dh = z[5] - z[2];
    const double chord = std::hypot(z[3] - z[0], z[4] - z[1]);
    if (ps.constraints.base_limits) {
      const double len = std::sqrt(PathLengthSquared(motion, z, nullptr));
      if (!Meets(len / dt, robot.base.v_max))
        out.Add("base_speed", wps[i].t, len / dt, robot.base.v_max, iv);
      if (!Meets(std::abs(dh) / dt, robot.base.omega_max))
        out.Add("base_turn_rate", wps[i].t, dh / dt, robot.base.omega_max, iv);
    }
    const BaseMotionKind kind = nlp.IntervalKind(i);
    const bool moves = motion == BaseMotion::kArc || kind == BaseMotionKind::kTranslate;
    if (motion == BaseMotion::kTurnInPlace) {
      // The checker's "unchanged" (1e-9 m or rad); the kinds' rows are linear equalities, which
      // Ipopt meets to rounding.
      constexpr double kUnchanged = 1e-9;
      if ((kind == BaseMotionKind::kRotate || kind == BaseMotionKind::kStay) &&
          chord > kUnchanged) {
        out.Add("base_motion_kind", wps[i].t, chord, kUnchanged, iv + " moves in a turn");
      }
      if ((kind == BaseMotionKind::kTranslate || kind == BaseMotionKind::kStay) &&
          std::abs(dh) > kUnchanged) {
        out.Add("base_motion_kind", wps[i].t, dh, kUnchanged, iv + " turns in a translation");
      }
    }
    if (moves && ps.constraints.rolling) {
      const double e = LateralDisplacement(motion, z, nullptr);
      if (!(std::abs(e) <= kWaypointTolerance))
        out.Add("rolling", wps[i].t, e, kWaypointTolerance, iv);
      // The limit rule of problem.md for ℓ ≥ 0 (the checker's): ℓ ≥ -1e-12 m.
      const double l = LongitudinalDisplacement(motion, z, nullptr);
      if (!ps.allow_reverse && !Meets(-l, 0.0)) out.Add("rolling_reverse", wps[i].t, l, 0.0, iv);
    }
    if (geometry.forbidden != nullptr) {
      const BasePath path{{z[0], z[1], z[2]}, {z[3], z[4], z[5]}, motion};
      if (geometry.forbidden->PathForbidden(path, ps.footprint, robot.envelope)) {
        out.Add("forbidden_area", wps[i].t, 0.0, 0.0, iv + ": the base path enters an area");
        report.forbidden_path.push_back(i);
      }
    }
  }
  // The collision distances between the NLP's samples, on the same samples as the TCP (the
  // checker's among them): the rows hold the margin at the NLP's samples only. Only the pairs
  // whose bounding volumes come within kBetweenCutoff of the margin are computed exactly.
  for (int i = 1; i < n && geometry.collision != nullptr; ++i) {
    const double t0 = wps[i - 1].t;
    const double dt = wps[i].t - t0;
    for (int k = 1; k < s_between; ++k) {
      const double t = t0 + static_cast<double>(k) / s_between * dt;
      Q q;
      nlp.Sample(x, i, t, &q, nullptr, nullptr);
      check_collision(i, t, q, margin + kBetweenCutoff, false);
    }
  }
  if (problem.task.start_base || problem.task.goal_base) {
    const std::vector<double>& x0 = nlp.StartPoint();
    for (int i : {0, n - 1}) {
      if ((i == 0 && !problem.task.start_base) || (i == n - 1 && !problem.task.goal_base)) continue;
      for (int r = 0; r < 3; ++r) {
        const double d = std::abs(x[3 * i + r] - x0[3 * i + r]);
        if (d > 1e-9)
          out.Add(i == 0 ? "start_base" : "goal_base", wps[i].t, d, 1e-9, robot.joint_names[r]);
      }
    }
  }
  if (ps.base_acceleration && ps.constraints.base_limits) {
    // At the waypoints, as the checker judges it (the base is piecewise linear or on arcs, so
    // its velocity jumps there): signed path speeds and heading rates of the two intervals.
    const auto signed_speed = [&](int i, double* rate) {
      double z[6];
      for (int r = 0; r < 6; ++r) z[r] = x[3 * (i - 1) + r];
      const double dt = wps[i].t - wps[i - 1].t;
      const double path = std::sqrt(PathLengthSquared(motion, z, nullptr));
      *rate = (z[5] - z[2]) / dt;
      return std::copysign(path, LongitudinalDisplacement(motion, z, nullptr)) / dt;
    };
    for (int i = 1; i + 1 < n; ++i) {
      const double dt_bar = 0.5 * (wps[i + 1].t - wps[i - 1].t);
      double w1 = 0.0;
      double w2 = 0.0;
      const double v1 = signed_speed(i, &w1);
      const double v2 = signed_speed(i + 1, &w2);
      const std::string at = "waypoint " + std::to_string(i);
      const double a = std::abs(v2 - v1) / dt_bar;
      const double alpha = std::abs(w2 - w1) / dt_bar;
      if (!Meets(a, robot.base.a_max))
        out.Add("base_acceleration", wps[i].t, a, robot.base.a_max, at);
      if (!Meets(alpha, robot.base.alpha_max))
        out.Add("base_heading_acceleration", wps[i].t, alpha, robot.base.alpha_max, at);
    }
  }
  if (geometry.collision != nullptr && geometry.collision->ShadowActive()) {
    Q q;
    nlp.Sample(x, n - 1, wps[n - 1].t, &q, nullptr, nullptr);
    RobotPoints pts;
    RobotForward(robot, q, &pts);
    if (!geometry.collision->ArmShadowFree(pts.p_W, cdata.get()) ||
        !geometry.collision->RoverShadowFree(pts.X_WB, cdata.get())) {
      report.shadow_failed = true;
      // Name the bodies in the ray, with the deepest penetration as the value (for the message;
      // the verdict is the exact test above).
      std::string& bodies = report.shadow_bodies;
      for (const int body : geometry.collision->ShadowBodies()) {
        PairDistance d;
        geometry.collision->ShadowSignedDistance(body, pts.X_WB, pts.p_W, cdata.get(), &d);
        if (d.distance > 0.0) continue;
        bodies += (bodies.empty() ? "" : ", ") + robot.bodies[body].name;
        report.shadow_depth = std::max(report.shadow_depth, -d.distance);
      }
      const std::string phrase = ShadowPhrase(report);
      out.Add("shadow", wps[n - 1].t, report.shadow_depth, 0.0,
              "the robot shades the target at the last waypoint" +
                  (phrase.empty() ? std::string() : ": " + phrase));
    }
  }
  report.missing_collision.assign(add_c.begin(), add_c.end());
  report.missing_forbidden.assign(add_f.begin(), add_f.end());
  return report;
}

}  // namespace owb
