#include <cstdio>

#include "io/result_writer.hpp"
#include "io/scenario_reader.hpp"
#include "viz_commands.hpp"

namespace owb::cli {
namespace {
// The readers name the file in some messages already: say it once.
void PrintInputError(const char* command, const std::string& path, const std::string& error) {
  if (error.rfind(path, 0) == 0) {
    std::fprintf(stderr, "optiwb %s: %s\n", command, error.c_str());
  } else {
    std::fprintf(stderr, "optiwb %s: %s: %s\n", command, path.c_str(), error.c_str());
  }
}
}  // namespace

bool ReadVizInputs(const char* command, const std::string& scenario, const std::string& result,
                   Problem* problem, PlanResult* plan) {
  std::string error;
  if (scenario.empty()) {
    problem->robot = MakeAnalog1Iiwa14();
  } else if (!ReadScenarioFile(scenario, problem, &error)) {
    PrintInputError(command, scenario, error);
    return false;
  }
  if (!ReadResultFile(result, plan, &error)) {
    PrintInputError(command, result, error);
    return false;
  }
  return true;
}

}  // namespace owb::cli
