// The documented alternative to Ipopt's limited-memory Hessian (docs/smoothing.md): the
// Hessian of the Lagrangian by forward differences of its exact gradient ∇f·σ_f + Jᵀλ.
// Every nonlinear term of the NLP depends only on the 34 variables of one interval, so the
// Hessian is banded; variables are grouped by colour (waypoint group mod 7, coordinate) so
// that no two variables of one colour share an interval, and one gradient difference per
// colour (70 in all, independent of N) recovers every entry exactly up to the difference error.
#pragma once

#include <functional>
#include <vector>

#include "smoothing/smoothing_nlp.hpp"

namespace owb {

class FdHessian {
 public:
  explicit FdHessian(const SmoothingNlp& nlp);
  [[nodiscard]] int Nonzeros() const { return static_cast<int>(rows_.size()); }
  /// Lower triangle (row ≥ column), C indexing.
  void Structure(int* rows, int* cols) const;
  /// σ_f ∇²f + Σ λ_r ∇²g_r at x. `stop` (may be empty) is asked before each of the 70 gradient
  /// differences; when it returns true the evaluation ends there and Values returns false
  /// (cancellation and time limits within one gradient evaluation, not one Hessian).
  bool Values(const double* x, double obj_factor, const double* lambda, double* values,
              const std::function<bool()>& stop = {});

 private:
  void LagrangianGradient(const double* x, double obj_factor, const double* lambda,
                          std::vector<double>* out);

  const SmoothingNlp& nlp_;
  std::vector<int> rows_, cols_;
  std::vector<int> color_;                  // per variable
  std::vector<std::vector<int>> by_color_;  // variables of each colour
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<double> jac_, grad_f_, base_, pert_, xp_, step_;
  std::vector<std::vector<double>> diff_;
};

}  // namespace owb
