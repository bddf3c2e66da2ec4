// Type A of autocorrelated samples: a hand example, white noise and an AR(1) process
// whose integrated autocorrelation time is known, tau = (1 + phi) / (1 - phi).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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
  // x = 1, 1, -1, -1: g0 = 1, g1 = 0.25, g2 = -0.5, g3 = -0.25.
  // Gamma_0 = 1.25 > 0, Gamma_1 = -0.75 stops: K = 1, S = 2*1.25 - 1 = 1.5;
  // d = n - (2K + 1) + K (K + 1)/n = 4 - 3 + 0.5 = 1.5, V = S/d = 1 > s^2/n = 1/3;
  // tau = 1 / (1/3) = 3, u = 1, nu = n / (2K + 1) = 4/3.
  const std::vector<double> x = {1, 1, -1, -1};
  const auto s = autocorrelated_mean(x);
  EXPECT_EQ(s.n, 4U);
  EXPECT_DOUBLE_EQ(s.mean, 0.0);
  EXPECT_EQ(s.window_lags, 1U);
  EXPECT_DOUBLE_EQ(s.autocorrelation_time, 3.0);
  EXPECT_DOUBLE_EQ(s.effective_samples, 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.standard_uncertainty, 1.0);
  EXPECT_DOUBLE_EQ(s.degrees_of_freedom, 4.0 / 3.0);
}

TEST(TypeA, HandExampleThreeLags) {
  // x = five 1s then five -1s: g0 = 1, g1 = 0.7, g2 = 0.4, g3 = 0.1, g4 = -0.2, g5 = -0.5.
  // Gamma = 1.7, 0.5, -0.7: K = 3, S = 2 (1.7 + 0.5) - 1 = 3.4;
  // d = 10 - 7 + 12/10 = 4.2, V = 3.4 / 4.2 = 17/21; s^2/n = (10/9)/10 = 1/9;
  // tau = 9 * 17/21 = 51/7, nu = 10/7.
  const std::vector<double> x = {1, 1, 1, 1, 1, -1, -1, -1, -1, -1};
  const auto s = autocorrelated_mean(x);
  EXPECT_EQ(s.window_lags, 3U);
  EXPECT_DOUBLE_EQ(s.standard_uncertainty, std::sqrt(17.0 / 21.0));
  EXPECT_DOUBLE_EQ(s.autocorrelation_time, 51.0 / 7.0);
  EXPECT_DOUBLE_EQ(s.degrees_of_freedom, 10.0 / 7.0);
}

