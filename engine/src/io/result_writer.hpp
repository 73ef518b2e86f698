// Writer and reader of result files `optiwb-result/1` (shared/spec/files.md) and the CSV export
// of trajectories. Output is deterministic: keys in the order of files.md, doubles printed in
// the shortest form that reads back to the same double (nlohmann's, round-trip safe), arrays
// of numbers on one line. Non-finite doubles are written as null and read back as NaN.
#pragma once

#include <string>

#include "problem/result.hpp"

namespace owb {

/// The result as optiwb-result/1 JSON text (ends with a newline).
std::string ResultToJson(const PlanResult& result);
bool WriteResultFile(const std::string& path, const PlanResult& result, std::string* error);

/// Reads a result file back; false with *error naming the JSON path on malformed input.
bool ReadResultString(const std::string& json, PlanResult* out, std::string* error);
bool ReadResultFile(const std::string& path, PlanResult* out, std::string* error);

/// CSV of a trajectory: header "t,<joint names>", then for smoothed trajectories (with_derivatives)
/// "qd_<name>..." and "qdd_<name>..." columns; one row per sample, doubles as %.17g.
std::string TrajectoryCsv(const Trajectory& trajectory, bool with_derivatives);
bool WriteTrajectoryCsv(const std::string& path, const Trajectory& trajectory,
                        bool with_derivatives, std::string* error);

}  // namespace owb
