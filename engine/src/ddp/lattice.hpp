// The lattice of base poses (problem.md §3) and the base motion model between two poses
// (problem.md §4 items 8, 9). Vocabulary of the DP, defined once here:
//   waypoint i     — a task sample at t_i;
//   layer          — the candidate nodes of one waypoint;
//   lattice pose   — (k, l, m): x = k·Δx, y = l·Δy, h = wrap(m·2π/N_h), anchored at the origin;
//   node           — (waypoint i, pose, IK branch b);
//   transition     — a (source node in layer i-1, target node in layer i) pair;
//   predecessor    — the source node of the best transition into a node;
//   move / stencil — a pose displacement (dk, dl, m_src → m_dst) the base model admits.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "parallel/stop_token.hpp"
#include "problem/problem.hpp"
#include "problem/result.hpp"

namespace owb {

struct LatticePose {
  std::int32_t k = 0;
  std::int32_t l = 0;
  std::int32_t m = 0;  ///< heading index, 0..N_h-1
};

/// Geometry of the lattice: steps, headings, region.
struct Lattice {
  double dx = 0.1;  ///< m (Δx = Δy)
  int n_headings = 31;
  double heading_step = 0.0;                                  ///< 2π/N_h, rad
  std::array<double, 4> region{};                             ///< x_min, x_max, y_min, y_max (m)
  std::int32_t k_min = 0, k_max = -1, l_min = 0, l_max = -1;  ///< lattice indices in the region

  [[nodiscard]] double X(std::int32_t k) const { return k * dx; }
  [[nodiscard]] double Y(std::int32_t l) const { return l * dx; }
  [[nodiscard]] double Heading(std::int32_t m) const;
};

Lattice MakeLattice(const Problem& problem);

/// A base move over one interval of length dt, and what it costs and needs.
struct BaseMove {
  bool admissible = false;
  BaseMotionKind kind = BaseMotionKind::kStay;
  double dx = 0.0, dy = 0.0, dh = 0.0;  ///< displacement, dh wrapped to (-π, π]
  double path_length = 0.0;             ///< m
  double snv = 0.0;  ///< (dx² + dy² + dh²)/dt: the base's share of ζ_SNV·Δt
  /// Signed path speed, m/s: path_length/dt, negative when the displacement's part along the
  /// reference heading h_r (h0, or h0 + δ on arcs; problem.md §4 item 9) is negative. Base
  /// accelerations are differences of these: reversing at speed v changes it by 2v.
  double speed = 0.0;
};

/// What limits the base between two waypoints (from the problem's switches and settings).
struct BaseRules {
  BaseMotion model = BaseMotion::kTurnInPlace;
  bool base_limits = true;
  bool rolling = true;
  bool allow_reverse = true;
  double rolling_tolerance = 0.05;  ///< m
  double v_max = 0.3;               ///< m/s
  double omega_max = 0.6;           ///< rad/s
};
BaseRules MakeBaseRules(const Problem& problem);

/// The move from (x0, y0, h0) to (x1, y1, h1) in dt (problem.md §4 items 8, 9). With rolling off
/// the base is holonomic (any translation and rotation together); with base_limits off there is
/// no speed or turn-rate bound.
BaseMove EvaluateMove(const BaseRules& rules, double x0, double y0, double h0, double x1, double y1,
                      double h1, double dt);

/// One entry of the stencil into a target heading: the source pose is
/// (k - dk, l - dl, m_src) for a target (k, l, m_dst).
struct StencilEntry {
  std::int32_t dk = 0;
  std::int32_t dl = 0;
  std::int32_t m_src = 0;
  BaseMotionKind kind = BaseMotionKind::kStay;
  double snv = 0.0;          ///< base share of ζ_SNV·Δt
  double path_length = 0.0;  ///< m
  double speed = 0.0;        ///< BaseMove::speed, signed (base acceleration checks)
  double rate = 0.0;         ///< dh / dt
};

/// For each target heading m_dst, every admissible lattice move into it, ordered by
/// (dk, dl, m_src). Built once per distinct interval length dt.
struct Stencil {
  double dt = 0.0;
  std::vector<std::vector<StencilEntry>> into;  ///< into[m_dst]
  bool dense = false;  ///< no bound on the displacement (base_limits off): every pose pair
  [[nodiscard]] std::size_t MaxEntries() const;
};
/// With `stop`, polled once per (target heading, dk) row: after a stop the stencil is incomplete
/// and the caller must not use it.
Stencil BuildStencil(const Lattice& lattice, const BaseRules& rules, double dt,
                     const StopToken* stop = nullptr);

/// The largest |dk| (and |dl|) of a stencil move over dt: floor(v_max·dt/Δx), clamped in double
/// to the region's index span (no move between two cells of the region is longer; a huge v_max
/// or dt, or a tiny Δx, would overflow int32). 0 for an empty region.
std::int32_t StencilRadius(const Lattice& lattice, const BaseRules& rules, double dt);

/// An upper bound of the entries of BuildStencil(lattice, rules, dt), without building it (the
/// memory estimate): N_h·(N_h + (2r+1)²) for rolling turn_in_place moves (a translation keeps
/// the heading), N_h²·(2r+1)² otherwise; 0 when dense. Saturates at INT64_MAX / 2.
std::int64_t StencilEntriesBound(const Lattice& lattice, const BaseRules& rules, double dt);

/// Candidate poses of one waypoint: lattice poses in the region from which the wrist centre of
/// the waypoint is in the arm's reach annulus (a necessary condition for IK), in (k, l, m) order.
void EnumerateCandidates(const Problem& problem, const Lattice& lattice, int waypoint,
                         std::vector<LatticePose>* out);

}  // namespace owb
