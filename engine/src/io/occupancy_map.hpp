// Occupancy maps as forbidden areas (files.md `occupancy_map`): the ROS map_server YAML + PGM
// pair and the inline OccupancyGrid-like form, both resolved to an owb::ForbiddenGrid with the
// ROS conventions: row 0 of the image is the top (largest y); occupancy p = (max - v)/max
// (v/max with negate); a cell is forbidden when p > occupied_thresh or it is unknown
// (free_thresh ≤ p ≤ occupied_thresh), i.e. whenever p ≥ free_thresh; origin yaw must be 0.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "problem/problem.hpp"

namespace owb::io {

/// The largest grid accepted (cells): beyond, the map is refused as too large.
inline constexpr long long kMaxGridCells = 100'000'000;

/// Loads a map_server YAML file and its PGM image (P5 binary or P2 ASCII, maxval ≤ 65535).
/// Throws InputError "<file>: line N: ..." (YAML) or "<file>: byte N: ..." (PGM).
ForbiddenGrid LoadOccupancyMapYaml(const std::string& yaml_file);

/// The inline form {resolution, origin [x, y, yaw], width, height, data, occupied_thresh,
/// free_thresh}: data row-major from the bottom row, values 0..100 or -1 (unknown).
ForbiddenGrid ReadInlineGrid(const nlohmann::json& j, const std::string& path);

/// Number of forbidden cells of a grid.
long long ForbiddenCellCount(const ForbiddenGrid& grid);

}  // namespace owb::io
