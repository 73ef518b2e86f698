// SmoothTrajectory: the optimal interpolation stage of problem.md §6 end to end. Builds the NLP
// from the DDP seed, selects the geometry rows near contact on the seed, solves with Ipopt,
// validates the solution on a denser sampling, adds the geometry rows the validation asks for
// and re-solves (warm) when needed, and returns the trajectory sampled for the result file
// (problem.md §7) — success only when converged, valid and no more expensive than the seed.
#include "smoothing/smoothing.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>

#include "collision/collision_model.hpp"
#include "cost/trajectory_cost.hpp"
#include "forbidden/forbidden_map.hpp"
#include "smoothing/smoothing_ipopt.hpp"
#include "smoothing/smoothing_messages.hpp"
#include "smoothing/smoothing_nlp.hpp"
#include "smoothing/smoothing_repair.hpp"
#include "smoothing/smoothing_validate.hpp"

namespace owb {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kMaxRounds = 6;                  // solve rounds: geometry rows, the shadow steps
constexpr double kCollisionActivation = 0.25;  // m beyond the margin: rows from the seed
constexpr double kForbiddenActivation = 0.5;   // m
constexpr double kElasticTcpWeight = 10.0;     // ℓ1 weight of the TCP tolerance slacks
// The TCP repair round: only when the elastic rows kept no slack to speak of (their penalty
// below this), and it shrinks an interval's tolerance² by the excess² and this factor.
constexpr double kTcpRepairPenalty = 1e-6;
constexpr double kTcpRepairShrink = 0.99;
// The denser restart runs only with at least this much of the time limit left, s.
constexpr double kDenseRestartMinSeconds = 0.1;
// The Newton start's iteration cap, NewtonStartIterations: kNewtonWork / N (a finite-difference
// Hessian costs up to about 7 ms per waypoint on this machine, so about 10 s whatever N), at
// least kNewtonMinIterations, at most the scenario's max_iter.
constexpr int kNewtonWork = 1500;
constexpr int kNewtonMinIterations = 20;

/// Geometry rows near contact on the trajectory x of `nlp` (the seed spline at first).
void SelectRows(const Problem& problem, const SmoothingNlp& nlp, const std::vector<double>& x,
                Clock::time_point deadline, SmoothingGeometry* g) {
  const int n = nlp.WaypointCount();
  const int s_count = nlp.SamplesPerInterval();
  const auto& wps = problem.task.waypoints;
  std::unique_ptr<CollisionData> data;
  std::vector<PairDistance> dist;
  if (g->collision != nullptr) {
    data = std::make_unique<CollisionData>(*g->collision);
    dist.resize(g->collision->Pairs().size());
  }
  const std::vector<Eigen::Vector2d> footprint = FootprintPoints(problem);
  const double margin = problem.planner.collision_margin;
  for (int i = 1; i < n; ++i) {
    if (Clock::now() >= deadline) return;  // the caller reports the time limit
    for (int k = 0; k <= s_count; ++k) {
      const double t =
          k == s_count ? wps[i].t : wps[i - 1].t + (wps[i].t - wps[i - 1].t) * k / s_count;
      Q q;
      nlp.Sample(x.data(), i, t, &q, nullptr, nullptr);
      if (g->collision != nullptr) {
        RobotPoints pts;
        RobotForward(problem.robot, q, &pts);
        g->collision->SignedDistances(pts.X_WB, pts.p_W, margin + kCollisionActivation, data.get(),
                                      dist);
        for (std::size_t p = 0; p < dist.size(); ++p) {
          if (dist[p].distance < margin + kCollisionActivation) {
            g->collision_rows.push_back({i, static_cast<int>(p)});
          }
        }
      }
      if (g->forbidden != nullptr) {
        const double c = std::cos(q[2]);
        const double sn = std::sin(q[2]);
        for (std::size_t f = 0; f < footprint.size(); ++f) {
          const Eigen::Vector2d& b = footprint[f];
          const double d = g->forbidden->SignedDistance(q[0] + c * b.x() - sn * b.y(),
                                                        q[1] + sn * b.x() + c * b.y(), nullptr);
          if (d < kForbiddenActivation) g->forbidden_rows.push_back({i, static_cast<int>(f)});
        }
      }
    }
  }
}

/// The multipliers of `m` (a solution of `from`) for the rows and variables of `to`: rows that
/// both NLPs have keep theirs, new rows start at 0.
IpoptMultipliers MapMultipliers(const SmoothingNlp& from, const IpoptMultipliers& m,
                                const SmoothingNlp& to) {
  IpoptMultipliers out;
  out.z_l = m.z_l;
  out.z_u = m.z_u;
  const std::vector<RowKey> old_keys = from.RowKeys();
  std::map<RowKey, int> old_row;
  for (std::size_t r = 0; r < old_keys.size(); ++r)
    old_row.emplace(old_keys[r], static_cast<int>(r));
  const std::vector<RowKey> keys = to.RowKeys();
  out.lambda.assign(keys.size(), 0.0);
  for (std::size_t r = 0; r < keys.size(); ++r) {
    const auto it = old_row.find(keys[r]);
    if (it != old_row.end() && it->second < static_cast<int>(m.lambda.size())) {
      out.lambda[r] = m.lambda[static_cast<std::size_t>(it->second)];
    }
  }
  return out;
}

/// Uniform grid at rate_hz from t_0, together with every waypoint time (problem.md §7).
Trajectory SampleTrajectory(const Problem& problem, const SmoothingNlp& nlp,
                            const std::vector<double>& x) {
  const auto& wps = problem.task.waypoints;
  const int n = static_cast<int>(wps.size());
  const double t0 = wps.front().t;
  const double t1 = wps.back().t;
  const double rate = problem.planner.output_rate_hz > 0.0 ? problem.planner.output_rate_hz : 10.0;
  // (time, interval): waypoints take their outgoing interval, the last one its incoming one.
  std::vector<std::pair<double, int>> samples;
  samples.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) samples.emplace_back(wps[i].t, i < n - 1 ? i + 1 : n - 1);
  for (long k = 1;; ++k) {
    const double t = t0 + static_cast<double>(k) / rate;
    if (t >= t1 - 1e-9) break;
    samples.emplace_back(t, nlp.Spline().IntervalOf(t));
  }
  std::sort(samples.begin(), samples.end());
  std::vector<std::pair<double, int>> unique;
  for (const auto& s : samples) {
    if (!unique.empty() && s.first - unique.back().first <= 1e-9) {
      // A grid time on a waypoint: the waypoint sample (outgoing interval) stands.
      if (std::abs(s.first - unique.back().first) <= 1e-9) continue;
    }
    unique.push_back(s);
  }
  Trajectory tr;
  tr.joint_names.assign(problem.robot.joint_names.begin(), problem.robot.joint_names.end());
  for (const auto& [t, interval] : unique) {
    Q q, qd, qdd;
    nlp.Sample(x.data(), interval, t, &q, &qd, &qdd);
    tr.t.push_back(t);
    tr.q.push_back(q);
    tr.qd.push_back(qd);
    tr.qdd.push_back(qdd);
  }
  return tr;
}

