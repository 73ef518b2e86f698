// The base's trajectory between two waypoints for the smoothing stage (problem.md §4 item 9,
// §6), as a function of the interval's six base variables z = (x_a, y_a, h_a, x_b, y_b, h_b)
// (headings unwrapped) and the interval fraction s ∈ [0, 1]:
//   turn_in_place: q_b(s) = (1 - s)·z_a + s·z_b (piecewise linear in t);
//   arc: constant speed along the circular arc through both points whose travel direction
//        turns by 2δ, δ = (h_b - h_a)/2: p(s) = p_a + sin(δs)/sin δ · Rot(δ(s - 1))·(p_b - p_a),
//        h(s) = h_a + 2δs. It is tangent to both headings exactly when the chord bisector
//        holds (an equality constraint of the stage); with δ → 0 the straight segment.
// Also the camera term ζ_TV of §5 with its gradient in (x, y, h).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "problem/problem.hpp"
#include "robot/robot_model.hpp"

namespace owb {

/// Base configuration at s and its derivatives.
struct BaseSample {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();    ///< (x, y, h)
  Eigen::Vector3d qd = Eigen::Vector3d::Zero();   ///< d/dt
  Eigen::Vector3d qdd = Eigen::Vector3d::Zero();  ///< d²/dt²
  Eigen::Matrix<double, 3, 6> dq_dz = Eigen::Matrix<double, 3, 6>::Zero();
  Eigen::Matrix<double, 3, 6> dqd_dz = Eigen::Matrix<double, 3, 6>::Zero();
};

/// q_b, q̇_b, q̈_b at fraction s of an interval of duration dt, with Jacobians in z.
BaseSample EvaluateBase(BaseMotion motion, const double* z, double s, double dt);

/// Base path length squared over the interval (|d|² for a segment, |d|²·(δ/sin δ)² on an arc)
/// and its gradient in z.
double PathLengthSquared(BaseMotion motion, const double* z, double* grad6);

/// Lateral displacement of the chord relative to the reference heading h_r (h_a for
/// turn_in_place, (h_a + h_b)/2 for arc), e = -sin h_r Δx + cos h_r Δy, and the longitudinal
/// ℓ = cos h_r Δx + sin h_r Δy, with gradients in z.
double LateralDisplacement(BaseMotion motion, const double* z, double* grad6);
double LongitudinalDisplacement(BaseMotion motion, const double* z, double* grad6);

/// Signed path length: ℓ for turn_in_place, ℓ·δ/sin δ on an arc (= ± the path length when the
/// lateral displacement is 0, negative backwards), with its gradient in z. Divided by Δt it is
/// the signed speed whose differences the base acceleration limit bounds (problem.md §4 item 8).
double SignedPathLength(BaseMotion motion, const double* z, double* grad6);

/// ζ_TV = 1 - x̂_C·η̂ at base pose (x, y, h) (problem.md §5), gradient in (x, y, h) if given.
/// Zero (and zero gradient) without a target.
double TargetCost(const RobotModel& robot, const std::optional<Eigen::Vector3d>& target,
                  const Eigen::Vector3d& qb, Eigen::Vector3d* grad);

}  // namespace owb
