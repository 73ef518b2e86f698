// `optiwb plan FILE -o RESULT`: plans a scenario and writes the result file (and CSV files).
#pragma once

#include <CLI/CLI.hpp>

#include "problem/result.hpp"

namespace owb::cli {

void AddPlanCommand(CLI::App& app, int* exit_code);

/// The exit code of a finished plan (problem.md §7): 0 optimal, 1 infeasible, 2 invalid input,
/// 4 ddp_only, 5 time_limit or cancelled.
int ExitCodeOf(PlanStatus status);

}  // namespace owb::cli
