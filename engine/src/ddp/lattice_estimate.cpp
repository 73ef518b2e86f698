#include "ddp/lattice_estimate.hpp"

#include <unistd.h>

#include <algorithm>

#include "ddp/lattice.hpp"
#include "ddp/layer.hpp"

namespace owb {

LatticeEstimate EstimateLattice(const Problem& problem) {
  LatticeEstimate e;
  const Lattice lat = MakeLattice(problem);
  e.headings = lat.n_headings;
  e.region_cells = std::max<std::int64_t>(0, std::int64_t{lat.k_max} - lat.k_min + 1) *
                   std::max<std::int64_t>(0, std::int64_t{lat.l_max} - lat.l_min + 1);
  std::vector<LatticePose> poses;
  const int n = static_cast<int>(problem.task.waypoints.size());
  for (int i = 0; i < n; ++i) {
    EnumerateCandidates(problem, lat, i, &poses);
    const auto c = static_cast<std::int64_t>(poses.size());
    e.candidate_poses += c;
    e.max_layer_poses = std::max(e.max_layer_poses, c);
  }
  e.nodes_upper_bound = e.candidate_poses * kern::kMaxIkBranches;
  // Two full layers (the one being relaxed and its source) plus the IK slots of the layer
  // being built, plus the backtracking record of every node.
  const std::int64_t layer_nodes = e.max_layer_poses * kern::kMaxIkBranches;
  e.peak_bytes = 2 * layer_nodes * kLayerBytesPerNode + layer_nodes * kIkSlotBytes +
                 e.nodes_upper_bound * kTraceBytesPerNode;
  return e;
}

std::int64_t MemoryBudgetBytes(const Problem& problem) {
  if (problem.planner.memory_budget_mb > 0.0) {
    return static_cast<std::int64_t>(problem.planner.memory_budget_mb * 1024.0 * 1024.0);
  }
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return std::int64_t{4} << 30;  // unknown: assume 8 GiB
  return static_cast<std::int64_t>(pages) * page_size / 2;
}

}  // namespace owb
