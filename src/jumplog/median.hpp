// The median of a sample, as the jumplog stage takes it (events, air data, the reader's
// gap rule, the attitude), the sample's 5-95 % range relative to it (the attitude's
// field-magnitude rules) and a series' noise from its differences (the phases). Private to the
// jumplog stage.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "common/quantile.hpp"

namespace sitfly::jumplog::detail {

/// The median of `x`, non-empty: the upper one of an even count (x is reordered).
inline double median(std::vector<double>& x) {
  const auto mid = x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2);
  std::nth_element(x.begin(), mid, x.end());
  return *mid;
}

/// The 5-95 % range of `x`, non-empty, relative to its median (x is sorted; the
/// percentiles are sitfly's one sample quantile, common/quantile.hpp); infinity when the
/// median is not positive. `*median_out`, when given, receives the median.
inline double relative_spread(std::vector<double>& x, double* median_out = nullptr) {
  std::sort(x.begin(), x.end());
  const double med = x[x.size() / 2];  // median()'s, of a sorted sample
  if (median_out != nullptr) {
    *median_out = med;
  }
  return med > 0.0 ? (quantile(x, 0.95) - quantile(x, 0.05)) / med
                   : std::numeric_limits<double>::infinity();
}

/// The noise sigma of a series of independent normal errors about a piecewise-constant
/// level, from its successive differences: median |x_i - x_(i-1)| / (0.6745 sqrt 2) (a
/// difference of two errors has sigma sqrt 2; the median of |N(0, s^2)| is 0.6745 s, the
/// normal's 75 % point), robust to the level's few steps. `x` has at least two values.
inline double difference_noise_sigma(const std::vector<double>& x) {
  std::vector<double> d;
  d.reserve(x.size());
  for (std::size_t i = 1; i < x.size(); ++i) {
    d.push_back(x[i] > x[i - 1] ? x[i] - x[i - 1] : x[i - 1] - x[i]);
  }
  return median(d) / (0.6745 * 1.4142135623730951);
}

}  // namespace sitfly::jumplog::detail
