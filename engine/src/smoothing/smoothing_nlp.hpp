// The optimal interpolation NLP of problem.md §6 without the solver: variables, bounds,
// constraints, cost, their exact sparse first derivatives, and the trajectory they describe.
// smoothing_ipopt.cpp hands it to Ipopt; the tests check its derivatives.
//
// Variables z (N waypoints):
//   z[3i .. 3i+2]            base (x_i, y_i, h_i), headings unwrapped       (3N)
//   z[3N + 7j + a]           arm B-spline control point j (0..N+1), joint a (7(N+2))
//   z[3N + 7(N+2) + r]       slack of elastic TCP tolerance row r (SmoothingGeometry)
// Constraints (each row belongs to one block; the Jacobian of a block is dense on its
// variables, which are those of one interval or one waypoint: the Jacobian is banded):
//   waypoint_pose   6 per waypoint: TCP position error and vee(skew(R_dᵀR)) = 0
//   waypoint_q3     1 per waypoint: a3(t_i) = task q3 (linear)
//   rest            7 + 7: first/last velocity control point = 0 (linear, rest_to_rest)
//   velocity        velocity control points within ±q̇_max (linear, convex hull)
//   acceleration    acceleration control points within ±q̈_max (linear, exact: q̈ is linear)
//   turn_rate       |h_i - h_{i-1}| ≤ ω_max Δt (linear)
//   base_kind       turn_in_place: rotate keeps (x, y), stay keeps (x, y, h), translate keeps h
//   lateral         turn_in_place translate / arc: lateral chord displacement = 0
//   forward         without allow_reverse: longitudinal displacement ≥ 0
//   base_speed      path length² ≤ (v_max Δt)²
//   tcp_tolerance   |p_TCP(t) - p_task(t)|² ≤ tol² at the interior dense samples
//   collision       soft minimum over an interval's samples of a selected pair's signed
//                   distance ≥ collision_margin (GeometryRowSpec)
//   forbidden       the same for a footprint point's forbidden-set signed distance ≥ clearance
//   shadow          at the last waypoint, per arm body: signed distance to the shadow ray
//                   (target → sun) ≥ kShadowClearance
//   rover_shadow    at the last waypoint, per rover body and vertex of a polytope around it
//                   (only with SmoothingGeometry::rover_planes_at): the vertex's distance
//                   beyond the body's plane, which separates it from the ray there
//                   (shadow_planes.hpp), ≥ kShadowClearance
// Joint position limits are bounds on the control points (convex hull).
#pragma once

#include <compare>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "forbidden/forbidden_map.hpp"
#include "problem/problem.hpp"
#include "problem/result.hpp"
#include "robot/robot_kinematics.hpp"
#include "smoothing/base_path.hpp"
#include "smoothing/bspline.hpp"
#include "smoothing/shadow_planes.hpp"

