// The clamped cubic B-spline of problem.md §6: partition of unity, derivatives, interpolation,
// and the convex-hull bounds of its derivative control points.
#include "smoothing/bspline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace owb {
namespace {

const std::vector<double> kTimes = {0.0, 0.7, 1.5, 2.0, 3.2, 4.0};

double Value(const CubicBspline& s, const std::vector<double>& cp, double t, int order) {
  const int i = s.IntervalOf(t);
  const CubicBspline::Basis b = s.Evaluate(i, t);
  double v = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double w = order == 0 ? b.b[k] : order == 1 ? b.db[k] : b.ddb[k];
    v += w * cp[CubicBspline::FirstControl(i) + k];
  }
  return v;
}

TEST(CubicBspline, PartitionOfUnityAndDerivatives) {
  const CubicBspline s(kTimes);
  EXPECT_EQ(s.ControlPointCount(), 8);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> cp(8);
  for (double& c : cp) c = u(rng);
  for (double t = 0.0; t <= 4.0; t += 0.05) {
    const CubicBspline::Basis b = s.Evaluate(s.IntervalOf(t), t);
    EXPECT_NEAR(b.b[0] + b.b[1] + b.b[2] + b.b[3], 1.0, 1e-14);
    EXPECT_NEAR(b.db[0] + b.db[1] + b.db[2] + b.db[3], 0.0, 1e-12);
    const double h = 1e-6;
    const bool near_knot =
        std::any_of(kTimes.begin(), kTimes.end(), [&](double k) { return std::abs(t - k) < 1e-3; });
    if (!near_knot) {
      EXPECT_NEAR(Value(s, cp, t, 1), (Value(s, cp, t + h, 0) - Value(s, cp, t - h, 0)) / (2 * h),
                  1e-7);
      EXPECT_NEAR(Value(s, cp, t, 2), (Value(s, cp, t + h, 1) - Value(s, cp, t - h, 1)) / (2 * h),
                  1e-6);
    }
  }
  // Clamped: the ends are the first and last control points.
  EXPECT_NEAR(Value(s, cp, 0.0, 0), cp.front(), 1e-15);
  EXPECT_NEAR(Value(s, cp, 4.0, 0), cp.back(), 1e-15);
}

TEST(CubicBspline, InterpolatesWithEndDerivatives) {
  const CubicBspline s(kTimes);
  const std::vector<double> v = {0.1, -0.3, 0.5, 0.2, 0.9, -0.4};
  const std::vector<double> cp = s.Interpolate(v, 0.25, -0.5);
  for (std::size_t i = 0; i < kTimes.size(); ++i)
    EXPECT_NEAR(Value(s, cp, kTimes[i], 0), v[i], 1e-12);
  EXPECT_NEAR(Value(s, cp, 0.0, 1), 0.25, 1e-12);
  EXPECT_NEAR(Value(s, cp, 4.0, 1), -0.5, 1e-12);
}

TEST(CubicBspline, DerivativeControlPointsBoundTheDerivatives) {
  const CubicBspline s(kTimes);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> cp(8);
  for (double& c : cp) c = u(rng);
  double vmax = 0.0;
  for (int j = 0; j + 1 < 8; ++j)
    vmax = std::max(vmax, std::abs(s.VelocityCoefficient(j) * (cp[j + 1] - cp[j])));
  double amax = 0.0;
  for (int j = 0; j + 2 < 8; ++j) {
    const double v0 = s.VelocityCoefficient(j) * (cp[j + 1] - cp[j]);
    const double v1 = s.VelocityCoefficient(j + 1) * (cp[j + 2] - cp[j + 1]);
    amax = std::max(amax, std::abs(s.AccelerationCoefficient(j) * (v1 - v0)));
  }
  double seen_v = 0.0;
  double seen_a = 0.0;
  for (double t = 0.0; t <= 4.0; t += 1e-3) {
    seen_v = std::max(seen_v, std::abs(Value(s, cp, t, 1)));
    seen_a = std::max(seen_a, std::abs(Value(s, cp, t, 2)));
  }
  EXPECT_LE(seen_v, vmax + 1e-12);
  EXPECT_LE(seen_a, amax + 1e-9);
  // The acceleration is piecewise linear: its control points are its values at the knots.
  EXPECT_NEAR(seen_a, amax, 1e-9);
}

}  // namespace
}  // namespace owb
