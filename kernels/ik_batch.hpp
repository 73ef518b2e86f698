// Batched q3-fixed IK: one waypoint (a flange pose in W) solved from many base poses into flat
// structure-of-arrays storage: the IK table the DP reads (problem.md §3, robot.md IK).
// Slot layout: pose p owns the slots [p·8, p·8 + 8); its count[p] first slots are filled with
// its solutions in ascending branch id. Fixed slots let disjoint pose ranges be solved in
// parallel without any synchronisation.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "kernels/arm_kinematics.hpp"

namespace owb::kern {

/// Where one waypoint is solved from: the flange pose in W and the arm mount in B.
struct IkBatchTask {
  Eigen::Matrix3d R_WF;
  Eigen::Vector3d p_WF;
  double q3 = 0.0;
  Eigen::Matrix3d R_BM = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_BM = Eigen::Vector3d::Zero();
};

/// Caller-owned output arrays, each of capacity n_poses·kMaxIkBranches (count: n_poses).
struct IkTableView {
  double* q[kArmDof] = {};         ///< q[j][slot]: joint j+1, rad
  std::uint8_t* branch = nullptr;  ///< branch id of each slot
  std::uint8_t* count = nullptr;   ///< solutions per pose
};

/// Solves poses [begin, end) of the base-pose arrays (x, y, h); writes their slots only.
/// With filter_limits only the solutions within the joint position limits are kept.
/// Returns the number of solutions written.
int SolveIkBatch(const SrsArm& arm, const IkBatchTask& task, const double* x, const double* y,
                 const double* h, int begin, int end, IkTableView out, bool filter_limits = true);

}  // namespace owb::kern
