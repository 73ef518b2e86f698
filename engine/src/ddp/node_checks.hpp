// The node constraints of problem.md §4 items 2–5 as the DP asks them: per base pose (rover
// bodies, footprint) once, then per node (arm bodies). An adapter over the collision and
// forbidden-area models, so the DP kernel sees one small interface.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>

#include "problem/problem.hpp"

namespace owb {

/// Per-thread scratch and counters of the node checks.
class NodeCheckData {
 public:
  NodeCheckData();
  ~NodeCheckData();
  NodeCheckData(NodeCheckData&&) noexcept;
  NodeCheckData& operator=(NodeCheckData&&) noexcept;
  [[nodiscard]] std::int64_t narrow_phase_calls() const;
  void ResetCounters();

  struct Impl;
  std::unique_ptr<Impl> impl;
};

/// The verdict on one base pose, shared by all its nodes.
struct PoseVerdict {
  bool forbidden = false;        ///< the base point / footprint is in a forbidden area
  bool environment_hit = false;  ///< a rover body is closer than the margin to an obstacle
  bool shadow_hit = false;       ///< a rover body meets the shadow ray (last waypoint only)
};

class NodeChecks {
 public:
  explicit NodeChecks(const Problem& problem);
  ~NodeChecks();
  NodeChecks(const NodeChecks&) = delete;
  NodeChecks& operator=(const NodeChecks&) = delete;

  [[nodiscard]] NodeCheckData MakeData() const;

  /// True when the shadow constraint applies (switch on, a target and a sun above the horizon).
  [[nodiscard]] bool shadow_active() const { return shadow_active_; }

  /// The pose-level checks that do not depend on the waypoint (PoseVerdicts carries them
  /// between layers): forbidden area, then (unless forbidden) rover bodies vs the environment;
  /// shadow_hit stays false.
  [[nodiscard]] PoseVerdict CheckPoseStatic(double x, double y, double h,
                                            NodeCheckData& data) const;
  /// Rover bodies meet the shadow ray (false when the shadow is not active).
  [[nodiscard]] bool PoseShadowHit(double x, double y, double h, NodeCheckData& data) const;
  /// Self collision of the checked pairs; arm skeleton points (ArmPoint order) in B.
  [[nodiscard]] bool SelfCollides(const std::array<Eigen::Vector3d, 6>& p_B,
                                  NodeCheckData& data) const;
  /// Arm bodies vs obstacles and the ground; points in W.
  [[nodiscard]] bool ArmEnvironmentCollides(const std::array<Eigen::Vector3d, 6>& p_W,
                                            NodeCheckData& data) const;
  /// Arm bodies vs the shadow ray; points in W.
  [[nodiscard]] bool ArmShadows(const std::array<Eigen::Vector3d, 6>& p_W,
                                NodeCheckData& data) const;
  /// A length L such that no base path shorter than L that ends at (x, y) can meet a
  /// forbidden area (PathForbidden is then false for it; the footprint is accounted for):
  /// +∞ without forbidden areas, ≤ 0 near one.
  [[nodiscard]] double PathCheckLength(double x, double y) const;
  /// The base path between two poses crosses a forbidden area (problem.md §4 item 9).
  [[nodiscard]] bool PathForbidden(double x0, double y0, double h0, double x1, double y1,
                                   double h1) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool shadow_active_ = false;
};

}  // namespace owb
