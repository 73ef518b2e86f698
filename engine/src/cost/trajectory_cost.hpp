// The cost of problem.md §5: φ = σ·ζ_TV + (1-σ)·ζ_SNV with ζ_TV = 1 - x̂_C·η̂ (η̂ the unit
// vector from the camera origin to the target) and ζ_SNV = q̇ᵀq̇ over all 10 coordinates.
// Discrete integral (rectangle rule on the waypoints, w_0 = Δt_1, w_i = Δt_i) and continuous
// integral (5-point Gauss–Legendre per interval) of a trajectory.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "problem/problem.hpp"
#include "problem/result.hpp"

namespace owb {

/// ζ_TV at base pose (x, y, h); 0 without a target; 1 when the camera sits on the target.
double TargetVisibility(const RobotModel& robot, const std::optional<Eigen::Vector3d>& target,
                        double x, double y, double h);

/// Discrete cost of a trajectory sampled at the waypoints (one sample per waypoint).
Cost DiscreteCost(const Problem& problem, const Trajectory& trajectory);

/// Continuous cost of the linear interpolation (all 10 coordinates, the heading along the
/// wrapped difference) of a trajectory, by 5-point Gauss–Legendre on each interval between
/// consecutive samples.
Cost LinearContinuousCost(const Problem& problem, const Trajectory& trajectory);

/// Nodes and weights of the 5-point Gauss–Legendre rule on [0, 1].
struct GaussLegendre5 {
  static const std::array<double, 5> kNodes;
  static const std::array<double, 5> kWeights;
};

}  // namespace owb
