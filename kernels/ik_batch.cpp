#include "kernels/ik_batch.hpp"

#include <cmath>

namespace owb::kern {

int SolveIkBatch(const SrsArm& arm, const IkBatchTask& task, const double* x, const double* y,
                 const double* h, int begin, int end, IkTableView out, bool filter_limits) {
  const Eigen::Matrix3d R_MB = task.R_BM.transpose();
  int written = 0;
  IkSolutions sol;
  for (int p = begin; p < end; ++p) {
    const double c = std::cos(h[p]);
    const double s = std::sin(h[p]);
    Eigen::Matrix3d R_BW;
    R_BW << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
    const Eigen::Vector3d d = task.p_WF - Eigen::Vector3d(x[p], y[p], 0.0);
    const Eigen::Matrix3d R_MF = R_MB * (R_BW * task.R_WF);
    const Eigen::Vector3d p_MF = R_MB * (R_BW * d - task.p_BM);
    const int n = SolveIkFixedQ3(arm, R_MF, p_MF, task.q3, filter_limits, &sol);
    const int base = p * kMaxIkBranches;
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < kArmDof; ++j) out.q[j][base + k] = sol.q[k][j];
      out.branch[base + k] = sol.branch[k];
    }
    out.count[p] = static_cast<std::uint8_t>(n);
    written += n;
  }
  return written;
}

}  // namespace owb::kern
