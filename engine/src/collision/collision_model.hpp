// Node collision checks of problem.md §4 items 3–5 (self collision, environment collision with
// the ground, shadow) for the DP's hot loop, and signed distances with witness points for the
// smoothing stage (problem.md §6). Immutable CollisionModel shared const& by all threads +
// one CollisionData per thread (scratch, counters). FCL stays inside collision/*.cpp.
//
// Frames and inputs. ArmPoints holds the arm skeleton points indexed by ArmPoint (kMount,
// kShoulder, kElbow, kWrist, kFlange, kTcp), in B for the self check and in W for the
// environment and shadow checks; SkeletonPoints() makes them from kern::ForwardSkeleton's
// output. Rover bodies are fixed in B and placed in W by the base pose X_WB.
//
// The checks return true when the constraint HOLDS (free / no shadow). Switched-off
// constraints (planner.constraints) always hold and contribute no pairs. A pair is free when
// its signed distance ≥ collision_margin (shadow: no margin, the ray only must not touch).
//
// Gradients for the smoothing stage (the contract): for a PairDistance of the pair (A, B), with
// n = normal_W (from A toward B; unit except at a face tie in penetration, where it is
// the exact derivative, see kernels/distance.hpp) and d = distance (signed):
//   - A (or B) an arm body spanned between skeleton points P_from, P_to (in W): the witness on
//     its axis is (1-s)·P_from + s·P_to with s = s_a (s_b for B); then
//       ∂d/∂P_from = -(1-s_a)·n, ∂d/∂P_to = -s_a·n            for A,
//       ∂d/∂P_from = +(1-s_b)·n, ∂d/∂P_to = +s_b·n            for B;
//     chain with ∂P/∂q from the FK (e.g. kern::ArmPointJacobian, the base terms via X_WB).
//   - A or B a rover body (rigid in B) or an obstacle (static): a rigid displacement δ of the
//     body changes d by -n·δ (A) / +n·δ (B); a rover body's witness moves with the base as
//     δp = (δx, δy, 0) + δh·e_z × (p_W - p_WB), so ∂d/∂(x, y, h) = ∓(n_x, n_y, (e_z × r)·n)
//     with r = p_a_W - p_WB (A) or p_b_W - p_WB (B). For self pairs arm vs rover the base terms
//     of both bodies cancel exactly (the distance is invariant to the base pose).
//   - Ground (B = the half-space z ≤ 0): n = (0, 0, -1).
// The value is exact wherever both shapes are primitives; for convex meshes it is FCL's
// GJK/EPA (libccd) signed distance; see docs/collision.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "collision/narrow_phase.hpp"
#include "kernels/arm_kinematics.hpp"
#include "kernels/distance.hpp"
#include "problem/problem.hpp"
#include "robot/robot_model.hpp"

namespace owb {

/// Arm skeleton points indexed by ArmPoint, in one frame (B or W).
using ArmPoints = std::array<Eigen::Vector3d, kArmPointCount>;

/// Skeleton points in frame X: mount = X_XM origin, S, E, W, F of `skeleton` (in M) mapped by
/// X_XM, TCP = F + tool_length·(R_MF e_z) mapped by X_XM. X_XM = X_BM for B, X_WB·X_BM for W.
void SkeletonPoints(const kern::ArmSkeleton& skeleton, double tool_length,
                    const Eigen::Isometry3d& X_XM, ArmPoints* out);

enum class PairKind : std::uint8_t { kSelf, kEnvironment, kGround };

/// What FCL's GJK distance (libccd, iterative) is allowed to be off by, m: a rover wheel
/// 0.0199997 m from a mesh by the checker's exact support-function distance measured 0.0200029
/// by FCL (random sweep --wide seed 4154: 3.2e-6 m), so the smoothing validates such pairs this
/// much beyond the margin.
inline constexpr double kFclDistanceError = 1e-5;

/// One checked pair. a: a robot body index (RobotModel::bodies). b: a robot body index (kSelf),
/// an obstacle index into Environment::obstacles (kEnvironment), -1 (kGround).
struct CollisionPair {
  PairKind kind = PairKind::kSelf;
  int a = -1;
  int b = -1;
};

/// Signed distance of one pair with witness points, everything in W (see the header comment).
struct PairDistance {
  double distance = 0.0;                                ///< signed, m (negative: penetration)
  Eigen::Vector3d p_a_W = Eigen::Vector3d::Zero();      ///< witness on body a's surface
  Eigen::Vector3d p_b_W = Eigen::Vector3d::Zero();      ///< witness on b's surface
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitX();  ///< unit, from a toward b
  double s_a = 0.0;  ///< axis parameter of a's witness (arm bodies), [0, 1]
  double s_b = 0.0;  ///< axis parameter of b's witness (arm bodies in self pairs), [0, 1]
};

/// Work counters; add them up over threads for the diagnostics.
struct CollisionCounters {
  std::int64_t narrow_phase_calls = 0;      ///< exact shape-pair distance/intersection calls
  std::int64_t broad_phase_rejections = 0;  ///< pairs rejected by bounding volumes alone
  std::int64_t fcl_calls = 0;  ///< narrow-phase calls that went to FCL (meshes, box/cylinder pairs)
};

class CollisionModel;

/// Per-thread scratch and counters. Build one per thread from the model, before the loops.
class CollisionData {
 public:
  explicit CollisionData(const CollisionModel& model);
  CollisionCounters counters;

