// Internals shared by the smoothing NLP's translation units (smoothing_nlp.cpp,
// smoothing_eval.cpp, smoothing_geometry.cpp): block and point records, quadrature, the
// chain rule. Not for use outside engine/src/smoothing/.
#pragma once

#include <array>
#include <memory>

#include "cost/trajectory_cost.hpp"
#include "parallel/executor.hpp"
#include "smoothing/smoothing_nlp.hpp"

namespace owb {
namespace smoothing_detail {
// Inequality limits are imposed this much (relative) inside, so that Ipopt's final constraint
// violation (≤ constr_viol_tol) cannot carry a trajectory over the limit rule of problem.md.
constexpr double kLimitSafety = 1e-7;
// The same for distances (m): collision margins and forbidden-area clearance.
constexpr double kGeometrySafety = 1e-7;
constexpr int kIntervalVars = 34;
constexpr int kBaseVars = 6;
constexpr int kWaypointBaseVars = 3;      // the base variables of one waypoint
constexpr int kBaseAccelerationVars = 9;  // the base variables of three consecutive waypoints

inline double Shrunk(double limit) { return limit * (1.0 - kLimitSafety); }

/// Calls f(i, slot) for i in [0, n) on the executor (slot: the worker, for per-thread scratch).
template <class F>
void ForEach(const Executor& ex, int n, const F& f) {
  ex.For(0, n, 1, [&](int begin, int end, int slot) {
    for (int i = begin; i < end; ++i) f(i, slot);
  });
}

inline Eigen::Vector3d VeeSkew(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

/// d(row)/d(interval variables) from d(row)/dq (10), through q = (base(z), spline(P)).
template <class P>
void ChainQ(const P& p, const double* dq, double* out) {
  for (int v = 0; v < 6; ++v) {
    out[v] = dq[0] * p.base.dq_dz(0, v) + dq[1] * p.base.dq_dz(1, v) + dq[2] * p.base.dq_dz(2, v);
  }
  for (int k = 0; k < 4; ++k) {
    for (int a = 0; a < 7; ++a) out[6 + 7 * k + a] = dq[3 + a] * p.basis.b[k];
  }
}

}  // namespace smoothing_detail

struct SmoothingNlp::Block {
  RowKind kind = RowKind::kWaypointPose;
  int interval = 1;
  int waypoint = 0;
  int row0 = 0;
  int rows = 0;
  int var0 = 0;
  int nvars = 0;
  int jac0 = 0;
  int aux0 = 0;
  int slack0 = -1;  ///< elastic TCP tolerance rows: the first slack, else -1
  double s = 0.0;
};

/// From this many intervals on, linear rows get their siblings' columns (PadLinearRow).
constexpr int kPadFromIntervals = 20;

struct SmoothingNlp::LinearRow {
  int row = 0;
  int nz0 = 0;
  int nnz = 0;    ///< entries of the row's pattern: its terms, then explicit zeros (PadLinearRow)
  int terms = 0;  ///< the first `terms` entries carry the row's coefficients
};

struct SmoothingNlp::PointEval {
  Q q{};
  Q qd{};
  Q qdd{};
  BaseSample base;
  CubicBspline::Basis basis;
  double t = 0.0;
};

}  // namespace owb
