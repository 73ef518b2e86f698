// Evaluation of the smoothing NLP (problem.md §5 cost, §6 constraints) with exact first
// derivatives: every nonlinear row is a function of the configuration q(t) (or of the six base
// variables), differentiated in q analytically (TCP Jacobian, camera-term gradient) and
// chained through the base path (base_path.hpp) and the B-spline basis to the block's
// variables.
#include <algorithm>
#include <cstddef>

#include "smoothing/smoothing_nlp.hpp"
#include "smoothing/smoothing_nlp_detail.hpp"

namespace owb {

using namespace smoothing_detail;  // NOLINT(google-build-using-namespace)

void SmoothingNlp::IntervalBase(const double* x, int interval, double* z6) const {
  for (int r = 0; r < 6; ++r) z6[r] = x[3 * (interval - 1) + r];
}

SmoothingNlp::PointEval SmoothingNlp::EvaluatePoint(const double* x, int interval, double s) const {
  PointEval p;
  const auto& times = spline_.Times();
  const double t0 = times[interval - 1];
  const double t1 = times[interval];
  const double dt = t1 - t0;
  p.t = s >= 1.0 ? t1 : t0 + s * dt;
  double z[6];
  IntervalBase(x, interval, z);
  p.base = EvaluateBase(motion_, z, s, dt);
  p.basis = spline_.Evaluate(interval, p.t);
  for (int r = 0; r < 3; ++r) {
    p.q[r] = p.base.q[r];
    p.qd[r] = p.base.qd[r];
    p.qdd[r] = p.base.qdd[r];
  }
  const int c0 = CubicBspline::FirstControl(interval);
  for (int a = 0; a < 7; ++a) {
    double v = 0.0;
    double vd = 0.0;
    double vdd = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double cp = x[ControlIndex(c0 + k, a)];
      v += p.basis.b[k] * cp;
      vd += p.basis.db[k] * cp;
      vdd += p.basis.ddb[k] * cp;
    }
    p.q[3 + a] = v;
    p.qd[3 + a] = vd;
    p.qdd[3 + a] = vdd;
  }
  return p;
}

void SmoothingNlp::Sample(const double* x, int interval, double t, Q* q, Q* qd, Q* qdd) const {
  const auto& times = spline_.Times();
  const double s =
      std::clamp((t - times[interval - 1]) / (times[interval] - times[interval - 1]), 0.0, 1.0);
  const PointEval p = EvaluatePoint(x, interval, s);
  if (q != nullptr) *q = p.q;
  if (qd != nullptr) *qd = p.qd;
  if (qdd != nullptr) *qdd = p.qdd;
}

Cost SmoothingNlp::IntervalCost(const double* x, int interval, double* grad34) const {
  const auto& times = spline_.Times();
  const double dt = times[interval] - times[interval - 1];
  const double sigma = problem_.planner.sigma;
  const auto& target = problem_.environment.target;
  Cost c;
  if (grad34 != nullptr) std::fill(grad34, grad34 + kIntervalVars, 0.0);
  for (int g = 0; g < 5; ++g) {
    const PointEval p = EvaluatePoint(x, interval, GaussLegendre5::kNodes[g]);
    const double w = GaussLegendre5::kWeights[g] * dt;
    Eigen::Vector3d gtv;
    const double tv = TargetCost(problem_.robot, target, p.base.q, &gtv);
    double snv = 0.0;
    for (int r = 0; r < kDof; ++r) snv += p.qd[r] * p.qd[r];
    c.tv += w * tv;
    c.snv += w * snv;
    if (grad34 == nullptr) continue;
    const Eigen::Matrix<double, 1, 6> gb =
        sigma * w * gtv.transpose() * p.base.dq_dz +
        (1.0 - sigma) * w * 2.0 * p.base.qd.transpose() * p.base.dqd_dz;
    for (int v = 0; v < 6; ++v) grad34[v] += gb[v];
    for (int k = 0; k < 4; ++k) {
      for (int a = 0; a < 7; ++a) {
        grad34[6 + 7 * k + a] += (1.0 - sigma) * w * 2.0 * p.qd[3 + a] * p.basis.db[k];
      }
    }
  }
  c.total = sigma * c.tv + (1.0 - sigma) * c.snv;
  return c;
}

Cost SmoothingNlp::CostParts(const double* x) const {
  const int n = n_wp_ - 1;
  cost_scratch_.resize(static_cast<std::size_t>(n));
  ForEach(*executor_, n,
          [&](int k, int /*slot*/) { cost_scratch_[k] = IntervalCost(x, k + 1, nullptr); });
  Cost total;
  for (const Cost& c : cost_scratch_) {
    total.tv += c.tv;
    total.snv += c.snv;
    total.total += c.total;
  }
  return total;
}

