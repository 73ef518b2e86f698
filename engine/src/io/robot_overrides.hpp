// robot.overrides of optiwb-scenario/1 (files.md): values that replace those of the built-in
// model (robot.md). Every key is documented in docs/files.md and the JSON Schema.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "robot/robot_model.hpp"

namespace owb::io {

/// Applies the overrides object `j` (at JSON path `path`) to `robot`, then validates the model.
/// Throws InputError on bad input.
void ApplyRobotOverrides(const nlohmann::json& j, const std::string& path, RobotModel* robot);

}  // namespace owb::io