 private:
  friend class CollisionModel;
  std::vector<int> candidates_;               // obstacles from the broad phase (sized once)
  std::vector<int> stack_;                    // BVH traversal stack (sized once)
  std::vector<collision_detail::Shape> arm_;  // arm bodies placed by the last call
};

struct CollisionModelImpl;  // FCL objects, private to collision/*.cpp

class CollisionModel {
 public:
  /// Copies what it needs; robot, environment and settings may die afterwards.
  CollisionModel(const RobotModel& robot, const Environment& environment,
                 const PlannerSettings& settings);
  ~CollisionModel();
  CollisionModel(const CollisionModel&) = delete;
  CollisionModel& operator=(const CollisionModel&) = delete;

  // ---- DP node checks (problem.md §4 items 3, 4, 5), no allocation ----------------------

  /// Item 3: every RobotModel::self_pairs pair separated by ≥ margin; p_B in B.
  [[nodiscard]] bool SelfCollisionFree(const ArmPoints& p_B, CollisionData* data) const;
  /// Item 4, arm part: every arm body vs every obstacle, and the arm bodies with vs_ground vs
  /// z = 0, separated by ≥ margin; p_W in W.
  [[nodiscard]] bool ArmEnvironmentFree(const ArmPoints& p_W, CollisionData* data) const;
  /// Item 4, rover part (once per base pose): every rover body vs every obstacle, and the
  /// rover bodies with vs_ground vs z = 0.
  [[nodiscard]] bool RoverEnvironmentFree(const Eigen::Isometry3d& X_WB, CollisionData* data) const;
  /// Item 5, arm part: the shadow ray meets no arm body (the tool skipped with
  /// shadow_ignore_tool). True when the shadow is not active.
  [[nodiscard]] bool ArmShadowFree(const ArmPoints& p_W, CollisionData* data) const;
  /// Item 5, rover part (once per base pose).
  [[nodiscard]] bool RoverShadowFree(const Eigen::Isometry3d& X_WB, CollisionData* data) const;

  /// Whether the shadow constraint applies: switched on, sun and target given, elevation > 0.
  [[nodiscard]] bool ShadowActive() const { return shadow_active_; }
  /// The shadow ray in W: from the target toward the sun, ray_length long.
  [[nodiscard]] const Eigen::Vector3d& ShadowRayStart() const { return ray_a_; }
  [[nodiscard]] const Eigen::Vector3d& ShadowRayEnd() const { return ray_b_; }
  [[nodiscard]] double margin() const { return margin_; }

  // ---- signed distances for the smoothing stage -----------------------------------------

  /// Every pair of the enabled collision constraints, in a fixed order: self pairs (order of
  /// RobotModel::self_pairs), then environment pairs (body-major, obstacle-minor, arm and rover
  /// bodies in body order), then ground pairs (body order).
  [[nodiscard]] const std::vector<CollisionPair>& Pairs() const { return pairs_; }

  /// Signed distances of every pair of Pairs() at the configuration (X_WB, p_W); out has
  /// Pairs().size() entries. Pairs whose bounding volumes are farther apart than `cutoff` get
  /// distance = that lower bound (≥ cutoff), zero normal_W and are not computed exactly; pass
  /// +infinity for all exact. No allocation except inside FCL for mesh pairs.
  void SignedDistances(const Eigen::Isometry3d& X_WB, const ArmPoints& p_W, double cutoff,
                       CollisionData* data, std::span<PairDistance> out) const;

