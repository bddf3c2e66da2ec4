// Tests of the Student-t coverage factor (src/common/student_t.hpp) against tabulated
// values (Abramowitz & Stegun table 26.10; any statistics table gives 4 digits).
#include <cmath>

#include <gtest/gtest.h>

#include "common/student_t.hpp"

namespace sitfly {
namespace {

TEST(StudentT, MatchesTheTables) {
  EXPECT_NEAR(student_t_coverage_factor(5.0), 2.5706, 5e-5);
  EXPECT_NEAR(student_t_coverage_factor(10.0), 2.2281, 5e-5);
  EXPECT_NEAR(student_t_coverage_factor(30.0), 2.0423, 5e-5);
  EXPECT_NEAR(student_t_coverage_factor(5.0, 0.99), 4.0321, 5e-5);
  // To the digits of the solve: bisection of the closed-form distribution functions of
  // odd and even nu (A&S 26.7.3, 26.7.4) in double precision.
  EXPECT_NEAR(student_t_coverage_factor(5.0), 2.570581835636314, 1e-13);
  EXPECT_NEAR(student_t_coverage_factor(10.0), 2.2281388519862735, 1e-13);
  EXPECT_NEAR(student_t_coverage_factor(12.0), 2.1788128296672284, 1e-13);
}

TEST(StudentT, ClosedFormsAndTheNormalLimit) {
  // nu = 1 (Cauchy): k = tan(pi p / 2); nu = 2: k = p sqrt(2 / (1 - p^2)).
  for (const double p : {0.5, 0.9, 0.95, 0.99}) {
    EXPECT_NEAR(student_t_coverage_factor(1.0, p), std::tan(M_PI * p / 2.0), 1e-10) << p;
    EXPECT_NEAR(student_t_coverage_factor(2.0, p), p * std::sqrt(2.0 / (1.0 - p * p)), 1e-11) << p;
  }
  EXPECT_NEAR(student_t_coverage_factor(kInfiniteDegreesOfFreedom), 1.959963984540054, 1e-14);
  // Decreasing in nu towards the normal quantile.
  EXPECT_GT(student_t_coverage_factor(2.5), student_t_coverage_factor(3.0));
  EXPECT_GT(student_t_coverage_factor(1e4), student_t_coverage_factor(kInfiniteDegreesOfFreedom));
}

}  // namespace
}  // namespace sitfly
