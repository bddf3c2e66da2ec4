// Per-point statistics (spec step 9): the mean of autocorrelated samples, its Type A
// standard uncertainty, the degrees of freedom of that uncertainty, and the Student-t
// coverage factor of an expanded uncertainty (JCGM 100:2008, the GUM, Annex G).
//
// Bluff-body wakes are unsteady, so consecutive balance samples are correlated and the
// textbook s/sqrt(n) understates the uncertainty of the mean. For a stationary series
// the variance of the mean is (Bayley & Hammersley 1946, "The effective number of
// independent observations in an autocorrelated time series", JRSS Suppl. 8, eq. 1)
//
//     V = var(mean) = sum_{|k|<n} (1 - |k|/n) gamma_k / n = gamma_0 tau_n / n,
//
// gamma_k the lag-k autocovariance, tau_n = 1 + 2 sum_{k>=1} (1 - k/n) rho_k the
// integrated autocorrelation time and n_eff = n / tau the effective number of
// independent samples.
//
// Estimate. gamma_k is estimated about the sample mean with the 1/n normalisation,
// g_k = (1/n) sum_i (x_i - m)(x_{i+k} - m), and n V by a lag window of half-width K,
// S = g_0 + 2 sum_{k=1..K} g_k, where K is chosen by Geyer's initial monotone sequence
// (Geyer 1992, "Practical Markov chain Monte Carlo", Stat. Sci. 7, sec. 3.3): the sums of
// adjacent pairs Gamma_m = g_2m + g_2m+1 are added while they stay positive, each clipped
// to the previous one, and K = 2M + 1 for the last pair M kept.
//
// Bias correction. Centring on the sample mean biases every g_k low by about V (the
// sum of all 2n - 1 centred autocovariances is exactly zero), so S is low by about
// (2K + 1) V; with only a few effective samples this is the main reason the plain
// s sqrt(tau / n) under-covers (s^2 itself is low by the factor (n - tau)/(n - 1), which
// Bayley & Hammersley's correction of s^2 undoes; this one corrects every lag). For white noise
// of variance sigma^2, E[g_0] = sigma^2 (n - 1)/n and E[g_k] = -sigma^2 (n - k)/n^2, so
//
//     E[S] = sigma^2 d / n,   d = n - (2K + 1) + K (K + 1) / n,
//
// and the bias-corrected estimate of the variance of the mean is V = S / d (exactly
// unbiased for white noise; for correlated series it removes the -V per lag to first
// order; cf. Zhang 2006, "Calculation of the uncertainty of the mean of autocorrelated
// measurements", Metrologia 43 S276, which corrects s^2 the same way). d is held >= 1
// and V >= s^2 / n: the reduction never claims more information than n independent
// samples. The reported tau = n V / s^2, n_eff = n / tau and u_A = sqrt(V) = s sqrt(tau/n)
// (the GUM's s/sqrt(n), JCGM 100:2008 4.2.3, for independent samples).
//
// Degrees of freedom. A lag-window estimate of the spectrum at zero frequency with a
// rectangular window of 2K + 1 lags is approximately chi-square with
// nu = n / (2K + 1) degrees of freedom (Priestley 1981, "Spectral Analysis and Time
// Series", sec. 6.2.4, the equivalent degrees of freedom 2n / sum w_k^2, halved at
// frequency zero). When V is held at s^2/n, nu = n - 1 (GUM G.3.3). nu is held >= 1.
// The combined uncertainty u^2 = u_A^2 + sum u_B,i^2 has the Welch-Satterthwaite
// effective degrees of freedom nu_eff = u^4 / (u_A^4 / nu_A) (GUM G.4.1, eq. G.2b;
// Type B terms from stated uncertainties count as nu = infinity, GUM G.4.3), and the
// 95 % expanded uncertainty is U95 = t_0.975(nu_eff) u (GUM G.3.4, G.4.1).
// Coverage measured by Monte Carlo on AR(1) series: docs/reduction.md.
//
// Cost: O(n (K + 1)).
#pragma once

#include <cstddef>
#include <span>

#include "common/student_t.hpp"  // kInfiniteDegreesOfFreedom, student_t_coverage_factor

namespace sitfly::reduction {

struct SeriesStatistics {
  std::size_t n = 0;
  double mean = 0.0;
  double standard_deviation = 0.0;    ///< s, unbiased (n - 1); 0 when n < 2
  double autocorrelation_time = 1.0;  ///< tau = n u_A^2 / s^2 >= 1 (bias-corrected)
  double effective_samples = 0.0;     ///< n / tau
  double standard_uncertainty = 0.0;  ///< u_A of the mean; 0 when n < 2 (no estimate)
  std::size_t window_lags = 0;        ///< K, lags summed on each side (0 when n < 2)
  /// nu_A of u_A: n / (2K + 1), or n - 1 when u_A = s / sqrt(n); >= 1; 0 when n < 2.
  double degrees_of_freedom = 0.0;
};

/// Mean and autocorrelation-aware, bias-corrected Type A uncertainty of a series.
SeriesStatistics autocorrelated_mean(std::span<const double> x);

/// Welch-Satterthwaite (GUM G.4.1, eq. G.2b) with one Type A term of nu_A degrees of
/// freedom and Type B terms of infinite degrees of freedom:
/// nu_eff = nu_A (u / u_A)^4. Infinity when u_A = 0 or nu_A is infinite.
double welch_satterthwaite(double u_combined, double u_type_a, double nu_type_a);

}  // namespace sitfly::reduction