  /// Whether pair `pair` (index into Pairs()) is measured by FCL's GJK (libccd) rather than by
  /// an exact primitive kernel: every pair without a capsule, and a capsule against a mesh. Its
  /// distance can then be off by up to kFclDistanceError.
  [[nodiscard]] bool PairUsesFcl(int pair) const;

  /// One pair (index into Pairs()), exact.
  void PairSignedDistance(int pair, const Eigen::Isometry3d& X_WB, const ArmPoints& p_W,
                          CollisionData* data, PairDistance* out) const;

  /// Robot bodies the shadow constraint checks (every body, without the tool when
  /// planner.shadow_ignore_tool); empty when ShadowActive() is false.
  [[nodiscard]] const std::vector<int>& ShadowBodies() const { return shadow_bodies_; }
  /// Signed distance of robot body `body` (A) to the shadow ray (B: the segment from
  /// ShadowRayStart() to ShadowRayEnd(), static, no radius), exact; the gradient contract is
  /// that of an environment pair. Positive: the body does not touch the ray.
  void ShadowSignedDistance(int body, const Eigen::Isometry3d& X_WB, const ArmPoints& p_W,
                            CollisionData* data, PairDistance* out) const;

  // ---- model facts (tests, diagnostics) -------------------------------------------------
  [[nodiscard]] int ObstacleCount() const { return static_cast<int>(obstacles_.size()); }
  [[nodiscard]] int BodyCount() const { return static_cast<int>(bodies_.size()); }

 private:
  friend class CollisionData;
  friend struct CollisionModelImpl;

  /// A robot body: arm bodies by skeleton point indices, rover bodies as shapes in B.
  struct BodyGeom {
    bool arm = true;
    bool vs_ground = false;
    bool is_tool = false;
    int from = 0;
    int to = 0;
    bool cylinder = false;  // arm body spanned as a cylinder instead of a capsule
    double radius = 0.0;
    collision_detail::Shape shape_B;  // rover bodies
  };
  /// Flat AABB tree over the obstacles (a leaf holds one obstacle).
  struct BvhNode {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero();
    Eigen::Vector3d hi = Eigen::Vector3d::Zero();
    int left = -1;  // child indices, -1 for a leaf
    int right = -1;
    int obstacle = -1;
  };

  int BuildBvh(std::vector<int>* ids, int begin, int end);
  /// Obstacles whose AABB is within `grow` of [lo, hi], into data->candidates_; the count.
  int QueryObstacles(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double grow,
                     CollisionData* data) const;
  void PlaceArm(const ArmPoints& p, CollisionData* data) const;
  void Distances(std::span<const CollisionPair> pairs, const Eigen::Isometry3d& X_WB,
                 const ArmPoints& p_W, double cutoff, CollisionData* data,
                 std::span<PairDistance> out) const;
  [[nodiscard]] collision_detail::Shape ArmShape(int body, const ArmPoints& p) const;
  [[nodiscard]] collision_detail::Shape RoverShapeW(int body, const Eigen::Isometry3d& X_WB) const;
  [[nodiscard]] collision_detail::Shape BodyShapeW(int body, const Eigen::Isometry3d& X_WB,
                                                   const ArmPoints& p_W) const;

  std::vector<BodyGeom> bodies_;
  std::vector<int> arm_bodies_;  // body indices of the arm bodies
  std::vector<int> arm_slot_;    // per body: index into arm_bodies_, or -1
  std::vector<int> rover_bodies_;
  std::vector<std::pair<int, int>> self_pairs_;
  std::vector<collision_detail::Shape> obstacles_;
  std::vector<BvhNode> bvh_;
  std::vector<CollisionPair> pairs_;
  std::unique_ptr<CollisionModelImpl> impl_;
  Eigen::Vector3d ray_a_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d ray_b_ = Eigen::Vector3d::Zero();
  double margin_ = 0.02;
  bool self_on_ = true;
  bool env_on_ = true;
  bool shadow_active_ = false;
  std::vector<int> shadow_bodies_;
  bool shadow_ignore_tool_ = false;
};

}  // namespace owb
