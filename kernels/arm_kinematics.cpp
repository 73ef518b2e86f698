// Forward kinematics, Jacobian and the closed-form q3-fixed IK of robot.md (compact form).
//
// IK derivation (robot.md): the wrist centre w = p_F - d_wf R e_z does not depend on q5..q7.
// With s = w - S and q3 fixed, s = Rz(q1) Ry(q2) v where v = d_se e_z + d_ew Rz(q3) Ry(-q4) e_z
//   = (-d_ew s4 c3, -d_ew s4 s3, d_se + d_ew c4),
// so |s|² fixes cos q4 (two signs), the z row s_z = ρ cos(q2 + φ) with ρ = √(v_x² + v_z²),
// φ = atan2(v_x, v_z) gives two q2 roots q2 = ±acos(s_z/ρ) - φ (+ root first), and the planar
// rows give q1. The wrist rotation R04ᵀ R = Rz(q5) Ry(q6) Rz(q7) is a ZYZ Euler decomposition
// with two solutions (q6 ≥ 0 and q6 < 0). Sines and cosines are propagated directly: the only
// transcendental calls are the atan2 that produce the output angles.
#include "kernels/arm_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace owb::kern {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Below this, a sine is treated as exactly zero: the configuration is singular and the two
// branches it separates coincide. For q4 and the q2 roots the sine comes from √(1 - c²), where
// a rounding error of 1e-16 in c already gives sines of 1.5e-8, hence the larger threshold;
// sin q6 is read directly off the rotation matrix.
constexpr double kSingularRootSine = 2e-7;
constexpr double kSingularSine = 1e-10;
// Below this horizontal distance (m) the wrist centre is on the a1 axis and q1 is free.
constexpr double kAxisDistance = 1e-10;

Matrix3d RotZ(double c, double s) {
  Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

Matrix3d RotY(double c, double s) {
  Matrix3d r;
  r << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
  return r;
}

// √(x² + y²) for the IK's lengths and sines, all of order 1 or far above 1e-150: std::hypot's
// overflow and underflow care is not needed here, and it costs several times the square root.
double Norm2(double x, double y) { return std::sqrt(x * x + y * y); }

}  // namespace

double WrapAngle(double a) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // For |a| up to 2.5π (the IK's q5 + π, q7 + π): a ∓ 2π is exact
  // (Sterbenz: a and 2π within a factor of 2) and is what std::remainder returns there (the
  // nearest multiple of 2π is ±2π, or 0 at a = -π, which the branch below turns into π too).
  if (a > kPi && a < 2.5 * kPi) return a - kTwoPi;
  if (a <= -kPi && a > -2.5 * kPi) return a + kTwoPi;
  if (a > kPi || a <= -kPi) {
    a = std::remainder(a, kTwoPi);  // in [-π, π]
    if (a <= -kPi) a += kTwoPi;
  }
  return a;
}

JointBox::JointBox(const SrsArm& arm, double margin) {
  for (int j = 0; j < kArmDof; ++j) {
    // problem.md: v meets a limit L when v ≤ L·(1 + 1e-9) + 1e-12 (and symmetrically below).
    const double l = arm.q_min[j] + margin;
    const double h = arm.q_max[j] - margin;
    lo[j] = l - (std::abs(l) * 1e-9 + 1e-12);
    hi[j] = h + (std::abs(h) * 1e-9 + 1e-12);
  }
}

bool WithinLimits(const SrsArm& arm, const ArmQ& q, double margin) {
  return JointBox(arm, margin).Contains(q);
}

namespace {

// a · Rz(c, s) and a · Ry(c, s) with the zeros of the elementary rotation left out: the same
// sums as the full 3×3 product, term by term in the same order, without the terms that are
// exactly zero (x + 0·y = x), so the result is the full product's (tests compare them).
Matrix3d TimesRotZ(const Matrix3d& a, double c, double s) {
  Matrix3d r;
  r.col(0) = a.col(0) * c + a.col(1) * s;
  r.col(1) = a.col(0) * -s + a.col(1) * c;
  r.col(2) = a.col(2);
  return r;
}

Matrix3d TimesRotY(const Matrix3d& a, double c, double s) {
  Matrix3d r;
  r.col(0) = a.col(0) * c + a.col(2) * -s;
  r.col(1) = a.col(1);
  r.col(2) = a.col(0) * s + a.col(2) * c;
  return r;
}

}  // namespace

