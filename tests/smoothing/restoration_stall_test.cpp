// RestorationStallWatch (smoothing/restoration_stall.hpp) on hand-made sequences of Ipopt
// iterations: progress restarts the count, a phase left and entered again starts afresh, and a
// violation at or below the floor (the constraint tolerance) is never a stall.
#include "smoothing/restoration_stall.hpp"

#include <gtest/gtest.h>

namespace owb {
namespace {

constexpr int kStall = 5;
constexpr double kFloor = 1e-9;

// Feeds iterations first..last (inclusive) of one violation; returns the first that stalls, or -1.
int Feed(RestorationStallWatch* w, bool restoration, int first, int last, double violation) {
  for (int it = first; it <= last; ++it) {
    if (w->Stalled(restoration, it, violation)) return it;
  }
  return -1;
}

TEST(RestorationStall, FlatViolationStallsAfterTheStallIterations) {
  RestorationStallWatch w(kStall, kFloor);
  EXPECT_EQ(Feed(&w, false, 0, 9, 0.5), -1) << "no stall outside the restoration phase";
  // The phase starts at 10 with 0.2: a stall when 10 + kStall is reached without progress.
  EXPECT_EQ(Feed(&w, true, 10, 30, 0.2), 10 + kStall);
  EXPECT_DOUBLE_EQ(w.best(), 0.2);
}

TEST(RestorationStall, ProgressOfMoreThanOnePercentRestartsTheCount) {
  RestorationStallWatch w(kStall, kFloor);
  EXPECT_EQ(Feed(&w, true, 0, 3, 1.0), -1);
  // 0.98 is more than 1 % below 1.0: the count starts again at 4.
  EXPECT_FALSE(w.Stalled(true, 4, 0.98));
  EXPECT_EQ(Feed(&w, true, 5, 20, 0.98), 4 + kStall);
}

TEST(RestorationStall, ProgressOfLessThanOnePercentKeepsTheCount) {
  RestorationStallWatch w(kStall, kFloor);
  EXPECT_EQ(Feed(&w, true, 0, 3, 1.0), -1);
  // 0.995 is less than 1 % below 1.0: it lowers the best but the count runs on from 0.
  EXPECT_FALSE(w.Stalled(true, 4, 0.995));
  EXPECT_DOUBLE_EQ(w.best(), 0.995);
  EXPECT_EQ(Feed(&w, true, 5, 20, 0.995), kStall);
}

TEST(RestorationStall, LeavingTheRestorationPhaseStartsAfresh) {
  RestorationStallWatch w(kStall, kFloor);
  EXPECT_EQ(Feed(&w, true, 0, kStall - 1, 0.3), -1);
  EXPECT_FALSE(w.Stalled(false, kStall, 0.3));  // back in the regular phase
  // A new phase at 20 with a worse violation: its own count, from 20.
  EXPECT_EQ(Feed(&w, true, 20, 40, 0.4), 20 + kStall);
  EXPECT_DOUBLE_EQ(w.best(), 0.4);
}

TEST(RestorationStall, ViolationWithinTheFloorIsNeverAStall) {
  RestorationStallWatch at(kStall, kFloor);
  EXPECT_EQ(Feed(&at, true, 0, 100, kFloor), -1);
  RestorationStallWatch below(kStall, kFloor);
  EXPECT_EQ(Feed(&below, true, 0, 100, 3.5e-11), -1);
  RestorationStallWatch above(kStall, kFloor);
  EXPECT_EQ(Feed(&above, true, 0, 100, 2.0 * kFloor), kStall);
}

TEST(RestorationStall, NonPositiveStallIterationsNeverStall) {
  RestorationStallWatch off(0, kFloor);
  EXPECT_EQ(Feed(&off, true, 0, 1000, 0.7), -1);
}

}  // namespace
}  // namespace owb