// A stop requested now (cancel flag or deadline): recorded in the outcome as Ipopt would.
bool Stopped(const IpoptRunOptions& opt, SmoothingOutcome* out) {
  if (!RequestedStop(opt, &out->cancelled, &out->time_limit)) return false;
  out->smoothed.solver = {"User_Requested_Stop", out->stats.iterations,
                          StopMessage(out->cancelled)};
  return true;
}

// One attempt: round 0 cold from the seed, then the rounds the validation asks for. Fills *out
// (its seed_cost must be set; stats are accumulated).
void SolveRounds(const Problem& problem, const DdpResult& seed, const SmoothingControls& controls,
                 IpoptRunOptions opt, const SmoothingGeometry& initial_geometry,
                 const std::vector<double>& seed_x, SmoothingOutcome* out_ptr) {
  SmoothingOutcome& out = *out_ptr;
  std::vector<double> x = seed_x;
  // Round 0 solves cold from the seed, with elastic TCP tolerance rows and the arm's shadow
  // rows. Later rounds add what the validation asks for: geometry rows that came near contact
  // (warm: from the previous solution with its multipliers, new rows at 0). When a rover body
  // shades the target, two steps follow, each cold from the seed: the rover_shadow rows, each
  // body's plane chosen at the seed's last base pose (which the DDP checked); then, if that
  // shades too, does not converge or fails the validation, the seed's last configuration fixed.
  SmoothingGeometry geometry = initial_geometry;
  geometry.shadow = true;
  geometry.elastic_tcp = kElasticTcpWeight;
  const Q& ddp_end = seed.trajectory.q.back();  // the DDP checked its shadow
  const Eigen::Vector3d seed_end(ddp_end[0], ddp_end[1], ddp_end[2]);
  // Whether any rover body gets planes there (else a shading round goes to the fixed end).
  const bool rover_planes = geometry.collision != nullptr &&
                            RoverShadowPlanesExist(problem, *geometry.collision, seed_end);
  std::unique_ptr<SmoothingNlp> nlp;
  IpoptRun run;
  ValidationReport report;
  IpoptMultipliers warm;
  bool restart_cold = false;
  std::string history;  // what earlier rounds ended with, for the message
  // The last shadow step, the fixed end (after the planes, or without them): true when it was
  // taken (not when no round is left for it).
  const auto fix_end = [&](int round, const std::string& why) {
    if (geometry.fix_last || round + 1 >= kMaxRounds) return false;
    history += "round " + std::to_string(round) +
               (geometry.rover_planes_at ? " with the rover's shadow planes " : " ") + why +
               ", re-solved with the seed's last configuration fixed; ";
    geometry.rover_planes_at.reset();
    geometry.fix_last = true;
    restart_cold = true;
    return true;
  };
  // A pair the previous round's point overlapped without a row (the phrase, for the message):
  // when the next round, warm from that point, does not converge, it is solved again cold from
  // the seed, whose poses the DDP checked clear of every pair (random sweep --wide seed 3030: round
  // 0 drove the chassis 0.318 m into a cylinder that no row watched; warm, the restoration phase
  // stalled).
  std::string overlapped;
  // A round that stops without converging (Ipopt's local infeasibility; not the iteration cap,
  // whose L-BFGS tail the Newton start handles: from the capped point L-BFGS only ran into the
  // cap again, NewtonStart.ThenAScaledLimitedMemoryStartWhenItFailsToo) at a point the
  // validation accepts is solved again from that point: warm with its multipliers,
  // and if that stops so too, from the point alone with Ipopt's own initial multipliers and
  // barrier (random sweep seed 997: Infeasible_Problem_Detected at a point that meets every
  // constraint of the validation, and warm from it Ipopt converges in 24 iterations; --wide
  // seed 3013: warm from it infeasible again, from the point alone it converges). At most these
  // two per start, and one cold re-solve; none in the Newton start, whose finite-difference
  // Hessians make every round costly (random sweep seed 703: 2.0 s → 10.3 s of a failing
  // smoothing with re-solves in every start, most of it there).
  int valid_point_resolves = 0;
  bool cold_resolved = false;
  bool drop_multipliers = false;
  for (int round = 0; round < kMaxRounds; ++round) {
    if (round > 0 && Stopped(opt, &out)) return;
    auto next = std::make_unique<SmoothingNlp>(problem, seed, geometry);
    next->SetThreads(controls.threads);
    std::vector<double> x_start = next->StartPoint();
    opt.warm = nullptr;
    const bool warm_round = round > 0 && !restart_cold;
    if (warm_round) {
      x_start = run.x;
      if (!drop_multipliers) {
        warm = MapMultipliers(*nlp, run.multipliers, *next);
        opt.warm = &warm;
      }
    }
    drop_multipliers = false;
    nlp = std::move(next);
    run = RunIpopt(*nlp, x_start, opt);
    out.stats.iterations += run.iterations;
    out.stats.time_solver_s += run.time_solver_s;
    out.stats.time_evaluations_s += run.time_evaluations_s;
    out.stats.evaluations += run.evaluations;
    out.stats.variables = nlp->VariableCount();
    out.stats.constraints = nlp->ConstraintCount();
    out.stats.jacobian_nonzeros = nlp->JacobianNonzeros();
    ++out.stats.rounds;
    if (!run.returned_point || !run.converged) {
      const bool may_resolve = !run.cancelled && !run.time_limit && round + 1 < kMaxRounds &&
                               opt.hessian != SmoothingHessian::kFiniteDifference;
      if (may_resolve && run.returned_point && valid_point_resolves < 2 &&
          run.status != "Maximum_Iterations_Exceeded" &&
          ValidateSmoothed(problem, *nlp, run.x, geometry).violations.empty()) {
        drop_multipliers = valid_point_resolves == 1;
        history += "round " + std::to_string(round) + " ended " + run.status +
                   " at a point that passes the validation, re-solved from it" +
                   (drop_multipliers ? " with fresh multipliers; " : " (warm); ");
        out.resolved_failures.push_back(run.status);
        ++out.stats.valid_point_resolves;
        ++valid_point_resolves;
        overlapped.clear();
        restart_cold = false;
        continue;
      }
      if (warm_round && !overlapped.empty() && may_resolve && !cold_resolved) {
        cold_resolved = true;
        history += "round " + std::to_string(round) + ", warm from a point where " + overlapped +
                   ", ended " + run.status + ", re-solved cold from the seed; ";
        out.resolved_failures.push_back(run.status);
        ++out.stats.cold_resolves;
        overlapped.clear();
        restart_cold = true;
        continue;
      }
      if (!run.cancelled && !run.time_limit && geometry.rover_planes_at &&
          fix_end(round,
                  "ended " + run.status + (run.message.empty() ? "" : " (" + run.message + ")"))) {
        continue;
      }
      break;
    }
    x = run.x;
    report = ValidateSmoothed(problem, *nlp, x, geometry);
    const bool more_rows = !report.missing_collision.empty() || !report.missing_forbidden.empty();
    bool changed = more_rows;
    bool cold = false;
    overlapped.clear();
    for (const Violation& v : report.violations) {
      if (!more_rows) break;
      if (v.value < 0.0 &&
          (v.constraint == "environment_collision" || v.constraint == "self_collision")) {
        overlapped = v.detail + " overlapped by " + Number(-v.value) + " m";
        break;
      }
    }
    if (report.shadow_failed && !geometry.fix_last) {
      // The arm bodies have exact shadow rows, so a rover body shades the target.
      const std::string phrase = ShadowPhrase(report);
      const std::string shades = "shades the target (" + (phrase.empty() ? "" : phrase + ", ") +
                                 "cost " + Number(nlp->CostParts(x.data()).total) + ")";
      if (round + 1 >= kMaxRounds) {
        history += "round " + std::to_string(round) + " " + shades + ", no solve round left; ";
      } else if (rover_planes && !geometry.rover_planes_at) {
        history += "round " + std::to_string(round) + " " + shades +
                   ", re-solved with shadow planes for the rover at the seed's last pose; ";
        geometry.rover_planes_at = seed_end;
        changed = cold = true;
      } else {
        changed = cold = fix_end(round, shades);
      }
    }
    // (Only with TCP rows to tighten: samples_per_interval ≥ 2.)
    if (!report.tcp_excess.empty() && nlp->SamplesPerInterval() >= 2 &&
        nlp->Penalty(x.data()) <= kTcpRepairPenalty) {
      // The rows held the tolerance at their samples but the TCP left it between them:
      // tighten those intervals' rows by the excess (and a little more) and solve again, warm.
      geometry.tcp_scale.resize(report.tcp_excess.size(), 1.0);
      for (std::size_t i = 0; i < report.tcp_excess.size(); ++i) {
        const double r = report.tcp_excess[i];
        if (r > 0.0) geometry.tcp_scale[i] *= kTcpRepairShrink / (r * r);
      }
      changed = true;
    }
    if (!report.forbidden_path.empty()) {
      const int raised = RepairForbidden(problem, report, &geometry);
      out.stats.forbidden_repairs += raised;
      changed = changed || raised > 0;
    }
    if (!report.collision_shortfall.empty()) {
      const int raised = RepairCollision(report, &geometry);
      out.stats.collision_repairs += raised;
      changed = changed || raised > 0;
    }
    if (!report.violations.empty() && !changed) {
      const Violation& v = report.violations.front();
      changed = cold = geometry.rover_planes_at &&
                       fix_end(round, "fails validation (" + v.constraint + ", " + v.detail + ")");
    }
    if (report.violations.empty() || !changed) break;
    restart_cold = cold;
    Merge(&geometry.collision_rows, report.missing_collision);
    Merge(&geometry.forbidden_rows, report.missing_forbidden);
  }

  // The shadow steps leave their mark in the geometry (fix_end resets the planes it replaces).
  out.shadow_fallback = geometry.fix_last || geometry.rover_planes_at.has_value();
  out.cancelled = run.cancelled;
  out.time_limit = run.time_limit;
  out.smoothed.solver.status = run.status;
  out.smoothed.solver.iterations = out.stats.iterations;
  if (!run.returned_point) {
    out.smoothed.solver.message = run.message.empty() ? "Ipopt returned no point" : run.message;
    return;
  }
  if (!run.converged) {
    out.smoothed.solver.message = history + run.message;
    x = run.x;
    report = ValidateSmoothed(problem, *nlp, x, geometry);
    // Where Ipopt stopped, the TCP can be off the task on an interval whose end rest_to_rest
    // holds still (random sweep --wide seed 4016: every start stops so).
    out.smoothed.solver.message += RestToRestTcpHint(problem, report);
  }
  out.violations = report.violations;
  out.smoothed.trajectory = SampleTrajectory(problem, *nlp, x);
  out.smoothed.cost_continuous = nlp->CostParts(x.data());
  if (!run.converged) return;
  if (!out.violations.empty()) {
    const Violation& v = out.violations.front();
    out.smoothed.solver.message =
        history + "smoothed trajectory fails validation: " + ViolationPhrase(v);
    const double penalty = nlp->Penalty(x.data());
    out.failed_between_samples =
        penalty <= kTcpRepairPenalty &&
        std::all_of(out.violations.begin(), out.violations.end(), [](const Violation& w) {
          return w.constraint == "tcp_tolerance" || w.constraint == "self_collision" ||
                 w.constraint == "environment_collision";
        });
    if (v.constraint == "tcp_tolerance" && penalty > 0.0) {
      // Converged with slack left in the elastic rows: no trajectory of this class (one cubic
      // per interval and joint) near the seed keeps the TCP within the tolerance.
      out.smoothed.solver.message +=
          "; the elastic TCP-tolerance rows kept slack (penalty " + Number(penalty) +
          "): Ipopt found no spline trajectory near the seed within the tolerance";
      out.smoothed.solver.message += RestToRestTcpHint(problem, report);
    }
    return;
  }
  if (out.smoothed.cost_continuous.total > out.seed_cost.total * (1.0 + 1e-12) + 1e-15) {
    out.smoothed.solver.message = history + "smoothed trajectory costs more than the DDP seed (" +
                                  Number(out.smoothed.cost_continuous.total) + " > " +
                                  Number(out.seed_cost.total) + ")";
    // A second start can find a cheaper local optimum; not after the shadow fallback, whose
    // fixed end, not the barrier path, is what costs (measured on analog1_paper with `arc`).
    out.lost_to_seed = !geometry.fix_last;
    return;
  }
  out.success = true;
}

