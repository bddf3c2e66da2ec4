// Type A of autocorrelated samples: a hand example, white noise and an AR(1) process
// whose integrated autocorrelation time is known, tau = (1 + phi) / (1 - phi).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "reduction/statistics.hpp"

namespace sitfly::reduction {
namespace {

// Box-Muller on a seeded mt19937_64 (std::normal_distribution is not portable).
class Gauss {
 public:
  explicit Gauss(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

std::vector<double> ar1(double phi, std::size_t n, std::uint64_t seed) {
  Gauss g(seed);
  std::vector<double> x(n);
  double v = g() / std::sqrt(1.0 - phi * phi);  // stationary start
  for (auto& e : x) {
    e = v;
    v = phi * v + g();
  }
  return x;
}

TEST(TypeA, HandExample) {
  // x = 1, 1, -1, -1: gamma0 = 1, gamma1 = 0.25, gamma2 = -0.5, gamma3 = -0.25.
  // Gamma_0 = 1.25 > 0, Gamma_1 = -0.75 stops: tau = 2*1.25 - 1 = 1.5;
  // s^2 = 4/3, u = sqrt(4/3 * 1.5 / 4) = sqrt(0.5).
  const std::vector<double> x = {1, 1, -1, -1};
  const auto s = autocorrelated_mean(x);
  EXPECT_EQ(s.n, 4U);
  EXPECT_DOUBLE_EQ(s.mean, 0.0);
  EXPECT_DOUBLE_EQ(s.autocorrelation_time, 1.5);
  EXPECT_DOUBLE_EQ(s.effective_samples, 4.0 / 1.5);
  EXPECT_DOUBLE_EQ(s.standard_uncertainty, std::sqrt(0.5));
}

TEST(TypeA, SingleSampleAndConstantSeries) {
  const std::vector<double> one = {3.5};
  const auto s1 = autocorrelated_mean(one);
  EXPECT_EQ(s1.mean, 3.5);
  EXPECT_EQ(s1.standard_uncertainty, 0.0);
  const std::vector<double> flat(10, 2.0);
  const auto s2 = autocorrelated_mean(flat);
  EXPECT_EQ(s2.mean, 2.0);
  EXPECT_EQ(s2.standard_uncertainty, 0.0);
  EXPECT_EQ(s2.autocorrelation_time, 1.0);
}

TEST(TypeA, WhiteNoiseIsTheGumFormula) {
  const auto x = ar1(0.0, 20000, 7);
  const auto s = autocorrelated_mean(x);
  EXPECT_NEAR(s.autocorrelation_time, 1.0, 0.1);
  EXPECT_NEAR(s.standard_uncertainty,
              s.standard_deviation / std::sqrt(20000.0) * std::sqrt(s.autocorrelation_time), 1e-15);
}

TEST(TypeA, Ar1AutocorrelationTime) {
  // phi = 0.8: tau = 9. 200k samples give tau within a few percent.
  const auto x = ar1(0.8, 200000, 11);
  const auto s = autocorrelated_mean(x);
  EXPECT_NEAR(s.autocorrelation_time, 9.0, 0.9);
  EXPECT_NEAR(s.effective_samples, 200000.0 / 9.0, 2500.0);
}

TEST(TypeA, UncertaintyCoversTheScatterOfMeans) {
  // 400 independent AR(1) records of 2000 samples: the scatter of their means must
  // match the mean predicted u_A (the naive s/sqrt(n) is 3x too small here).
  const int records = 400;
  double sum = 0.0;
  double sum2 = 0.0;
  double u2 = 0.0;
  for (int r = 0; r < records; ++r) {
    const auto x = ar1(0.8, 2000, 1000 + static_cast<std::uint64_t>(r));
    const auto s = autocorrelated_mean(x);
    sum += s.mean;
    sum2 += s.mean * s.mean;
    u2 += s.standard_uncertainty * s.standard_uncertainty;
  }
  const double scatter = std::sqrt((sum2 - sum * sum / records) / (records - 1));
  const double predicted = std::sqrt(u2 / records);
  // Theory: sqrt(tau / n) = sqrt(9 / 2000) / sqrt(1 - 0.64) = 0.1118.
  EXPECT_NEAR(predicted, 0.1118, 0.012);
  EXPECT_NEAR(scatter / predicted, 1.0, 0.12);  // 400 records: ~3.5 % sampling error
}

}  // namespace
}  // namespace sitfly::reduction
