// problem.md §3 (lattice, region, reach annulus) and §4 items 8–9 (base speed, turn rate, pure
// rolling for the turn_in_place and arc models).
#include "ddp/lattice.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "kernels/arm_kinematics.hpp"

namespace owb {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Displacements below this are "no motion" (lattice moves are exact; off-lattice start and
// goal poses are not).
constexpr double kZeroMotion = 1e-12;

// An integral-valued double as a lattice index in [lo, hi] (NaN gives lo), converted only once
// it is in range.
std::int32_t ClampedIndex(double v, std::int32_t lo, std::int32_t hi) {
  if (!(v >= static_cast<double>(lo))) return lo;
  if (v > static_cast<double>(hi)) return hi;
  return static_cast<std::int32_t>(v);
}

}  // namespace

double Lattice::Heading(std::int32_t m) const { return kern::WrapAngle(m * heading_step); }

Lattice MakeLattice(const Problem& problem) {
  Lattice lat;
  lat.dx = problem.planner.lattice.xy_step;
  lat.n_headings =
      std::max(1, static_cast<int>(std::lround(kTwoPi / problem.planner.lattice.heading_step)));
  lat.heading_step = kTwoPi / lat.n_headings;
  lat.region = EffectiveRegion(problem);
  lat.k_min = static_cast<std::int32_t>(std::ceil((lat.region[0] - 1e-9) / lat.dx));
  lat.k_max = static_cast<std::int32_t>(std::floor((lat.region[1] + 1e-9) / lat.dx));
  lat.l_min = static_cast<std::int32_t>(std::ceil((lat.region[2] - 1e-9) / lat.dx));
  lat.l_max = static_cast<std::int32_t>(std::floor((lat.region[3] + 1e-9) / lat.dx));
  // Integer rounding of k·Δx may put the first/last index just outside: apply the exact rule.
  while (lat.k_min <= lat.k_max && lat.X(lat.k_min) < lat.region[0] - 1e-9) ++lat.k_min;
  while (lat.k_min <= lat.k_max && lat.X(lat.k_max) > lat.region[1] + 1e-9) --lat.k_max;
  while (lat.l_min <= lat.l_max && lat.Y(lat.l_min) < lat.region[2] - 1e-9) ++lat.l_min;
  while (lat.l_min <= lat.l_max && lat.Y(lat.l_max) > lat.region[3] + 1e-9) --lat.l_max;
  return lat;
}

BaseRules MakeBaseRules(const Problem& problem) {
  const PlannerSettings& s = problem.planner;
  BaseRules r;
  r.model = s.base_motion;
  r.base_limits = s.constraints.base_limits;
  r.rolling = s.constraints.rolling;
  r.allow_reverse = s.allow_reverse;
  r.rolling_tolerance = s.RollingTolerance();
  r.v_max = problem.robot.base.v_max;
  r.omega_max = problem.robot.base.omega_max;
  return r;
}

BaseMove EvaluateMove(const BaseRules& rules, double x0, double y0, double h0, double x1, double y1,
                      double h1, double dt) {
  BaseMove mv;
  mv.dx = x1 - x0;
  mv.dy = y1 - y0;
  mv.dh = kern::WrapAngle(h1 - h0);
  const double d = std::hypot(mv.dx, mv.dy);
  const bool moves = d > kZeroMotion;
  const bool turns = std::abs(mv.dh) > kZeroMotion;
  mv.kind = moves ? (turns ? BaseMotionKind::kArc : BaseMotionKind::kTranslate)
                  : (turns ? BaseMotionKind::kRotate : BaseMotionKind::kStay);
  mv.path_length = d;
  if (rules.rolling && moves) {
    double h_ref = h0;
    if (rules.model == BaseMotion::kTurnInPlace) {
      if (turns) return mv;  // translating and turning at once is not a turn_in_place move
    } else {
      // Arc tangent to h0 and h1: the chord bisects the two tangents, h_r = h0 + δ.
      const double delta = mv.dh / 2.0;
      h_ref = h0 + delta;
      if (std::abs(delta) > 1e-12) mv.path_length = d * delta / std::sin(delta);
    }
    const double c = std::cos(h_ref);
    const double s = std::sin(h_ref);
    const double along = c * mv.dx + s * mv.dy;
    const double lateral = -s * mv.dx + c * mv.dy;
    if (!kern::MeetsLimit(std::abs(lateral), rules.rolling_tolerance)) return mv;
    if (!rules.allow_reverse && along < -1e-12) return mv;
  }
  if (rules.base_limits) {
    if (!kern::MeetsLimit(mv.path_length / dt, rules.v_max)) return mv;
    if (!kern::MeetsLimit(std::abs(mv.dh) / dt, rules.omega_max)) return mv;
  }
  mv.snv = (mv.dx * mv.dx + mv.dy * mv.dy + mv.dh * mv.dh) / dt;
  // The direction of travel, with the reference heading of the motion model (the independent
  // checker's rule, whatever the rolling switch): forward or reverse.
  const double h_r = rules.model == BaseMotion::kArc ? h0 + mv.dh / 2.0 : h0;
  const double along = std::cos(h_r) * mv.dx + std::sin(h_r) * mv.dy;
  mv.speed = std::copysign(mv.path_length, along) / dt;
  mv.admissible = true;
  return mv;
}

std::size_t Stencil::MaxEntries() const {
  std::size_t n = 0;
  for (const auto& v : into) n = std::max(n, v.size());
  return n;
}

std::int32_t StencilRadius(const Lattice& lattice, const BaseRules& rules, double dt) {
  const double span =
      static_cast<double>(std::max<std::int64_t>({0, std::int64_t{lattice.k_max} - lattice.k_min,
                                                  std::int64_t{lattice.l_max} - lattice.l_min}));
  // The chord is never longer than the path: |d| ≤ v_max·dt bounds the displacement.
  const double reach = rules.v_max * dt * (1.0 + 1e-9) + 1e-12;
  const double r = std::floor(reach / lattice.dx + 1e-9);
  if (!(r > 0.0)) return 0;  // NaN too
  return static_cast<std::int32_t>(std::min(r, span));
}

std::int64_t StencilEntriesBound(const Lattice& lattice, const BaseRules& rules, double dt) {
  if (!rules.base_limits) return 0;
  const double side = 2.0 * StencilRadius(lattice, rules, dt) + 1.0;
  const double nh = lattice.n_headings;
  const double bound = rules.rolling && rules.model == BaseMotion::kTurnInPlace
                           ? nh * (nh + side * side)
                           : nh * nh * side * side;
  constexpr double kCap = static_cast<double>(std::numeric_limits<std::int64_t>::max()) / 2.0;
  return static_cast<std::int64_t>(std::min(bound, kCap));
}

Stencil BuildStencil(const Lattice& lattice, const BaseRules& rules, double dt,
                     const StopToken* stop) {
  Stencil st;
  st.dt = dt;
  st.into.resize(lattice.n_headings);
  if (!rules.base_limits) {
    st.dense = true;
    return st;
  }
  const std::int32_t r = StencilRadius(lattice, rules, dt);
  for (std::int32_t m_dst = 0; m_dst < lattice.n_headings; ++m_dst) {
    auto& entries = st.into[m_dst];
    const double h1 = lattice.Heading(m_dst);
    for (std::int32_t dk = -r; dk <= r; ++dk) {
      if (stop != nullptr && stop->StopRequested()) return st;
      for (std::int32_t dl = -r; dl <= r; ++dl) {
        for (std::int32_t m_src = 0; m_src < lattice.n_headings; ++m_src) {
          const double h0 = lattice.Heading(m_src);
          const BaseMove mv =
              EvaluateMove(rules, 0.0, 0.0, h0, dk * lattice.dx, dl * lattice.dx, h1, dt);
          if (!mv.admissible) continue;
          StencilEntry e;
          e.dk = dk;
          e.dl = dl;
          e.m_src = m_src;
          e.kind = mv.kind;
          e.snv = mv.snv;
          e.path_length = mv.path_length;
          e.speed = mv.speed;
          e.rate = mv.dh / dt;
          entries.push_back(e);
        }
      }
    }
  }
  return st;
}

void EnumerateCandidates(const Problem& problem, const Lattice& lattice, int waypoint,
                         std::vector<LatticePose>* out) {
  out->clear();
  const RobotModel& robot = problem.robot;
  const kern::SrsArm arm = robot.Arm();
  const Waypoint& wp = problem.task.waypoints[waypoint];
  const Eigen::Matrix3d R_WE = wp.quat.normalized().toRotationMatrix();
  const Eigen::Vector3d p_WW = wp.p - (robot.tool_length + arm.d_wf) * R_WE.col(2);
  const Eigen::Vector3d c_B =
      robot.X_BM.translation() + robot.X_BM.linear() * Eigen::Vector3d(0.0, 0.0, arm.d_bs);
  // |W - S| between the folded and the stretched elbow; with joint limits on, |q4| ≤ q4_max
  // bounds the fold: |v|² = d3² + d5² + 2 d3 d5 cos q4.
  const double d3 = arm.d_se;
  const double d5 = arm.d_ew;
  double r_lo = std::abs(d3 - d5);
  if (problem.planner.constraints.joint_limits) {
    const double q4_max = std::max(std::abs(arm.q_min[3]), std::abs(arm.q_max[3]));
    if (q4_max < std::numbers::pi) {
      r_lo = std::sqrt(d3 * d3 + d5 * d5 + 2.0 * d3 * d5 * std::cos(q4_max));
    }
  }
  const double r_hi = d3 + d5;
  constexpr double kSlack = 1e-6;  // m: the IK, not this prefilter, is the judge
  const double dz = p_WW.z() - c_B.z();
  const double hi2 = (r_hi + kSlack) * (r_hi + kSlack) - dz * dz;
  if (hi2 < 0.0) return;
  const double lo = std::max(0.0, r_lo - kSlack);
  const double lo2 = lo * lo - dz * dz;
  const double r_out = std::sqrt(hi2);
  // Per heading the annulus is a disc of cells around its own centre; the headings that admit a
  // cell are marked as bits of that cell over the bounding box of all discs, then read out in
  // (k, l, m) order: no sort.
  struct Disc {
    double cx, cy;
    std::int32_t k0, k1, l0, l1;
  };
  std::vector<Disc> discs(static_cast<std::size_t>(lattice.n_headings));
  std::int32_t bk0 = std::numeric_limits<std::int32_t>::max();
  std::int32_t bl0 = bk0;
  std::int32_t bk1 = std::numeric_limits<std::int32_t>::min();
  std::int32_t bl1 = bk1;
  for (std::int32_t m = 0; m < lattice.n_headings; ++m) {
    const double h = lattice.Heading(m);
    const double c = std::cos(h);
    const double s = std::sin(h);
    Disc& d = discs[static_cast<std::size_t>(m)];
    d.cx = p_WW.x() - (c * c_B.x() - s * c_B.y());
    d.cy = p_WW.y() - (s * c_B.x() + c * c_B.y());
    // Clamped before the conversion: a waypoint far outside the region (|p| up to 1e9 m) gives
    // cell indices beyond int32 (undefined behaviour, found by fuzzing). k0 ≤ k_max + 1 and
    // k1 ≥ k_min - 1 keep an empty range empty.
    d.k0 = ClampedIndex(std::ceil((d.cx - r_out) / lattice.dx), lattice.k_min, lattice.k_max + 1);
    d.k1 = ClampedIndex(std::floor((d.cx + r_out) / lattice.dx), lattice.k_min - 1, lattice.k_max);
    d.l0 = ClampedIndex(std::ceil((d.cy - r_out) / lattice.dx), lattice.l_min, lattice.l_max + 1);
    d.l1 = ClampedIndex(std::floor((d.cy + r_out) / lattice.dx), lattice.l_min - 1, lattice.l_max);
    if (d.k0 > d.k1 || d.l0 > d.l1) continue;
    bk0 = std::min(bk0, d.k0);
    bk1 = std::max(bk1, d.k1);
    bl0 = std::min(bl0, d.l0);
    bl1 = std::max(bl1, d.l1);
  }
  if (bk0 > bk1) return;
  const auto ny = static_cast<std::size_t>(bl1 - bl0) + 1;
  const auto words = static_cast<std::size_t>((lattice.n_headings + 63) / 64);
  std::vector<std::uint64_t> marks(static_cast<std::size_t>(bk1 - bk0 + 1) * ny * words, 0);
  for (std::int32_t m = 0; m < lattice.n_headings; ++m) {
    const Disc& d = discs[static_cast<std::size_t>(m)];
    const std::uint64_t bit = std::uint64_t{1} << (m % 64);
    const auto word = static_cast<std::size_t>(m / 64);
    for (std::int32_t k = d.k0; k <= d.k1; ++k) {
      for (std::int32_t l = d.l0; l <= d.l1; ++l) {
        const double ex = lattice.X(k) - d.cx;
        const double ey = lattice.Y(l) - d.cy;
        const double r2 = ex * ex + ey * ey;
        if (r2 <= hi2 && r2 >= lo2) {
          marks[(static_cast<std::size_t>(k - bk0) * ny + (l - bl0)) * words + word] |= bit;
        }
      }
    }
  }
  for (std::int32_t k = bk0; k <= bk1; ++k) {
    for (std::int32_t l = bl0; l <= bl1; ++l) {
      const std::size_t cell = (static_cast<std::size_t>(k - bk0) * ny + (l - bl0)) * words;
      for (std::size_t w = 0; w < words; ++w) {
        std::uint64_t bits = marks[cell + w];
        while (bits != 0) {
          const int b = std::countr_zero(bits);
          bits &= bits - 1;
          out->push_back({k, l, static_cast<std::int32_t>(w * 64 + static_cast<std::size_t>(b))});
        }
      }
    }
  }
}

}  // namespace owb
