// Geometry rows of the smoothing NLP (problem.md §4 items 2–4 on the dense samples of §6):
// signed distances of the selected collision pairs ≥ collision_margin, and the forbidden-set
// signed distance of the footprint points ≥ kForbiddenClearance. Derivatives follow the
// contract of collision/collision_model.hpp: ∂d/∂(witness point) = ∓n, chained through the
// Jacobians of the arm's skeleton points (computed here from the compact-form joint axes) and
// the rigid motion of rover bodies with the base.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "collision/collision_model.hpp"
#include "forbidden/forbidden_map.hpp"
#include "smoothing/smoothing_nlp.hpp"
#include "smoothing/smoothing_nlp_detail.hpp"

namespace owb {

using namespace smoothing_detail;  // NOLINT(google-build-using-namespace)

namespace {

using PointJacobian = Eigen::Matrix<double, 3, kDof>;

/// Jacobians in W of the skeleton points (index = ArmPoint) with respect to q.
void SkeletonJacobians(const RobotModel& robot, const Q& q, const RobotPoints& pts,
                       std::array<PointJacobian, kArmPointCount>* out) {
  const kern::ArmQ qa = {q[3], q[4], q[5], q[6], q[7], q[8], q[9]};
  std::array<Eigen::Matrix3d, kern::kArmDof> frames;
  kern::CompactFrames(qa, &frames);
  const Eigen::Matrix3d R_WM = pts.X_WB.linear() * robot.X_BM.linear();
  // Joint axes and a point on each axis, in W: Rz Ry Rz Ry(-) Rz Ry Rz (robot.md).
  static const std::array<Eigen::Vector3d, kern::kArmDof> kLocal = {
      Eigen::Vector3d::UnitZ(),  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
      -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
      Eigen::Vector3d::UnitZ()};
  const auto P = [&](ArmPoint a) { return pts.p_W[static_cast<int>(a)]; };
  const std::array<Eigen::Vector3d, kern::kArmDof> origin = {
      P(ArmPoint::kShoulder), P(ArmPoint::kShoulder), P(ArmPoint::kShoulder), P(ArmPoint::kElbow),
      P(ArmPoint::kElbow),    P(ArmPoint::kWrist),    P(ArmPoint::kWrist)};
  std::array<Eigen::Vector3d, kern::kArmDof> axis;
  for (int j = 0; j < kern::kArmDof; ++j) {
    axis[j] = R_WM * (j == 0 ? kLocal[0] : Eigen::Vector3d(frames[j - 1] * kLocal[j]));
  }
  // The last joint that moves each point: mount and shoulder none, elbow 3, wrist 5, F/TCP 7.
  constexpr std::array<int, kArmPointCount> kLastJoint = {0, 0, 3, 5, 7, 7};
  const Eigen::Vector3d p_WB = pts.X_WB.translation();
  for (int k = 0; k < kArmPointCount; ++k) {
    PointJacobian& J = (*out)[k];
    J.setZero();
    J(0, 0) = 1.0;
    J(1, 1) = 1.0;
    J.col(2) = Eigen::Vector3d::UnitZ().cross(pts.p_W[k] - p_WB);
    for (int j = 0; j < kLastJoint[k]; ++j) J.col(3 + j) = axis[j].cross(pts.p_W[k] - origin[j]);
  }
}

/// Adds to dq the derivative of the distance through body `index` (sign -1 for A, +1 for B).
void BodyTerms(const RobotModel& robot, int index, double sign, double s,
               const Eigen::Vector3d& witness, const Eigen::Vector3d& n, const RobotPoints& pts,
               const std::array<PointJacobian, kArmPointCount>& J,
               Eigen::Matrix<double, 1, kDof>* dq) {
  const Body& body = robot.bodies[index];
  if (body.attachment == Attachment::kArm) {
    if (body.shape == ShapeKind::kSphere) {
      *dq += sign * n.transpose() * J[static_cast<int>(body.from)];
    } else {
      *dq += sign * (1.0 - s) * n.transpose() * J[static_cast<int>(body.from)];
      *dq += sign * s * n.transpose() * J[static_cast<int>(body.to)];
    }
    return;
  }
  const Eigen::Vector3d r = witness - pts.X_WB.translation();
  (*dq)[0] += sign * n.x();
  (*dq)[1] += sign * n.y();
  (*dq)[2] += sign * Eigen::Vector3d::UnitZ().cross(r).dot(n);
}

/// Adds sample value d with gradient v (nv entries, null without derivatives) to the running
/// soft minimum (*m, *sum, G) of smoothing_nlp.hpp's GeometryRowSpec: with the running minimum m
/// as shift, sum = Σ exp(−ρ (d_k − m)) and G = Σ exp(−ρ (d_k − m)) ∇d_k, rescaled whenever a
/// new minimum arrives, so no exponential overflows.
void SoftMinAdd(bool first, double d, const double* v, int nv, double* m, double* sum, double* G) {
  if (first) {
    *m = d;
    *sum = 1.0;
    if (G != nullptr) std::copy(v, v + nv, G);
  } else if (d >= *m) {
    const double w = std::exp(-kSoftMinSharpness * (d - *m));
    *sum += w;
    if (G != nullptr) {
      for (int j = 0; j < nv; ++j) G[j] += w * v[j];
    }
  } else {
    const double w = std::exp(-kSoftMinSharpness * (*m - d));
    *sum = *sum * w + 1.0;
    *m = d;
    if (G != nullptr) {
      for (int j = 0; j < nv; ++j) G[j] = G[j] * w + v[j];
    }
  }
}

/// KS = m − ln(sum)/ρ and ∇KS = G / sum.
void SoftMinFinish(int rows, int nv, const double* m, const double* sum, double* g, double* jac) {
  for (int r = 0; r < rows; ++r) {
    g[r] = m[r] - std::log(sum[r]) / kSoftMinSharpness;
    if (jac == nullptr) continue;
    for (int j = 0; j < nv; ++j) jac[r * nv + j] /= sum[r];
  }
}

}  // namespace

std::vector<Eigen::Vector2d> FootprintPoints(const Problem& problem) {
  if (problem.planner.footprint == Footprint::kPoint) return {Eigen::Vector2d::Zero()};
  const Envelope& e = problem.robot.envelope;
  const std::array<Eigen::Vector2d, 4> corner = {
      Eigen::Vector2d(e.x_min, e.y_min), Eigen::Vector2d(e.x_max, e.y_min),
      Eigen::Vector2d(e.x_max, e.y_max), Eigen::Vector2d(e.x_min, e.y_max)};
  std::vector<Eigen::Vector2d> out;
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector2d& a = corner[c];
    const Eigen::Vector2d& b = corner[(c + 1) % 4];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.1)));
    for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

