// libFuzzer target: the scenario reader (io/scenario_reader.hpp) on arbitrary JSON text. The
// reader must never throw, crash or leak, and must return true only with a problem that its own
// invariants accept; on false the message must not be empty. Relative mesh and map names resolve
// against the source tree's scenarios/analog1_paper (boulder.stl), so seeds that name files keep
// reaching the file readers.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/scenario_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string json(reinterpret_cast<const char*>(data), size);
  owb::Problem problem;
  std::string error;
  const bool ok =
      owb::ReadScenarioString(json, OWB_SOURCE_DIR "/scenarios/analog1_paper", &problem, &error);
  if (!ok && error.empty()) {
    std::fprintf(stderr, "ReadScenarioString refused the input without a message\n");
    std::abort();
  }
  if (!ok) return 0;
  // What the planner relies on (problem.hpp, Task): N >= 2, finite, strictly increasing times.
  const auto& w = problem.task.waypoints;
  if (w.size() < 2) {
    std::fprintf(stderr, "ReadScenarioString accepted a task with fewer than 2 waypoints\n");
    std::abort();
  }
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!std::isfinite(w[i].t) || !w[i].p.allFinite() || (i > 0 && !(w[i].t > w[i - 1].t))) {
      std::fprintf(stderr, "ReadScenarioString accepted waypoint %zu with bad t or p\n", i);
      std::abort();
    }
  }
  return 0;
}
