// Small problems built in code for the DP tests: a few waypoints, coarse lattices; and the
// scenarios of scenarios/ by name.
#pragma once

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "io/scenario_reader.hpp"

#include "problem/problem.hpp"
#include "robot/robot_model.hpp"

namespace owb::test {

/// scenarios/<name>/scenario.json, read (a failure is a test failure).
inline Problem LoadScenario(const std::string& name) {
  Problem p;
  std::string error;
  const std::string path = std::string(OWB_SOURCE_DIR) + "/scenarios/" + name + "/scenario.json";
  EXPECT_TRUE(ReadScenarioFile(path, &p, &error)) << error;
  return p;
}

/// A straight TCP line along +x at height z, tool pointing down, q3 = 0, at the given times.
inline Problem TinyLine(const std::vector<double>& times, double step_x = 0.1, double z = 0.6) {
  Problem p;
  p.name = "tiny_line";
  p.robot = MakeAnalog1Iiwa14();
  for (std::size_t i = 0; i < times.size(); ++i) {
    Waypoint w;
    w.t = times[i];
    w.p = Eigen::Vector3d(1.0 + step_x * static_cast<double>(i), 0.0, z);
    w.quat = Eigen::Quaterniond(0.0, 0.0, 1.0, 0.0);  // π about y: tool z down, x backward
    w.q3 = 0.0;
    p.task.waypoints.push_back(w);
  }
  p.planner.lattice.xy_step = 0.2;
  p.planner.lattice.heading_step = 0.8;  // N_h = 8
  p.planner.lattice.region = std::array<double, 4>{-0.2, 1.2, -0.8, 0.8};
  p.planner.smoothing.enabled = false;
  p.planner.constraints.acceleration = false;
  p.environment.target = Eigen::Vector3d(2.5, 1.0, 0.0);
  return p;
}

}  // namespace owb::test
