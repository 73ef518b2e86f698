// Size and memory of the DP lattice of a problem, estimated before anything is allocated
// (problem.md §3; files.md planner.memory_budget_mb).
#pragma once

#include <cstdint>

#include "problem/problem.hpp"

namespace owb {

struct LatticeEstimate {
  int headings = 0;                    ///< N_h = round(2π/Δh)
  std::int64_t region_cells = 0;       ///< lattice (x, y) points in the base region
  std::int64_t candidate_poses = 0;    ///< Σ over waypoints of poses in the reach annulus × N_h
  std::int64_t max_layer_poses = 0;    ///< the largest layer's candidate poses
  std::int64_t nodes_upper_bound = 0;  ///< candidate_poses × 8 branches
  /// Σ over the distinct interval lengths of StencilEntriesBound (the stencils are kept).
  std::int64_t stencil_entries = 0;
  /// False when the candidate count is a bound from the reach disc instead of an enumeration
  /// (a layer above kMaxEnumeratedPoses: enumerating it would itself take that memory and time).
  bool enumerated = true;
  std::int64_t peak_bytes = 0;  ///< estimated peak memory of the DDP, bytes
};

/// Layers larger than this (candidate poses per waypoint, from the reach disc) are not
/// enumerated by EstimateLattice (the scenario reader refuses them with their own message).
inline constexpr double kMaxEnumeratedPoses = 2e8;

LatticeEstimate EstimateLattice(const Problem& problem);

/// The memory budget in bytes: planner.memory_budget_mb, or half the physical memory when 0.
std::int64_t MemoryBudgetBytes(const Problem& problem);

/// Bytes per MiB (memory_budget_mb and the messages about it).
inline constexpr std::int64_t kBytesPerMiB = std::int64_t{1024} * 1024;

}  // namespace owb
