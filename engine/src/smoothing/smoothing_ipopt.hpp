// One Ipopt solve of the smoothing NLP (problem.md §6): options, time limit and cancellation
// through the intermediate callback, timing of the evaluations. Ipopt stays inside
// smoothing_ipopt.cpp.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "smoothing/smoothing.hpp"
#include "smoothing/smoothing_nlp.hpp"

namespace owb {

/// Multipliers of an Ipopt solution: variable bounds (n each) and constraints (m).
struct IpoptMultipliers {
  std::vector<double> z_l, z_u, lambda;
};

struct IpoptRunOptions {
  int max_iter = 500;
  double tol = 1e-8;
  double constr_viol_tol = 1e-9;  ///< unscaled; the waypoint equalities need 1e-6
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  const std::atomic<bool>* cancel = nullptr;
  std::function<bool(double)> progress;
  SmoothingHessian hessian = SmoothingHessian::kLimitedMemory;
  int print_level = 0;
  /// Stop when Ipopt's restoration phase has not lowered the constraint violation by
  /// kRestorationProgress (relative) for this many restoration iterations while it is above
  /// constr_viol_tol (RestorationStallWatch): the problem is then locally infeasible near the
  /// start (status "Restoration_Stalled"). 0 = never.
  int restoration_stall_iterations = 50;
  /// Warm start: the multipliers that go with the start point (sized for this NLP), or null
  /// for a cold start. Ipopt then starts close to the barrier path of the previous solve.
  const IpoptMultipliers* warm = nullptr;
  /// Ipopt's monotone (Fiacco–McCormick) barrier update instead of the adaptive one: the
  /// stage's second start when the first converged to a point costlier than the seed.
  bool monotone_mu = false;
  /// L-BFGS's initial matrix σI with σ = yᵀy/sᵀy (Ipopt's `limited_memory_initialization
  /// scalar2`) instead of sᵀy/sᵀs (`scalar1`, the default): σ is never smaller, so the first
  /// steps after each update are shorter. The stage's last restart, after the Newton start or
  /// after a restoration failure (docs/smoothing.md, "Newton start").
  bool lbfgs_scalar2 = false;
};

/// The stop requested now, if any (the cancel flag first, then the deadline): sets *cancelled
/// or *time_limit and returns true, else returns false and sets nothing.
bool RequestedStop(const IpoptRunOptions& options, bool* cancelled, bool* time_limit);
/// The result sentence of a stopped smoothing.
inline const char* StopMessage(bool cancelled) {
  return cancelled ? "smoothing cancelled" : "smoothing stopped by the time limit";
}

struct IpoptRun {
  bool returned_point = false;  ///< x holds Ipopt's last iterate
  bool converged = false;       ///< Solve_Succeeded or Solved_To_Acceptable_Level
  bool cancelled = false;
  bool time_limit = false;
  /// Stopped because the restoration phase stalled (IpoptRunOptions); then
  /// restoration_violation is the smallest constraint violation it reached (Ipopt's inf_pr).
  bool restoration_stalled = false;
  double restoration_violation = 0.0;
  std::string status;   ///< ApplicationReturnStatus name
  std::string message;  ///< a sentence for the result
  std::vector<double> x;
  IpoptMultipliers multipliers;  ///< with x
  int iterations = 0;
  double time_solver_s = 0.0;
  double time_evaluations_s = 0.0;
  int evaluations = 0;
};

/// Solves `nlp` from `start` (size nlp.VariableCount()). Never throws.
IpoptRun RunIpopt(const SmoothingNlp& nlp, const std::vector<double>& start,
                  const IpoptRunOptions& options);

/// Name of an Ipopt ApplicationReturnStatus value (e.g. 0 → "Solve_Succeeded").
const char* IpoptStatusName(int status);

}  // namespace owb
