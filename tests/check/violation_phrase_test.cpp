// ViolationPhrase (problem/result.hpp): the one phrase for a violation in the planner's and the
// smoothing stage's messages.
#include <gtest/gtest.h>

#include "problem/result.hpp"

namespace owb {
namespace {

TEST(ViolationPhrase, GivesTheNumbersTheTimeAndTheDetail) {
  const Violation v{"tcp_position_between", 12.4, 0.02012857, 0.02, "interval 13"};
  EXPECT_EQ(ViolationPhrase(v),
            "tcp_position_between 0.0201286 (limit 0.02) at t = 12.4 s "
            "(interval 13)");
}

TEST(ViolationPhrase, AnExactTestHasNoNumbers) {
  const Violation v{"forbidden_path", 3.25, 0.0, 0.0, "interval 4"};
  EXPECT_EQ(ViolationPhrase(v), "forbidden_path at t = 3.25 s (interval 4)");
}

TEST(ViolationPhrase, NoDetailNoParentheses) {
  const Violation v{"shadow", 39.0, -0.05, 0.0, ""};
  EXPECT_EQ(ViolationPhrase(v), "shadow -0.05 (limit 0) at t = 39 s");
}

}  // namespace
}  // namespace owb
