// `optiwb demo`: forward and inverse kinematics of a sample pose of the built-in robot.
#pragma once

#include <CLI/CLI.hpp>

namespace owb::cli {
void AddDemoCommand(CLI::App& app, int* exit_code);
}  // namespace owb::cli