double SmoothingNlp::Penalty(const double* x) const {
  double sum = 0.0;
  for (int v = slack_begin_; v < n_vars_; ++v) sum += x[v];
  return geometry_.elastic_tcp * sum;
}

double SmoothingNlp::Objective(const double* x) const { return CostParts(x).total + Penalty(x); }

void SmoothingNlp::ObjectiveGradient(const double* x, double* grad) const {
  const int n = n_wp_ - 1;
  grad_scratch_.resize(static_cast<std::size_t>(n) * kIntervalVars);
  ForEach(*executor_, n, [&](int k, int /*slot*/) {
    (void)IntervalCost(x, k + 1,
                       grad_scratch_.data() + static_cast<std::size_t>(k) * kIntervalVars);
  });
  std::fill(grad, grad + slack_begin_, 0.0);
  std::fill(grad + slack_begin_, grad + n_vars_, geometry_.elastic_tcp);
  std::array<int, kIntervalVars> vars{};
  for (int k = 0; k < n; ++k) {
    IntervalVariables(k + 1, vars.data());
    for (int v = 0; v < kIntervalVars; ++v) {
      grad[vars[v]] += grad_scratch_[static_cast<std::size_t>(k) * kIntervalVars + v];
    }
  }
}

void SmoothingNlp::LinearRowValues(const double* x, double* g) const {
  for (const LinearRow& r : linear_) {
    double v = 0.0;
    for (int k = 0; k < r.terms; ++k) v += lin_coef_[r.nz0 + k] * x[lin_cols_[r.nz0 + k]];
    g[r.row] = v;
  }
}

void SmoothingNlp::Constraints(const double* x, double* g) const {
  LinearRowValues(x, g);
  ForEach(*executor_, static_cast<int>(blocks_.size()), [&](int k, int slot) {
    const Block& b = blocks_[k];
    EvalBlock(b, x, g + b.row0, nullptr, slot);
  });
}

void SmoothingNlp::JacobianValues(const double* x, double* values, double* g) const {
  std::copy(lin_coef_.begin(), lin_coef_.end(), values);
  if (g != nullptr) {
    LinearRowValues(x, g);
  } else {
    g_scratch_.resize(static_cast<std::size_t>(n_rows_));
    g = g_scratch_.data();
  }
  ForEach(*executor_, static_cast<int>(blocks_.size()), [&](int k, int slot) {
    const Block& b = blocks_[k];
    EvalBlock(b, x, g + b.row0, values + b.jac0, slot);
  });
  int k = slack_jac0_;  // the slack columns, in JacobianStructure's order
  for (const Block& b : blocks_) {
    if (b.slack0 < 0) continue;
    for (int r = 0; r < b.rows; ++r) values[k++] = -1.0;
  }
}

void SmoothingNlp::EvalBlock(const Block& b, const double* x, double* g, double* jac,
                             int slot) const {
  switch (b.kind) {
    case RowKind::kWaypointPose:
      EvalPose(b, x, g, jac);
      return;
    case RowKind::kTcpTolerance:
      EvalTcpTolerance(b, x, g, jac);
      break;
    case RowKind::kLateral:
    case RowKind::kForward:
    case RowKind::kBaseSpeed:
      EvalBaseRow(b, x, g, jac);
      return;
    case RowKind::kBaseAcceleration:
      EvalBaseAcceleration(b, x, g, jac);
      return;
    case RowKind::kCollision:
      EvalCollision(b, x, g, jac, slot);
      return;
    case RowKind::kForbidden:
      EvalForbidden(b, x, g, jac, slot);
      return;
    case RowKind::kShadow:
      EvalShadow(b, x, g, jac, slot);
      break;
    case RowKind::kRoverShadow:
      EvalRoverShadow(b, x, g, jac);
      return;
    default:
      return;  // linear rows are not blocks
  }
  if (b.slack0 >= 0) {
    for (int r = 0; r < b.rows; ++r) g[r] -= x[b.slack0 + r];
  }
}

