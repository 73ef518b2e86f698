// The checker's recomputation of the costs of problem.md §5: the view term ζ_TV, the squared
// velocity ζ_SNV, their discrete (rectangle rule on the waypoints) and continuous (5-point
// Gauss–Legendre per waypoint interval of the interpolant) integrals.
#pragma once

#include <vector>

#include "check/check_sampling.hpp"
#include "problem/problem.hpp"
#include "problem/result.hpp"
#include "robot/robot_kinematics.hpp"

namespace owb::check {

/// ζ_TV = 1 - x̂_C·η̂ at base pose (x, y, h); 0 when the scenario has no target.
double ViewCost(const Problem& problem, double x, double y, double h);

/// Discrete costs from the configurations at the waypoint times (one per waypoint).
Cost DiscreteCost(const Problem& problem, const std::vector<Q>& q_waypoints);

/// Continuous costs of the interpolant over [t_0, t_{N-1}].
Cost ContinuousCost(const Problem& problem, const Interpolant& interpolant);

}  // namespace owb::check