void SmoothingNlp::ResizeGeometryScratch() {
  const int slots = executor_->threads();
  int rows = 0;
  for (const Block& b : blocks_) {
    if (b.kind == RowKind::kCollision || b.kind == RowKind::kForbidden)
      rows = std::max(rows, b.rows);
  }
  softmin_scratch_.assign(static_cast<std::size_t>(slots),
                          std::vector<double>(2 * static_cast<std::size_t>(rows)));
  collision_data_.clear();
  if (geometry_.collision == nullptr) return;
  for (int k = 0; k < slots; ++k) {
    collision_data_.push_back(std::make_unique<CollisionData>(*geometry_.collision));
  }
}

bool RoverShadowPlanesExist(const Problem& problem, const CollisionModel& collision,
                            const Eigen::Vector3d& base) {
  return !RoverShadowRows(problem.robot, collision, BasePose(base.x(), base.y(), base.z()),
                          kShadowClearance + kGeometrySafety)
              .empty();
}

void SmoothingNlp::AddGeometryRows(RowKind kind, const std::vector<GeometryRowSpec>& rows,
                                   double lo) {
  std::size_t k = 0;
  while (k < rows.size()) {
    std::size_t e = k;
    while (e < rows.size() && rows[e].interval == rows[k].interval) ++e;
    const double extra =
        kind == RowKind::kForbidden ? geometry_.ForbiddenExtra(rows[k].interval) : 0.0;
    Block& b = blocks_[AddBlock(kind, rows[k].interval, static_cast<int>(e - k),
                                kind == RowKind::kForbidden, lo + extra, kInfinity)];
    b.aux0 = static_cast<int>(k);
    if (kind == RowKind::kCollision) {
      for (std::size_t r = k; r < e; ++r) {
        g_l_[static_cast<std::size_t>(b.row0) + (r - k)] += geometry_.CollisionExtra(rows[r]);
      }
    }
    k = e;
  }
}

