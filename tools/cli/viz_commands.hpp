// `optiwb plot`, `optiwb replay`, `optiwb export` (docs/viz.md): the pictures, the 3D replay page
// and the ROS files of a result. Exit codes: 0 written, 2 bad input, 3 internal error (a missing
// plotting interpreter or page bundle).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "problem/problem.hpp"
#include "problem/result.hpp"

namespace owb::cli {
void AddPlotCommand(CLI::App& app, int* exit_code);
void AddReplayCommand(CLI::App& app, int* exit_code);
void AddExportCommand(CLI::App& app, int* exit_code);

/// The scenario (an empty path: the built-in model only) and the result file of `optiwb
/// <command>`; false after printing "optiwb <command>: <file>: <error>" to stderr.
bool ReadVizInputs(const char* command, const std::string& scenario, const std::string& result,
                   Problem* problem, PlanResult* plan);
}  // namespace owb::cli