// Another start from the seed with `opt`: its outcome replaces *out when it succeeds (returns
// true); otherwise *out keeps its trajectory and message, with `fails` and the other start's
// message appended, and the statistics of both.
bool AnotherStart(const Problem& problem, const DdpResult& seed, const SmoothingControls& controls,
                  const IpoptRunOptions& opt, const SmoothingGeometry& geometry,
                  const std::vector<double>& seed_x, const std::string& fails,
                  SmoothingOutcome* out) {
  SmoothingOutcome other;
  other.seed_cost = out->seed_cost;
  other.stats = out->stats;  // SolveRounds adds this start's rounds to these
  SolveRounds(problem, seed, controls, opt, geometry, seed_x, &other);
  if (other.success) {
    *out = std::move(other);
    return true;
  }
  out->stats = other.stats;
  out->cancelled = other.cancelled;
  out->time_limit = other.time_limit;
  // Either start converging with only between-samples violations asks for the denser restart.
  out->failed_between_samples = out->failed_between_samples || other.failed_between_samples;
  out->smoothed.solver.iterations = other.stats.iterations;
  AppendStartMessage(fails,
                     other.smoothed.solver.message.empty() ? other.smoothed.solver.status
                                                           : other.smoothed.solver.message,
                     &out->smoothed.solver.message);
  return false;
}

}  // namespace

