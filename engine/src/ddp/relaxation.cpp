// problem.md §4 items 6–9 (transition constraints) and §5 (ζ_SNV·Δt = |Δq|²/Δt).
//
// Two kernels compute the same thing. The reference (RelaxPosePairScalar) is the plain loop: each
// (source node, target node) pair, 7 joints, early exit. The fast one (RelaxPosePairFast) first
// decides whole groups of pairs by bounds and then scores one source node against all ≤ 8 target
// branches of a pose in fixed-width lanes without branches:
//   - a source pose is rejected when, for some joint, the gap between its joint interval (over
//     its reachable nodes) and the target pose's interval exceeds the velocity limit: every pair
//     has |Δq_j| ≥ gap_j (rounding is monotone), so no pair can pass;
//   - a source node likewise against the target pose's interval;
//   - a source pose or node whose lower bound from_min + (1-σ)·(Σ gap_j²/Δt + base) exceeds the
//     worst cost still held by the target's branches is skipped: every pair's cost is at least
//     that bound (each term of the sum, in the same order, is at least the gap term), so no pair
//     can win or tie.
// Lane sums run over j = 0..6 in the reference's order, so costs are bit-identical; a lane that
// breaks a limit carries +inf and never wins. Ties go to the lowest source node index in both.
// Transitions are counted identically (reachable source node × target node of every admissible
// pose pair), whether decided by a bound or scored.
#include "ddp/relaxation.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "kernels/arm_kinematics.hpp"

