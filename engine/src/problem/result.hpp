// The outcome of a planning run, field for field the result file `optiwb-result/1` of
// shared/spec/files.md (io/result_writer writes it, io/result_reader reads it back).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace owb {

/// How a solve ended (files.md `status`).
enum class PlanStatus : std::uint8_t {
  kOptimal,
  kDdpOnly,
  kInfeasible,
  kTimeLimit,
  kCancelled,
  kInvalidInput,
};
const char* PlanStatusName(PlanStatus s);
bool ParsePlanStatus(const std::string& name, PlanStatus* out);

/// Base motion of one interval (files.md `base_motion`): kStart for waypoint 0.
enum class BaseMotionKind : std::uint8_t { kStart, kTranslate, kRotate, kStay, kArc };
const char* BaseMotionKindName(BaseMotionKind k);
bool ParseBaseMotionKind(const std::string& name, BaseMotionKind* out);

struct Cost {
  double total = 0.0;  ///< σ·tv + (1-σ)·snv
  double tv = 0.0;     ///< I_TV, s (integral of a dimensionless integrand)
  double snv = 0.0;    ///< I_SNV
};

/// A sampled joint trajectory: t[k] and q[k] (10 values in the order of joint_names).
/// qd/qdd are empty for the DDP trajectory.
struct Trajectory {
  std::vector<std::string> joint_names;
  std::vector<double> t;
  std::vector<std::array<double, 10>> q;
  std::vector<std::array<double, 10>> qd;
  std::vector<std::array<double, 10>> qdd;
};

struct DdpResult {
  Trajectory trajectory;                    ///< one sample per waypoint
  std::vector<int> ik_branch;               ///< per waypoint
  std::vector<BaseMotionKind> base_motion;  ///< per waypoint (kStart first)
  Cost cost;                                ///< discrete (rectangle rule), problem.md §5
  Cost cost_continuous;                     ///< linear interpolation, Gauss–Legendre
};

struct SolverInfo {
  /// Ipopt's return status name, e.g. "Solve_Succeeded", or "disabled" (no smoothing) or
  /// "Restoration_Stalled" (a round stopped as locally infeasible: docs/smoothing.md).
  std::string status;
  int iterations = 0;
  std::string message;
};

struct SmoothedResult {
  Trajectory trajectory;
  Cost cost_continuous;
  SolverInfo solver;
};

struct Violation {
  std::string constraint;  ///< e.g. "joint_velocity", "environment_collision"
  double t = 0.0;          ///< s
  double value = 0.0;      ///< the offending quantity
  double limit = 0.0;      ///< its limit
  std::string detail;      ///< which joint / body / obstacle
};

/// A violation as a phrase for messages: "tcp_position_between 0.0201286 (limit 0.02) at
/// t = 12.4 s (interval 13)"; one without a quantity (an exact path test: value and limit 0)
/// has no numbers: "forbidden_path at t = 3.25 s (interval 4)".
std::string ViolationPhrase(const Violation& v);

struct CheckVerdict {
  std::string verdict = "not_run";  ///< "pass", "fail" or "not_run"
  std::vector<Violation> violations;
};

/// Per-waypoint candidate counts (problem.md §4: each rejected candidate under the first
/// constraint it fails; a pose without IK counts once under no_ik).
struct LayerDiagnostics {
  int waypoint = 0;
  std::int64_t candidates = 0;
  std::int64_t no_ik = 0;
  std::int64_t joint_limits = 0;
  std::int64_t forbidden_area = 0;
  std::int64_t self_collision = 0;
  std::int64_t environment_collision = 0;
  std::int64_t shadow = 0;
  std::int64_t feasible = 0;
  std::int64_t reachable = 0;  ///< feasible nodes with an admissible predecessor chain
};

struct Diagnostics {
  std::vector<LayerDiagnostics> layers;
  int first_dead_waypoint = -1;    ///< first waypoint with no feasible or reachable node, or -1
  std::string dead_reason;         ///< e.g. "no feasible node: 812 no_ik, 40 joint_limits"
  std::vector<std::string> notes;  ///< e.g. "sun below the horizon: shadow constraint skipped"
};

struct PhaseTimes {
  double total = 0.0;  ///< s, wall clock
  double ik = 0.0;
  double feasibility = 0.0;
  double relaxation = 0.0;
  double smoothing = 0.0;
  double check = 0.0;
};

struct Stats {
  int threads = 1;
  PhaseTimes time_s;
  std::int64_t nodes = 0;  ///< feasible nodes over all layers
  /// (reachable source node, target node) pairs of the admitted pose pairs, each decided by the
  /// relaxation by a pair test or by its exact cost bound (docs/ddp.md, "fifth round")
  std::int64_t transitions = 0;
  std::int64_t narrow_phase_calls = 0;
};

struct PlanResult {
  std::string scenario;  ///< scenario name
  PlanStatus status = PlanStatus::kInfeasible;
  std::string message;
  bool has_ddp = false;  ///< ddp present (status optimal or ddp_only)
  DdpResult ddp;
  bool has_smoothed = false;  ///< smoothed present
  SmoothedResult smoothed;
  CheckVerdict check;
  Stats stats;
  Diagnostics diagnostics;
};

}  // namespace owb
