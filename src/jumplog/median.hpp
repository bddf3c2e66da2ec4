// The median of a sample, as the jumplog stage takes it (events, air data, the reader's
// gap rule, the attitude). Private to the jumplog stage.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace sitfly::jumplog::detail {

/// The median of `x`, non-empty: the upper one of an even count (x is reordered).
inline double median(std::vector<double>& x) {
  const auto mid = x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2);
  std::nth_element(x.begin(), mid, x.end());
  return *mid;
}

}  // namespace sitfly::jumplog::detail