int NewtonStartIterations(int max_iter, int waypoints) {
  return std::min(max_iter, std::max(kNewtonMinIterations, kNewtonWork / std::max(1, waypoints)));
}

namespace {

// SmoothTrajectory at the problem's samples per interval. Its Ipopt runs' fractions f are
// reported as progress_from + (1 - progress_from)·f, so that an attempt after another (the
// denser restart) moves the bar over what is left of it; `most_progress` is the largest
// fraction reported so far (the caller's progress never goes back, over the restarts too).
SmoothingOutcome SmoothAtSamples(const Problem& problem, const DdpResult& seed,
                                 const SmoothingControls& controls, double progress_from,
                                 double* most_progress_ptr) {
  double& most_progress = *most_progress_ptr;
  const Clock::time_point start = Clock::now();
  SmoothingOutcome out;
  const auto finish = [&]() -> SmoothingOutcome {
    out.stats.time_total_s = std::chrono::duration<double>(Clock::now() - start).count();
    out.stats.time_per_iteration_s =
        out.stats.iterations > 0 ? out.stats.time_solver_s / out.stats.iterations : 0.0;
    return std::move(out);
  };
  const int n = static_cast<int>(problem.task.waypoints.size());
  if (n < 2 || static_cast<int>(seed.trajectory.q.size()) != n) {
    out.smoothed.solver = {"Invalid_Problem_Definition", 0,
                           "smoothing needs at least 2 waypoints and one seed q per waypoint"};
    return finish();
  }
  out.seed_cost = LinearContinuousCost(problem, seed.trajectory);

  const ConstraintSwitches& sw = problem.planner.constraints;
  std::unique_ptr<CollisionModel> collision;
  if (sw.self_collision || sw.environment_collision || sw.shadow) {
    collision =
        std::make_unique<CollisionModel>(problem.robot, problem.environment, problem.planner);
  }
  std::unique_ptr<ForbiddenMap> forbidden;
  const ForbiddenAreas& fa = problem.environment.forbidden;
  if (sw.forbidden_areas && (!fa.polygons.empty() || !fa.grids.empty())) {
    forbidden = std::make_unique<ForbiddenMap>(fa);
  }

  IpoptRunOptions opt;
  opt.max_iter = problem.planner.smoothing.ipopt.max_iter;
  opt.tol = problem.planner.smoothing.ipopt.tol;
  opt.deadline = start + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(std::max(0.0, controls.time_limit_s)));
  opt.cancel = controls.cancel;
  // Each round (and the second start) counts its iterations from 0: report the largest
  // fraction so far, so that the caller's progress never goes back (one value for every copy of
  // the options).
  if (controls.progress) {
    opt.progress = [&progress = controls.progress, &most_progress, progress_from](double f) {
      most_progress = std::max(most_progress, progress_from + (1.0 - progress_from) * f);
      return progress(most_progress);
    };
  }
  opt.hessian = controls.hessian;
  opt.print_level = controls.print_level;

