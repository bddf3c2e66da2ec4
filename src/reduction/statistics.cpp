#include "reduction/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "common/autocorrelation.hpp"
#include "common/student_t.hpp"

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
  // Lag-k autocovariance with the 1/n normalisation (Geyer 1992), on centred samples;
  // gamma(k) and gamma(k + 1) as Eigen's vectorised dot products.
  const Eigen::VectorXd dv =
      Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(s.n)).array() - s.mean;
  auto gamma_pair = [&](std::size_t k, double& g_k, double& g_k1) {
    const auto m = static_cast<Eigen::Index>(s.n - k);
    const auto k0 = static_cast<Eigen::Index>(k);
    g_k = dv.head(m).dot(dv.segment(k0, m)) / n;
    g_k1 = m > 1 ? dv.head(m - 1).dot(dv.segment(k0 + 1, m - 1)) / n : 0.0;
  };
  double gamma0 = 0.0;
  double gamma1 = 0.0;
  gamma_pair(0, gamma0, gamma1);
  s.standard_deviation = std::sqrt(gamma0 * n / (n - 1.0));
  s.window_lags = 1;
  s.degrees_of_freedom = n - 1.0;
  if (!(gamma0 > 0.0)) {
    return s;  // constant series: tau = 1, u = 0
  }
  // Initial monotone sequence (common/autocorrelation.hpp): S = 2 sum Gamma_m - gamma_0
  // estimates n var(mean).
  const MonotoneSequence ims = initial_monotone_sequence(s.n / 2, [&](std::size_t m) {
    if (m == 0) {
      return gamma0 + gamma1;
    }
    double g_even = 0.0;
    double g_odd = 0.0;
    gamma_pair(2 * m, g_even, g_odd);
    return g_even + g_odd;
  });
  s.window_lags = std::max<std::size_t>(1, ims.window_lags);
  const double window = 2.0 * ims.pair_sum - gamma0;
  // Bias of the centred autocovariances: E[S] = sigma^2 d / n for white noise (header).
  const auto K = static_cast<double>(s.window_lags);
  const double denominator = std::max(1.0, n - (2.0 * K + 1.0) + K * (K + 1.0) / n);
  const double var_iid = s.standard_deviation * s.standard_deviation / n;  // GUM 4.2.3
  const double var_window = window / denominator;
  double var_mean = var_iid;
  if (var_window > var_iid) {
    var_mean = var_window;
    s.degrees_of_freedom = std::max(1.0, n / (2.0 * K + 1.0));  // Priestley 1981, 6.2.4
  }
  s.autocorrelation_time = var_mean / var_iid;
  s.effective_samples = n / s.autocorrelation_time;
  s.standard_uncertainty = std::sqrt(var_mean);
  return s;
}

double welch_satterthwaite(double u_combined, double u_type_a, double nu_type_a) {
  if (!(u_type_a > 0.0) || std::isinf(nu_type_a)) {
    return kInfiniteDegreesOfFreedom;
  }
  const double r = u_combined / u_type_a;  // GUM eq. G.2b with nu_B = infinity
  return nu_type_a * r * r * r * r;
}

}  // namespace sitfly::reduction
