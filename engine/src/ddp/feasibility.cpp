// problem.md §4 items 1–5 (node constraints) and §5 (node cost σ·ζ_TV·w_i).
#include "ddp/feasibility.hpp"

#include <algorithm>
#include <cmath>

#include "cost/trajectory_cost.hpp"
#include "kernels/ik_batch.hpp"
#include "robot/robot_kinematics.hpp"

namespace owb {
namespace {

constexpr int kPoseGrain = 32;
constexpr int kCompactGrain = 1024;  // poses per compaction chunk

enum Count : int {
  kNoIk = 0,
  kJointLimits,
  kForbidden,
  kSelf,
  kEnvironment,
  kShadow,
  kFeasible,
};

// The flange pose in W that waypoint `i` asks for (the TCP pose minus the tool along its z):
// the IK's input, and the source of the node points that every IK solution reaches.
Eigen::Isometry3d FlangeTarget(const Problem& problem, int i) {
  const Waypoint& wp = problem.task.waypoints[i];
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
  X_WF.linear() = wp.quat.normalized().toRotationMatrix();
  X_WF.translation() = wp.p - problem.robot.tool_length * X_WF.linear().col(2);
  return X_WF;
}

}  // namespace

void SetCandidates(const Problem& problem, const Lattice& lattice, const LayerSpec& spec,
                   LayerScratch* s) {
  const Task& task = problem.task;
  const int n = static_cast<int>(task.waypoints.size());
  const std::optional<BasePose2>& fixed =
      spec.waypoint == 0 ? task.start_base
                         : (spec.waypoint == n - 1 ? task.goal_base : std::nullopt);
  s->candidates.clear();
  s->x.clear();
  s->y.clear();
  s->h.clear();
  if (fixed) {
    s->candidates.push_back({0, 0, -1});
    s->x.push_back(fixed->x);
    s->y.push_back(fixed->y);
    s->h.push_back(kern::WrapAngle(fixed->h));
  } else {
    EnumerateCandidates(problem, lattice, spec.waypoint, &s->candidates);
    for (const LatticePose& p : s->candidates) {
      s->x.push_back(lattice.X(p.k));
      s->y.push_back(lattice.Y(p.l));
      s->h.push_back(lattice.Heading(p.m));
    }
  }
  const std::size_t poses = s->candidates.size();
  const std::size_t slots = poses * kern::kMaxIkBranches;
  for (auto& v : s->q) v.resize(slots);
  s->branch.resize(slots);
  s->feasible.assign(slots, 0);
  s->count.assign(poses, 0);
  s->pose_cost.assign(poses, 0.0);
  s->pose_counts.assign(poses, {});
}

void SolveLayerIk(const Problem& problem, const LayerSpec& spec, const Executor& exec,
                  LayerScratch* s, const StopToken* stop) {
  const RobotModel& robot = problem.robot;
  const kern::SrsArm arm = robot.Arm();
  const Eigen::Isometry3d X_WF = FlangeTarget(problem, spec.waypoint);
  kern::IkBatchTask task;
  task.R_WF = X_WF.linear();
  task.p_WF = X_WF.translation();
  task.q3 = problem.task.waypoints[spec.waypoint].q3;
  task.R_BM = robot.X_BM.linear();
  task.p_BM = robot.X_BM.translation();
  kern::IkTableView view;
  for (int j = 0; j < kern::kArmDof; ++j) view.q[j] = s->q[j].data();
  view.branch = s->branch.data();
  view.count = s->count.data();
  const double* x = s->x.data();
  const double* y = s->y.data();
  const double* h = s->h.data();
  exec.For(0, static_cast<int>(s->candidates.size()), 4 * kPoseGrain,
           [&](int b, int e, int /*slot*/) {
             if (stop != nullptr && stop->StopRequested()) return;
             kern::SolveIkBatch(arm, task, x, y, h, b, e, view, /*filter_limits=*/false);
           });
}

void CheckLayerNodes(const Problem& problem, const NodeChecks& checks, const LayerSpec& spec,
                     const Executor& exec, LayerScratch* s, Layer* layer, LayerDiagnostics* diag,
                     const StopToken* stop) {
  const RobotModel& robot = problem.robot;
  const kern::SrsArm arm = robot.Arm();
  const ConstraintSwitches& on = problem.planner.constraints;
  const kern::JointBox limits(arm, problem.planner.joint_limit_margin);
  const double sigma = problem.planner.sigma;
  const bool shadow = spec.last && checks.shadow_active();
  const Eigen::Isometry3d X_BM = robot.X_BM;
  const Eigen::Vector3d p_MS(0.0, 0.0, arm.d_bs);
  constexpr int kMount = static_cast<int>(ArmPoint::kMount);
  constexpr int kShoulder = static_cast<int>(ArmPoint::kShoulder);
  constexpr int kElbow = static_cast<int>(ArmPoint::kElbow);
  constexpr int kWrist = static_cast<int>(ArmPoint::kWrist);
  constexpr int kFlange = static_cast<int>(ArmPoint::kFlange);
  constexpr int kTcp = static_cast<int>(ArmPoint::kTcp);
  // The waypoint's wrist centre, flange and TCP in W (the IK's input, SolveLayerIk), and the
  // points fixed in B.
  std::array<Eigen::Vector3d, kArmPointCount> task_W{};
  {
    const Eigen::Isometry3d X_WF = FlangeTarget(problem, spec.waypoint);
    task_W[kFlange] = X_WF.translation();
    task_W[kWrist] = task_W[kFlange] - arm.d_wf * X_WF.linear().col(2);
    task_W[kTcp] = problem.task.waypoints[spec.waypoint].p;
  }
  const Eigen::Vector3d p_BMount = X_BM.translation();
  const Eigen::Vector3d p_BS = X_BM * p_MS;

  s->verdicts.Begin(s->candidates, exec);
  exec.For(0, static_cast<int>(s->candidates.size()), kPoseGrain, [&](int b, int e, int slot) {
    NodeCheckData& data = s->check_data[static_cast<std::size_t>(slot)];
    for (int p = b; p < e; ++p) {
      // Every 4 poses, not once per 32-pose chunk: the chunks were the coarsest poll of the DDP.
      if (stop != nullptr && (p - b) % 4 == 0 && stop->StopRequested()) return;
      auto& counts = s->pose_counts[static_cast<std::size_t>(p)];
      const int n = s->count[p];
      if (n == 0) {
        counts[kNoIk] = 1;
        continue;
      }
      s->pose_cost[p] =
          sigma * TargetVisibility(robot, problem.environment.target, s->x[p], s->y[p], s->h[p]) *
          spec.weight;
      const int base = p * kern::kMaxIkBranches;
      std::array<bool, kern::kMaxIkBranches> alive{};
      int n_alive = 0;
      for (int k = 0; k < n; ++k) {
        kern::ArmQ q;
        for (int j = 0; j < kern::kArmDof; ++j) q[j] = s->q[j][base + k];
        alive[k] = !on.joint_limits || limits.Contains(q);
        if (alive[k]) {
          ++n_alive;
        } else {
          ++counts[kJointLimits];
        }
      }
      if (n_alive == 0) continue;
      const PoseVerdict pose =
          s->verdicts.Check(checks, p, s->x[p], s->y[p], s->h[p], spec.last, data);
      if (on.forbidden_areas && pose.forbidden) {
        counts[kForbidden] += n_alive;
        continue;
      }
      // The wrist centre, flange and TCP of every node of the pose are the waypoint's (its IK
      // solutions reach it), so only the elbow differs between the nodes: it needs q1 and q2.
      // FK of the whole chain would reproduce the same points to rounding (≈ 1e-16 m).
      const Eigen::Isometry3d X_WB = BasePose(s->x[p], s->y[p], s->h[p]);
      const Eigen::Isometry3d X_WM = X_WB * X_BM;
      const Eigen::Isometry3d X_BW = X_WB.inverse(Eigen::Isometry);
      std::array<Eigen::Vector3d, kArmPointCount> p_B;
      std::array<Eigen::Vector3d, kArmPointCount> p_W;
      p_B[kMount] = p_BMount;
      p_B[kShoulder] = p_BS;
      p_W[kMount] = X_WM.translation();
      p_W[kShoulder] = X_WM * p_MS;
      for (const int a : {kWrist, kFlange, kTcp}) {
        p_W[a] = task_W[a];
        p_B[a] = X_BW * task_W[a];
      }
      for (int k = 0; k < n; ++k) {
        if (!alive[k]) continue;
        const double q1 = s->q[0][base + k];
        const double q2 = s->q[1][base + k];
        const double s2 = std::sin(q2);
        const Eigen::Vector3d p_ME =
            p_MS + arm.d_se * Eigen::Vector3d(std::cos(q1) * s2, std::sin(q1) * s2, std::cos(q2));
        p_B[kElbow] = X_BM * p_ME;
        p_W[kElbow] = X_WM * p_ME;
        if (on.self_collision && checks.SelfCollides(p_B, data)) {
          ++counts[kSelf];
          continue;
        }
        if (on.environment_collision &&
            (pose.environment_hit || checks.ArmEnvironmentCollides(p_W, data))) {
          ++counts[kEnvironment];
          continue;
        }
        if (shadow && (pose.shadow_hit || checks.ArmShadows(p_W, data))) {
          ++counts[kShadow];
          continue;
        }
        s->feasible[base + k] = 1;
        ++counts[kFeasible];
      }
    }
  });
  s->verdicts.End(s->candidates);

  if (stop != nullptr && stop->StopRequested()) {
    // The counts are incomplete: no layer, and the caller reports the stop.
    *diag = LayerDiagnostics{};
    diag->waypoint = spec.waypoint;
    layer->waypoint = spec.waypoint;
    layer->Resize(0);
    layer->poses = LayerPoses{};
    return;
  }

  // Compaction: poses with a feasible node, nodes in (k, l, m, b) order. Chunks of poses count
  // their nodes in parallel, an exclusive prefix over the chunks gives each its offsets, and the
  // chunks copy in parallel (integer counts: the same layer for any thread count).
  const int n_cand = static_cast<int>(s->candidates.size());
  const int n_chunks = (n_cand + kCompactGrain - 1) / kCompactGrain;
  std::vector<std::array<std::int64_t, 9>> chunk(static_cast<std::size_t>(n_chunks));
  exec.For(0, n_chunks, 1, [&](int cb, int ce, int /*slot*/) {
    for (int c = cb; c < ce; ++c) {
      auto& t = chunk[static_cast<std::size_t>(c)];
      t.fill(0);
      const int p1 = std::min(n_cand, (c + 1) * kCompactGrain);
      for (int p = c * kCompactGrain; p < p1; ++p) {
        const auto& n = s->pose_counts[static_cast<std::size_t>(p)];
        t[0] += n[kNoIk] != 0 ? 1 : s->count[p];
        for (int k = kNoIk; k <= kFeasible; ++k) t[1 + k] += n[k];
        t[8] += n[kFeasible] > 0 ? 1 : 0;
      }
    }
  });
  *diag = LayerDiagnostics{};
  diag->waypoint = spec.waypoint;
  std::vector<std::int32_t> node_at(static_cast<std::size_t>(n_chunks));
  std::vector<std::int32_t> pose_at(static_cast<std::size_t>(n_chunks));
  std::int64_t n_nodes = 0;
  std::int64_t n_poses = 0;
  for (int c = 0; c < n_chunks; ++c) {
    const auto& t = chunk[static_cast<std::size_t>(c)];
    node_at[static_cast<std::size_t>(c)] = static_cast<std::int32_t>(n_nodes);
    pose_at[static_cast<std::size_t>(c)] = static_cast<std::int32_t>(n_poses);
    diag->candidates += t[0];
    diag->no_ik += t[1 + kNoIk];
    diag->joint_limits += t[1 + kJointLimits];
    diag->forbidden_area += t[1 + kForbidden];
    diag->self_collision += t[1 + kSelf];
    diag->environment_collision += t[1 + kEnvironment];
    diag->shadow += t[1 + kShadow];
    diag->feasible += t[1 + kFeasible];
    n_nodes += t[1 + kFeasible];
    n_poses += t[8];
  }
  layer->waypoint = spec.waypoint;
  layer->Resize(static_cast<int>(n_nodes));
  LayerPoses& poses = layer->poses;
  const auto np = static_cast<std::size_t>(n_poses);
  poses.lattice.resize(np);
  poses.x.resize(np);
  poses.y.resize(np);
  poses.h.resize(np);
  poses.first.resize(np + 1);
  poses.first[np] = static_cast<std::int32_t>(n_nodes);
  exec.For(0, n_chunks, 1, [&](int cb, int ce, int /*slot*/) {
    for (int c = cb; c < ce; ++c) {
      std::int32_t node = node_at[static_cast<std::size_t>(c)];
      auto pose_index = static_cast<std::size_t>(pose_at[static_cast<std::size_t>(c)]);
      const int p1 = std::min(n_cand, (c + 1) * kCompactGrain);
      for (int p = c * kCompactGrain; p < p1; ++p) {
        if (s->pose_counts[static_cast<std::size_t>(p)][kFeasible] == 0) continue;
        poses.lattice[pose_index] = s->candidates[static_cast<std::size_t>(p)];
        poses.x[pose_index] = s->x[p];
        poses.y[pose_index] = s->y[p];
        poses.h[pose_index] = s->h[p];
        poses.first[pose_index] = node;
        const std::size_t base = static_cast<std::size_t>(p) * kern::kMaxIkBranches;
        for (int k = 0; k < s->count[p]; ++k) {
          if (!s->feasible[base + k]) continue;
          layer->pose[node] = static_cast<std::int32_t>(pose_index);
          layer->branch[node] = s->branch[base + k];
          for (int j = 0; j < kern::kArmDof; ++j) layer->q[j][node] = s->q[j][base + k];
          layer->node_cost[node] = s->pose_cost[p];
          ++node;
        }
        ++pose_index;
      }
    }
  });
}

}  // namespace owb
