// The smoothing stage's own verdict on its solution (problem.md §6: never report a
// constraint-breaking trajectory as a success): every §4 constraint and the task on the dense
// sampling of §6 (samples_per_interval; the TCP tolerance and the collision distances also on
// TcpValidationSamples, at least kTcpValidationFactor times as many and the checker's among
// them), with the limit rule of problem.md (v ≤ L·(1 + 1e-9) + 1e-12); the waypoint equalities
// to 1e-6.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "problem/problem.hpp"
#include "problem/result.hpp"
#include "smoothing/smoothing_nlp.hpp"

namespace owb {

/// The waypoint equalities must hold to this (m for positions, rad for angles).
inline constexpr double kWaypointTolerance = 1e-6;

struct ValidationReport {
  std::vector<Violation> violations;
  /// Geometry rows the NLP lacked where the validation found a violation or near-contact
  /// (to be added for a new solve round), sorted by (interval, sample).
  std::vector<GeometryRowSpec> missing_collision;
  std::vector<GeometryRowSpec> missing_forbidden;
  bool shadow_failed = false;  ///< the last waypoint's configuration casts a shadow
  /// With shadow_failed: the bodies that touch the ray ("chassis, wheel_fl") and the deepest
  /// one's penetration, m (empty and 0 when only the exact test saw the contact).
  std::string shadow_bodies;
  double shadow_depth = 0.0;
  /// Per interval (index = interval, 0 unused; empty when none): the largest TCP error over
  /// the validation's TCP samples divided by tcp_tolerance, for the intervals where it exceeds
  /// the tolerance.
  std::vector<double> tcp_excess;
  /// The intervals whose exact base path enters a forbidden area (sorted).
  std::vector<int> forbidden_path;
  /// Per collision row (interval, pair) that the NLP had: how far the pair came inside
  /// collision_margin, m, the deepest (between the row's samples, since the row holds the margin
  /// at those up to Ipopt's tolerance). Pairs without a row are in missing_collision.
  std::map<GeometryRowSpec, double> collision_shortfall;
};

/// TCP samples per interval of the validation: at least this many times the NLP's (its rows
/// hold the tolerance at the NLP's samples only), rounded up to a multiple of the checker's
/// samples per interval so that each of those is among them (TcpValidationSamples).
inline constexpr int kTcpValidationFactor = 4;

/// kTcpValidationFactor × nlp_samples rounded up to a multiple of the checker's default samples
/// per interval (CheckOptions::samples_per_interval, 20): 40 at the default 10 samples; 20 at
/// 2–5, where 4 × the NLP's samples missed most of the checker's (docs/smoothing.md).
int TcpValidationSamples(int nlp_samples);

/// "chassis 0.200 m inside the ray" for a report with shadow_bodies, else "".
std::string ShadowPhrase(const ValidationReport& report);

/// Checks the trajectory x of `nlp`. `geometry` names the collision model and forbidden map
/// (either may be null when the constraint is off or absent) and the rows the NLP had.
ValidationReport ValidateSmoothed(const Problem& problem, const SmoothingNlp& nlp,
                                  const std::vector<double>& x, const SmoothingGeometry& geometry);

}  // namespace owb
