// Ipopt 3.11 driver of the smoothing NLP (problem.md §6): the TNLP adapter, the options
// (limited-memory Hessian by default, MUMPS, tight constraint violation for the waypoint
// equalities) and the time limit / cancellation, which the intermediate callback turns into
// User_Requested_Stop within one iteration.
#include "smoothing/smoothing_ipopt.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "smoothing/restoration_stall.hpp"
#include "smoothing/smoothing_hessian.hpp"

namespace owb {

namespace {

/// L-BFGS pairs kept (Ipopt's default is 6; RunIpopt says why 10).
constexpr int kLbfgsHistory = 10;

using Clock = std::chrono::steady_clock;
using Ipopt::Index;
using Ipopt::Number;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

class SmoothingTnlp final : public Ipopt::TNLP {
 public:
  SmoothingTnlp(const SmoothingNlp& nlp, const std::vector<double>& start,
                const IpoptRunOptions& options, IpoptRun* run)
      : nlp_(nlp), start_(start), options_(options), run_(run) {
    if (options.hessian == SmoothingHessian::kFiniteDifference) hessian_.emplace(nlp);
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nlp_.VariableCount();
    m = nlp_.ConstraintCount();
    nnz_jac_g = nlp_.JacobianNonzeros();
    nnz_h_lag = hessian_ ? hessian_->Nonzeros() : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index /*n*/, Number* x_l, Number* x_u, Index /*m*/, Number* g_l,
                       Number* g_u) override {
    nlp_.Bounds(x_l, x_u, g_l, g_u);
    return true;
  }

  bool get_starting_point(Index /*n*/, bool init_x, Number* x, bool init_z, Number* z_L,
                          Number* z_U, Index /*m*/, bool init_lambda, Number* lambda) override {
    if (init_x) std::copy(start_.begin(), start_.end(), x);
    const IpoptMultipliers* w = options_.warm;
    if (init_z) {
      if (w == nullptr) return false;
      std::copy(w->z_l.begin(), w->z_l.end(), z_L);
      std::copy(w->z_u.begin(), w->z_u.end(), z_U);
    }
    if (init_lambda) {
      if (w == nullptr) return false;
      std::copy(w->lambda.begin(), w->lambda.end(), lambda);
    }
    return true;
  }

  bool eval_f(Index /*n*/, const Number* x, bool /*new_x*/, Number& obj_value) override {
    const Timer t(run_);
    obj_value = nlp_.Objective(x);
    return true;
  }

  bool eval_grad_f(Index /*n*/, const Number* x, bool /*new_x*/, Number* grad_f) override {
    const Timer t(run_);
    nlp_.ObjectiveGradient(x, grad_f);
    return true;
  }

  // eval_g computes the Jacobian on the way (most of the work is shared: the forward kinematics
  // and the collision witnesses of every sample) and keeps it for eval_jac_g at the same point,
  // which Ipopt asks for next whenever it accepts the trial point. A rejected trial point wastes
  // one Jacobian; an accepted one saves one evaluation of the rows.
  bool eval_g(Index n, const Number* x, bool /*new_x*/, Index /*m*/, Number* g) override {
    const Timer t(run_);
    jac_cache_x_.clear();  // no stale pairing if the evaluation throws half-way
    jac_cache_.resize(static_cast<std::size_t>(nlp_.JacobianNonzeros()));
    nlp_.JacobianValues(x, jac_cache_.data(), g);
    jac_cache_x_.assign(x, x + n);
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool /*new_x*/, Index /*m*/, Index /*nele_jac*/,
                  Index* iRow, Index* jCol, Number* values) override {
    const Timer t(run_);
    if (values == nullptr) {
      nlp_.JacobianStructure(iRow, jCol);
    } else if (jac_cache_x_.size() == static_cast<std::size_t>(n) &&
               std::equal(x, x + n, jac_cache_x_.begin())) {
      std::copy(jac_cache_.begin(), jac_cache_.end(), values);
    } else {
      nlp_.JacobianValues(x, values);
    }
    return true;
  }

