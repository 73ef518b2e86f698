// Finite-difference Hessian of the smoothing NLP's Lagrangian with a colouring that exploits
// its banded structure (see smoothing_hessian.hpp).
#include "smoothing/smoothing_hessian.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace owb {

namespace {
constexpr int kGroupPeriod = 7;  // an interval's variables span 4 consecutive groups
constexpr int kPerGroup = 10;    // 3 base + 7 joint coordinates
constexpr int kIntervalVars = 34;
}  // namespace

FdHessian::FdHessian(const SmoothingNlp& nlp) : nlp_(nlp) {
  const int n = nlp.VariableCount();
  const int nwp = nlp.WaypointCount();
  color_.resize(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    int group = 0;
    int local = 0;
    if (v < 3 * nwp) {
      group = v / 3;
      local = v % 3;
    } else {
      group = (v - 3 * nwp) / 7;
      local = 3 + (v - 3 * nwp) % 7;
    }
    color_[v] = (group % kGroupPeriod) * kPerGroup + local;
  }
  by_color_.resize(static_cast<std::size_t>(kGroupPeriod) * kPerGroup);
  for (int v = 0; v < n; ++v) by_color_[color_[v]].push_back(v);
  std::set<std::pair<int, int>> entries;
  std::array<int, kIntervalVars> vars{};
  for (int i = 1; i < nwp; ++i) {
    nlp.IntervalVariables(i, vars.data());
    for (int a : vars) {
      for (int b : vars) {
        if (a >= b) entries.emplace(a, b);
      }
    }
  }
  for (const auto& [r, c] : entries) {
    rows_.push_back(r);
    cols_.push_back(c);
  }
  jac_rows_.resize(static_cast<std::size_t>(nlp.JacobianNonzeros()));
  jac_cols_.resize(jac_rows_.size());
  nlp.JacobianStructure(jac_rows_.data(), jac_cols_.data());
  jac_.resize(jac_rows_.size());
  grad_f_.resize(static_cast<std::size_t>(n));
}

void FdHessian::Structure(int* rows, int* cols) const {
  std::copy(rows_.begin(), rows_.end(), rows);
  std::copy(cols_.begin(), cols_.end(), cols);
}

void FdHessian::LagrangianGradient(const double* x, double obj_factor, const double* lambda,
                                   std::vector<double>* out) {
  nlp_.ObjectiveGradient(x, grad_f_.data());
  nlp_.JacobianValues(x, jac_.data());
  out->assign(grad_f_.size(), 0.0);
  for (std::size_t v = 0; v < grad_f_.size(); ++v) (*out)[v] = obj_factor * grad_f_[v];
  for (std::size_t k = 0; k < jac_.size(); ++k) {
    (*out)[jac_cols_[k]] += lambda[jac_rows_[k]] * jac_[k];
  }
}

bool FdHessian::Values(const double* x, double obj_factor, const double* lambda, double* values,
                       const std::function<bool()>& stop) {
  const int n = nlp_.VariableCount();
  LagrangianGradient(x, obj_factor, lambda, &base_);
  xp_.assign(x, x + n);
  // One gradient difference per colour; the entry (r, c) is colour(c)'s difference at row r.
  diff_.resize(by_color_.size());
  step_.assign(static_cast<std::size_t>(n), 0.0);
  auto& diff = diff_;
  auto& step = step_;
  for (std::size_t c = 0; c < by_color_.size(); ++c) {
    if (by_color_[c].empty()) continue;
    if (stop && stop()) return false;
    for (int v : by_color_[c]) {
      step[v] = 1e-7 * std::max(1.0, std::abs(x[v]));
      xp_[v] = x[v] + step[v];
    }
    LagrangianGradient(xp_.data(), obj_factor, lambda, &pert_);
    for (int v : by_color_[c]) xp_[v] = x[v];
    diff[c].resize(static_cast<std::size_t>(n));
    for (int r = 0; r < n; ++r) diff[c][r] = pert_[r] - base_[r];
  }
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const int r = rows_[k];
    const int c = cols_[k];
    // Symmetrise: both one-sided estimates of the entry.
    const double h_rc = diff[color_[c]][r] / step[c];
    const double h_cr = diff[color_[r]][c] / step[r];
    values[k] = 0.5 * (h_rc + h_cr);
  }
  return true;
}

}  // namespace owb
