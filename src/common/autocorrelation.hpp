// The integrated autocorrelation time of a series, tau = 1 + 2 sum_{k>=1} rho_k, by
// Geyer's initial monotone sequence (Geyer 1992, "Practical Markov chain Monte Carlo",
// Statistical Science 7(4), 473-483, sec. 3.3): the sums of adjacent pairs of
// autocovariances Gamma_m = g_2m + g_2m+1 (m = 0, 1, ...) are added while they stay
// positive, each clipped to the one before (the sequence of a reversible chain's pairs is
// positive and decreasing), and tau = (2 sum Gamma_m - g_0) / g_0. The variance of the
// mean of n such samples is tau g_0 / n; for an AR(1) process of coefficient phi, tau =
// (1 + phi) / (1 - phi).
//
// The one home of that sum: the reduction's uncertainty of a mean (reduction/
// statistics.hpp, which adds its bias correction) and the jump-log fit's residual check
// (jumplog/colored_residuals.hpp) call initial_monotone_sequence with their own autocovariances.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>

namespace sitfly {

struct MonotoneSequence {
  double pair_sum = 0.0;        ///< sum of the pairs kept, Gamma_0 + ... + Gamma_M
  std::size_t window_lags = 0;  ///< K = 2M + 1 for the last pair M kept; 0 for none
};

/// The pairs pair_at(m) = g_2m + g_2m+1 for m < max_pairs, added while positive and each
/// clipped to the one before (header).
template <class PairAt>
MonotoneSequence initial_monotone_sequence(std::size_t max_pairs, PairAt pair_at) {
  MonotoneSequence s;
  double previous = std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; m < max_pairs; ++m) {
    double pair = pair_at(m);
    if (!(pair > 0.0)) {
      break;
    }
    pair = std::min(pair, previous);
    s.pair_sum += pair;
    previous = pair;
    s.window_lags = 2 * m + 1;
  }
  return s;
}

/// tau of a series about its own mean (autocovariances with the 1/n normalisation, pairs
/// while 2m + 1 < n); 1 for a constant series or fewer than 2 samples. No bias
/// correction (reduction/statistics.hpp has one for the uncertainty of a mean).
double integrated_autocorrelation_time(std::span<const double> x);

}  // namespace sitfly
