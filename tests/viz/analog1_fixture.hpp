// What the tests drawing analog1_paper share (tests/viz/CMakeLists.txt: the fixture
// viz_plan_analog1_paper writes OWB_VIZ_RESULT): the scenario, the result, a work folder.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "io/result_writer.hpp"
#include "io/scenario_reader.hpp"

namespace owb::test {

inline constexpr const char* kAnalog1Scenario =
    OWB_SOURCE_DIR "/scenarios/analog1_paper/scenario.json";

/// A work folder per process: ctest runs the tests of one executable in parallel processes.
inline const std::string& VizWorkDir() {
  static const std::string dir = std::string(OWB_VIZ_WORK) + "/" + std::to_string(getpid());
  return dir;
}

/// analog1_paper and the fixture's result of it (which has a DDP trajectory).
inline void LoadAnalog1(Problem* problem, PlanResult* result) {
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(kAnalog1Scenario, problem, &error)) << error;
  ASSERT_TRUE(ReadResultFile(OWB_VIZ_RESULT, result, &error)) << error;
  ASSERT_TRUE(result->has_ddp) << "the fixture's plan has no DDP trajectory";
}

/// `optiwb <args>` on the fixture's result: `optiwb <command> RESULT <args>`; the exit code.
inline int RunOptiwbOnResult(const std::string& command, const std::string& args) {
  const std::string cmd =
      std::string(OWB_OPTIWB) + " " + command + " " + OWB_VIZ_RESULT + " " + args;
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace owb::test
