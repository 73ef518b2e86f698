// The NLP of problem.md §6 (see smoothing_nlp.hpp for the variables and rows): bounds, seed,
// cost of §5 by 5-point Gauss–Legendre per interval, constraints and their exact Jacobian.
// Interval blocks are evaluated independently (optionally in parallel, each writing only its
// own rows), and the cost gradient is summed over intervals in a fixed order, so results are
// bit-identical for any thread count.
#include "smoothing/smoothing_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "collision/collision_model.hpp"
#include "smoothing/smoothing_nlp_detail.hpp"

namespace owb {

using namespace smoothing_detail;  // NOLINT(google-build-using-namespace)

const char* RowKindName(RowKind k) {
  static constexpr std::array<const char*, kRowKindCount> kNames = {"waypoint_pose",
                                                                    "waypoint_q3",
                                                                    "rest",
                                                                    "velocity",
                                                                    "acceleration",
                                                                    "turn_rate",
                                                                    "base_kind",
                                                                    "lateral",
                                                                    "forward",
                                                                    "base_speed",
                                                                    "tcp_tolerance",
                                                                    "collision",
                                                                    "forbidden_area",
                                                                    "shadow",
                                                                    "base_acceleration",
                                                                    "base_heading_acceleration",
                                                                    "rover_shadow"};
  return kNames[static_cast<int>(k)];
}

SmoothingNlp::SmoothingNlp(const Problem& problem, const DdpResult& seed,
                           SmoothingGeometry geometry)
    : problem_(problem),
      geometry_(std::move(geometry)),
      spline_([&] {
        std::vector<double> t;
        for (const Waypoint& w : problem.task.waypoints) t.push_back(w.t);
        return t;
      }()),
      motion_(problem.planner.base_motion),
      executor_(std::make_unique<Executor>(1)) {
  n_wp_ = static_cast<int>(problem.task.waypoints.size());
  if (static_cast<int>(seed.trajectory.q.size()) != n_wp_) {
    throw std::invalid_argument("SmoothingNlp: the seed needs one q per waypoint");
  }
  samples_ = std::max(1, problem.planner.smoothing.samples_per_interval);
  kinds_ = seed.base_motion;
  kinds_.resize(static_cast<std::size_t>(n_wp_), BaseMotionKind::kTranslate);
  n_vars_ = 3 * n_wp_ + 7 * spline_.ControlPointCount();
  BuildStart(seed);
  BuildLinearRows();
  BuildBlocks();
  ResizeGeometryScratch();  // AddSlacks evaluates rows
  AddSlacks();
}

void SmoothingNlp::AddSlacks() {
  slack_begin_ = n_vars_;
  slack_jac0_ = n_jac_;
  if (!(geometry_.elastic_tcp > 0.0)) return;
  std::vector<double> g;
  for (Block& b : blocks_) {
    if (b.kind != RowKind::kTcpTolerance) continue;
    g.assign(static_cast<std::size_t>(b.rows), 0.0);
    EvalBlock(b, x0_.data(), g.data(), nullptr, 0);
    b.slack0 = n_vars_;
    for (int r = 0; r < b.rows; ++r) {
      // Start where the row holds with a little room: g - s ≤ hi - 0.1. (The result is
      // sensitive to the start: with s = max(0, g - hi) + 0.1 analog1_paper's round 0 ended in
      // a worse local optimum, 2.014 instead of 1.686.)
      x0_.push_back(std::max(0.0, g[r] - g_u_[b.row0 + r] + 0.1));
      x_l_.push_back(0.0);
      x_u_.push_back(kInfinity);
    }
    n_vars_ += b.rows;
    n_jac_ += b.rows;
  }
}

SmoothingNlp::~SmoothingNlp() = default;

void SmoothingNlp::SetThreads(int threads) {
  executor_ = std::make_unique<Executor>(std::max(1, threads));
  ResizeGeometryScratch();
}

void SmoothingNlp::BuildStart(const DdpResult& seed) {
  x0_.assign(static_cast<std::size_t>(n_vars_), 0.0);
  x_l_.assign(static_cast<std::size_t>(n_vars_), -kInfinity);
  x_u_.assign(static_cast<std::size_t>(n_vars_), kInfinity);
  const auto& q = seed.trajectory.q;
  double h = q[0][2];
  for (int i = 0; i < n_wp_; ++i) {
    if (i > 0) h += kern::WrapAngle(q[i][2] - q[i - 1][2]);
    const auto o = 3 * static_cast<std::size_t>(i);
    x0_[o] = q[i][0];
    x0_[o + 1] = q[i][1];
    x0_[o + 2] = h;
  }
  // The rover's start and goal poses are the DDP's first and last poses (problem.md §2).
  auto fix = [&](int i) {
    for (int r = 0; r < 3; ++r) x_l_[3 * i + r] = x_u_[3 * i + r] = x0_[3 * i + r];
  };
  if (problem_.task.start_base) fix(0);
  if (problem_.task.goal_base || geometry_.fix_last) fix(n_wp_ - 1);

  const auto& times = spline_.Times();
  const bool rest = problem_.planner.smoothing.rest_to_rest;
  for (int a = 0; a < 7; ++a) {
    std::vector<double> values(static_cast<std::size_t>(n_wp_));
    for (int i = 0; i < n_wp_; ++i) values[i] = q[i][3 + a];
    double d0 = 0.0;
    double d1 = 0.0;
    if (!rest) {
      d0 = (values[1] - values[0]) / (times[1] - times[0]);
      d1 = (values[n_wp_ - 1] - values[n_wp_ - 2]) / (times[n_wp_ - 1] - times[n_wp_ - 2]);
    }
    const std::vector<double> cps = spline_.Interpolate(values, d0, d1);
    const ArmJointLimits& lim = problem_.robot.joints[a];
    const double margin = problem_.planner.joint_limit_margin;
    for (int j = 0; j < spline_.ControlPointCount(); ++j) {
      x0_[ControlIndex(j, a)] = cps[j];
      if (geometry_.fix_last && j == spline_.ControlPointCount() - 1) {
        x_l_[ControlIndex(j, a)] = x_u_[ControlIndex(j, a)] = cps[j];
      } else if (problem_.planner.constraints.joint_limits) {
        x_l_[ControlIndex(j, a)] = Shrunk(lim.q_min + margin);
        x_u_[ControlIndex(j, a)] = Shrunk(lim.q_max - margin);
      }
    }
  }
}

int SmoothingNlp::AddLinear(RowKind kind, std::initializer_list<std::pair<int, double>> terms,
                            double lo, double hi) {
  LinearRow r;
  r.row = n_rows_++;
  r.nz0 = static_cast<int>(lin_cols_.size());
  for (const auto& [col, coef] : terms) {
    lin_cols_.push_back(col);
    lin_coef_.push_back(coef);
  }
  r.terms = static_cast<int>(terms.size());
  PadLinearRow(&r);
  r.nnz = static_cast<int>(lin_cols_.size()) - r.nz0;
  linear_.push_back(r);
  row_kind_.push_back(kind);
  g_l_.push_back(lo);
  g_u_.push_back(hi);
  return r.row;
}

// On long tasks MUMPS's time per factorisation grows with the number of distinct row patterns,
// not only with the non-zeros: without analog1_paper's 273 two-entry velocity rows an iteration
// takes 7.4 instead of 9.2 ms. Rows with one pattern are indistinguishable to the ordering and
// eliminated together, so from kPadFromIntervals intervals on every linear row gets the columns
// of its variables' siblings as explicit zeros: all 7 joints of each control point it touches,
// all 3 coordinates of each base waypoint. The velocity rows of one pair of control points then
// share a pattern, and so do the acceleration rows of three and the rest rows. The rows' values
// are unchanged (only the first `terms` entries are evaluated) and so is the Jacobian as a
// matrix. Measured (docs/smoothing.md): analog1_paper's smoothing benchmark (39 intervals) the
// same 62 iterations and cost at 0.88× the time per iteration; its first 30 waypoints 0.94×;
// random tasks of 3–12 waypoints 0.74–1.14× per iteration, mostly 1.05–1.08× at 8–11, with
// Ipopt's path perturbed; its first 13–19 waypoints 0.98–1.06×, 21–29 waypoints 0.90–0.95×:
// shorter tasks keep the plain rows.
void SmoothingNlp::PadLinearRow(LinearRow* r) {
  if (n_wp_ - 1 < kPadFromIntervals) return;
  const int base_end = ControlIndex(0, 0);  // base waypoint i is [3i, 3i + 3) before it
  const int end = r->nz0 + r->terms;
  for (int k = r->nz0; k < end; ++k) {
    const int col = lin_cols_[static_cast<std::size_t>(k)];
    const bool base = col < base_end;
    const int first = base ? 3 * (col / 3) : ControlIndex((col - base_end) / 7, 0);
    const int size = base ? 3 : 7;
    for (int v = first; v < first + size; ++v) {
      if (std::find(lin_cols_.begin() + r->nz0, lin_cols_.end(), v) != lin_cols_.end()) continue;
      lin_cols_.push_back(v);
      lin_coef_.push_back(0.0);
    }
  }
}

void SmoothingNlp::BuildLinearRows() {
  const PlannerSettings& ps = problem_.planner;
  const auto& times = spline_.Times();
  const int nc = spline_.ControlPointCount();
  // a3 at every waypoint time: the basis at a breakpoint has at most 3 non-zeros.
  // With fix_last the last waypoint's configuration is the seed's: its rows would be constant.
  const int q3_rows = geometry_.fix_last ? n_wp_ - 1 : n_wp_;
  for (int i = 0; i < q3_rows; ++i) {
    const int interval = std::max(1, i);
    const CubicBspline::Basis b = spline_.Evaluate(interval, times[i]);
    const int c0 = CubicBspline::FirstControl(interval);
    const int k0 = i == 0 ? 0 : 1;
    AddLinear(RowKind::kWaypointQ3,
              {{ControlIndex(c0 + k0, 2), b.b[k0]},
               {ControlIndex(c0 + k0 + 1, 2), b.b[k0 + 1]},
               {ControlIndex(c0 + k0 + 2, 2), b.b[k0 + 2]}},
              problem_.task.waypoints[i].q3, problem_.task.waypoints[i].q3);
  }
  const bool rest = ps.smoothing.rest_to_rest;
  for (int a = 0; a < 7; ++a) {
    if (rest) {
      AddLinear(RowKind::kRest, {{ControlIndex(1, a), 1.0}, {ControlIndex(0, a), -1.0}}, 0, 0);
      AddLinear(RowKind::kRest, {{ControlIndex(nc - 1, a), 1.0}, {ControlIndex(nc - 2, a), -1.0}},
                0, 0);
    }
    const ArmJointLimits& lim = problem_.robot.joints[a];
    if (ps.constraints.velocity) {
      for (int j = rest ? 1 : 0; j <= (rest ? nc - 3 : nc - 2); ++j) {
        const double c = spline_.VelocityCoefficient(j);
        AddLinear(RowKind::kVelocity, {{ControlIndex(j + 1, a), c}, {ControlIndex(j, a), -c}},
                  -Shrunk(lim.v_max), Shrunk(lim.v_max));
      }
    }
    if (ps.constraints.acceleration) {
      for (int j = 0; j <= nc - 3; ++j) {
        const double ca = spline_.AccelerationCoefficient(j);
        const double c0 = spline_.VelocityCoefficient(j);
        const double c1 = spline_.VelocityCoefficient(j + 1);
        AddLinear(RowKind::kAcceleration,
                  {{ControlIndex(j + 2, a), ca * c1},
                   {ControlIndex(j + 1, a), -ca * (c1 + c0)},
                   {ControlIndex(j, a), ca * c0}},
                  -Shrunk(lim.a_max), Shrunk(lim.a_max));
      }
    }
  }
  for (int i = 1; i < n_wp_; ++i) {
    const double dt = times[i] - times[i - 1];
    const int b0 = 3 * (i - 1);
    const int b1 = 3 * i;
    double turn = kInfinity;
    if (ps.constraints.base_limits) turn = Shrunk(problem_.robot.base.omega_max * dt);
    // The arc formulas need |δ| < π/2; 3 rad of turn per interval is far beyond any rover.
    if (motion_ == BaseMotion::kArc) turn = std::min(turn, 3.0);
    if (turn < kInfinity)
      AddLinear(RowKind::kTurnRate, {{b1 + 2, 1.0}, {b0 + 2, -1.0}}, -turn, turn);
    if (ps.base_acceleration && ps.constraints.base_limits && i + 1 < n_wp_) {
      // Heading rates of intervals i and i+1 (headings unwrapped: the differences are the
      // wrapped ones of the checker) differ by at most α_max·Δt̄ at waypoint i.
      const double dt2 = times[i + 1] - times[i];
      const double lim = Shrunk(problem_.robot.base.alpha_max * 0.5 * (dt + dt2));
      AddLinear(
          RowKind::kBaseHeadingAcceleration,
          {{3 * (i + 1) + 2, 1.0 / dt2}, {b1 + 2, -(1.0 / dt2 + 1.0 / dt)}, {b0 + 2, 1.0 / dt}},
          -lim, lim);
    }
    if (motion_ != BaseMotion::kTurnInPlace) continue;
    const BaseMotionKind k = kinds_[i];
    if (k == BaseMotionKind::kRotate || k == BaseMotionKind::kStay) {
      AddLinear(RowKind::kBaseKind, {{b1, 1.0}, {b0, -1.0}}, 0, 0);
      AddLinear(RowKind::kBaseKind, {{b1 + 1, 1.0}, {b0 + 1, -1.0}}, 0, 0);
    }
    if (k == BaseMotionKind::kTranslate || k == BaseMotionKind::kStay) {
      AddLinear(RowKind::kBaseKind, {{b1 + 2, 1.0}, {b0 + 2, -1.0}}, 0, 0);
    }
  }
}

void SmoothingNlp::IntervalVariables(int interval, int* vars) const {
  for (int r = 0; r < 6; ++r) vars[r] = 3 * (interval - 1) + r;
  const int c0 = CubicBspline::FirstControl(interval);
  for (int k = 0; k < 4; ++k) {
    for (int a = 0; a < 7; ++a) vars[6 + 7 * k + a] = ControlIndex(c0 + k, a);
  }
}

int SmoothingNlp::AddBlock(RowKind kind, int interval, int rows, bool base_only, double lo,
                           double hi) {
  Block b;
  b.kind = kind;
  b.interval = interval;
  b.row0 = n_rows_;
  b.rows = rows;
  b.var0 = static_cast<int>(block_vars_.size());
  b.nvars = base_only ? kBaseVars : kIntervalVars;
  b.jac0 = n_jac_;
  std::array<int, kIntervalVars> vars{};
  IntervalVariables(interval, vars.data());
  if (kind == RowKind::kBaseAcceleration) {
    // Waypoints interval-1, interval, interval+1: nine consecutive base variables.
    b.nvars = kBaseAccelerationVars;
    for (int r = 0; r < b.nvars; ++r) vars[r] = 3 * (interval - 1) + r;
  }
  if (kind == RowKind::kRoverShadow) {
    // The base of waypoint `interval` (the end of the interval).
    b.nvars = kWaypointBaseVars;
    for (int r = 0; r < b.nvars; ++r) vars[r] = 3 * interval + r;
  }
  block_vars_.insert(block_vars_.end(), vars.begin(), vars.begin() + b.nvars);
  n_rows_ += rows;
  n_jac_ += rows * b.nvars;
  for (int r = 0; r < rows; ++r) {
    row_kind_.push_back(kind);
    g_l_.push_back(lo);
    g_u_.push_back(hi);
  }
  blocks_.push_back(b);
  return static_cast<int>(blocks_.size()) - 1;
}

void SmoothingNlp::BuildBlocks() {
  const PlannerSettings& ps = problem_.planner;
  const auto& times = spline_.Times();
  n_jac_ = static_cast<int>(lin_cols_.size());
  for (int i = 0; i < (geometry_.fix_last ? n_wp_ - 1 : n_wp_); ++i) {
    const bool last = i == n_wp_ - 1;
    Block& b = blocks_[AddBlock(RowKind::kWaypointPose, last ? i : i + 1, 6, false, 0.0, 0.0)];
    b.waypoint = i;
    b.s = last ? 1.0 : 0.0;
  }
  const double tol = ps.smoothing.tcp_tolerance;
  for (int i = 1; i < n_wp_; ++i) {
    if (samples_ >= 2 && tol > 0.0) {
      // Rows |e|²/tol² ≤ 1: scale-free, so that Ipopt's absolute tolerances mean the same for
      // any tcp_tolerance.
      AddBlock(RowKind::kTcpTolerance, i, samples_ - 1, false, -kInfinity, Shrunk(Shrunk(1.0)));
    }
    const bool moves = motion_ == BaseMotion::kArc || kinds_[i] == BaseMotionKind::kTranslate;
    if (moves && ps.constraints.rolling) {
      AddBlock(RowKind::kLateral, i, 1, true, 0.0, 0.0);
      // ℓ ≥ kGeometrySafety: Ipopt's constraint violation must not leave ℓ a few 1e-11 m below
      // 0, which the limit rule's 1e-12 m rejects (random sweep seed 587: an `arc` interval the
      // DDP held still came out 1.4e-11 m backwards). Not when both ends are fixed: ℓ is then a
      // constant the DDP accepted.
      const bool both_fixed = BaseFixed(i - 1) && BaseFixed(i);
      if (!ps.allow_reverse) {
        AddBlock(RowKind::kForward, i, 1, true, both_fixed ? 0.0 : kGeometrySafety, kInfinity);
      }
    }
    // Every interval whose base moves has a speed row: with rolling off, turn_in_place's
    // intervals that move and turn at once (kind arc) too (random sweep --wide seed 3064: the
    // row was missing there, and the validation found 0.157 m/s against 0.15).
    const bool displaces = moves || kinds_[i] == BaseMotionKind::kArc;
    if (displaces && ps.constraints.base_limits) {
      const double len = problem_.robot.base.v_max * (times[i] - times[i - 1]);
      AddBlock(RowKind::kBaseSpeed, i, 1, true, -kInfinity, Shrunk(Shrunk(len * len)));
    }
    if (ps.base_acceleration && ps.constraints.base_limits && i + 1 < n_wp_) {
      // At waypoint i (problem.md §4 item 8, the checker's rule): the signed path speeds of
      // intervals i and i+1 differ by at most a_max·Δt̄.
      const double dt_bar = 0.5 * (times[i + 1] - times[i - 1]);
      const double lim = Shrunk(problem_.robot.base.a_max * dt_bar);
      AddBlock(RowKind::kBaseAcceleration, i, 1, true, -lim, lim);
    }
  }
  BuildGeometryBlocks();
}

void SmoothingNlp::Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const {
  std::copy(x_l_.begin(), x_l_.end(), x_l);
  std::copy(x_u_.begin(), x_u_.end(), x_u);
  std::copy(g_l_.begin(), g_l_.end(), g_l);
  std::copy(g_u_.begin(), g_u_.end(), g_u);
}

std::vector<RowKey> SmoothingNlp::RowKeys() const {
  std::vector<RowKey> keys(static_cast<std::size_t>(n_rows_));
  std::array<int, kRowKindCount> ordinal{};
  for (const LinearRow& r : linear_) {
    const RowKind k = row_kind_[r.row];
    keys[r.row] = {k, ordinal[static_cast<int>(k)]++, 0};
  }
  for (const Block& b : blocks_) {
    for (int r = 0; r < b.rows; ++r) {
      RowKey& key = keys[b.row0 + r];
      key.kind = b.kind;
      switch (b.kind) {
        case RowKind::kWaypointPose:
          key.a = b.waypoint;
          key.b = r;
          break;
        case RowKind::kCollision:
          key.a = b.interval;
          key.b = geometry_.collision_rows[b.aux0 + r].index;
          break;
        case RowKind::kForbidden:
          key.a = b.interval;
          key.b = geometry_.forbidden_rows[b.aux0 + r].index;
          break;
        case RowKind::kShadow:
          key.a = 0;
          key.b = shadow_bodies_[r];
          break;
        case RowKind::kRoverShadow:
          key.a = 0;
          key.b = r;
          break;
        default:
          key.a = b.interval;
          key.b = r;
          break;
      }
    }
  }
  return keys;
}

void SmoothingNlp::JacobianStructure(int* rows, int* cols) const {
  for (const LinearRow& r : linear_) {
    for (int k = 0; k < r.nnz; ++k) {
      rows[r.nz0 + k] = r.row;
      cols[r.nz0 + k] = lin_cols_[r.nz0 + k];
    }
  }
  int k = slack_jac0_;
  for (const Block& b : blocks_) {
    for (int r = 0; r < b.rows; ++r) {
      for (int v = 0; v < b.nvars; ++v) {
        rows[b.jac0 + r * b.nvars + v] = b.row0 + r;
        cols[b.jac0 + r * b.nvars + v] = block_vars_[b.var0 + v];
      }
      if (b.slack0 >= 0) {
        rows[k] = b.row0 + r;
        cols[k++] = b.slack0 + r;
      }
    }
  }
}

}  // namespace owb
