// `optiwb plan FILE -o RESULT`: plans a scenario through the C API (optiwb.h, liboptiwb) and
// writes the result file (and CSV files); progress on stderr, a summary table (or --json) on
// stdout.
#pragma once

#include <CLI/CLI.hpp>

namespace owb::cli {

void AddPlanCommand(CLI::App& app, int* exit_code);

/// The exit code of a finished plan (problem.md §7) from its owb_plan_status: 0 optimal,
/// 1 infeasible, 2 invalid input, 4 ddp_only, 5 time_limit or cancelled, 3 otherwise.
int ExitCodeOf(int plan_status);

}  // namespace owb::cli
