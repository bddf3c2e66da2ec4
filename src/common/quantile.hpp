// The one sample quantile of sitfly: Hyndman & Fan (1996), "Sample quantiles in
// statistical packages", Am. Stat. 50 (4) 361-365, definition 7 (R's and NumPy's
// default): with the n values sorted, h = (n - 1) p and the quantile is linear between
// the order statistics x[floor(h)] and x[floor(h) + 1] (0-based).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "common/units.hpp"

namespace sitfly {

/// Quantile p in [0, 1] of `sorted` (ascending) values by Hyndman & Fan definition 7;
/// NaN for no values.
inline double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) {
    return kNaN;
  }
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace sitfly
