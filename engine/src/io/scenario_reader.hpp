// Reader of scenario files `optiwb-scenario/1` (shared/spec/files.md, problem.md §7): fills an
// owb::Problem with every documented default, or returns false with one message naming the JSON
// path and the rule broken. Never throws, never yields a half-read problem as success.
#pragma once

#include <string>

#include "problem/problem.hpp"

namespace owb {

/// Reads the scenario file at `path` (relative mesh and map files are resolved against its
/// folder). On failure returns false and sets *error (the problem is then unspecified).
bool ReadScenarioFile(const std::string& path, Problem* out, std::string* error);

/// Reads a scenario from JSON text; relative file names are resolved against base_dir (may be
/// empty: the current directory).
bool ReadScenarioString(const std::string& json, const std::string& base_dir, Problem* out,
                        std::string* error);

}  // namespace owb
