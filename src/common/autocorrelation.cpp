#include "common/autocorrelation.hpp"

#include <Eigen/Core>

namespace sitfly {

double integrated_autocorrelation_time(std::span<const double> x) {
  const std::size_t n = x.size();
  if (n < 2) {
    return 1.0;
  }
  const Eigen::Map<const Eigen::VectorXd> v(x.data(), static_cast<Eigen::Index>(n));
  const Eigen::VectorXd d = v.array() - v.mean();
  // g_k = (1/n) sum_i d_i d_{i+k} (Geyer 1992).
  const auto g = [&](std::size_t k) {
    if (k >= n) {
      return 0.0;
    }
    const auto m = static_cast<Eigen::Index>(n - k);
    return d.head(m).dot(d.segment(static_cast<Eigen::Index>(k), m)) / static_cast<double>(n);
  };
  const double g0 = g(0);
  if (!(g0 > 0.0)) {
    return 1.0;
  }
  const MonotoneSequence s =
      initial_monotone_sequence(n / 2, [&](std::size_t m) { return g(2 * m) + g(2 * m + 1); });
  return std::max(1.0, (2.0 * s.pair_sum - g0) / g0);
}

}  // namespace sitfly
