// `optiwb version`: the program's and the loaded library's versions, and where the command
// finds its assets (which install or build tree it belongs to) — the first lines of a bug report.
#pragma once

#include <CLI/CLI.hpp>

namespace owb::cli {
void AddVersionCommand(CLI::App& app, int* exit_code);
}  // namespace owb::cli
