// The DDP trajectory's continuous form (problem.md §5: linear interpolation of all 10
// coordinates, heading along the wrapped difference) sampled as a result trajectory
// (problem.md §7: uniform grid at output_rate_hz together with every waypoint time; qd the
// outgoing value at a velocity jump, the incoming one at the last sample; qdd zero between
// jumps).
#pragma once

#include "problem/result.hpp"

namespace owb {

Trajectory SampleLinear(const Trajectory& waypoints, double rate_hz);

}  // namespace owb