namespace owb {

class CollisionModel;
class CollisionData;
class Executor;

enum class RowKind : std::uint8_t {
  kWaypointPose,
  kWaypointQ3,
  kRest,
  kVelocity,
  kAcceleration,
  kTurnRate,
  kBaseKind,
  kLateral,
  kForward,
  kBaseSpeed,
  kTcpTolerance,
  kCollision,
  kForbidden,
  kShadow,
  kBaseAcceleration,         ///< signed path speed difference at an interior waypoint
  kBaseHeadingAcceleration,  ///< heading rate difference at an interior waypoint (linear)
  kRoverShadow,              ///< a rover body's polytope vertex beyond its shadow plane
};
inline constexpr int kRowKindCount = 17;
const char* RowKindName(RowKind k);

/// One geometry row on `interval` (1..N-1) for `index`: collision, a pair of
/// CollisionModel::Pairs(); forbidden, a footprint point (FootprintPoints). The row is the
/// Kreisselmeier–Steinhauser soft minimum over the interval's dense samples s_k = k/S,
/// k = 0..S, of that pair's signed distance (of that point's forbidden-set signed distance):
///   KS(d) = m − ln Σ_k exp(−ρ (d_k − m)) / ρ,  m = min_k d_k,  ρ = kSoftMinSharpness,
/// smooth, and never above the minimum (m − ln(S+1)/ρ ≤ KS ≤ m), so KS ≥ limit implies every
/// sample meets the limit. One row per interval instead of one per sample keeps the KKT
/// matrix Ipopt factorises small.
struct GeometryRowSpec {
  int interval = 1;
  int index = 0;
  friend bool operator<(const GeometryRowSpec& a, const GeometryRowSpec& b) {
    return a.interval != b.interval ? a.interval < b.interval : a.index < b.index;
  }
  friend bool operator==(const GeometryRowSpec& a, const GeometryRowSpec& b) = default;
};

/// ρ of the soft minimum, 1/m: at S = 10 the row is at most ln(11)/ρ = 4.8 mm below the
/// sampled minimum distance (only when all samples tie; typically ≤ 1 mm).
inline constexpr double kSoftMinSharpness = 500.0;

/// Geometry the NLP may use; null pointers or empty row lists leave those constraints out.
/// Rows must be sorted by (interval, index), without duplicates.
struct SmoothingGeometry {
  const CollisionModel* collision = nullptr;
  const ForbiddenMap* forbidden = nullptr;
  std::vector<GeometryRowSpec> collision_rows;
  std::vector<GeometryRowSpec> forbidden_rows;
  /// Fix the last waypoint's configuration to the seed's (the DDP checked its shadow): the
  /// fallback when the shadow rows (kShadow, present whenever `collision` has the shadow
  /// constraint active) did not keep the target lit.
  bool fix_last = false;
  /// Add the shadow rows of the arm bodies (when `collision` has the shadow constraint
  /// active). Rover bodies get no exact rows: with them (box/cylinder–segment distances, or
  /// those of capsules around the bodies, elastic or not) Ipopt did not converge on
  /// analog1_paper. They get the rover_shadow rows instead when rover_planes_at is set.
  bool shadow = true;
  /// With `shadow` and the shadow constraint active: the rover_shadow rows, each rover body's
  /// plane chosen at this last base pose (x, y, h; the seed's, which the DDP checked). A body
  /// whose polytope no plane separates from the ray there by kShadowClearance gets none.
  std::optional<Eigen::Vector3d> rover_planes_at;
  /// > 0: the TCP tolerance rows are elastic, g_r(x) - s_r ≤ 1 with a slack variable
  /// s_r ≥ 0 each, and the objective adds this weight times Σ s_r (an exact ℓ1 penalty for a
  /// weight above the rows' multipliers). The seed spline leaves the task path between
  /// waypoints by several tolerances; with slacks Ipopt starts from a point that meets these
  /// rows and follows the cost instead of fighting its way back inside. Only s = 0 is
  /// feasible: the validation checks the real tolerance.
  double elastic_tcp = 0.0;
  /// Per interval i (index i, 1 ≤ i ≤ N-1; empty or missing: 1): the TCP tolerance rows of the
  /// interval hold |e| ≤ √scale·tcp_tolerance at their samples. Below 1 where a solve's TCP
  /// left the tolerance between the samples (the validation checks a denser sampling than the
  /// rows): the repair round of SmoothTrajectory.
  std::vector<double> tcp_scale;
  [[nodiscard]] double TcpScale(int interval) const {
    return interval < static_cast<int>(tcp_scale.size()) ? tcp_scale[interval] : 1.0;
  }
  /// Per interval i (index i; empty or missing: 0): extra clearance of the interval's forbidden
  /// rows, m, on top of ForbiddenClearance. Above 0 where a solve's exact base path entered a
  /// forbidden area between the rows' samples (an arc bulging into an edge, a segment cutting a
  /// corner): the forbidden repair round of SmoothTrajectory.
  std::vector<double> forbidden_extra;
  [[nodiscard]] double ForbiddenExtra(int interval) const {
    return interval < static_cast<int>(forbidden_extra.size()) ? forbidden_extra[interval] : 0.0;
  }
  /// Per collision row (interval, pair; missing: 0): extra margin, m, on top of
  /// collision_margin. Above 0 where a solve met the margin at the row's samples and the pair
  /// came closer between them (the validation samples more densely): the collision repair round
  /// of SmoothTrajectory.
  std::map<GeometryRowSpec, double> collision_extra;
  [[nodiscard]] double CollisionExtra(const GeometryRowSpec& row) const {
    const auto it = collision_extra.find(row);
    return it == collision_extra.end() ? 0.0 : it->second;
  }
};

/// What a constraint row stands for, independent of its position: linear rows by kind and
/// ordinal within their kind; block rows by kind, waypoint or interval (a) and the row in the
/// block, the pair or footprint point, or the shadow body (b). Two NLPs of one problem that
/// differ only in their geometry rows or fix_last give equal keys to the rows they share.
struct RowKey {
  RowKind kind = RowKind::kWaypointPose;
  int a = 0;
  int b = 0;
  // NOLINTNEXTLINE(modernize-use-nullptr): clang-tidy 14 misreads the defaulted comparison
  friend auto operator<=>(const RowKey&, const RowKey&) = default;
};

/// Points of the base footprint in B tested against the forbidden areas: the origin for
/// `point`; the envelope's perimeter every ≤ 0.1 m (corners included) for `rectangle`.
std::vector<Eigen::Vector2d> FootprintPoints(const Problem& problem);

/// Whether SmoothingGeometry::rover_planes_at = `base` (x, y, h) gives the NLP any rover_shadow
/// row: a rover body whose polytope a plane separates from the shadow ray there.
bool RoverShadowPlanesExist(const Problem& problem, const CollisionModel& collision,
                            const Eigen::Vector3d& base);

/// Minimum clearance of a footprint point from the forbidden set, m (the boundary is forbidden).
inline constexpr double kForbiddenClearance = 1e-6;
/// The clearance of the rectangle footprint's perimeter points, m: the rectangle's path test
/// (ForbiddenMap::PathForbidden, which the validation and the DDP use) grows the envelope by
/// kSweepInflation between its sampled poses, so a perimeter within that of an area fails it.
inline constexpr double kRectangleForbiddenClearance = 2.0 * kSweepInflation;
/// The clearance of the forbidden rows for this footprint option.
inline double ForbiddenClearance(Footprint footprint) {
  return footprint == Footprint::kRectangle ? kRectangleForbiddenClearance : kForbiddenClearance;
}

/// Minimum distance of every robot body from the shadow ray at the last waypoint, m (the
/// constraint only forbids touching; 1 mm keeps the solution clear of the ray's surface).
inline constexpr double kShadowClearance = 1e-3;

inline constexpr double kInfinity = 1e20;  ///< Ipopt treats |bound| ≥ 1e19 as infinite

class SmoothingNlp {
 public:
  /// Interval fractions of the dense samples of one interval: s_k = k/S, k = 0..S.
  SmoothingNlp(const Problem& problem, const DdpResult& seed, SmoothingGeometry geometry = {});
  ~SmoothingNlp();
  SmoothingNlp(const SmoothingNlp&) = delete;
  SmoothingNlp& operator=(const SmoothingNlp&) = delete;

