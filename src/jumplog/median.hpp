// The median of a sample, as the jumplog stage takes it (events, air data, the reader's
// gap rule, the attitude), and the sample's 5-95 % range relative to it (the attitude's
// field-magnitude rules). Private to the jumplog stage.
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

}  // namespace sitfly::jumplog::detail
