// `environment` of optiwb-scenario/1 (files.md): obstacles, forbidden areas, sun, target.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "problem/problem.hpp"

namespace owb::io {

/// Reads the environment object `j` at JSON path `path`; relative file names (meshes, maps) are
/// resolved against base_dir. Throws InputError on bad input.
Environment ReadEnvironment(const nlohmann::json& j, const std::string& path,
                            const std::string& base_dir);

/// The scenario file's name of an obstacle shape (files.md): "box", "sphere", ...
const char* ObstacleShapeName(ObstacleShape shape);

/// `file` if absolute (or base_dir is empty), else base_dir/file.
std::string ResolvePath(const std::string& base_dir, const std::string& file);

}  // namespace owb::io