  bool eval_h(Index /*n*/, const Number* x, bool /*new_x*/, Number obj_factor, Index /*m*/,
              const Number* lambda, bool /*new_lambda*/, Index /*nele_hess*/, Index* iRow,
              Index* jCol, Number* values) override {
    if (!hessian_) return false;
    const Timer t(run_);
    if (values == nullptr) {
      hessian_->Structure(iRow, jCol);
    } else {
      // A stop between the gradient differences fails the evaluation; the flags say why.
      return hessian_->Values(x, obj_factor, lambda, values, [this] { return StopRequested(); });
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn /*status*/, Index n, const Number* x,
                         const Number* z_L, const Number* z_U, Index m, const Number* /*g*/,
                         const Number* lambda, Number /*obj_value*/,
                         const Ipopt::IpoptData* /*ip_data*/,
                         Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    run_->x.assign(x, x + n);
    run_->multipliers.z_l.assign(z_L, z_L + n);
    run_->multipliers.z_u.assign(z_U, z_U + n);
    run_->multipliers.lambda.assign(lambda, lambda + m);
    run_->returned_point = true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number /*obj_value*/,
                             Number inf_pr, Number /*inf_du*/, Number /*mu*/, Number /*d_norm*/,
                             Number /*regularization_size*/, Number /*alpha_du*/,
                             Number /*alpha_pr*/, Index /*ls_trials*/,
                             const Ipopt::IpoptData* /*ip_data*/,
                             Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    run_->iterations = iter;
    if (StopRequested()) return false;
    if (RestorationStalled(mode, iter, inf_pr)) return false;
    if (options_.progress) {
      const double f = std::min(1.0, static_cast<double>(iter) / std::max(1, options_.max_iter));
      if (!options_.progress(f)) {
        run_->cancelled = true;
        return false;
      }
    }
    return true;
  }

 private:
  struct Timer {
    explicit Timer(IpoptRun* run) : run_(run), start_(Clock::now()) {}
    ~Timer() {
      run_->time_evaluations_s += Seconds(Clock::now() - start_);
      ++run_->evaluations;
    }
    Timer(const Timer&) = delete;
    Timer& operator=(const Timer&) = delete;
    IpoptRun* run_;
    Clock::time_point start_;
  };

  // The caller's stop (cancel flag, deadline); sets the run's flag.
  bool StopRequested() { return RequestedStop(options_, &run_->cancelled, &run_->time_limit); }

  // RestorationStallWatch of this run; records the stall in the run.
  bool RestorationStalled(Ipopt::AlgorithmMode mode, Index iter, Number inf_pr) {
    if (!stall_.Stalled(mode == Ipopt::RestorationPhaseMode, iter, inf_pr)) return false;
    run_->restoration_stalled = true;
    run_->restoration_violation = stall_.best();
    return true;
  }

  const SmoothingNlp& nlp_;
  const std::vector<double>& start_;
  const IpoptRunOptions& options_;
  IpoptRun* run_;
  std::optional<FdHessian> hessian_;
  // The Jacobian computed by the last eval_g and its point (eval_g above).
  std::vector<double> jac_cache_;
  std::vector<double> jac_cache_x_;
  RestorationStallWatch stall_{options_.restoration_stall_iterations, options_.constr_viol_tol};
};

}  // namespace

const char* IpoptStatusName(int status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    default:
      return "Internal_Error";
  }
}

bool RequestedStop(const IpoptRunOptions& options, bool* cancelled, bool* time_limit) {
  if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
    *cancelled = true;
  } else if (Clock::now() >= options.deadline) {
    *time_limit = true;
  } else {
    return false;
  }
  return true;
}

