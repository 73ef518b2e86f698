// Base trajectory of the smoothing stage (problem.md §4 item 9, §6) and the camera term of §5.
// The arc formulas are differentiated by forward-mode automatic differentiation (exact first
// derivatives, no truncation error); near δ = 0 the ratios use their Taylor series to O(δ⁶).
#include "smoothing/base_path.hpp"

#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "robot/robot_kinematics.hpp"

namespace owb {

namespace {

using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
constexpr double kSeriesBelow = 1e-2;  // |δ| below which the series replace the ratios

/// sin(δs) / sin(δ).
template <class T>
T SinRatio(const T& delta, double s) {
  using std::abs;
  using std::sin;
  if (abs(delta) < kSeriesBelow) {
    const T d2 = delta * delta;
    return s *
           (1.0 + (1.0 - s * s) * d2 / 6.0 + (1.0 - s * s) * (7.0 - 3.0 * s * s) * d2 * d2 / 360.0);
  }
  return sin(delta * s) / sin(delta);
}

/// δ / sin(δ).
template <class T>
T DeltaOverSin(const T& delta) {
  using std::abs;
  using std::sin;
  if (abs(delta) < kSeriesBelow) {
    const T d2 = delta * delta;
    return 1.0 + d2 / 6.0 + 7.0 * d2 * d2 / 360.0;
  }
  return delta / sin(delta);
}

template <class T>
void ArcPosition(const T* z, double s, T* q) {
  using std::cos;
  using std::sin;
  const T dx = z[3] - z[0];
  const T dy = z[4] - z[1];
  const T delta = (z[5] - z[2]) / 2.0;
  const T g = SinRatio(delta, s);
  const T a = delta * (s - 1.0);
  const T c = cos(a);
  const T sn = sin(a);
  q[0] = z[0] + g * (c * dx - sn * dy);
  q[1] = z[1] + g * (sn * dx + c * dy);
  q[2] = z[2] + 2.0 * delta * s;
}

/// dq/ds on the arc.
template <class T>
void ArcRate(const T* z, double s, T* qs) {
  using std::cos;
  using std::sin;
  const T dx = z[3] - z[0];
  const T dy = z[4] - z[1];
  const T delta = (z[5] - z[2]) / 2.0;
  const T k = DeltaOverSin(delta);
  const T a = delta * (2.0 * s - 1.0);
  const T c = cos(a);
  const T sn = sin(a);
  qs[0] = k * (c * dx - sn * dy);
  qs[1] = k * (sn * dx + c * dy);
  qs[2] = 2.0 * delta;
}

void Seed(const double* z, Ad* za) {
  for (int j = 0; j < 6; ++j) za[j] = Ad(z[j], 6, j);
}

template <class T>
T ReferenceHeading(BaseMotion motion, const T* z) {
  return motion == BaseMotion::kArc ? (z[2] + z[5]) / 2.0 : z[2];
}

template <class T>
T Lateral(BaseMotion motion, const T* z) {
  using std::cos;
  using std::sin;
  const T hr = ReferenceHeading(motion, z);
  return -sin(hr) * (z[3] - z[0]) + cos(hr) * (z[4] - z[1]);
}

template <class T>
T Longitudinal(BaseMotion motion, const T* z) {
  using std::cos;
  using std::sin;
  const T hr = ReferenceHeading(motion, z);
  return cos(hr) * (z[3] - z[0]) + sin(hr) * (z[4] - z[1]);
}

template <class T>
T LengthSquared(BaseMotion motion, const T* z) {
  const T dx = z[3] - z[0];
  const T dy = z[4] - z[1];
  T len2 = dx * dx + dy * dy;
  if (motion == BaseMotion::kArc) {
    const T k = DeltaOverSin(T((z[5] - z[2]) / 2.0));
    len2 = len2 * k * k;
  }
  return len2;
}

double Out(const Ad& v, double* grad6) {
  if (grad6 != nullptr) {
    for (int j = 0; j < 6; ++j) grad6[j] = v.derivatives()[j];
  }
  return v.value();
}

}  // namespace

BaseSample EvaluateBase(BaseMotion motion, const double* z, double s, double dt) {
  BaseSample out;
  if (motion == BaseMotion::kTurnInPlace) {
    for (int r = 0; r < 3; ++r) {
      out.q[r] = (1.0 - s) * z[r] + s * z[3 + r];
      out.qd[r] = (z[3 + r] - z[r]) / dt;
      out.dq_dz(r, r) = 1.0 - s;
      out.dq_dz(r, 3 + r) = s;
      out.dqd_dz(r, r) = -1.0 / dt;
      out.dqd_dz(r, 3 + r) = 1.0 / dt;
    }
    return out;
  }
  Ad za[6];
  Seed(z, za);
  Ad q[3];
  Ad qs[3];
  ArcPosition(za, s, q);
  ArcRate(za, s, qs);
  for (int r = 0; r < 3; ++r) {
    out.q[r] = q[r].value();
    out.qd[r] = qs[r].value() / dt;
    out.dq_dz.row(r) = q[r].derivatives().transpose();
    out.dqd_dz.row(r) = qs[r].derivatives().transpose() / dt;
  }
  // q̈ on the arc: the velocity turns at the heading rate (centripetal), speed constant.
  const double hd = out.qd[2];
  out.qdd = Eigen::Vector3d(-hd * out.qd[1], hd * out.qd[0], 0.0);
  return out;
}

double PathLengthSquared(BaseMotion motion, const double* z, double* grad6) {
  Ad za[6];
  Seed(z, za);
  return Out(LengthSquared(motion, za), grad6);
}

double LateralDisplacement(BaseMotion motion, const double* z, double* grad6) {
  Ad za[6];
  Seed(z, za);
  return Out(Lateral(motion, za), grad6);
}

double LongitudinalDisplacement(BaseMotion motion, const double* z, double* grad6) {
  Ad za[6];
  Seed(z, za);
  return Out(Longitudinal(motion, za), grad6);
}

double SignedPathLength(BaseMotion motion, const double* z, double* grad6) {
  Ad za[6];
  Seed(z, za);
  Ad l = Longitudinal(motion, za);
  if (motion == BaseMotion::kArc) l = l * DeltaOverSin(Ad((za[5] - za[2]) / 2.0));
  return Out(l, grad6);
}

double TargetCost(const RobotModel& robot, const std::optional<Eigen::Vector3d>& target,
                  const Eigen::Vector3d& qb, Eigen::Vector3d* grad) {
  if (!target) {
    if (grad != nullptr) grad->setZero();
    return 0.0;
  }
  const Eigen::Isometry3d X_WC = CameraPose(robot, qb[0], qb[1], qb[2]);
  const Eigen::Vector3d x_c = X_WC.linear().col(0);
  const Eigen::Vector3d v = *target - X_WC.translation();
  const double len = v.norm();
  const Eigen::Vector3d eta = v / len;
  if (grad != nullptr) {
    // dζ/dp_C = x̂ᵀ(I - ηηᵀ)/|v|; p_C moves with (x, y) and turns about the base's z axis.
    const Eigen::Vector3d w = (x_c - eta * eta.dot(x_c)) / len;
    const Eigen::Vector3d r = X_WC.translation() - Eigen::Vector3d(qb[0], qb[1], 0.0);
    const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
    (*grad)[0] = w.x();
    (*grad)[1] = w.y();
    (*grad)[2] = -ez.cross(x_c).dot(eta) + w.dot(ez.cross(r));
  }
  return 1.0 - x_c.dot(eta);
}

}  // namespace owb