void CompactFrames(const ArmQ& q, std::array<Matrix3d, kArmDof>* out) {
  auto& r = *out;
  r[0] = RotZ(std::cos(q[0]), std::sin(q[0]));
  r[1] = TimesRotY(r[0], std::cos(q[1]), std::sin(q[1]));
  r[2] = TimesRotZ(r[1], std::cos(q[2]), std::sin(q[2]));
  r[3] = TimesRotY(r[2], std::cos(q[3]), -std::sin(q[3]));
  r[4] = TimesRotZ(r[3], std::cos(q[4]), std::sin(q[4]));
  r[5] = TimesRotY(r[4], std::cos(q[5]), std::sin(q[5]));
  r[6] = TimesRotZ(r[5], std::cos(q[6]), std::sin(q[6]));
}

void ForwardSkeleton(const SrsArm& arm, const ArmQ& q, ArmSkeleton* out) {
  std::array<Matrix3d, kArmDof> r;
  CompactFrames(q, &r);
  out->p_MS = Vector3d(0.0, 0.0, arm.d_bs);
  out->p_ME = out->p_MS + arm.d_se * r[1].col(2);
  out->p_MW = out->p_ME + arm.d_ew * r[3].col(2);
  out->p_MF = out->p_MW + arm.d_wf * r[5].col(2);
  out->R_MF = r[6];
}

void ArmPointJacobian(const SrsArm& arm, const ArmQ& q, const Vector3d& p_MP,
                      Eigen::Matrix<double, 6, kArmDof>* J) {
  std::array<Matrix3d, kArmDof> r;
  CompactFrames(q, &r);
  ArmSkeleton sk;
  ForwardSkeleton(arm, q, &sk);
  // Joint axes: z of the frame before a z rotation, ±y before a y rotation (joint 4 turns
  // about -y). Each axis passes through S (joints 1-3), E (joint 4) or W (joints 5-7).
  const std::array<Vector3d, kArmDof> axis = {Vector3d::UnitZ(), r[0].col(1), r[1].col(2),
                                              -r[2].col(1),      r[3].col(2), r[4].col(1),
                                              r[5].col(2)};
  const std::array<const Vector3d*, kArmDof> point = {&sk.p_MS, &sk.p_MS, &sk.p_MS, &sk.p_ME,
                                                      &sk.p_MW, &sk.p_MW, &sk.p_MW};
  for (int j = 0; j < kArmDof; ++j) {
    J->block<3, 1>(0, j) = axis[j].cross(p_MP - *point[j]);
    J->block<3, 1>(3, j) = axis[j];
  }
}

