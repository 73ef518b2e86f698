// `optiwb check-scenario FILE`: validates a scenario and prints what the planner would work on.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "problem/problem.hpp"

namespace owb::cli {

void AddCheckScenarioCommand(CLI::App& app, int* exit_code);

/// The summary printed by check-scenario (also by plan without --quiet).
std::string ScenarioSummary(const Problem& problem);

}  // namespace owb::cli