  [[nodiscard]] int VariableCount() const { return n_vars_; }
  /// Slack variables of the elastic TCP tolerance rows: [SlackBegin(), VariableCount()).
  [[nodiscard]] int SlackBegin() const { return slack_begin_; }
  /// The objective's elastic penalty: elastic_tcp × Σ slacks (0 without slacks).
  [[nodiscard]] double Penalty(const double* x) const;
  [[nodiscard]] int ConstraintCount() const { return n_rows_; }
  [[nodiscard]] int JacobianNonzeros() const { return n_jac_; }
  [[nodiscard]] int WaypointCount() const { return n_wp_; }
  [[nodiscard]] int SamplesPerInterval() const { return samples_; }
  [[nodiscard]] const CubicBspline& Spline() const { return spline_; }
  /// Base motion kind of interval i (1..N-1), from the seed.
  [[nodiscard]] BaseMotionKind IntervalKind(int i) const { return kinds_[i]; }

  /// Evaluation threads for the interval blocks (1: serial). Results do not depend on it.
  void SetThreads(int threads);

  void Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const;
  [[nodiscard]] const std::vector<double>& StartPoint() const { return x0_; }
  [[nodiscard]] RowKind KindOfRow(int row) const { return row_kind_[row]; }
  /// One key per constraint row (RowKey).
  [[nodiscard]] std::vector<RowKey> RowKeys() const;
  void JacobianStructure(int* rows, int* cols) const;

  [[nodiscard]] double Objective(const double* x) const;
  void ObjectiveGradient(const double* x, double* grad) const;
  void Constraints(const double* x, double* g) const;
  /// The Jacobian's values in JacobianStructure's order; with `g`, the rows' values too (the
  /// same numbers as Constraints, computed on the way).
  void JacobianValues(const double* x, double* values, double* g = nullptr) const;
  /// I_TV, I_SNV and σ·I_TV + (1-σ)·I_SNV of the trajectory x.
  [[nodiscard]] Cost CostParts(const double* x) const;

  /// The trajectory x at time t in [t_0, t_{N-1}], evaluated on `interval` (1..N-1; t may be
  /// an end of it, which decides the side of a base velocity jump).
  void Sample(const double* x, int interval, double t, Q* q, Q* qd, Q* qdd) const;
  /// Base variables of waypoints i-1, i (the 6 numbers z of base_path.hpp).
  void IntervalBase(const double* x, int interval, double* z6) const;
  [[nodiscard]] int ControlIndex(int control, int joint) const {
    return 3 * n_wp_ + 7 * control + joint;
  }