void SmoothingNlp::BuildGeometryBlocks() {
  footprint_ = FootprintPoints(problem_);
  if (geometry_.collision != nullptr) {
    const double margin = problem_.planner.collision_margin;
    AddGeometryRows(RowKind::kCollision, geometry_.collision_rows, margin + kGeometrySafety);
  }
  if (geometry_.forbidden != nullptr) {
    AddGeometryRows(RowKind::kForbidden, geometry_.forbidden_rows,
                    ForbiddenClearance(problem_.planner.footprint) + kGeometrySafety);
  }
  shadow_bodies_.clear();
  if (geometry_.collision != nullptr && geometry_.shadow && !geometry_.fix_last) {
    for (const int body : geometry_.collision->ShadowBodies()) {
      if (problem_.robot.bodies[body].attachment == Attachment::kArm)
        shadow_bodies_.push_back(body);
    }
  }
  if (!shadow_bodies_.empty()) {
    Block& b =
        blocks_[AddBlock(RowKind::kShadow, n_wp_ - 1, static_cast<int>(shadow_bodies_.size()),
                         false, kShadowClearance + kGeometrySafety, kInfinity)];
    b.s = 1.0;
  }
  rover_shadow_.clear();
  if (geometry_.collision != nullptr && geometry_.shadow && !geometry_.fix_last &&
      geometry_.rover_planes_at) {
    const Eigen::Vector3d& at = *geometry_.rover_planes_at;
    rover_shadow_ =
        RoverShadowRows(problem_.robot, *geometry_.collision, BasePose(at.x(), at.y(), at.z()),
                        kShadowClearance + kGeometrySafety);
  }
  if (!rover_shadow_.empty()) {
    AddBlock(RowKind::kRoverShadow, n_wp_ - 1, static_cast<int>(rover_shadow_.size()), true,
             kShadowClearance + kGeometrySafety, kInfinity);
  }
}

void SmoothingNlp::EvalCollision(const Block& b, const double* x, double* g, double* jac,
                                 int slot) const {
  CollisionData* data = collision_data_[static_cast<std::size_t>(slot)].get();
  double* m = softmin_scratch_[static_cast<std::size_t>(slot)].data();
  double* sum = m + b.rows;
  const auto& pairs = geometry_.collision->Pairs();
  for (int k = 0; k <= samples_; ++k) {
    const PointEval p = EvaluatePoint(x, b.interval, static_cast<double>(k) / samples_);
    RobotPoints pts;
    RobotForward(problem_.robot, p.q, &pts);
    std::array<PointJacobian, kArmPointCount> J;
    if (jac != nullptr) SkeletonJacobians(problem_.robot, p.q, pts, &J);
    for (int r = 0; r < b.rows; ++r) {
      const int pair = geometry_.collision_rows[b.aux0 + r].index;
      PairDistance d;
      geometry_.collision->PairSignedDistance(pair, pts.X_WB, pts.p_W, data, &d);
      std::array<double, kIntervalVars> row{};
      if (jac != nullptr) {
        Eigen::Matrix<double, 1, kDof> dq = Eigen::Matrix<double, 1, kDof>::Zero();
        const CollisionPair& cp = pairs[pair];
        BodyTerms(problem_.robot, cp.a, -1.0, d.s_a, d.p_a_W, d.normal_W, pts, J, &dq);
        if (cp.kind == PairKind::kSelf) {
          BodyTerms(problem_.robot, cp.b, 1.0, d.s_b, d.p_b_W, d.normal_W, pts, J, &dq);
        }
        ChainQ(p, dq.data(), row.data());
      }
      SoftMinAdd(k == 0, d.distance, row.data(), kIntervalVars, &m[r], &sum[r],
                 jac != nullptr ? jac + static_cast<std::ptrdiff_t>(r) * kIntervalVars : nullptr);
    }
  }
  SoftMinFinish(b.rows, kIntervalVars, m, sum, g, jac);
}

