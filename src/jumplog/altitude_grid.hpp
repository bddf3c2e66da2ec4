// The altitude grids of the jumplog stage: how many intervals of at most a given height
// cover an altitude range, and the evenly spaced knots of that many intervals. The fit's
// wind knots (fit.cpp), the circling winds' bands and their knots (wind_circling.cpp) are
// laid out by these. Private to the jumplog stage.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace sitfly::jumplog::detail {

/// The fewest intervals of at most `spacing_m` that cover [lo_m, hi_m]: at least one.
inline int interval_count(double lo_m, double hi_m, double spacing_m) {
  return std::max(1, static_cast<int>(std::ceil((hi_m - lo_m) / spacing_m)));
}

/// lo + (hi - lo) k / n for k = 0..n, n = interval_count(lo, hi, spacing): knots at most
/// `spacing_m` apart from lo to hi, both included.
inline std::vector<double> even_knots(double lo_m, double hi_m, double spacing_m) {
  const int n = interval_count(lo_m, hi_m, spacing_m);
  std::vector<double> knots;
  knots.reserve(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) {
    knots.push_back(lo_m + (hi_m - lo_m) * k / n);
  }
  return knots;
}

}  // namespace sitfly::jumplog::detail
