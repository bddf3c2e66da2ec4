// Per-point statistics (spec step 9): the mean of autocorrelated samples and its Type A
// standard uncertainty.
//
// Bluff-body wakes are unsteady, so consecutive balance samples are correlated and the
// textbook s/sqrt(n) understates the uncertainty of the mean. For a stationary series
// the variance of the mean is
//
//     var(mean) = (gamma_0 / n) * tau,   tau = 1 + 2 sum_{k>=1} (1 - k/n) rho_k
//
// (Bayley & Hammersley 1946, "The effective number of independent observations in an
// autocorrelated time series"), with gamma_k the lag-k autocovariance, rho_k = gamma_k /
// gamma_0, tau the integrated autocorrelation time and n_eff = n / tau the effective
// number of independent samples. tau is estimated with Geyer's initial monotone sequence
// estimator (Geyer 1992, "Practical Markov chain Monte Carlo", Stat. Sci. 7, sec. 3.3):
// sums of adjacent pairs Gamma_m = gamma_2m + gamma_2m+1 are added while they stay
// positive, each clipped to the previous one (monotone). tau is clamped to >= 1: the
// reduction never claims more information than n independent samples. The reported
// Type A uncertainty is u_A = s sqrt(tau / n), s^2 the unbiased sample variance, which
// is the GUM's s/sqrt(n) (JCGM 100:2008, 4.2.3) when the samples are independent.
//
// Cost: O(n * (number of lags summed)), about O(n tau); the lags are capped at n - 1.
#pragma once

#include <cstddef>
#include <span>

namespace sitfly::reduction {

struct SeriesStatistics {
  std::size_t n = 0;
  double mean = 0.0;
  double standard_deviation = 0.0;    ///< s, unbiased (n - 1); 0 when n < 2
  double autocorrelation_time = 1.0;  ///< tau >= 1
  double effective_samples = 0.0;     ///< n / tau
  double standard_uncertainty = 0.0;  ///< u_A of the mean; 0 when n < 2 (no estimate)
};

/// Mean and autocorrelation-aware Type A uncertainty of a series of samples.
SeriesStatistics autocorrelated_mean(std::span<const double> x);

}  // namespace sitfly::reduction