void SmoothingNlp::EvalForbidden(const Block& b, const double* x, double* g, double* jac,
                                 int slot) const {
  double* m = softmin_scratch_[static_cast<std::size_t>(slot)].data();
  double* sum = m + b.rows;
  double z[6];
  IntervalBase(x, b.interval, z);
  const double dt = spline_.Times()[b.interval] - spline_.Times()[b.interval - 1];
  // A fixed base pose (start_base, goal_base, fix_last) is a constant sample: the DDP accepted
  // it, and the row's clearance (1 cm for the rectangle) could make it an infeasible constant.
  // It is left out of the soft minimum (the validation still checks it), unless every sample is.
  const bool fixed_from = BaseFixed(b.interval - 1);
  const bool fixed_to = BaseFixed(b.interval);
  const bool keep_all = samples_ <= 1 && fixed_from && fixed_to;
  const int k0 = fixed_from && !keep_all ? 1 : 0;
  const int k1 = fixed_to && !keep_all ? samples_ - 1 : samples_;
  for (int k = k0; k <= k1; ++k) {
    const BaseSample base = EvaluateBase(motion_, z, static_cast<double>(k) / samples_, dt);
    const double c = std::cos(base.q[2]);
    const double sn = std::sin(base.q[2]);
    for (int r = 0; r < b.rows; ++r) {
      const Eigen::Vector2d& f = footprint_[geometry_.forbidden_rows[b.aux0 + r].index];
      const Eigen::Vector2d pt(base.q[0] + c * f.x() - sn * f.y(),
                               base.q[1] + sn * f.x() + c * f.y());
      Eigen::Vector2d grad;
      const double d = geometry_.forbidden->SignedDistance(pt.x(), pt.y(), &grad);
      std::array<double, kBaseVars> row{};
      if (jac != nullptr) {
        // The point moves with (x, y) and turns about the base origin with h.
        const Eigen::Vector3d dq(
            grad.x(), grad.y(),
            grad.x() * (-sn * f.x() - c * f.y()) + grad.y() * (c * f.x() - sn * f.y()));
        for (int v = 0; v < kBaseVars; ++v) row[v] = dq.transpose() * base.dq_dz.col(v);
      }
      SoftMinAdd(k == k0, d, row.data(), kBaseVars, &m[r], &sum[r],
                 jac != nullptr ? jac + static_cast<std::ptrdiff_t>(r) * kBaseVars : nullptr);
    }
  }
  SoftMinFinish(b.rows, kBaseVars, m, sum, g, jac);
}

void SmoothingNlp::EvalShadow(const Block& b, const double* x, double* g, double* jac,
                              int slot) const {
  CollisionData* data = collision_data_[static_cast<std::size_t>(slot)].get();
  const PointEval p = EvaluatePoint(x, b.interval, b.s);
  RobotPoints pts;
  RobotForward(problem_.robot, p.q, &pts);
  std::array<PointJacobian, kArmPointCount> J;
  if (jac != nullptr) SkeletonJacobians(problem_.robot, p.q, pts, &J);
  for (int r = 0; r < b.rows; ++r) {
    PairDistance d;
    geometry_.collision->ShadowSignedDistance(shadow_bodies_[r], pts.X_WB, pts.p_W, data, &d);
    g[r] = d.distance;
    if (jac == nullptr) continue;
    Eigen::Matrix<double, 1, kDof> dq = Eigen::Matrix<double, 1, kDof>::Zero();
    BodyTerms(problem_.robot, shadow_bodies_[r], -1.0, d.s_a, d.p_a_W, d.normal_W, pts, J, &dq);
    ChainQ(p, dq.data(), jac + static_cast<std::ptrdiff_t>(r) * kIntervalVars);
  }
}

void SmoothingNlp::EvalRoverShadow(const Block& b, const double* x, double* g, double* jac) const {
  const double* z = x + static_cast<std::ptrdiff_t>(3 * b.interval);  // x, y, h of the last base
  const double c = std::cos(z[2]);
  const double s = std::sin(z[2]);
  for (int r = 0; r < b.rows; ++r) {
    const RoverShadowRow& row = rover_shadow_[static_cast<std::size_t>(r)];
    const Eigen::Vector3d& p = row.p_B;
    const Eigen::Vector3d& n = row.plane.n;
    const double rx = c * p.x() - s * p.y();  // R(h) p_B
    const double ry = s * p.x() + c * p.y();
    g[r] = n.x() * (z[0] + rx) + n.y() * (z[1] + ry) + n.z() * p.z() - row.plane.c;
    if (jac == nullptr) continue;
    double* j = jac + static_cast<std::ptrdiff_t>(kWaypointBaseVars) * r;
    j[0] = n.x();
    j[1] = n.y();
    j[2] = n.y() * rx - n.x() * ry;  // d(R(h) p_B)/dh = ẑ × R(h) p_B
  }
}

}  // namespace owb
