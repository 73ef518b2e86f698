// The optimal interpolation NLP of problem.md §6 without the solver: variables, bounds,
// constraints, cost, their exact sparse first derivatives, and the trajectory they describe.
// smoothing_ipopt.cpp hands it to Ipopt; the tests check its derivatives.
//
// Variables z (N waypoints):
//   z[3i .. 3i+2]            base (x_i, y_i, h_i), headings unwrapped       (3N)
//   z[3N + 7j + a]           arm B-spline control point j (0..N+1), joint a (7(N+2))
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
//   collision       signed distance ≥ collision_margin per (sample, pair) selected
//   forbidden       base point signed distance to the forbidden set ≥ clearance per sample
// Joint position limits are bounds on the control points (convex hull).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "problem/problem.hpp"
#include "problem/result.hpp"
#include "robot/robot_kinematics.hpp"
#include "smoothing/base_path.hpp"
#include "smoothing/bspline.hpp"

namespace owb {

class CollisionModel;
class CollisionData;
class Executor;
class ForbiddenMap;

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
};
inline constexpr int kRowKindCount = 13;
const char* RowKindName(RowKind k);

/// One geometry row at dense sample `sample` (0..samples_per_interval) of `interval` (1..N-1):
/// collision: `index` is a pair of CollisionModel::Pairs(), the row is its signed distance;
/// forbidden: `index` is a footprint point (FootprintPoints), the row is the forbidden-set
/// signed distance of that point.
struct GeometryRowSpec {
  int interval = 1;
  int sample = 0;
  int index = 0;
};

/// Geometry the NLP may use; null pointers or empty row lists leave those constraints out.
/// Rows must be sorted by (interval, sample).
struct SmoothingGeometry {
  const CollisionModel* collision = nullptr;
  const ForbiddenMap* forbidden = nullptr;
  std::vector<GeometryRowSpec> collision_rows;
  std::vector<GeometryRowSpec> forbidden_rows;
  /// Fix the last waypoint's configuration to the seed's (the DDP checked its shadow).
  bool fix_last = false;
};

/// Points of the base footprint in B tested against the forbidden areas: the origin for
/// `point`; the envelope's perimeter every ≤ 0.1 m (corners included) for `rectangle`.
std::vector<Eigen::Vector2d> FootprintPoints(const Problem& problem);

/// Minimum clearance of a footprint point from the forbidden set, m (the boundary is forbidden).
inline constexpr double kForbiddenClearance = 1e-6;

inline constexpr double kInfinity = 1e20;  ///< Ipopt treats |bound| ≥ 1e19 as infinite

class SmoothingNlp {
 public:
  /// Interval fractions of the dense samples of one interval: s_k = k/S, k = 0..S.
  SmoothingNlp(const Problem& problem, const DdpResult& seed, SmoothingGeometry geometry = {});
  ~SmoothingNlp();
  SmoothingNlp(const SmoothingNlp&) = delete;
  SmoothingNlp& operator=(const SmoothingNlp&) = delete;

  [[nodiscard]] int VariableCount() const { return n_vars_; }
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
  void JacobianStructure(int* rows, int* cols) const;

  [[nodiscard]] double Objective(const double* x) const;
  void ObjectiveGradient(const double* x, double* grad) const;
  void Constraints(const double* x, double* g) const;
  void JacobianValues(const double* x, double* values) const;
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
  void BuildBlocks();
  void BuildGeometryBlocks();
  void ResizeGeometryScratch();
  void AddGeometryRows(RowKind kind, const std::vector<GeometryRowSpec>& rows, double lo);
  /// Appends a block of `rows` rows on interval `interval`'s variables (or only its 6 base
  /// variables) with bounds [lo, hi]; returns its index.
  int AddBlock(RowKind kind, int interval, int rows, bool base_only, double lo, double hi);
  void BuildStart(const DdpResult& seed);
  int AddLinear(RowKind kind, std::initializer_list<std::pair<int, double>> terms, double lo,
                double hi);
  [[nodiscard]] PointEval EvaluatePoint(const double* x, int interval, double s) const;
  void EvalBlock(const Block& b, const double* x, double* g, double* jac, int slot) const;
  void EvalPose(const Block& b, const double* x, double* g, double* jac) const;
  void EvalTcpTolerance(const Block& b, const double* x, double* g, double* jac) const;
  void EvalBaseRow(const Block& b, const double* x, double* g, double* jac) const;
  void EvalCollision(const Block& b, const double* x, double* g, double* jac, int slot) const;
  void EvalForbidden(const Block& b, const double* x, double* g, double* jac) const;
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
  std::vector<std::unique_ptr<CollisionData>> collision_data_;  // one per evaluation thread
  mutable std::vector<double> g_scratch_;     // block values while computing the Jacobian
  mutable std::vector<double> grad_scratch_;  // per-interval cost gradients (34 each)
  mutable std::vector<Cost> cost_scratch_;    // per-interval costs
};

}  // namespace owb