namespace owb {
namespace {

constexpr int kTargetPoseGrain = 16;
constexpr int kSourcePoseGrain = 256;
constexpr int kLanes = kern::kMaxIkBranches;
constexpr int kDof = kern::kArmDof;

/// The base part of one pose pair, from the stencil or evaluated directly.
struct PairBase {
  double snv = 0.0;
  double speed = 0.0;
  double rate = 0.0;
  BaseMotionKind kind = BaseMotionKind::kStay;
};

/// Best source for each of up to 8 target nodes of one target pose, and (fast kernel) the
/// target pose's joint values in lanes and their intervals.
struct TargetBest {
  alignas(16) std::array<double, kLanes> cost;
  std::array<std::int32_t, kLanes> src;
  std::array<double, kLanes> speed;
  std::array<double, kLanes> rate;
  int n = 0;                           ///< target nodes of the pose
  int vecs = 0;                        ///< lane pairs in use, ceil(n/2)
  double worst = kUnreachable;         ///< max of cost[0..n)
  alignas(64) double q[kDof][kLanes];  ///< target joint values, lanes ≥ n zero
  std::array<double, kDof> lo, hi;     ///< target joint intervals
  void Reset() {
    cost.fill(kUnreachable);
    src.fill(-1);
    worst = kUnreachable;
  }
  void Load(const Layer& dst, int tp) {
    const int t0 = dst.poses.first[tp];
    n = dst.poses.first[tp + 1] - t0;
    vecs = (n + 1) / 2;
    for (int j = 0; j < kDof; ++j) {
      double l = kUnreachable;
      double h = -kUnreachable;
      for (int k = 0; k < kLanes; ++k) {
        const double v = k < n ? dst.q[j][t0 + k] : 0.0;
        q[j][k] = v;
        if (k < n) {
          l = std::min(l, v);
          h = std::max(h, v);
        }
      }
      lo[j] = l;
      hi[j] = h;
    }
    // Unused lanes can never improve (the lane kernel compares all of them).
    for (int k = n; k < kLanes; ++k) cost[k] = -kUnreachable;
  }
  void UpdateWorst() {
    double w = cost[0];
    for (int k = 1; k < n; ++k) w = std::max(w, cost[k]);
    worst = w;
  }
};

/// Per source pose: reachable nodes, the cheapest of their costs and their joint intervals.
struct SourceBounds {
  const std::int32_t* reach;
  const double* from_min;
  std::array<const double*, kDof> lo, hi;
};

/// Per-interval constants of the fast kernel.
struct Limits {
  std::array<double, kDof> v;  ///< |Δq_j| ≤ v_j
  std::array<double, kDof> a;  ///< |Δq_j/Δt - q̇_j| ≤ a_j (MeetsLimit's threshold)
  double inv_dt = 1.0;
  double w_snv = 0.0;
};

Limits MakeLimits(const IntervalRules& r) {
  Limits l;
  for (int j = 0; j < kDof; ++j) {
    l.v[j] = r.v_lim[j];
    const double lim = r.a_max[j] * r.dt_bar;
    l.a[j] = lim * (1.0 + 1e-9) + 1e-12;  // kern::MeetsLimit's rule
  }
  l.inv_dt = 1.0 / r.dt;
  l.w_snv = 1.0 - r.sigma;
  return l;
}

bool BaseAccelerationFails(const IntervalRules& r, const PairBase& base, const Layer& src, int s) {
  return !kern::MeetsLimit(std::abs(base.speed - src.base_speed[s]), r.base_a_max * r.dt_bar) ||
         !kern::MeetsLimit(std::abs(base.rate - src.base_rate[s]), r.base_alpha_max * r.dt_bar);
}

// The reference kernel: all node pairs between source pose sp and target pose tp. Returns the
// pairs evaluated.
std::int64_t RelaxPosePairScalar(const IntervalRules& r, const Layer& src, int sp, const Layer& dst,
                                 int tp, const PairBase& base, TargetBest* best) {
  const int s0 = src.poses.first[sp];
  const int s1 = src.poses.first[sp + 1];
  const int t0 = dst.poses.first[tp];
  const int t1 = dst.poses.first[tp + 1];
  const double inv_dt = 1.0 / r.dt;
  const double w_snv = 1.0 - r.sigma;
  std::int64_t evaluated = 0;
  for (int s = s0; s < s1; ++s) {
    const double from = src.best[s];
    if (from == kUnreachable) continue;
    if (r.base_acceleration && BaseAccelerationFails(r, base, src, s)) {
      evaluated += t1 - t0;
      continue;
    }
    for (int n = t0; n < t1; ++n) {
      ++evaluated;
      double sq = 0.0;
      bool ok = true;
      for (int j = 0; j < kDof; ++j) {
        const double d = dst.q[j][n] - src.q[j][s];
        if (r.velocity && !(std::abs(d) <= r.v_lim[j])) {
          ok = false;
          break;
        }
        if (r.acceleration &&
            !kern::MeetsLimit(std::abs(d * inv_dt - src.qd[j][s]), r.a_max[j] * r.dt_bar)) {
          ok = false;
          break;
        }
        sq += d * d;
      }
      if (!ok) continue;
      const double c = from + w_snv * (sq * inv_dt + base.snv);
      const int slot = n - t0;
      if (c < best->cost[slot] || (c == best->cost[slot] && s < best->src[slot])) {
        best->cost[slot] = c;
        best->src[slot] = s;
        best->speed[slot] = base.speed;
        best->rate[slot] = base.rate;
      }
    }
  }
  return evaluated;
}

// Two lanes of doubles and their comparison masks (GCC/Clang vector extensions: one SSE2
// register on the baseline x86-64, NEON on arm64; element-wise IEEE operations, hence the
// same bits as the scalar reference).
using V2 = double __attribute__((vector_size(16)));
using M2 = std::int64_t __attribute__((vector_size(16)));
constexpr int kVecs = kLanes / 2;

inline V2 Abs(V2 v) {
  const M2 no_sign = {INT64_MAX, INT64_MAX};
  return std::bit_cast<V2>(std::bit_cast<M2>(v) & no_sign);
}
inline V2 Load2(const double* p) {
  V2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// One source node against the ≤ 8 target lanes. kVel/kAcc: which arm limits apply.
template <bool kVel, bool kAcc>
void ScoreNode(const Limits& lim, const Layer& src, int s, double from, const PairBase& base,
               TargetBest* best) {
  const V2 inf = {kUnreachable, kUnreachable};
  V2 sq[kVecs] = {};
  for (int j = 0; j < kDof; ++j) {
    const double qs = src.q[j][s];
    const double qds = kAcc ? src.qd[j][s] : 0.0;
    for (int h = 0; h < best->vecs; ++h) {
      const V2 d = Load2(best->q[j] + 2 * h) - qs;
      const V2 next = sq[h] + d * d;
      if constexpr (kVel || kAcc) {
        M2 ok = {-1, -1};
        if constexpr (kVel) ok &= Abs(d) <= lim.v[j];
        if constexpr (kAcc) ok &= Abs(d * lim.inv_dt - qds) <= lim.a[j];
        sq[h] = ok ? next : inf;
      } else {
        sq[h] = next;
      }
    }
  }
  // Lanes that may improve (a tie needs the index rule): c ≤ cost.
  V2 c[kVecs] = {};
  M2 any = {0, 0};
  for (int h = 0; h < best->vecs; ++h) {
    c[h] = from + lim.w_snv * (sq[h] * lim.inv_dt + base.snv);
    any |= c[h] <= Load2(best->cost.data() + 2 * h);
  }
  if (!(any[0] | any[1])) return;
  bool changed = false;
  for (int k = 0; k < best->n; ++k) {
    const double ck = c[k / 2][k % 2];
    if (ck < best->cost[k] || (ck == best->cost[k] && s < best->src[k])) {
      best->cost[k] = ck;
      best->src[k] = s;
      best->speed[k] = base.speed;
      best->rate[k] = base.rate;
      changed = true;
    }
  }
  if (changed) best->UpdateWorst();
}

// Gap of value interval [a_lo, a_hi] to [b_lo, b_hi] (0 when they overlap).
inline double Gap(double a_lo, double a_hi, double b_lo, double b_hi) {
  return std::max(0.0, std::max(b_lo - a_hi, a_lo - b_hi));
}

template <bool kVel, bool kAcc>
std::int64_t RelaxPosePairFast(const IntervalRules& r, const Limits& lim, const SourceBounds& sb,
                               const Layer& src, int sp, const PairBase& base, TargetBest* best) {
  const int nr = sb.reach[sp];
  if (nr == 0) return 0;
  const std::int64_t evaluated = static_cast<std::int64_t>(nr) * best->n;
  // The whole source pose, by its intervals.
  double lb_sq = 0.0;
  for (int j = 0; j < kDof; ++j) {
    const double g = Gap(sb.lo[j][sp], sb.hi[j][sp], best->lo[j], best->hi[j]);
    if (kVel && g > lim.v[j]) return evaluated;
    lb_sq += g * g;
  }
  if (sb.from_min[sp] + lim.w_snv * (lb_sq * lim.inv_dt + base.snv) > best->worst) {
    return evaluated;
  }
  const int s0 = src.poses.first[sp];
  const int s1 = src.poses.first[sp + 1];
  for (int s = s0; s < s1; ++s) {
    const double from = src.best[s];
    if (from == kUnreachable) continue;
    if (r.base_acceleration && BaseAccelerationFails(r, base, src, s)) continue;
    // The node, by the target pose's intervals.
    double nsq = 0.0;
    bool out = false;
    for (int j = 0; j < kDof; ++j) {
      const double qs = src.q[j][s];
      const double g = Gap(qs, qs, best->lo[j], best->hi[j]);
      out = out || (kVel && g > lim.v[j]);
      nsq += g * g;
    }
    if (out || from + lim.w_snv * (nsq * lim.inv_dt + base.snv) > best->worst) continue;
    ScoreNode<kVel, kAcc>(lim, src, s, from, base, best);
  }
  return evaluated;
}

using FastKernel = std::int64_t (*)(const IntervalRules&, const Limits&, const SourceBounds&,
                                    const Layer&, int, const PairBase&, TargetBest*);

FastKernel PickKernel(const IntervalRules& r) {
  if (r.velocity) {
    return r.acceleration ? &RelaxPosePairFast<true, true> : &RelaxPosePairFast<true, false>;
  }
  return r.acceleration ? &RelaxPosePairFast<false, true> : &RelaxPosePairFast<false, false>;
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
    for (int j = 0; j < kDof; ++j) {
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

// Every source pose against target pose tp with EvaluateMove (off-lattice poses, dense stencil,
// reference); `score` relaxes one admissible pose pair.
template <typename Score>
std::int64_t RelaxAllPoses(const IntervalRules& r, const Layer& src, const NodeChecks& checks,
                           const Layer& dst, int tp, const Score& score) {
  std::int64_t evaluated = 0;
  const LatticePose& t = dst.poses.lattice[tp];
  for (int sp = 0; sp < src.poses.size(); ++sp) {
    const LatticePose& f = src.poses.lattice[sp];
    // Between lattice poses the move is the lattice displacement, exactly as the stencil
    // evaluates it (k·Δx differences would round differently).
    const BaseMove mv =
        f.m >= 0 && t.m >= 0
            ? EvaluateMove(r.base, 0.0, 0.0, src.poses.h[sp], (t.k - f.k) * r.lattice_dx,
                           (t.l - f.l) * r.lattice_dx, dst.poses.h[tp], r.dt)
            : EvaluateMove(r.base, src.poses.x[sp], src.poses.y[sp], src.poses.h[sp],
                           dst.poses.x[tp], dst.poses.y[tp], dst.poses.h[tp], r.dt);
    if (!mv.admissible) continue;
    if (!PairAllowed(r, checks, src, sp, dst, tp, mv.kind)) continue;
    evaluated += score(sp, PairBase{mv.snv, mv.path_length / r.dt, mv.dh / r.dt, mv.kind});
  }
  return evaluated;
}

// The per-source-pose bounds of the fast kernel (reachable nodes only).
void BuildSourceBounds(const Layer& src, const Executor& exec, RelaxScratch* scratch) {
  const int n_sp = src.poses.size();
  const auto n = static_cast<std::size_t>(n_sp);
  scratch->src_reach.resize(n);
  scratch->src_from_min.resize(n);
  for (int j = 0; j < kDof; ++j) {
    scratch->src_lo[j].resize(n);
    scratch->src_hi[j].resize(n);
  }
  exec.For(0, n_sp, kSourcePoseGrain, [&](int b, int e, int /*slot*/) {
    for (int sp = b; sp < e; ++sp) {
      std::int32_t reach = 0;
      double from_min = kUnreachable;
      std::array<double, kDof> lo;
      std::array<double, kDof> hi;
      lo.fill(kUnreachable);
      hi.fill(-kUnreachable);
      for (int s = src.poses.first[sp]; s < src.poses.first[sp + 1]; ++s) {
        if (src.best[s] == kUnreachable) continue;
        ++reach;
        from_min = std::min(from_min, src.best[s]);
        for (int j = 0; j < kDof; ++j) {
          lo[j] = std::min(lo[j], src.q[j][s]);
          hi[j] = std::max(hi[j], src.q[j][s]);
        }
      }
      scratch->src_reach[sp] = reach;
      scratch->src_from_min[sp] = from_min;
      for (int j = 0; j < kDof; ++j) {
        scratch->src_lo[j][sp] = lo[j];
        scratch->src_hi[j][sp] = hi[j];
      }
    }
  });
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
  BuildSourceBounds(src, exec, scratch);
  SourceBounds sb;
  sb.reach = scratch->src_reach.data();
  sb.from_min = scratch->src_from_min.data();
  for (int j = 0; j < kDof; ++j) {
    sb.lo[j] = scratch->src_lo[j].data();
    sb.hi[j] = scratch->src_hi[j].data();
  }
  const Limits lim = MakeLimits(rules);
  const FastKernel kernel = PickKernel(rules);

  exec.For(0, n_tp, kTargetPoseGrain, [&](int b, int e, int /*slot*/) {
    if (stop.StopRequested()) return;
    TargetBest best;
    for (int tp = b; tp < e; ++tp) {
      best.Reset();
      best.Load(*dst, tp);
      std::int64_t evaluated = 0;
      const LatticePose& t = dst->poses.lattice[tp];
      if (stencil.dense || src_off_lattice || t.m < 0) {
        evaluated = RelaxAllPoses(rules, src, checks, *dst, tp, [&](int sp, const PairBase& pb) {
          return kernel(rules, lim, sb, src, sp, pb, &best);
        });
      } else {
        for (const StencilEntry& en : stencil.into[t.m]) {
          const std::int32_t sp = src_grid.Find(t.k - en.dk, t.l - en.dl, en.m_src);
          if (sp < 0 || sb.reach[sp] == 0) continue;
          if (!PairAllowed(rules, checks, src, sp, *dst, tp, en.kind)) continue;
          const PairBase pb{en.snv, en.speed, en.rate, en.kind};
          evaluated += kernel(rules, lim, sb, src, sp, pb, &best);
        }
      }
      StoreBest(rules, src, tp, best, dst);
      scratch->pose_transitions[tp] = evaluated;
    }
  });
  RelaxStats st;
  for (std::int64_t v : scratch->pose_transitions) st.transitions += v;
  return st;
}

RelaxStats RelaxReference(const IntervalRules& rules, const Layer& src, const NodeChecks& checks,
                          Layer* dst) {
  RelaxStats st;
  TargetBest best;
  for (int tp = 0; tp < dst->poses.size(); ++tp) {
    best.Reset();
    st.transitions += RelaxAllPoses(rules, src, checks, *dst, tp, [&](int sp, const PairBase& pb) {
      return RelaxPosePairScalar(rules, src, sp, *dst, tp, pb, &best);
    });
    StoreBest(rules, src, tp, best, dst);
  }
  return st;
}

}  // namespace owb
