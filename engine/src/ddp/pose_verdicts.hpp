// The pose-level node checks of problem.md §4 items 2 and 4 (forbidden area of the base,
// rover bodies vs obstacles and the ground) depend on the lattice pose only, not on the
// waypoint; consecutive waypoints share most candidate poses (the task moves a few cm per
// step). PoseVerdicts carries these verdicts from one layer to the next, so each pose is
// checked once while it stays a candidate. The shadow (last waypoint only) is never reused.
// Same verdicts as checking afresh: NodeChecks is deterministic and a lattice pose has the
// same (x, y, h) in every layer.
#pragma once

#include <cstdint>
#include <vector>

#include "ddp/lattice.hpp"
#include "ddp/node_checks.hpp"
#include "parallel/executor.hpp"

namespace owb {

class PoseVerdicts {
 public:
  /// Looks up the verdicts of the previous layer for `candidates` ((k, l, m) order), in
  /// parallel chunks. Call before the node checks of a layer.
  void Begin(const std::vector<LatticePose>& candidates, const Executor& exec);
  /// The verdict of candidate p (its stored one, or checked now and stored). Distinct p may be
  /// called from different threads.
  PoseVerdict Check(const NodeChecks& checks, int p, double x, double y, double h,
                    bool last_waypoint, NodeCheckData& data);
  /// Keeps this layer's verdicts for the next one.
  void End(const std::vector<LatticePose>& candidates);

 private:
  // Per pose: 0 not known; kKnown with kForbidden / kEnvironmentHit.
  static constexpr std::uint8_t kKnown = 1;
  static constexpr std::uint8_t kForbidden = 2;
  static constexpr std::uint8_t kEnvironmentHit = 4;
  std::vector<LatticePose> prev_poses_;
  std::vector<std::uint8_t> prev_;
  std::vector<std::uint8_t> now_;
};

}  // namespace owb
