// When Ipopt's restoration phase has stopped making progress (IpoptRunOptions::
// restoration_stall_iterations): the smoothing NLP is then locally infeasible near its start,
// and waiting for Ipopt's own verdict costs hundreds of iterations (docs/smoothing.md).
#pragma once

#include <algorithm>

namespace owb {

/// The relative drop of the constraint violation that counts as progress of the restoration
/// phase (IpoptRunOptions::restoration_stall_iterations).
inline constexpr double kRestorationProgress = 0.01;

/// Watches the restoration phase's best constraint violation (of the original problem) and the
/// iteration it was reached. A phase that leaves restoration starts afresh next time.
class RestorationStallWatch {
 public:
  /// `stall_iterations` ≤ 0: never a stall. `floor`: a best violation at or below it is never a
  /// stall (restoration then works on the filter's acceptance, not on feasibility: random sweep
  /// --wide seed 1367 was stopped at 3.5e-11 before the floor existed).
  RestorationStallWatch(int stall_iterations, double floor)
      : stall_iterations_(stall_iterations), floor_(floor) {}

  /// One Ipopt iteration: whether it is a restoration iteration, its number and the original
  /// problem's constraint violation. True when the phase has gone `stall_iterations` iterations
  /// since its violation last fell by kRestorationProgress (relative) and is above the floor.
  bool Stalled(bool restoration, int iter, double violation) {
    if (stall_iterations_ <= 0) return false;
    if (!restoration) {
      active_ = false;
      return false;
    }
    if (!active_ || violation < best_ * (1.0 - kRestorationProgress)) {
      active_ = true;
      best_ = violation;
      best_iter_ = iter;
      return false;
    }
    best_ = std::min(best_, violation);
    if (iter - best_iter_ < stall_iterations_) return false;
    return best_ > floor_;
  }

  /// The phase's best violation so far (meaningful once a restoration iteration was seen).
  [[nodiscard]] double best() const { return best_; }

 private:
  int stall_iterations_;
  double floor_;
  bool active_ = false;
  double best_ = 0.0;
  int best_iter_ = 0;
};

}  // namespace owb