  /// The variable indices of interval i's block (34: base i-1, base i, 4 control points).
  void IntervalVariables(int interval, int* vars) const;

 private:
  struct Block;
  struct LinearRow;
  struct PointEval;

  void BuildLinearRows();
  /// The linear rows' values (their own terms, not the padding) into g.
  void LinearRowValues(const double* x, double* g) const;
  /// Widens the pattern of the linear row just added with explicit zeros (see the .cpp).
  void PadLinearRow(LinearRow* r);
  void BuildBlocks();
  void BuildGeometryBlocks();
  void ResizeGeometryScratch();
  /// Blocks of geometry rows ≥ lo (+ the interval's ForbiddenExtra for kForbidden, each row's
  /// CollisionExtra for kCollision).
  void AddGeometryRows(RowKind kind, const std::vector<GeometryRowSpec>& rows, double lo);
  /// Appends a block of `rows` rows on interval `interval`'s variables (or only its 6 base
  /// variables) with bounds [lo, hi]; returns its index.
  int AddBlock(RowKind kind, int interval, int rows, bool base_only, double lo, double hi);
  void BuildStart(const DdpResult& seed);
  void AddSlacks();
  /// Waypoint i's base (x, y, h) is fixed by its bounds.
  [[nodiscard]] bool BaseFixed(int i) const {
    for (int r = 0; r < 3; ++r) {
      if (x_l_[3 * i + r] != x_u_[3 * i + r]) return false;
    }
    return true;
  }
  int AddLinear(RowKind kind, std::initializer_list<std::pair<int, double>> terms, double lo,
                double hi);
  [[nodiscard]] PointEval EvaluatePoint(const double* x, int interval, double s) const;
  void EvalBlock(const Block& b, const double* x, double* g, double* jac, int slot) const;
  void EvalPose(const Block& b, const double* x, double* g, double* jac) const;
  void EvalTcpTolerance(const Block& b, const double* x, double* g, double* jac) const;
  void EvalBaseRow(const Block& b, const double* x, double* g, double* jac) const;
  void EvalBaseAcceleration(const Block& b, const double* x, double* g, double* jac) const;
  void EvalCollision(const Block& b, const double* x, double* g, double* jac, int slot) const;
  void EvalForbidden(const Block& b, const double* x, double* g, double* jac, int slot) const;
  void EvalShadow(const Block& b, const double* x, double* g, double* jac, int slot) const;
  void EvalRoverShadow(const Block& b, const double* x, double* g, double* jac) const;
  /// Cost of interval i with its gradient on the 34 interval variables (may be null).
  [[nodiscard]] Cost IntervalCost(const double* x, int interval, double* grad34) const;

  const Problem& problem_;
  SmoothingGeometry geometry_;
  CubicBspline spline_;
  BaseMotion motion_;
  int n_wp_ = 0;
  int samples_ = 10;
  int n_vars_ = 0;
  int n_rows_ = 0;
  int n_jac_ = 0;
  int slack_begin_ = 0;
  int slack_jac0_ = 0;                 // first Jacobian entry of the slack columns
  std::vector<BaseMotionKind> kinds_;  // per waypoint (kStart first)
  std::vector<double> x0_;
  std::vector<double> x_l_, x_u_;
  std::vector<double> g_l_, g_u_;
  std::vector<RowKind> row_kind_;
  std::vector<LinearRow> linear_;
  std::vector<int> lin_cols_;
  std::vector<double> lin_coef_;
  std::vector<Block> blocks_;
  std::vector<int> block_vars_;  // flat: each block's variables
  std::unique_ptr<Executor> executor_;
  std::vector<Eigen::Vector2d> footprint_;
  std::vector<int> shadow_bodies_;                              // robot bodies with a shadow row
  std::vector<RoverShadowRow> rover_shadow_;                    // one per rover_shadow row
  std::vector<std::unique_ptr<CollisionData>> collision_data_;  // one per evaluation thread
  mutable std::vector<std::vector<double>> softmin_scratch_;    // per slot: (m, sum) per row
  mutable std::vector<double> g_scratch_;     // block values while computing the Jacobian
  mutable std::vector<double> grad_scratch_;  // per-interval cost gradients (34 each)
  mutable std::vector<Cost> cost_scratch_;    // per-interval costs
};

}  // namespace owb
