// Kinematics of a 7R arm with a spherical shoulder and a spherical wrist (KUKA LBR iiwa class),
// in the compact form of shared/spec/robot.md ("Equivalent compact form"):
//   R_MF = Rz(q1) Ry(q2) Rz(q3) Ry(-q4) Rz(q5) Ry(q6) Rz(q7)
//   S = d_bs e_z,  E = S + Rz1 Ry2 d_se e_z,  W = E + R04 d_ew e_z,  F = W + R06 d_wf e_z
// and the closed-form inverse kinematics with q3 fixed (robot.md, "Closed-form IK with q3 fixed";
// problem.md §2, branch ids). Everything here is allocation-free and depends on Eigen only.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

namespace owb::kern {

inline constexpr int kArmDof = 7;
inline constexpr int kMaxIkBranches = 8;

using ArmQ = std::array<double, kArmDof>;

/// Link lengths and joint position limits of the arm. Units: metres and radians.
struct SrsArm {
  double d_bs = 0.36;   ///< mount origin to shoulder S along the a1 axis, m
  double d_se = 0.42;   ///< shoulder S to elbow E, m
  double d_ew = 0.40;   ///< elbow E to wrist centre W, m
  double d_wf = 0.126;  ///< wrist centre W to flange F, m
  ArmQ q_min{};         ///< lower position limits, rad
  ArmQ q_max{};         ///< upper position limits, rad
};

/// The skeleton points and the flange orientation, all in the arm-mount frame M.
struct ArmSkeleton {
  Eigen::Vector3d p_MS;
  Eigen::Vector3d p_ME;
  Eigen::Vector3d p_MW;
  Eigen::Vector3d p_MF;
  Eigen::Matrix3d R_MF;
};

/// Forward kinematics of the skeleton (S, E, W, F) and the flange orientation.
void ForwardSkeleton(const SrsArm& arm, const ArmQ& q, ArmSkeleton* out);

/// Rotation R_M,k of the compact-form frame after joint k (k = 1..7) for all joints; out[k-1].
void CompactFrames(const ArmQ& q, std::array<Eigen::Matrix3d, kArmDof>* out);

/// Geometric Jacobian (rows: linear velocity, angular velocity) in M of a point fixed in the
/// flange frame at p_MP (current position in M) with respect to q1..q7.
void ArmPointJacobian(const SrsArm& arm, const ArmQ& q, const Eigen::Vector3d& p_MP,
                      Eigen::Matrix<double, 6, kArmDof>* J);

/// Values used where the closed form leaves a joint free (singular configurations).
struct IkSingularChoice {
  double q1 = 0.0;  ///< q1 when the wrist centre lies on the a1 axis, rad
  double q5 = 0.0;  ///< q5 when sin q6 = 0 (only q5 ± q7 is defined), rad
};

/// Every IK solution of one pose, ordered by ascending branch id.
struct IkSolutions {
  int count = 0;
  std::array<ArmQ, kMaxIkBranches> q{};
  std::array<std::uint8_t, kMaxIkBranches> branch{};
};

/// Tolerance used when a cosine computed from the geometry falls just outside [-1, 1]:
/// within it the value is clamped (the pose is on the reach boundary), beyond it the pose is
/// unreachable.
inline constexpr double kIkCosineTolerance = 1e-9;

/// Branch id of problem.md §2: 4·[q4 < 0] + 2·[second q2 root] + [q6 < 0].
constexpr std::uint8_t BranchId(bool q4_negative, bool second_q2_root, bool q6_negative) {
  return static_cast<std::uint8_t>((q4_negative ? 4 : 0) + (second_q2_root ? 2 : 0) +
                                   (q6_negative ? 1 : 0));
}

/// The joint position limits [q_min + margin, q_max - margin] (rad) widened by the comparison
/// rule of problem.md (v ≤ L·(1 + 1e-9) + 1e-12 on each side), computed once for many tests.
struct JointBox {
  ArmQ lo{};
  ArmQ hi{};
  JointBox(const SrsArm& arm, double margin);
  [[nodiscard]] bool Contains(const ArmQ& q) const {
    for (int j = 0; j < kArmDof; ++j) {
      if (!(q[j] >= lo[j] && q[j] <= hi[j])) return false;
    }
    return true;
  }
};

/// True when q lies within [q_min, q_max] with the comparison rule of problem.md
/// (v ≤ L·(1 + 1e-9) + 1e-12 on each side), shrunk by `margin` (rad). JointBox(arm,
/// margin).Contains(q), for one test.
bool WithinLimits(const SrsArm& arm, const ArmQ& q, double margin = 0.0);

/// Closed-form IK of the flange pose (R_MF, p_MF) in the mount frame with q3 fixed. Returns
/// every branch; with `filter_limits` only those within the joint position limits. Never
/// produces NaN: degenerate poses yield fewer solutions (or none).
int SolveIkFixedQ3(const SrsArm& arm, const Eigen::Matrix3d& R_MF, const Eigen::Vector3d& p_MF,
                   double q3, bool filter_limits, IkSolutions* out,
                   const IkSingularChoice& singular = {});

/// problem.md's comparison rule: v meets an upper limit L when v ≤ L·(1 + 1e-9) + 1e-12.
constexpr bool MeetsLimit(double v, double limit) { return v <= limit * (1.0 + 1e-9) + 1e-12; }

/// Wraps an angle to (-π, π].
double WrapAngle(double a);

}  // namespace owb::kern
