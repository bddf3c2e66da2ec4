// Geyer's initial monotone sequence (common/autocorrelation.hpp): its rules on given
// pairs, and the integrated autocorrelation time of AR(1) processes against the closed
// form tau = (1 + phi) / (1 - phi), over many seeds.
#include "common/autocorrelation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

#include "common/random.hpp"

namespace sitfly {
namespace {

TEST(InitialMonotoneSequence, AddsPositivePairsEachClippedToTheOneBefore) {
  const std::vector<double> pairs = {1.5, 0.8, 0.9, 0.3, -0.1, 0.7};
  const MonotoneSequence s =
      initial_monotone_sequence(pairs.size(), [&](std::size_t m) { return pairs[m]; });
  // 1.5 + 0.8 + min(0.9, 0.8) + 0.3, stopped by the first non-positive pair.
  EXPECT_DOUBLE_EQ(s.pair_sum, 1.5 + 0.8 + 0.8 + 0.3);
  EXPECT_EQ(s.window_lags, 7U);  // 2 M + 1, M = 3
  const MonotoneSequence none = initial_monotone_sequence(3, [](std::size_t) { return 0.0; });
  EXPECT_EQ(none.pair_sum, 0.0);
  EXPECT_EQ(none.window_lags, 0U);
  const MonotoneSequence capped = initial_monotone_sequence(2, [](std::size_t) { return 1.0; });
  EXPECT_EQ(capped.pair_sum, 2.0);  // max_pairs
  EXPECT_EQ(capped.window_lags, 3U);
}

// AR(1) x_i = phi x_{i-1} + e_i has rho_k = phi^k, so tau = 1 + 2 sum phi^k = (1 + phi) /
// (1 - phi): 3, 9, 19 and 39 for phi = 0.5, 0.8, 0.9, 0.95. Over 100 seeds of 20000
// samples each, the mean estimate is within 4 of its standard errors (the spread of the
// estimates over the seeds / 10) of the closed form and within 3 % of it (the sum's
// truncation and the centring bias it low by ~(2K + 1) / n, under 2 % here). For white
// noise (phi = 0, tau = 1) the estimate is held >= 1, so its mean sits a little above.
TEST(IntegratedAutocorrelationTime, MatchesTheClosedFormOfAr1Processes) {
  constexpr int kSeeds = 100;
  constexpr std::size_t kN = 20000;
  for (const double phi : {0.0, 0.5, 0.8, 0.9, 0.95}) {
    const double truth = (1.0 + phi) / (1.0 - phi);
    double sum = 0.0, sum_sq = 0.0;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      Rng rng(static_cast<std::uint64_t>(seed) * 7919U + 11U);
      std::vector<double> x(kN);
      // Started from the stationary distribution, so no transient biases tau.
      double v = rng.normal() / std::sqrt(1.0 - phi * phi);
      for (double& xi : x) {
        v = phi * v + rng.normal();
        xi = v;
      }
      const double tau = integrated_autocorrelation_time(x);
      sum += tau;
      sum_sq += tau * tau;
    }
    const double mean = sum / kSeeds;
    const double sd = std::sqrt((sum_sq - kSeeds * mean * mean) / (kSeeds - 1));
    const double se = sd / std::sqrt(static_cast<double>(kSeeds));
    std::cout << "phi " << phi << ": tau " << truth << ", mean estimate " << mean << " (se " << se
              << ", sd of one estimate " << sd / truth * 100.0 << " %)\n";
    if (phi == 0.0) {
      EXPECT_GE(mean, 1.0);
      EXPECT_LT(mean, 1.05);
      continue;
    }
    EXPECT_LT(std::abs(mean - truth), 4.0 * se) << phi;
    EXPECT_NEAR(mean / truth, 1.0, 0.03) << phi;
  }
}

TEST(IntegratedAutocorrelationTime, IsOneForWhiteConstantOrTinySeries) {
  EXPECT_EQ(integrated_autocorrelation_time(std::vector<double>{}), 1.0);
  EXPECT_EQ(integrated_autocorrelation_time(std::vector<double>{3.0}), 1.0);
  EXPECT_EQ(integrated_autocorrelation_time(std::vector<double>(50, 2.0)), 1.0);
  // Alternating: the first pair g_0 + g_1 is not positive, nothing is added: tau 1.
  std::vector<double> alt(100);
  for (std::size_t i = 0; i < alt.size(); ++i) {
    alt[i] = i % 2 == 0 ? 1.0 : -1.0;
  }
  EXPECT_EQ(integrated_autocorrelation_time(alt), 1.0);
}

}  // namespace
}  // namespace sitfly
