// Building one layer: the IK table of its candidate poses, then the node constraints of
// problem.md §4 items 1–5 in that order (each rejected candidate counted under the first
// constraint it fails; a pose without IK once under no_ik), then the compaction of the
// feasible nodes into the layer's flat arrays in (k, l, m, b) order, with their node cost
// σ·ζ_TV·w_i.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "ddp/layer.hpp"
#include "ddp/node_checks.hpp"
#include "ddp/pose_verdicts.hpp"
#include "parallel/executor.hpp"
#include "parallel/stop_token.hpp"
#include "problem/result.hpp"

namespace owb {

/// Reused between layers; sized before the parallel loops, never inside them.
struct LayerScratch {
  std::vector<LatticePose> candidates;
  std::vector<double> x, y, h;
  std::array<std::vector<double>, kern::kArmDof> q;  ///< IK slots, 8 per pose
  std::vector<std::uint8_t> branch;                  ///< per slot
  std::vector<std::uint8_t> count;                   ///< IK solutions per pose
  std::vector<std::uint8_t> feasible;                ///< per slot: 1 when the node is feasible
  std::vector<double> pose_cost;                     ///< σ·ζ_TV·w_i per pose
  /// Per pose: no_ik, joint_limits, forbidden_area, self_collision, environment_collision,
  /// shadow, feasible.
  std::vector<std::array<std::int32_t, 7>> pose_counts;
  std::vector<NodeCheckData> check_data;  ///< one per executor slot
  PoseVerdicts verdicts;                  ///< pose-level checks carried between layers
};

struct LayerSpec {
  int waypoint = 0;
  bool last = false;
  double weight = 0.0;  ///< w_i of the rectangle rule, s
};

/// Fills scratch.candidates/x/y/h for the waypoint: the lattice poses of the reach annulus,
/// or the exact start/goal base pose when the task gives one.
void SetCandidates(const Problem& problem, const Lattice& lattice, const LayerSpec& spec,
                   LayerScratch* scratch);

/// Phase "ik": the IK table of every candidate pose (all branches, unfiltered). With `stop`,
/// each chunk of poses first polls it and is skipped once a stop was requested (the table is
/// then incomplete: the caller must check `stop` before using it).
void SolveLayerIk(const Problem& problem, const LayerSpec& spec, const Executor& exec,
                  LayerScratch* scratch, const StopToken* stop = nullptr);

/// Phase "feasibility": node constraints, counts and compaction into `layer`. With `stop`, as
/// for SolveLayerIk: chunks poll it, and after a stop `layer` is left empty.
void CheckLayerNodes(const Problem& problem, const NodeChecks& checks, const LayerSpec& spec,
                     const Executor& exec, LayerScratch* scratch, Layer* layer,
                     LayerDiagnostics* diag, const StopToken* stop = nullptr);

}  // namespace owb
