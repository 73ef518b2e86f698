// problem.md §4 items 2 and 4, pose part: verdicts carried between layers (pose_verdicts.hpp).
#include "ddp/pose_verdicts.hpp"

#include <algorithm>

namespace owb {
namespace {

constexpr int kLookupGrain = 4096;

bool Before(const LatticePose& a, const LatticePose& b) {
  if (a.k != b.k) return a.k < b.k;
  if (a.l != b.l) return a.l < b.l;
  return a.m < b.m;
}

}  // namespace

void PoseVerdicts::Begin(const std::vector<LatticePose>& candidates, const Executor& exec) {
  now_.assign(candidates.size(), 0);
  if (prev_poses_.empty()) return;
  exec.For(0, static_cast<int>(candidates.size()), kLookupGrain, [&](int b, int e, int /*slot*/) {
    auto it = std::lower_bound(prev_poses_.begin(), prev_poses_.end(),
                               candidates[static_cast<std::size_t>(b)], Before);
    for (int p = b; p < e && it != prev_poses_.end(); ++p) {
      const LatticePose& c = candidates[static_cast<std::size_t>(p)];
      if (c.m < 0) continue;  // off-lattice start / goal: never reused
      while (it != prev_poses_.end() && Before(*it, c)) ++it;
      if (it != prev_poses_.end() && it->k == c.k && it->l == c.l && it->m == c.m) {
        now_[static_cast<std::size_t>(p)] =
            prev_[static_cast<std::size_t>(it - prev_poses_.begin())];
      }
    }
  });
}

PoseVerdict PoseVerdicts::Check(const NodeChecks& checks, int p, double x, double y, double h,
                                bool last_waypoint, NodeCheckData& data) {
  std::uint8_t& known = now_[static_cast<std::size_t>(p)];
  PoseVerdict v;
  if ((known & kKnown) != 0) {
    v.forbidden = (known & kForbidden) != 0;
    v.environment_hit = (known & kEnvironmentHit) != 0;
  } else {
    v = checks.CheckPoseStatic(x, y, h, data);
    known = static_cast<std::uint8_t>(kKnown | (v.forbidden ? kForbidden : 0) |
                                      (v.environment_hit ? kEnvironmentHit : 0));
  }
  if (!v.forbidden && last_waypoint) v.shadow_hit = checks.PoseShadowHit(x, y, h, data);
  return v;
}

void PoseVerdicts::End(const std::vector<LatticePose>& candidates) {
  prev_poses_ = candidates;
  prev_.swap(now_);
}

}  // namespace owb
