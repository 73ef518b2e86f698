// Clamped cubic B-spline on the waypoint times (problem.md §6). Basis functions and their
// derivatives by the Cox–de Boor recursion (Piegl & Tiller, The NURBS Book, A2.3).
#include "smoothing/bspline.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <stdexcept>

namespace owb {

namespace {
constexpr int kDegree = 3;
}  // namespace

CubicBspline::CubicBspline(const std::vector<double>& times) : times_(times) {
  if (times_.size() < 2) throw std::invalid_argument("CubicBspline: needs at least 2 times");
  const int n = static_cast<int>(times_.size());
  knots_.resize(static_cast<std::size_t>(n) + 6);
  for (int j = 0; j < n + 6; ++j) knots_[j] = times_[std::clamp(j - 3, 0, n - 1)];
}

int CubicBspline::IntervalOf(double t) const {
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const int i = static_cast<int>(it - times_.begin());
  return std::clamp(i, 1, IntervalCount());
}

CubicBspline::Basis CubicBspline::Evaluate(int interval, double t) const {
  const int span = interval + 2;  // knots_[span] = t_{i-1}, knots_[span + 1] = t_i
  const double* u = knots_.data();
  double ndu[4][4];
  double left[4];
  double right[4];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= kDegree; ++j) {
    left[j] = t - u[span + 1 - j];
    right[j] = u[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  double ders[3][4];
  for (int j = 0; j <= kDegree; ++j) ders[0][j] = ndu[j][kDegree];
  double a[2][4];
  for (int r = 0; r <= kDegree; ++r) {
    int s1 = 0;
    int s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= 2; ++k) {
      double d = 0.0;
      const int rk = r - k;
      const int pk = kDegree - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : kDegree - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      std::swap(s1, s2);
    }
  }
  Basis out;
  for (int j = 0; j <= kDegree; ++j) {
    out.b[j] = ders[0][j];
    out.db[j] = ders[1][j] * kDegree;
    out.ddb[j] = ders[2][j] * kDegree * (kDegree - 1);
  }
  return out;
}

double CubicBspline::VelocityCoefficient(int j) const {
  return kDegree / (knots_[j + 4] - knots_[j + 1]);
}

double CubicBspline::AccelerationCoefficient(int j) const {
  return (kDegree - 1) / (knots_[j + 4] - knots_[j + 2]);
}

std::vector<double> CubicBspline::Interpolate(const std::vector<double>& values, double d0,
                                              double d1) const {
  const int n = static_cast<int>(times_.size());
  const int m = n + 2;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs(m);
  // Row 0: derivative at t_0; rows 1..n: values; row n+1: derivative at t_{N-1}.
  const Basis first = Evaluate(1, times_.front());
  const Basis last = Evaluate(IntervalCount(), times_.back());
  for (int k = 0; k < 4; ++k) {
    entries.emplace_back(0, k, first.db[k]);
    entries.emplace_back(n + 1, FirstControl(IntervalCount()) + k, last.db[k]);
  }
  rhs[0] = d0;
  rhs[n + 1] = d1;
  for (int i = 0; i < n; ++i) {
    const int interval = std::max(1, i);
    const Basis b = Evaluate(interval, times_[i]);
    for (int k = 0; k < 4; ++k) {
      if (b.b[k] != 0.0) entries.emplace_back(i + 1, FirstControl(interval) + k, b.b[k]);
    }
    rhs[i + 1] = values[i];
  }
  Eigen::SparseMatrix<double> a(m, m);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(a);
  const Eigen::VectorXd x = lu.solve(rhs);
  return {x.data(), x.data() + m};
}

}  // namespace owb