IpoptRun RunIpopt(const SmoothingNlp& nlp, const std::vector<double>& start,
                  const IpoptRunOptions& options) {
  IpoptRun run;
  const Clock::time_point t0 = Clock::now();
  try {
    // MUMPS (sequential, through Ipopt 3.11) keeps module-global state: two Ipopt solves at once
    // in one process abort in DMUMPS_LOAD_INIT. One solve at a time, from the application's
    // creation to its destruction (the guard outlives `app`); waiting counts against the deadline
    // and polls it and the cancel flag every few milliseconds (another plan's solve can hold the
    // lock for seconds). A plain mutex with try_lock and a sleep, not std::timed_mutex: its
    // try_lock_for goes through pthread_mutex_clocklock, which GCC 12's ThreadSanitizer does not
    // see as a lock (every unlock was reported as the unlock of an unlocked mutex).
    static std::mutex ipopt_mutex;
    std::unique_lock<std::mutex> lock(ipopt_mutex, std::defer_lock);
    while (!lock.try_lock()) {
      if (!RequestedStop(options, &run.cancelled, &run.time_limit)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        continue;
      }
      run.status = "User_Requested_Stop";
      run.message = StopMessage(run.cancelled);
      run.time_solver_s = Seconds(Clock::now() - t0);
      return run;
    }
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    Ipopt::OptionsList& o = *app->Options();
    o.SetIntegerValue("print_level", options.print_level);
    o.SetStringValue("sb", "yes");
    o.SetIntegerValue("max_iter", options.max_iter);
    o.SetNumericValue("tol", options.tol);
    o.SetNumericValue("constr_viol_tol", options.constr_viol_tol);
    o.SetNumericValue("acceptable_constr_viol_tol", options.constr_viol_tol);
    o.SetStringValue("linear_solver", "mumps");
    // MUMPS's AMD ordering (0): on analog1_paper 62 iterations of 10.0 ms against 71 of 13.4–13.7
    // ms with QAMD (6) at 2 threads, and QAMD beat MUMPS's automatic choice (7); the same cost. On
    // 65 random sweep plans the same statuses and costs (bench/RESULTS.md, 2026-12-23).
    o.SetIntegerValue("mumps_pivot_order", 0);
    // Ipopt relaxes every bound by 1e-8 by default; our limits already sit kLimitSafety inside
    // the spec's, and a relaxation that large would carry a solution over them.
    o.SetNumericValue("bound_relax_factor", 1e-10);
    o.SetStringValue("mu_strategy", options.monotone_mu ? "monotone" : "adaptive");
    o.SetStringValue("hessian_approximation", options.hessian == SmoothingHessian::kLimitedMemory
                                                  ? "limited-memory"
                                                  : "exact");
    // L-BFGS's low-rank term as extra rows of the one KKT factorisation instead of the
    // Sherman–Morrison update (two back-solves per stored pair every iteration): analog1_paper
    // 0.81× the smoothing time, the same iterations and cost (docs/smoothing.md, 2026-12-19).
    o.SetStringValue("limited_memory_aug_solver", "extended");
    // Ten stored pairs instead of Ipopt's 6: with the pairs inside the factorisation an iteration
    // costs about the same with 6, 8 or 10 of them (8.2–8.4 ms on analog1_paper), and the longer
    // memory takes analog1_paper (shadow off) to the same cost in 57 iterations instead of 62;
    // over 70 random sweep plans 0.90× / 0.94× the smoothing time (geometric means), one plan
    // `optimal` instead of `ddp_only`, five local optima moved; on 109 plans of seeds that had no
    // part in the choice 97 `optimal` instead of 94, none lost (docs/smoothing.md, 2026-12-23).
    o.SetIntegerValue("limited_memory_max_history", kLbfgsHistory);
    if (options.lbfgs_scalar2) o.SetStringValue("limited_memory_initialization", "scalar2");
    if (options.warm != nullptr) {
      // Start on the previous solve's barrier path: keep the point and its multipliers where
      // they are instead of pushing them into the interior.
      o.SetStringValue("warm_start_init_point", "yes");
      o.SetNumericValue("warm_start_bound_push", 1e-9);
      o.SetNumericValue("warm_start_bound_frac", 1e-9);
      o.SetNumericValue("warm_start_slack_bound_push", 1e-9);
      o.SetNumericValue("warm_start_slack_bound_frac", 1e-9);
      o.SetNumericValue("warm_start_mult_bound_push", 1e-9);
      o.SetNumericValue("mu_init", 1e-6);
    }
    // A CPU-time backstop beside the wall-clock deadline checked every iteration.
    const double remaining = Seconds(options.deadline - t0);
    if (remaining < 1e6) o.SetNumericValue("max_cpu_time", std::max(1e-3, 2.0 * remaining));
    // No options file: Initialize() would read ./ipopt.opt, and a stray file in the caller's
    // working directory would silently override every option above (tolerances included).
    Ipopt::ApplicationReturnStatus status = app->Initialize(std::string());
    if (status == Ipopt::Solve_Succeeded) {
      Ipopt::SmartPtr<Ipopt::TNLP> tnlp = new SmoothingTnlp(nlp, start, options, &run);
      status = app->OptimizeTNLP(tnlp);
      if (Ipopt::IsValid(app->Statistics())) run.iterations = app->Statistics()->IterationCount();
    }
    run.status = IpoptStatusName(status);
    run.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
    if (run.time_limit || run.cancelled) {
      run.status = "User_Requested_Stop";  // also when the stop came inside the FD Hessian
      run.converged = false;
      run.message = StopMessage(run.cancelled);
    } else if (run.restoration_stalled) {
      run.status = "Restoration_Stalled";
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "Ipopt's restoration phase stalled: its constraint violation (best %.3g) fell "
                    "by less than %g %% in %d iterations (locally infeasible near this start)",
                    run.restoration_violation, 100.0 * kRestorationProgress,
                    options.restoration_stall_iterations);
      run.message = buf;
    } else if (!run.converged) {
      run.message = std::string("Ipopt did not converge: ") + run.status;
    }
  } catch (const std::exception& e) {
    run.status = "NonIpopt_Exception_Thrown";
    run.message = std::string("Ipopt raised an exception: ") + e.what();
  } catch (...) {
    run.status = "Unrecoverable_Exception";
    run.message = "Ipopt raised an unknown exception";
  }
  run.time_solver_s = Seconds(Clock::now() - t0);
  return run;
}

}  // namespace owb
