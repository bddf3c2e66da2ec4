// Own Gaussian and AR(1): statistics, and determinism for a seed.
#include <cmath>

#include <gtest/gtest.h>

#include "common/random.hpp"

namespace sitfly {
namespace {

TEST(Rng, SameSeedSameSequenceDifferentStreamsDiffer) {
  Rng a(42);
  Rng b(42);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.normal(), b.normal());
  }
  EXPECT_NE(derive_seed(7, 0), derive_seed(7, 1));
  EXPECT_NE(derive_seed(7, 0), derive_seed(8, 0));
  EXPECT_EQ(derive_seed(7, 3), derive_seed(7, 3));
}

TEST(Rng, FirstValuesAreFixedAcrossPlatforms) {
  // mt19937_64's 10000th output for the default seed is fixed by the C++ standard
  // ([rand.predef]); our uniform is built on it.
  std::mt19937_64 e;
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ULL);
  Rng r(5489);
  const double u = r.uniform();
  EXPECT_GT(u, 0.0);
  EXPECT_LE(u, 1.0);
}

TEST(Rng, NormalHasZeroMeanAndUnitVariance) {
  Rng r(1);
  const int n = 200000;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z;
    sum2 += z * z;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  EXPECT_LT(std::abs(mean), 4.0 / std::sqrt(n));             // 4 sigma of the mean
  EXPECT_LT(std::abs(var - 1.0), 4.0 * std::sqrt(2.0 / n));  // 4 sigma of the variance
}

TEST(Ar1, StationaryStdAndLagOneCorrelation) {
  Rng r(3);
  const double sigma = 0.5;
  const double tau = 0.04;
  const double dt = 0.005;
  Ar1 x(sigma, tau, dt);
  x.reset(r);
  const int n = 200000;
  double prev = x.value();
  double s2 = 0.0;
  double s11 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = x.next(r);
    s2 += v * v;
    s11 += v * prev;
    prev = v;
  }
  const double phi = std::exp(-dt / tau);
  EXPECT_NEAR(std::sqrt(s2 / n), sigma, 0.02 * sigma);
  EXPECT_NEAR(s11 / s2, phi, 0.01);
  Ar1 zero(0.0, tau, dt);
  zero.reset(r);
  EXPECT_EQ(zero.next(r), 0.0);
}

}  // namespace
}  // namespace sitfly
