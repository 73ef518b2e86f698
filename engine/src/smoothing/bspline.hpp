// The arm's trajectory class of problem.md §6: a clamped cubic B-spline whose breakpoints are the
// waypoint times t_0..t_{N-1}. Knot vector u = (t_0 ×4, t_1, .., t_{N-2}, t_{N-1} ×4), N + 2
// control points; on interval i ([t_{i-1}, t_i], i = 1..N-1) control points i-1..i+2 act.
// The derivative splines' control points (degree 2 and 1) are linear in the control points and
// bound the derivatives for all t (convex hull), which is how the stage imposes the velocity and
// acceleration limits.
#pragma once

#include <array>
#include <vector>

namespace owb {

class CubicBspline {
 public:
  /// `times`: strictly increasing breakpoints, at least 2.
  explicit CubicBspline(const std::vector<double>& times);

  [[nodiscard]] int ControlPointCount() const { return static_cast<int>(times_.size()) + 2; }
  [[nodiscard]] int IntervalCount() const { return static_cast<int>(times_.size()) - 1; }
  [[nodiscard]] const std::vector<double>& Times() const { return times_; }

  /// Basis values and first/second t-derivatives of the 4 control points (first_control(i) +
  /// 0..3) acting on interval i (1..N-1) at time t in that interval.
  struct Basis {
    std::array<double, 4> b{};
    std::array<double, 4> db{};
    std::array<double, 4> ddb{};
  };
  [[nodiscard]] static int FirstControl(int interval) { return interval - 1; }
  [[nodiscard]] Basis Evaluate(int interval, double t) const;
  /// The interval containing t (ties at a breakpoint go to the later interval, the last
  /// breakpoint to the last interval).
  [[nodiscard]] int IntervalOf(double t) const;

  /// First-derivative control point j (0..N): V_j = cv_[j]·(P_{j+1} - P_j).
  [[nodiscard]] double VelocityCoefficient(int j) const;
  /// Second-derivative control point j (0..N-1):
  /// A_j = ca_[j]·(V_{j+1} - V_j), the value of q̈ at t_j (the second derivative is piecewise
  /// linear, so these bounds are exact).
  [[nodiscard]] double AccelerationCoefficient(int j) const;

  /// Control points (one joint) interpolating values[i] at t_i with end derivatives d0, d1.
  [[nodiscard]] std::vector<double> Interpolate(const std::vector<double>& values, double d0,
                                                double d1) const;

 private:
  std::vector<double> times_;
  std::vector<double> knots_;
};

}  // namespace owb
