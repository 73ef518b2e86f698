// The `optiwb` command: one binary, one subcommand per job.
// Exit codes (problem.md §7): 0 optimal / ok, 1 infeasible, 2 bad input, 3 internal error,
// 4 ddp_only, 5 time_limit or cancelled.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "check_command.hpp"
#include "check_scenario_command.hpp"
#include "demo_command.hpp"
#include "plan_command.hpp"
#include "version_command.hpp"
#include "viz_commands.hpp"

namespace {

int Run(int argc, char** argv) {
  CLI::App app{"optiwb: optimal whole-body trajectories for mobile manipulators"};
  app.require_subcommand(1);
  int exit_code = 0;
  owb::cli::AddDemoCommand(app, &exit_code);
  owb::cli::AddCheckCommand(app, &exit_code);
  owb::cli::AddCheckScenarioCommand(app, &exit_code);
  owb::cli::AddPlanCommand(app, &exit_code);
  owb::cli::AddPlotCommand(app, &exit_code);
  owb::cli::AddReplayCommand(app, &exit_code);
  owb::cli::AddExportCommand(app, &exit_code);
  owb::cli::AddVersionCommand(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "optiwb: internal error: %s\n", e.what());
    return 3;
  }
  return exit_code;
}

}  // namespace

// Nothing escapes main: an exception outside Run's own handlers (CLI11's exit(), an allocation
// failure while building the commands) is an internal error.
int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (...) {
    std::fputs("optiwb: internal error\n", stderr);
    return 3;
  }
}
