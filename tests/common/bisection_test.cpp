// The one bisection for a sign change (src/common/bisection.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/bisection.hpp"

namespace sitfly {
namespace {

TEST(Bisection, FindsTheRootFromEitherSign) {
  const auto falling = [](double x) { return std::cos(x); };  // + at 1, - at 2
  const auto rising = [](double x) { return -std::cos(x); };  // - at 1, + at 2
  EXPECT_NEAR(bisect_sign_change(falling, 1.0, 2.0), std::numbers::pi / 2, 1e-13);
  EXPECT_NEAR(bisect_sign_change(rising, 1.0, 2.0), std::numbers::pi / 2, 1e-13);
}

TEST(Bisection, StopsAtTheToleranceOrTheIterationLimit) {
  int calls = 0;
  const auto line = [&](double x) {
    ++calls;
    return 0.3 - x;
  };
  // Two halvings of [0, 1]: [0, 0.5] then [0.25, 0.5]; midpoint 0.375.
  EXPECT_DOUBLE_EQ(bisect_sign_change(line, 0.0, 1.0, 1e-13, 2), 0.375);
  EXPECT_EQ(calls, 3);  // f(lo) once, then one value per halving
  // A tolerance of 0.3 stops after two halvings as well (width 0.25 <= 0.3).
  EXPECT_DOUBLE_EQ(bisect_sign_change(line, 0.0, 1.0, 0.3), 0.375);
}

TEST(Bisection, ZeroAtTheUpperEndIsTheNonPositiveSide) {
  // f(hi) = 0 counts as the "<= 0" side: the bracket closes onto hi.
  const auto f = [](double x) { return 1.0 - x; };
  EXPECT_NEAR(bisect_sign_change(f, 0.0, 1.0), 1.0, 1e-13);
}

}  // namespace
}  // namespace sitfly
