#include "ddp/lattice_estimate.hpp"

#include <unistd.h>

#include <algorithm>
#include <limits>
#include <set>

#include "ddp/lattice.hpp"
#include "ddp/layer.hpp"

namespace owb {

LatticeEstimate EstimateLattice(const Problem& problem) {
  LatticeEstimate e;
  const Lattice lat = MakeLattice(problem);
  e.headings = lat.n_headings;
  e.region_cells = std::max<std::int64_t>(0, std::int64_t{lat.k_max} - lat.k_min + 1) *
                   std::max<std::int64_t>(0, std::int64_t{lat.l_max} - lat.l_min + 1);
  const auto& wps = problem.task.waypoints;
  const int n = static_cast<int>(wps.size());
  // The lattice points of the arm's reach disc × headings bound a layer without allocating.
  const double reach = ArmReachFromBase(problem.robot) + lat.dx;
  const double side_x = std::min(2.0 * reach, lat.region[1] - lat.region[0]) / lat.dx + 1.0;
  const double side_y = std::min(2.0 * reach, lat.region[3] - lat.region[2]) / lat.dx + 1.0;
  const double layer_bound = std::max(0.0, side_x) * std::max(0.0, side_y) * lat.n_headings;
  if (!(layer_bound <= kMaxEnumeratedPoses)) {
    // Far beyond any budget: saturate instead of enumerating (and of overflowing below).
    e.enumerated = false;
    e.max_layer_poses = static_cast<std::int64_t>(kMaxEnumeratedPoses);
    e.candidate_poses = e.max_layer_poses * n;
    e.nodes_upper_bound = e.candidate_poses * kern::kMaxIkBranches;
    e.peak_bytes = std::numeric_limits<std::int64_t>::max();
    return e;
  }
  std::vector<LatticePose> poses;
  for (int i = 0; i < n; ++i) {
    EnumerateCandidates(problem, lat, i, &poses);
    const auto c = static_cast<std::int64_t>(poses.size());
    e.candidate_poses += c;
    e.max_layer_poses = std::max(e.max_layer_poses, c);
  }
  e.nodes_upper_bound = e.candidate_poses * kern::kMaxIkBranches;
  // One stencil per distinct interval length, all kept until the DDP ends (ddp_solver.cpp).
  const BaseRules rules = MakeBaseRules(problem);
  std::set<double> dts;
  for (int i = 1; i < n; ++i) dts.insert(wps[i].t - wps[i - 1].t);
  constexpr std::int64_t kCap = std::numeric_limits<std::int64_t>::max() / 4;
  for (const double dt : dts) {
    e.stencil_entries = std::min(kCap, e.stencil_entries + StencilEntriesBound(lat, rules, dt));
  }
  // Two full layers (the one being relaxed and its source) plus the IK slots and candidate
  // poses of the layer being built, plus the backtracking record of every node, plus the
  // stencils.
  const std::int64_t layer_nodes = e.max_layer_poses * kern::kMaxIkBranches;
  const std::int64_t stencil_bytes =
      e.stencil_entries > kCap / static_cast<std::int64_t>(sizeof(StencilEntry))
          ? kCap
          : e.stencil_entries * static_cast<std::int64_t>(sizeof(StencilEntry));
  e.peak_bytes = std::min(kCap, 2 * layer_nodes * kLayerBytesPerNode + layer_nodes * kIkSlotBytes +
                                    e.max_layer_poses * kCandidatePoseBytes +
                                    e.nodes_upper_bound * kTraceBytesPerNode) +
                 stencil_bytes;
  return e;
}

std::int64_t MemoryBudgetBytes(const Problem& problem) {
  if (problem.planner.memory_budget_mb > 0.0) {
    return static_cast<std::int64_t>(problem.planner.memory_budget_mb *
                                     static_cast<double>(kBytesPerMiB));
  }
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return std::int64_t{4} << 30;  // unknown: assume 8 GiB
  return static_cast<std::int64_t>(pages) * page_size / 2;
}

}  // namespace owb
