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
  std::int64_t peak_bytes = 0;         ///< estimated peak memory of the DDP, bytes
};

LatticeEstimate EstimateLattice(const Problem& problem);

/// The memory budget in bytes: planner.memory_budget_mb, or half the physical memory when 0.
std::int64_t MemoryBudgetBytes(const Problem& problem);

}  // namespace owb
