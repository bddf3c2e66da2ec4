// Zeros and zero drift: the reading of each balance channel with no load, at any time of
// a run (spec ../shared/spec/tunnel-campaign-format.md, "Reduction, in order", step 1).
// Readings r = raw - zero(t) go on to the calibration (calibration.hpp).
#pragma once

#include <cstddef>
#include <span>

#include "campaign/campaign.hpp"

namespace sitfly::reduction {

using campaign::Vector6d;

/// One zero point of a run: mean reading of each channel and mean time.
struct ZeroPoint {
  long long point = 0;
  long first_line = 0;
  std::size_t samples = 0;
  double time_s = 0.0;
  Vector6d reading = Vector6d::Zero();  ///< mV/V, channel order of the calibration
};

/// Zero reading at time t (spec step 1): linear in time between consecutive zero points
/// (start and end zero; intermediate zeros, if any, make it piecewise linear), held
/// constant before the first and after the last. `zeros` sorted by time, not empty.
/// Defined here so that the reduction's sample loop inlines it.
inline Vector6d zero_at(std::span<const ZeroPoint> zeros, double time_s) {
  if (zeros.size() == 1 || time_s <= zeros.front().time_s) {
    return zeros.front().reading;
  }
  if (time_s >= zeros.back().time_s) {
    return zeros.back().reading;
  }
  std::size_t k = 1;
  while (zeros[k].time_s < time_s) {
    ++k;
  }
  const ZeroPoint& a = zeros[k - 1];
  const ZeroPoint& b = zeros[k];
  const double span = b.time_s - a.time_s;
  if (!(span > 0.0)) {
    return b.reading;
  }
  const double w = (time_s - a.time_s) / span;
  return a.reading + w * (b.reading - a.reading);
}

}  // namespace sitfly::reduction