TEST(TypeA, NegativelyCorrelatedSeriesKeepsTheGumValue) {
  // x = 1, -1, 1, -1: g0 = 1, g1 = -0.75, g2 = 0.5, g3 = -0.25: Gamma = 0.25, 0.25, so
  // K = 3 and S = 2 * 0.5 - 1 = 0 < s^2/n = (4/3)/4: V is held there and nu = n - 1.
  const std::vector<double> x = {1, -1, 1, -1};
  const auto s = autocorrelated_mean(x);
  EXPECT_EQ(s.window_lags, 3U);
  EXPECT_DOUBLE_EQ(s.autocorrelation_time, 1.0);
  EXPECT_DOUBLE_EQ(s.standard_uncertainty, std::sqrt(1.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.degrees_of_freedom, 3.0);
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

// AR(1) x_t = phi x_(t-1) + e_t: the exact variance of the mean of n samples,
// gamma_0 / n * (1 + 2 sum_k (1 - k/n) phi^k), gamma_0 = 1 / (1 - phi^2).
double ar1_variance_of_mean(double phi, std::size_t n) {
  double tau = 1.0;
  double rho = 1.0;
  for (std::size_t k = 1; k < n; ++k) {
    rho *= phi;
    tau += 2.0 * (1.0 - static_cast<double>(k) / static_cast<double>(n)) * rho;
  }
  return tau / (1.0 - phi * phi) / static_cast<double>(n);
}

struct CoverageRun {
  double coverage_t95 = 0.0;  ///< share of |mean| <= t_0.975(nu_A) u_A
  double coverage_2u = 0.0;   ///< share of |mean| <= 2 u_A
  double u_over_true = 0.0;   ///< rms u_A / true standard deviation of the mean
  double effective_samples = 0.0;
};

CoverageRun ar1_coverage(double phi, std::size_t n, int records, std::uint64_t seed) {
  CoverageRun c;
  double u2 = 0.0;
  for (int r = 0; r < records; ++r) {
    const auto x = ar1(phi, n, seed + static_cast<std::uint64_t>(r));
    const auto s = autocorrelated_mean(x);
    const double k = student_t_coverage_factor(s.degrees_of_freedom);
    c.coverage_t95 += std::abs(s.mean) <= k * s.standard_uncertainty ? 1.0 : 0.0;
    c.coverage_2u += std::abs(s.mean) <= 2.0 * s.standard_uncertainty ? 1.0 : 0.0;
    u2 += s.standard_uncertainty * s.standard_uncertainty;
  }
  const double true_var = ar1_variance_of_mean(phi, n);
  c.coverage_t95 /= records;
  c.coverage_2u /= records;
  c.u_over_true = std::sqrt(u2 / records / true_var);
  const double tau_n = static_cast<double>(n) * true_var * (1.0 - phi * phi);
  c.effective_samples = static_cast<double>(n) / tau_n;
  std::printf(
      "AR(1) phi %g, n %zu, %.1f effective samples, %d records: t95 coverage %.4f, "
      "2u coverage %.4f, rms u / true sd %.3f\n",
      phi, n, c.effective_samples, records, c.coverage_t95, c.coverage_2u, c.u_over_true);
  return c;
}

// Binomial band: 4000 records at a true rate of 0.95 have sd sqrt(0.95 0.05 / 4000) =
// 0.0034; +-3 sd is [0.940, 0.960].
constexpr int kRecords = 4000;
constexpr double kBand = 3.0 * 0.0034;

TEST(TypeAMonteCarlo, EighteenEffectiveSamplesCoverAt95Percent) {
  // phi = 0.78 (tau = 8.1), n = 144: n / tau_n = 18.3 effective samples.
  const auto c = ar1_coverage(0.78, 144, kRecords, 5000);
  EXPECT_NEAR(c.effective_samples, 18.3, 0.1);
  EXPECT_NEAR(c.coverage_t95, 0.95, kBand) << "2u coverage " << c.coverage_2u;
  EXPECT_GE(c.u_over_true, 0.95);  // not biased low ...
  EXPECT_LE(c.u_over_true, 3.0);   // ... nor inflated
}

TEST(TypeAMonteCarlo, HundredEffectiveSamplesCoverAt95Percent) {
  // phi = 0.78, n = 800: 99 effective samples.
  const auto c = ar1_coverage(0.78, 800, kRecords, 9000);
  EXPECT_NEAR(c.effective_samples, 99.4, 0.1);
  EXPECT_NEAR(c.coverage_t95, 0.95, kBand) << "2u coverage " << c.coverage_2u;
  EXPECT_GE(c.u_over_true, 0.95);
  EXPECT_LE(c.u_over_true, 3.0);
}

TEST(TypeAMonteCarlo, SixEffectiveSamplesStillCoverAtLeast90Percent) {
  // phi = 0.78, n = 48: 6.5 effective samples. The lag window holds only ~7 lags and
  // nu ~ 3, so the t interval is honest but a little short of 95 % (measured 93 %);
  // the plain 2u band covers only ~87 % even with the bias-corrected u (and ~82 % with
  // the uncorrected s sqrt(tau/n)).
  const auto c = ar1_coverage(0.78, 48, kRecords, 13000);
  EXPECT_NEAR(c.effective_samples, 6.5, 0.1);
  EXPECT_GE(c.coverage_t95, 0.90) << "2u coverage " << c.coverage_2u;
  EXPECT_LE(c.coverage_t95, 0.95 + kBand);
  EXPECT_LT(c.coverage_2u, 0.90);  // why the 2u rule needs a t factor here
  EXPECT_GE(c.u_over_true, 0.9);
  EXPECT_LE(c.u_over_true, 3.0);
}

TEST(WelchSatterthwaite, HandValues) {
  // GUM G.2b, one Type A term: nu_eff = nu_A (u / u_A)^4 = 3 * 2^4 = 48.
  EXPECT_DOUBLE_EQ(welch_satterthwaite(2.0, 1.0, 3.0), 48.0);
  EXPECT_DOUBLE_EQ(welch_satterthwaite(1.0, 1.0, 7.5), 7.5);
  EXPECT_TRUE(std::isinf(welch_satterthwaite(1.0, 0.0, 3.0)));
  EXPECT_TRUE(std::isinf(welch_satterthwaite(1.0, 0.5, kInfiniteDegreesOfFreedom)));
}

}  // namespace
}  // namespace sitfly::reduction
