// One DP layer as flat structure-of-arrays (architecture.md: "per-layer flat arrays"). Nodes
// are stored in the lexicographic order (k, l, m, b) of problem.md §3; the nodes of one pose
// are contiguous. The heavy arrays (joint values, velocities, costs) live only while a layer
// is the source or target of a relaxation; the Trace (pose, branch, predecessor) is kept for
// the backtrack.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "ddp/lattice.hpp"
#include "kernels/arm_kinematics.hpp"

namespace owb {

/// Bytes per node of a live layer (memory estimate; keep in step with Layer's arrays), with the
/// relaxation's flag per source node (RelaxScratch::implied).
inline constexpr std::int64_t kLayerBytesPerNode =
    2 * kern::kArmDof * 8 /*q, qd*/ + 4 * 8 /*cost, best, base speed, rate*/ + 4 + 4 + 1 + 1;
/// Bytes per IK slot of the layer being built (7 joints, branch, feasible flag).
inline constexpr std::int64_t kIkSlotBytes = kern::kArmDof * 8 + 1 + 1;
/// Bytes per candidate pose of the layer being built (LayerScratch: pose, x/y/h, IK count,
/// cost, 7 counts; PoseVerdicts: this layer's and the previous layer's pose and verdict).
inline constexpr std::int64_t kCandidatePoseBytes = 12 + 3 * 8 + 1 + 8 + 7 * 4 + 12 + 1 + 1;
/// Bytes per node of the backtracking trace.
inline constexpr std::int64_t kTraceBytesPerNode = 4 + 4 + 1;

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

/// The poses of a layer that carry at least one feasible node.
struct LayerPoses {
  std::vector<LatticePose> lattice;  ///< (k, l, m); for an off-lattice pose m = -1
  std::vector<double> x, y, h;       ///< m, m, rad
  std::vector<std::int32_t> first;   ///< nodes [first[p], first[p+1]) belong to pose p
  [[nodiscard]] int size() const { return static_cast<int>(x.size()); }
};

/// Lookup (k, l, m) → pose index in a layer, over the bounding box of its poses.
class PoseGrid {
 public:
  void Build(const LayerPoses& poses, int n_headings);
  /// Pose index or -1.
  [[nodiscard]] std::int32_t Find(std::int32_t k, std::int32_t l, std::int32_t m) const {
    if (k < k0_ || k > k1_ || l < l0_ || l > l1_) return -1;
    return cells_[(static_cast<std::size_t>(k - k0_) * ny_ + (l - l0_)) * nh_ + m];
  }

 private:
  std::int32_t k0_ = 0, k1_ = -1, l0_ = 0, l1_ = -1;
  std::size_t ny_ = 0, nh_ = 0;
  std::vector<std::int32_t> cells_;
};

struct Layer {
  int waypoint = 0;
  LayerPoses poses;
  // Per node:
  std::vector<std::int32_t> pose;                     ///< pose index
  std::vector<std::uint8_t> branch;                   ///< IK branch id
  std::array<std::vector<double>, kern::kArmDof> q;   ///< joint values, rad
  std::array<std::vector<double>, kern::kArmDof> qd;  ///< arm velocity into the node, rad/s
  std::vector<double> base_speed;                     ///< signed path speed into the node, m/s
  std::vector<double> base_rate;                      ///< heading rate into the node, rad/s
  std::vector<double> node_cost;                      ///< σ·ζ_TV·w_i
  std::vector<double> best;        ///< optimal cost to here (kUnreachable if none)
  std::vector<std::int32_t> pred;  ///< predecessor node in the previous layer, or -1
  [[nodiscard]] int size() const { return static_cast<int>(pose.size()); }
  void Resize(int n_nodes);
  /// Drops the heavy arrays, keeping pose, branch, pred (and the poses) for the backtrack.
  void ReleaseHeavy();
};

}  // namespace owb
