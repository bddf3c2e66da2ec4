#include "reduction/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sitfly::reduction {

SeriesStatistics autocorrelated_mean(std::span<const double> x) {
  SeriesStatistics s;
  s.n = x.size();
  if (s.n == 0) {
    return s;
  }
  double sum = 0.0;
  for (const double v : x) {
    sum += v;
  }
  const auto n = static_cast<double>(s.n);
  s.mean = sum / n;
  s.effective_samples = n;
  if (s.n < 2) {
    return s;
  }
  // Lag-k autocovariance with the 1/n normalisation (Geyer 1992), on centred samples.
  std::vector<double> d(x.begin(), x.end());
  for (double& v : d) {
    v -= s.mean;
  }
  auto gamma = [&](std::size_t k) {
    const double* a = d.data();
    const double* b = d.data() + k;
    const std::size_t m = s.n - k;
    double acc0 = 0.0;
    double acc1 = 0.0;
    std::size_t i = 0;
    for (; i + 1 < m; i += 2) {
      acc0 += a[i] * b[i];
      acc1 += a[i + 1] * b[i + 1];
    }
    if (i < m) {
      acc0 += a[i] * b[i];
    }
    return (acc0 + acc1) / n;
  };
  const double gamma0 = gamma(0);
  s.standard_deviation = std::sqrt(gamma0 * n / (n - 1.0));
  if (!(gamma0 > 0.0)) {
    return s;  // constant series: tau = 1, u = 0
  }
  // Initial monotone sequence: 2 sum Gamma_m - gamma_0 estimates n var(mean).
  double total = 0.0;
  double previous = gamma0 + (s.n > 1 ? gamma(1) : 0.0);
  for (std::size_t m = 0; 2 * m + 1 < s.n; ++m) {
    double pair = m == 0 ? previous : gamma(2 * m) + gamma(2 * m + 1);
    if (!(pair > 0.0)) {
      break;
    }
    pair = std::min(pair, previous);
    total += pair;
    previous = pair;
  }
  const double tau = (2.0 * total - gamma0) / gamma0;
  s.autocorrelation_time = std::max(1.0, tau);
  s.effective_samples = n / s.autocorrelation_time;
  s.standard_uncertainty = s.standard_deviation * std::sqrt(s.autocorrelation_time / n);
  return s;
}

}  // namespace sitfly::reduction