  SmoothingGeometry geometry;
  geometry.collision = collision.get();
  geometry.forbidden = forbidden.get();
  std::vector<double> x;
  std::vector<double> seed_x;  // the seed as NLP variables (base and control points)
  {
    const SmoothingNlp plain(problem, seed);
    x = plain.StartPoint();
    seed_x = x;
    SelectRows(problem, plain, x, opt.deadline, &geometry);
    Normalize(&geometry.collision_rows);
    Normalize(&geometry.forbidden_rows);
  }

  if (Stopped(opt, &out)) return finish();

  // The rounds from the seed; when they converge to a validated point that costs more than the
  // seed (a worse local optimum), once more with the monotone barrier strategy, whose path
  // differs (docs/smoothing.md, "Second start"). The cheaper validated result is kept.
  SolveRounds(problem, seed, controls, opt, geometry, seed_x, &out);
  if (out.lost_to_seed && !out.cancelled && !out.time_limit) {
    IpoptRunOptions opt2 = opt;
    opt2.monotone_mu = true;
    AnotherStart(problem, seed, controls, opt2, geometry, seed_x,
                 "; a second start (monotone barrier) did not do better: ", &out);
  }
  if (!out.success && out.lost_to_seed && problem.planner.smoothing.rest_to_rest) {
    // Over one interval a move from rest to rest costs at least 1.2× the velocity energy of the
    // linear move between the same ends (∫v² ≥ 6/5·D²/T): on tasks whose cost is mostly the
    // velocity term, the seed can win by construction (measured: 4 of 5 such sweep plans smooth
    // with rest_to_rest false).
    out.smoothed.solver.message +=
        "; the spline starts and stops at rest (rest_to_rest) and the seed's linear "
        "interpolation does not, which can cost more than the seed: rest_to_rest false frees "
        "the ends";
  }
  // A Newton start when the limited-memory solve did not converge: L-BFGS's tail can sit at a
  // feasible point that no longer lowers the cost while the dual infeasibility oscillates above
  // the tolerance (small tasks, whose cost is tiny against the waypoint equalities), or end at
  // a point of local infeasibility; the finite-difference Hessian's Newton steps converge from
  // the seed in most such cases (docs/smoothing.md, "Newton start"). Its iterations are
  // capped by NewtonStartIterations (about 10 s of finite-difference Hessians here whatever
  // the size), and the caller's time limit applies.
  //
  // When that fails too, or when the first start ended in a restoration failure (Ipopt's, or
  // our stall test) outside the shadow fallback, L-BFGS once more from the seed with its initial
  // matrix scaled by yᵀy/sᵀy (IpoptRunOptions::lbfgs_scalar2). On small tasks the default scaling
  // sᵀy/sᵀs, which follows the tiny cost's curvature, lets L-BFGS take steps of norm 10–100 that
  // throw the TCP far off the task and wander until the cap; the larger scale keeps the steps
  // short. Random sweep --wide: 9 of the 11 plans where both the default and the Newton start
  // failed converge so (docs/smoothing.md, "Newton start"). Last, so that every plan the other
  // starts solve keeps their result; not the default: on analog1_paper it takes 351
  // iterations to a worse optimum (2.154 against 1.686).
  const std::string first_status = out.smoothed.solver.status;
  // The restarts follow how the first start ended and also how its rounds that were solved
  // again ended: the restarts that solved such plans before those re-solves existed still run
  // (random sweep --wide seed 2012: a warm round stalled, its cold re-solve converged to a point
  // the validation rejects, and the scaled restart solves it).
  const std::vector<std::string> resolved = out.resolved_failures;
  const auto ended = [&](std::initializer_list<const char*> statuses) {
    for (const char* st : statuses) {
      if (first_status == st || std::find(resolved.begin(), resolved.end(), st) != resolved.end())
        return true;
    }
    return false;
  };
  const int first_iterations = out.stats.iterations;
  // The message of a rescued plan names the first start and every restart before the one that
  // solved it, with the iterations of each (solver.iterations counts them all).
  std::string before = "the limited-memory start ended " + first_status + " after " +
                       std::to_string(first_iterations) + " iterations";
  const auto restart = [&](const IpoptRunOptions& o, const char* name) {
    if (out.success || out.cancelled || out.time_limit) return;
    const int iterations_before = out.stats.iterations;
    if (AnotherStart(problem, seed, controls, o, geometry, seed_x,
                     std::string("; a ") + name + " did not succeed either: ", &out)) {
      out.smoothed.solver.message = before + "; solved by the " + name + " (" +
                                    std::to_string(out.stats.iterations - iterations_before) +
                                    " iterations)";
      return;
    }
    before += std::string("; the ") + name + " did not succeed (" +
              std::to_string(out.stats.iterations - iterations_before) + " iterations)";
  };
  const bool stuck = ended({"Maximum_Iterations_Exceeded", "Infeasible_Problem_Detected"});
  // Restoration failures get the scaled restart alone (the Newton start stalled too, at 3× the
  // time, session 10), and not after the shadow fallback, whose fixed planes or end, not the
  // step lengths, are what fails (analog1_paper).
  const bool restoration =
      ended({"Restoration_Failed", "Restoration_Stalled"}) && !out.shadow_fallback;
  if (!out.success && opt.hessian == SmoothingHessian::kLimitedMemory && (stuck || restoration)) {
    if (stuck) {
      IpoptRunOptions opt_n = opt;
      opt_n.hessian = SmoothingHessian::kFiniteDifference;
      opt_n.max_iter = NewtonStartIterations(opt.max_iter, n);
      restart(opt_n, "Newton start (finite-difference Hessian)");
    }
    IpoptRunOptions opt_s = opt;
    opt_s.lbfgs_scalar2 = true;
    restart(opt_s, "limited-memory restart with the initial matrix scaled by yᵀy/sᵀy");
  }
  return finish();
}

}  // namespace

