// `optiwb check SCENARIO RESULT [--samples N] [--json]`: the independent checker on a result
// file (docs/checker.md). Exit 0 when everything passes, 1 on any violation (or a cost that
// differs from the recomputed one), 2 on bad input.
#pragma once

#include <CLI/CLI.hpp>

namespace owb::cli {
void AddCheckCommand(CLI::App& app, int* exit_code);
}  // namespace owb::cli
