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

TEST(StudentT, TheGumTableAndTheLargeNuExpansion) {
  // nu = 1 (Cauchy): k = tan(pi p / 2); nu = 2: k = p sqrt(2 / (1 - p^2)).
  for (const double p : {0.5, 0.6827, 0.9, 0.95, 0.99}) {
    EXPECT_NEAR(student_t_coverage_factor(1.0, p), std::tan(M_PI * p / 2.0), 1e-10) << p;
    EXPECT_NEAR(student_t_coverage_factor(2.0, p), p * std::sqrt(2.0 / (1.0 - p * p)), 1e-11) << p;
  }
  // GUM table G.2 (t_95 for nu = 5, 10, 30) and the normal quantile.
  EXPECT_NEAR(student_t_coverage_factor(5.0), 2.570581835636314, 1e-9);
  EXPECT_NEAR(student_t_coverage_factor(10.0), 2.2281388520, 1e-9);
  EXPECT_NEAR(student_t_coverage_factor(30.0), 2.0422724563, 1e-9);
  EXPECT_NEAR(student_t_coverage_factor(kInfiniteDegreesOfFreedom), 1.9599639845, 1e-9);
  // nu = 1e9: z + (z^3 + z) / (4 nu) = 1.9599639845 + 2.4e-9.
  EXPECT_NEAR(student_t_coverage_factor(1e9), 1.9599639869, 1e-10);
  // Both sides of the switch to the 1/nu expansion at nu = 1e4 agree: t_95(1e4) =
  // z + (z^3 + z) / (4 nu) + ... = 1.9602012.
  EXPECT_NEAR(student_t_coverage_factor(9999.0), student_t_coverage_factor(1e4), 1e-7);
  EXPECT_NEAR(student_t_coverage_factor(1e4), 1.96020124, 1e-8);
  // Non-integer nu lies between its neighbours.
  const double k = student_t_coverage_factor(2.5);
  EXPECT_LT(k, student_t_coverage_factor(2.0));
  EXPECT_GT(k, student_t_coverage_factor(3.0));
}

TEST(StudentT, AgreesWithAnIndependentQuantileToTwelveDigits) {
  // Reference values: boost::math::quantile(complement(students_t_distribution(nu), a))
  // (Boost 1.74, an independent inverse incomplete beta), for a = 0.025 and 0.005, i.e. the
  // two-sided 95 % and 99 % coverage factors, at non-integer nu too.
  struct Case {
    double nu, k95, k99;
  };
  for (const Case& c : {Case{1.0, 12.706204736174705, 63.656741162871583},
                        Case{1.5, 6.0166631044279315, 17.820310514462808},
                        Case{3.7, 2.8675207071911903, 4.8692522532278293},
                        Case{6.5, 2.4020020079102777, 3.5931239959839552},
                        Case{18.0, 2.1009220402410387, 2.8784404727386081},
                        Case{99.0, 1.9842169515864174, 2.6264054572808275},
                        Case{2500.0, 1.9609133447955673, 2.5777973369278238},
                        Case{9999.0, 1.9602012636213577, 2.5763210958565979}}) {
    EXPECT_NEAR(student_t_coverage_factor(c.nu, 0.95), c.k95, 1e-12 * c.k95) << c.nu;
    EXPECT_NEAR(student_t_coverage_factor(c.nu, 0.99), c.k99, 1e-12 * c.k99) << c.nu;
  }
}

}  // namespace
}  // namespace sitfly