void SmoothingNlp::EvalPose(const Block& b, const double* x, double* g, double* jac) const {
  const PointEval p = EvaluatePoint(x, b.interval, b.s);
  const Waypoint& w = problem_.task.waypoints[b.waypoint];
  RobotPoints pts;
  RobotForward(problem_.robot, p.q, &pts);
  const Eigen::Matrix3d R_d = w.quat.normalized().toRotationMatrix();
  const Eigen::Matrix3d& R = pts.R_WE;
  const Eigen::Vector3d dp = pts.p_W[static_cast<int>(ArmPoint::kTcp)] - w.p;
  const Eigen::Vector3d dr = VeeSkew(R_d.transpose() * R);
  for (int r = 0; r < 3; ++r) {
    g[r] = dp[r];
    g[3 + r] = dr[r];
  }
  if (jac == nullptr) return;
  const Eigen::Matrix<double, 6, kDof> J = TcpJacobian(problem_.robot, p.q);
  // d(R_dᵀR) = R_dᵀ[ω]×R for a change of q with world angular velocity ω.
  Eigen::Matrix<double, 3, kDof> Jo;
  for (int c = 0; c < kDof; ++c) {
    const Eigen::Vector3d om = J.block<3, 1>(3, c);
    Eigen::Matrix3d wx;
    wx << 0, -om.z(), om.y(), om.z(), 0, -om.x(), -om.y(), om.x(), 0;
    Jo.col(c) = VeeSkew(R_d.transpose() * wx * R);
  }
  for (int r = 0; r < 3; ++r) {
    std::array<double, kDof> dq{};
    for (int c = 0; c < kDof; ++c) dq[c] = J(r, c);
    ChainQ(p, dq.data(), jac + static_cast<std::ptrdiff_t>(r) * kIntervalVars);
    for (int c = 0; c < kDof; ++c) dq[c] = Jo(r, c);
    ChainQ(p, dq.data(), jac + static_cast<std::ptrdiff_t>(3 + r) * kIntervalVars);
  }
}

void SmoothingNlp::EvalTcpTolerance(const Block& b, const double* x, double* g, double* jac) const {
  const Waypoint& wa = problem_.task.waypoints[b.interval - 1];
  const Waypoint& wb = problem_.task.waypoints[b.interval];
  const double tol = problem_.planner.smoothing.tcp_tolerance;
  const double inv_tol2 = 1.0 / (tol * tol * geometry_.TcpScale(b.interval));
  for (int k = 1; k < samples_; ++k) {
    const double s = static_cast<double>(k) / samples_;
    const PointEval p = EvaluatePoint(x, b.interval, s);
    RobotPoints pts;
    RobotForward(problem_.robot, p.q, &pts);
    const Eigen::Vector3d e =
        pts.p_W[static_cast<int>(ArmPoint::kTcp)] - ((1.0 - s) * wa.p + s * wb.p);
    g[k - 1] = e.squaredNorm() * inv_tol2;
    if (jac == nullptr) continue;
    const Eigen::Matrix<double, 6, kDof> J = TcpJacobian(problem_.robot, p.q);
    const Eigen::Matrix<double, 1, kDof> dq = 2.0 * inv_tol2 * e.transpose() * J.topRows<3>();
    ChainQ(p, dq.data(), jac + static_cast<std::ptrdiff_t>(k - 1) * kIntervalVars);
  }
}

void SmoothingNlp::EvalBaseRow(const Block& b, const double* x, double* g, double* jac) const {
  double z[6];
  IntervalBase(x, b.interval, z);
  switch (b.kind) {
    case RowKind::kLateral:
      g[0] = LateralDisplacement(motion_, z, jac);
      return;
    case RowKind::kForward:
      g[0] = LongitudinalDisplacement(motion_, z, jac);
      return;
    default:
      g[0] = PathLengthSquared(motion_, z, jac);
      return;
  }
}

void SmoothingNlp::EvalBaseAcceleration(const Block& b, const double* x, double* g,
                                        double* jac) const {
  const auto& times = spline_.Times();
  const int i = b.interval;
  const double dt1 = times[i] - times[i - 1];
  const double dt2 = times[i + 1] - times[i];
  double z1[6];
  double z2[6];
  IntervalBase(x, i, z1);
  IntervalBase(x, i + 1, z2);
  double g1[6];
  double g2[6];
  const double l1 = SignedPathLength(motion_, z1, jac != nullptr ? g1 : nullptr);
  const double l2 = SignedPathLength(motion_, z2, jac != nullptr ? g2 : nullptr);
  g[0] = l2 / dt2 - l1 / dt1;
  if (jac == nullptr) return;
  std::fill(jac, jac + kBaseAccelerationVars, 0.0);
  for (int k = 0; k < 6; ++k) {
    jac[k] -= g1[k] / dt1;
    jac[3 + k] += g2[k] / dt2;
  }
}

}  // namespace owb