SmoothingOutcome SmoothTrajectory(const Problem& problem, const DdpResult& seed,
                                  const SmoothingControls& controls) {
  const Clock::time_point start = Clock::now();
  double most_progress = 0.0;
  SmoothingOutcome out = SmoothAtSamples(problem, seed, controls, 0.0, &most_progress);
  const int samples = problem.planner.smoothing.samples_per_interval;
  const double remaining =
      controls.time_limit_s - std::chrono::duration<double>(Clock::now() - start).count();
  const bool cancelled = controls.cancel != nullptr && controls.cancel->load();
  if (!out.failed_between_samples || samples >= kDenseRestartSamples || cancelled ||
      remaining < kDenseRestartMinSeconds) {
    return out;
  }
  // The denser restart: the rows held the TCP tolerance and the collision margin at their few
  // samples, the trajectory broke them between those, and the repair rounds did not mend it
  // (at 2 samples per interval the TCP rows sit at mid-interval only). Found on the owb_solve
  // fuzzer's corpus: 27 of its 312 ddp_only plans smooth so (docs/smoothing.md). Not when too
  // little of the time limit is left: the first attempt's message then stands.
  Problem dense = problem;
  dense.planner.smoothing.samples_per_interval = kDenseRestartSamples;
  SmoothingControls dense_controls = controls;
  dense_controls.time_limit_s = remaining;
  // Its progress runs over what the first attempt left of the bar.
  SmoothingOutcome other =
      SmoothAtSamples(dense, seed, dense_controls, most_progress, &most_progress);
  const std::string why =
      "at " + std::to_string(samples) + " samples per interval: " + out.smoothed.solver.message;
  // The counts and times of both attempts; the sizes are those of the outcome kept.
  const auto add_stats = [start](const SmoothingStats& from, SmoothingStats* to) {
    to->iterations += from.iterations;
    to->rounds += from.rounds;
    to->time_solver_s += from.time_solver_s;
    to->time_evaluations_s += from.time_evaluations_s;
    to->evaluations += from.evaluations;
    to->forbidden_repairs += from.forbidden_repairs;
    to->collision_repairs += from.collision_repairs;
    to->cold_resolves += from.cold_resolves;
    to->valid_point_resolves += from.valid_point_resolves;
    to->time_total_s = std::chrono::duration<double>(Clock::now() - start).count();
    to->time_per_iteration_s = to->iterations > 0 ? to->time_solver_s / to->iterations : 0.0;
  };
  if (other.success) {
    add_stats(out.stats, &other.stats);
    other.smoothed.solver.iterations = other.stats.iterations;
    other.smoothed.solver.message =
        why + "; solved at " + std::to_string(kDenseRestartSamples) + " samples per interval" +
        (other.smoothed.solver.message.empty() ? "" : " (" + other.smoothed.solver.message + ")");
    return other;
  }
  out.cancelled = other.cancelled;
  out.time_limit = other.time_limit;
  add_stats(other.stats, &out.stats);
  out.smoothed.solver.iterations = out.stats.iterations;
  out.smoothed.solver.message +=
      "; at " + std::to_string(kDenseRestartSamples) +
      " samples per interval it did not succeed either: " +
      (other.smoothed.solver.message.empty() ? other.smoothed.solver.status
                                             : other.smoothed.solver.message);
  return out;
}

}  // namespace owb