int SolveIkFixedQ3(const SrsArm& arm, const Matrix3d& R_MF, const Vector3d& p_MF, double q3,
                   bool filter_limits, IkSolutions* out, const IkSingularChoice& singular) {
  out->count = 0;
  const double d3 = arm.d_se;
  const double d5 = arm.d_ew;
  const Vector3d w = p_MF - arm.d_wf * R_MF.col(2);
  const Vector3d s = w - Vector3d(0.0, 0.0, arm.d_bs);

  double c4 = (s.squaredNorm() - d3 * d3 - d5 * d5) / (2.0 * d3 * d5);
  if (!(std::abs(c4) <= 1.0 + kIkCosineTolerance)) return 0;  // also rejects NaN input
  c4 = std::clamp(c4, -1.0, 1.0);
  const double s4_abs = std::sqrt(std::max(0.0, 1.0 - c4 * c4));
  const int n_q4 = s4_abs < kSingularRootSine ? 1 : 2;

  const JointBox box(arm, 0.0);  // once per reachable pose, not once per solution
  const double c3 = std::cos(q3);
  const double s3 = std::sin(q3);
  const Matrix3d R_23 = RotZ(c3, s3);
  const double horizontal = Norm2(s.x(), s.y());
  // Both roots from one call: atan2(-y, x) = -atan2(y, x) exactly; one root (0 or π) when singular.
  const double q4_abs = std::atan2(n_q4 == 1 ? 0.0 : s4_abs, c4);

  for (int i4 = 0; i4 < n_q4; ++i4) {
    const double s4 = n_q4 == 1 ? 0.0 : (i4 == 0 ? s4_abs : -s4_abs);
    const double q4 = i4 == 0 ? q4_abs : -q4_abs;
    const Vector3d v(-d5 * s4 * c3, -d5 * s4 * s3, d3 + d5 * c4);
    const double rho = Norm2(v.x(), v.z());
    if (rho < kAxisDistance) continue;  // wrist folded onto the shoulder: no isolated solution
    const double c_phi = v.z() / rho;
    const double s_phi = v.x() / rho;
    double kappa = s.z() / rho;
    if (!(std::abs(kappa) <= 1.0 + kIkCosineTolerance)) continue;
    kappa = std::clamp(kappa, -1.0, 1.0);
    const double s_psi_abs = std::sqrt(std::max(0.0, 1.0 - kappa * kappa));
    const int n_q2 = s_psi_abs < kSingularRootSine ? 1 : 2;

    for (int i2 = 0; i2 < n_q2; ++i2) {
      const double s_psi = n_q2 == 1 ? 0.0 : (i2 == 0 ? s_psi_abs : -s_psi_abs);
      // q2 = ψ - φ with cos ψ = κ, sin ψ = s_psi.
      double c2 = kappa * c_phi + s_psi * s_phi;
      double s2 = s_psi * c_phi - kappa * s_phi;
      const double n2 = Norm2(c2, s2);
      c2 /= n2;
      s2 /= n2;
      const double a = c2 * v.x() + s2 * v.z();
      const double b = v.y();
      double c1 = 0.0;
      double s1 = 0.0;
      double q1 = 0.0;
      if (horizontal < kAxisDistance) {
        q1 = singular.q1;
        c1 = std::cos(q1);
        s1 = std::sin(q1);
      } else {
        c1 = a * s.x() + b * s.y();
        s1 = a * s.y() - b * s.x();
        const double n1 = Norm2(c1, s1);
        c1 /= n1;
        s1 /= n1;
        q1 = std::atan2(s1, c1);
      }
      const double q2 = std::atan2(s2, c2);
      const Matrix3d R_04 = RotZ(c1, s1) * RotY(c2, s2) * R_23 * RotY(c4, -s4);
      const Matrix3d M = R_04.transpose() * R_MF;
      const double s6_abs = Norm2(M(0, 2), M(1, 2));

      auto emit = [&](double q5, double q6, double q7, bool q6_negative) {
        ArmQ q = {q1, q2, q3, q4, WrapAngle(q5), q6, WrapAngle(q7)};
        if (filter_limits && !box.Contains(q)) return;
        const int k = out->count++;
        out->q[k] = q;
        out->branch[k] = BranchId(i4 == 1, i2 == 1, q6_negative);
      };

      if (s6_abs < kSingularSine) {
        if (M(2, 2) > 0.0) {
          emit(singular.q5, 0.0, std::atan2(M(1, 0), M(0, 0)) - singular.q5, false);
        } else {
          emit(singular.q5, std::numbers::pi, singular.q5 + std::atan2(M(1, 0), M(1, 1)), false);
        }
      } else {
        const double q6 = std::atan2(s6_abs, M(2, 2));
        const double q5 = std::atan2(M(1, 2), M(0, 2));
        const double q7 = std::atan2(M(2, 1), -M(2, 0));
        emit(q5, q6, q7, false);
        emit(q5 + std::numbers::pi, -q6, q7 + std::numbers::pi, true);
      }
    }
  }
  return out->count;
}

}  // namespace owb::kern
