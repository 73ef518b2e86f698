// problem.md §4 items 6–9 (transition constraints) and §5 (ζ_SNV·Δt = |Δq|²/Δt).
//
// The pair test is the plain scalar loop with early exit, over a target pose's joint values
// gathered once per target pose and a source node's once per source node; the acceleration
// test is skipped for source nodes whose velocity limits imply it (exact, PairLimits).
//
// An exact cost bound decides most pairs without testing them: every pair from source node s
// costs at least best_s + (1-σ)·snv of the move (|Δq|²/Δt ≥ 0), and in floating point too
// (each operation of the cost is monotone in its operands). A target pose visits its source
// poses cheapest bound first; a source pose whose bound (its cheapest reachable node) exceeds
// every target node's best so far ends the visit, a source node or a target node the same way
// one level down. The result is the same bits as without it (ties go to the lowest source node,
// whatever the order); RelaxReference has no bound and the tests compare the two.
//
// Measured alternatives that lost (docs/ddp.md): SSE2 and AVX2 kernels over target branches,
// source nodes or the joints of one pair, with and without joint-interval bounds: fewer
// instructions but no less time.
#include "ddp/relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/arm_kinematics.hpp"

namespace owb {
namespace {

constexpr int kTargetPoseGrain = 16;

/// The base part of one pose pair, from the stencil or evaluated directly.
struct PairBase {
  double snv = 0.0;
  double speed = 0.0;
  double rate = 0.0;
  BaseMotionKind kind = BaseMotionKind::kStay;
};

/// Best source for each of up to 8 target nodes of one target pose.
struct TargetBest {
  std::array<double, kern::kMaxIkBranches> cost{};
  std::array<std::int32_t, kern::kMaxIkBranches> src{};
  std::array<double, kern::kMaxIkBranches> speed{};
  std::array<double, kern::kMaxIkBranches> rate{};
  void Reset() {
    cost.fill(kUnreachable);
    src.fill(-1);
  }
};

/// The joint values of one target pose's nodes, gathered once per target pose (contiguous per
/// node) and the interval's limits in the form the pair test compares against.
struct TargetBlock {
  int t0 = 0;
  int count = 0;
  std::array<std::array<double, kern::kArmDof>, kern::kMaxIkBranches> q{};
  void Load(const Layer& dst, int tp) {
    t0 = dst.poses.first[tp];
    count = dst.poses.first[tp + 1] - t0;
    for (int n = 0; n < count; ++n) {
      for (int j = 0; j < kern::kArmDof; ++j) q[n][j] = dst.q[j][t0 + n];
    }
  }
};

/// Per-interval constants of the pair test (the same expressions as kern::MeetsLimit).
struct PairLimits {
  std::array<double, kern::kArmDof> v_lim{};
  std::array<double, kern::kArmDof> a_lim{};
  double inv_dt = 1.0;
  double w_snv = 0.0;
  double base_a_lim = 0.0;
  double base_alpha_lim = 0.0;
  /// v_lim_j / Δt and a_lim_j shrunk by 1e-9 relative: when |q̇_j| + v_lim_j/Δt ≤ that for every
  /// j, a pair within the velocity limits meets the acceleration limits too, so their test is
  /// skipped for that source node. Exact in floating point: |d| ≤ v_lim gives
  /// |fl(d/Δt)| ≤ fl(v_lim/Δt) and |fl(d/Δt - q̇)| ≤ fl(|q̇| + fl(v_lim/Δt)) by monotone
  /// rounding (the 1e-9 is spare).
  std::array<double, kern::kArmDof> v_rate{};
  std::array<double, kern::kArmDof> a_safe{};
  explicit PairLimits(const IntervalRules& r)
      : v_lim(r.v_lim), inv_dt(1.0 / r.dt), w_snv(1.0 - r.sigma) {
    for (int j = 0; j < kern::kArmDof; ++j) {
      a_lim[j] = r.a_max[j] * r.dt_bar * (1.0 + 1e-9) + 1e-12;
      v_rate[j] = v_lim[j] * inv_dt;
      a_safe[j] = a_lim[j] * (1.0 - 1e-9);
    }
    base_a_lim = r.base_a_max * r.dt_bar * (1.0 + 1e-9) + 1e-12;
    base_alpha_lim = r.base_alpha_max * r.dt_bar * (1.0 + 1e-9) + 1e-12;
  }
};

// The lower bound of every pair cost from + w·(|Δq|²/Δt + snv) below, from a source cost `from`:
// the same expression with |Δq|²/Δt = 0, so it is a bound in floating point too (monotone
// rounding).
double PairBound(const PairLimits& lim, double from, double snv) { return from + lim.w_snv * snv; }

// One source node (joint values qs, velocities qds) against every node of the target pose.
// With kBound, a target node whose best already costs less than `bound` (PairBound of this
// source node and move) is not tested.
template <bool kVelocity, bool kAcceleration, bool kBound>
void RelaxSourceNode(const PairLimits& lim, int s, double from, double bound,
                     const std::array<double, kern::kArmDof>& qs,
                     const std::array<double, kern::kArmDof>& qds, const TargetBlock& tb,
                     const PairBase& base, TargetBest* best, std::int64_t* bounded) {
  for (int n = 0; n < tb.count; ++n) {
    if (kBound && bound > best->cost[n]) {
      ++*bounded;
      continue;
    }
    double sq = 0.0;
    bool ok = true;
    for (int j = 0; j < kern::kArmDof; ++j) {
      const double d = tb.q[n][j] - qs[j];
      if constexpr (kVelocity) {
        if (!(std::abs(d) <= lim.v_lim[j])) {
          ok = false;
          break;
        }
      }
      if constexpr (kAcceleration) {
        if (!(std::abs(d * lim.inv_dt - qds[j]) <= lim.a_lim[j])) {
          ok = false;
          break;
        }
      }
      sq += d * d;
    }
    if (!ok) continue;
    const double c = from + lim.w_snv * (sq * lim.inv_dt + base.snv);
    if (c < best->cost[n] || (c == best->cost[n] && s < best->src[n])) {
      best->cost[n] = c;
      best->src[n] = s;
      best->speed[n] = base.speed;
      best->rate[n] = base.rate;
    }
  }
}

// All node pairs between source pose sp and the target pose in `tb`. Returns the pairs
// evaluated (decided by a test or by the bound). The switches are template parameters: the
// loop over the 7 joints has no test that does not apply. With kBound, source nodes whose
// bound exceeds `worst` (the largest best of the target nodes) are skipped, and so are the
// target nodes that already have a best below the bound (RelaxSourceNode).
template <bool kVelocity, bool kAcceleration, bool kBaseAcceleration, bool kBound>
std::int64_t RelaxPosePair(const PairLimits& lim, const std::uint8_t* implied, const Layer& src,
                           int sp, const TargetBlock& tb, const PairBase& base, double worst,
                           TargetBest* best, std::int64_t* bounded) {
  const int s0 = src.poses.first[sp];
  const int s1 = src.poses.first[sp + 1];
  std::int64_t evaluated = 0;
  for (int s = s0; s < s1; ++s) {
    const double from = src.best[s];
    if (from == kUnreachable) continue;
    evaluated += tb.count;
    const double bound = PairBound(lim, from, base.snv);
    if (kBound && bound > worst) {
      *bounded += tb.count;
      continue;
    }
    if constexpr (kBaseAcceleration) {
      if (!(std::abs(base.speed - src.base_speed[s]) <= lim.base_a_lim) ||
          !(std::abs(base.rate - src.base_rate[s]) <= lim.base_alpha_lim)) {
        continue;
      }
    }
    std::array<double, kern::kArmDof> qs{};
    std::array<double, kern::kArmDof> qds{};
    for (int j = 0; j < kern::kArmDof; ++j) qs[j] = src.q[j][s];
    if (kVelocity && kAcceleration && implied != nullptr && implied[s] != 0) {
      RelaxSourceNode<kVelocity, false, kBound>(lim, s, from, bound, qs, qds, tb, base, best,
                                                bounded);
      continue;
    }
    if constexpr (kAcceleration) {
      for (int j = 0; j < kern::kArmDof; ++j) qds[j] = src.qd[j][s];
    }
    RelaxSourceNode<kVelocity, kAcceleration, kBound>(lim, s, from, bound, qs, qds, tb, base, best,
                                                      bounded);
  }
  return evaluated;
}

using PairKernel = std::int64_t (*)(const PairLimits&, const std::uint8_t*, const Layer&, int,
                                    const TargetBlock&, const PairBase&, double, TargetBest*,
                                    std::int64_t*);

// Per source node: 1 when the velocity limits imply the acceleration limits (PairLimits).
void MarkImplied(const PairLimits& lim, const IntervalRules& r, const Layer& src,
                 const Executor& exec, std::vector<std::uint8_t>* implied) {
  implied->resize(static_cast<std::size_t>(src.size()));
  if (!(r.velocity && r.acceleration)) return;
  exec.For(0, src.size(), 4096, [&](int b, int e, int /*slot*/) {
    for (int s = b; s < e; ++s) {
      bool yes = true;
      for (int j = 0; j < kern::kArmDof; ++j) {
        yes = yes && std::abs(src.qd[j][s]) + lim.v_rate[j] <= lim.a_safe[j];
      }
      (*implied)[static_cast<std::size_t>(s)] = yes ? 1 : 0;
    }
  });
}

template <bool kV, bool kA, bool kB>
PairKernel PickKernel(bool base_acceleration) {
  return base_acceleration ? &RelaxPosePair<kV, kA, true, kB> : &RelaxPosePair<kV, kA, false, kB>;
}

template <bool kB>
PairKernel PickKernel(const IntervalRules& r) {
  if (r.velocity) {
    return r.acceleration ? PickKernel<true, true, kB>(r.base_acceleration)
                          : PickKernel<true, false, kB>(r.base_acceleration);
  }
  return r.acceleration ? PickKernel<false, true, kB>(r.base_acceleration)
                        : PickKernel<false, false, kB>(r.base_acceleration);
}

void StoreBest(const IntervalRules& r, const Layer& src, int tp, const TargetBest& best,
               Layer* dst) {
  const int t0 = dst->poses.first[tp];
  const int t1 = dst->poses.first[tp + 1];
  for (int n = t0; n < t1; ++n) {
    const int slot = n - t0;
    const int s = best.src[slot];
    dst->pred[n] = s;
    if (s < 0) {
      dst->best[n] = kUnreachable;
      continue;
    }
    dst->best[n] = best.cost[slot] + dst->node_cost[n];
    for (int j = 0; j < kern::kArmDof; ++j) {
      dst->qd[j][n] = (dst->q[j][n] - src.q[j][s]) / r.dt;
    }
    dst->base_speed[n] = best.speed[slot];
    dst->base_rate[n] = best.rate[slot];
  }
}

bool PairAllowed(const IntervalRules& r, const NodeChecks& checks, const Layer& src, int sp,
                 const Layer& dst, int tp, BaseMotionKind kind) {
  if (!r.forbidden_path || kind == BaseMotionKind::kStay) return true;
  return !checks.PathForbidden(src.poses.x[sp], src.poses.y[sp], src.poses.h[sp], dst.poses.x[tp],
                               dst.poses.y[tp], dst.poses.h[tp]);
}

// Evaluates every source pose against target pose tp with EvaluateMove (off-lattice poses,
// dense stencil, reference).
std::int64_t RelaxAllPoses(const IntervalRules& r, const Layer& src, const NodeChecks& checks,
                           const Layer& dst, int tp, TargetBest* best) {
  const PairLimits lim(r);
  const PairKernel kernel = PickKernel<false>(r);
  TargetBlock tb;
  tb.Load(dst, tp);
  std::int64_t evaluated = 0;
  const LatticePose& t = dst.poses.lattice[tp];
  for (int sp = 0; sp < src.poses.size(); ++sp) {
    const LatticePose& f = src.poses.lattice[sp];
    // Between lattice poses the move is the lattice displacement, exactly as the stencil
    // evaluates it (differences of k·Δx would round differently).
    const BaseMove mv =
        f.m >= 0 && t.m >= 0
            ? EvaluateMove(r.base, 0.0, 0.0, src.poses.h[sp], (t.k - f.k) * r.lattice_dx,
                           (t.l - f.l) * r.lattice_dx, dst.poses.h[tp], r.dt)
            : EvaluateMove(r.base, src.poses.x[sp], src.poses.y[sp], src.poses.h[sp],
                           dst.poses.x[tp], dst.poses.y[tp], dst.poses.h[tp], r.dt);
    if (!mv.admissible) continue;
    if (!PairAllowed(r, checks, src, sp, dst, tp, mv.kind)) continue;
    const PairBase pb{mv.snv, mv.speed, mv.dh / r.dt, mv.kind};
    // No bound here: `worst` and the bound counter are not used.
    evaluated += kernel(lim, nullptr, src, sp, tb, pb, kUnreachable, best, nullptr);
  }
  return evaluated;
}

}  // namespace

IntervalRules MakeIntervalRules(const Problem& problem, int i) {
  const auto& w = problem.task.waypoints;
  const PlannerSettings& s = problem.planner;
  IntervalRules r;
  r.dt = w[i].t - w[i - 1].t;
  r.dt_bar = i >= 2 ? 0.5 * (r.dt + (w[i - 1].t - w[i - 2].t)) : r.dt;
  r.sigma = s.sigma;
  r.velocity = s.constraints.velocity;
  r.acceleration = s.constraints.acceleration && i >= 2;
  r.base_acceleration = s.base_acceleration && s.constraints.base_limits && i >= 2;
  r.forbidden_path = s.constraints.forbidden_areas;
  for (int j = 0; j < kern::kArmDof; ++j) {
    const double v = problem.robot.joints[j].v_max * r.dt;
    r.v_lim[j] = v * (1.0 + 1e-9) + 1e-12;
    r.a_max[j] = problem.robot.joints[j].a_max;
  }
  r.base_a_max = problem.robot.base.a_max;
  r.base_alpha_max = problem.robot.base.alpha_max;
  r.base = MakeBaseRules(problem);
  r.lattice_dx = s.lattice.xy_step;
  return r;
}

RelaxStats Relax(const IntervalRules& rules, const Stencil& stencil, const Layer& src,
                 const PoseGrid& src_grid, const NodeChecks& checks, const Executor& exec,
                 const StopToken& stop, RelaxScratch* scratch, Layer* dst) {
  const int n_tp = dst->poses.size();
  scratch->pose_transitions.assign(static_cast<std::size_t>(n_tp), 0);
  bool src_off_lattice = false;
  for (const LatticePose& p : src.poses.lattice) src_off_lattice = src_off_lattice || p.m < 0;

  const PairLimits lim(rules);
  const PairKernel kernel = PickKernel<true>(rules);
  MarkImplied(lim, rules, src, exec, &scratch->implied);

  // Per source pose: its cheapest reachable node and how many are reachable (the bound).
  const int n_sp = src.poses.size();
  scratch->pose_from.resize(static_cast<std::size_t>(n_sp));
  scratch->pose_reachable.resize(static_cast<std::size_t>(n_sp));
  exec.For(0, n_sp, 4096, [&](int b, int e, int /*slot*/) {
    for (int sp = b; sp < e; ++sp) {
      double from = kUnreachable;
      std::int32_t reachable = 0;
      for (int s = src.poses.first[sp]; s < src.poses.first[sp + 1]; ++s) {
        if (src.best[s] == kUnreachable) continue;
        from = std::min(from, src.best[s]);
        ++reachable;
      }
      scratch->pose_from[static_cast<std::size_t>(sp)] = from;
      scratch->pose_reachable[static_cast<std::size_t>(sp)] = reachable;
    }
  });
  scratch->pose_bounded.assign(static_cast<std::size_t>(n_tp), 0);
  scratch->candidates.resize(static_cast<std::size_t>(std::max(1, exec.threads())));
  for (auto& c : scratch->candidates) c.list.reserve(stencil.MaxEntries());

  exec.For(0, n_tp, kTargetPoseGrain, [&](int b, int e, int slot) {
    if (stop.StopRequested()) return;
    TargetBest best;
    TargetBlock tb;
    std::vector<RelaxCandidate>& cand = scratch->candidates[static_cast<std::size_t>(slot)].list;
    for (int tp = b; tp < e; ++tp) {
      best.Reset();
      std::int64_t evaluated = 0;
      std::int64_t bounded = 0;
      const LatticePose& t = dst->poses.lattice[tp];
      if (stencil.dense || src_off_lattice || t.m < 0) {
        evaluated = RelaxAllPoses(rules, src, checks, *dst, tp, &best);
      } else {
        tb.Load(*dst, tp);
        // Moves shorter than this cannot meet a forbidden area: their path test is skipped.
        const double check_from = rules.forbidden_path
                                      ? checks.PathCheckLength(dst->poses.x[tp], dst->poses.y[tp])
                                      : std::numeric_limits<double>::infinity();
        const std::vector<StencilEntry>& row = stencil.into[t.m];
        cand.clear();
        for (std::size_t i = 0; i < row.size(); ++i) {
          const StencilEntry& en = row[i];
          const std::int32_t sp = src_grid.Find(t.k - en.dk, t.l - en.dl, en.m_src);
          if (sp < 0) continue;
          const double from = scratch->pose_from[static_cast<std::size_t>(sp)];
          if (from == kUnreachable) continue;
          if (en.path_length >= check_from &&
              !PairAllowed(rules, checks, src, sp, *dst, tp, en.kind))
            continue;
          // Every pair of this pose pair costs at least this (from is the pose's cheapest node).
          cand.push_back({PairBound(lim, from, en.snv), sp, static_cast<std::int32_t>(i)});
        }
        // Cheapest bound first: once a bound exceeds every target node's best, no later source
        // pose can improve (or tie) any of them. The order does not change the result: ties go
        // to the lowest source node whatever the order of evaluation.
        std::sort(cand.begin(), cand.end(), [](const RelaxCandidate& a, const RelaxCandidate& c) {
          return a.bound < c.bound || (a.bound == c.bound && a.sp < c.sp);
        });
        double worst = kUnreachable;
        for (std::size_t i = 0; i < cand.size(); ++i) {
          if (cand[i].bound > worst) {
            for (std::size_t r = i; r < cand.size(); ++r) {
              const std::int64_t n_src =
                  scratch->pose_reachable[static_cast<std::size_t>(cand[r].sp)];
              evaluated += n_src * tb.count;
              bounded += n_src * tb.count;
            }
            break;
          }
          const StencilEntry& en = row[static_cast<std::size_t>(cand[i].entry)];
          const PairBase pb{en.snv, en.speed, en.rate, en.kind};
          evaluated +=
              kernel(lim, scratch->implied.data(), src, cand[i].sp, tb, pb, worst, &best, &bounded);
          worst = *std::max_element(best.cost.begin(), best.cost.begin() + tb.count);
        }
      }
      StoreBest(rules, src, tp, best, dst);
      scratch->pose_transitions[tp] = evaluated;
      scratch->pose_bounded[tp] = bounded;
    }
  });
  RelaxStats st;
  for (std::int64_t v : scratch->pose_transitions) st.transitions += v;
  for (std::int64_t v : scratch->pose_bounded) st.bounded += v;
  return st;
}

RelaxStats RelaxReference(const IntervalRules& rules, const Layer& src, const NodeChecks& checks,
                          Layer* dst) {
  RelaxStats st;
  TargetBest best;
  for (int tp = 0; tp < dst->poses.size(); ++tp) {
    best.Reset();
    st.transitions += RelaxAllPoses(rules, src, checks, *dst, tp, &best);
    StoreBest(rules, src, tp, best, dst);
  }
  return st;
}

}  // namespace owb
