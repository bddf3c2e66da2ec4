#include "reduction/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sitfly::reduction {
namespace {

/// Continued fraction of the incomplete beta function, evaluated by the modified Lentz
/// method (Abramowitz & Stegun 26.5.8; Lentz 1976, Appl. Opt. 15, 668).
double incomplete_beta_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  auto guard = [](double v) { return std::abs(v) < kTiny ? kTiny : v; };
  double c = 1.0;
  double d = 1.0 / guard(1.0 - (a + b) * x / (a + 1.0));
  double h = d;
  for (int m = 1; m <= 1000; ++m) {
    const double md = m;
    const double even = md * (b - md) * x / ((a + 2.0 * md - 1.0) * (a + 2.0 * md));
    d = 1.0 / guard(1.0 + even * d);
    c = guard(1.0 + even / c);
    h *= d * c;
    const double odd = -(a + md) * (a + b + md) * x / ((a + 2.0 * md) * (a + 2.0 * md + 1.0));
    d = 1.0 / guard(1.0 + odd * d);
    c = guard(1.0 + odd / c);
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < 1e-15) {
      break;
    }
  }
  return h;
}

/// Regularized incomplete beta I_x(a, b) (A&S 26.5.8, with the symmetry 26.5.2).
double regularized_incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) {
    return 0.0;
  }
  if (x >= 1.0) {
    return 1.0;
  }
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) {
    return front * incomplete_beta_fraction(a, b, x) / a;
  }
  return 1.0 - front * incomplete_beta_fraction(b, a, 1.0 - x) / b;
}

/// Two-sided tail P(|T_nu| > t) (A&S 26.7.1 with 26.5.27); the normal tail erfc(t/sqrt2)
/// for infinite nu.
double two_sided_tail(double nu, double t) {
  if (std::isinf(nu)) {
    return std::erfc(t / std::sqrt(2.0));
  }
  return regularized_incomplete_beta(0.5 * nu, 0.5, nu / (nu + t * t));
}

}  // namespace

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
  s.window_lags = 1;
  s.degrees_of_freedom = n - 1.0;
  if (!(gamma0 > 0.0)) {
    return s;  // constant series: tau = 1, u = 0
  }
  // Initial monotone sequence: S = 2 sum Gamma_m - gamma_0 estimates n var(mean).
  double total = 0.0;
  double previous = gamma0 + gamma(1);
  for (std::size_t m = 0; 2 * m + 1 < s.n; ++m) {
    double pair = m == 0 ? previous : gamma(2 * m) + gamma(2 * m + 1);
    if (!(pair > 0.0)) {
      break;
    }
    pair = std::min(pair, previous);
    total += pair;
    previous = pair;
    s.window_lags = 2 * m + 1;
  }
  const double window = 2.0 * total - gamma0;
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

double student_t_coverage_factor(double nu, double p) {
  // Bisection on the two-sided tail; for nu >= 1e4 (where lgamma's cancellation would
  // cost digits) the normal quantile z with the Cornish-Fisher expansion in 1/nu
  // (Abramowitz & Stegun 26.7.5; the next term is below 1e-14 there).
  const bool asymptotic = nu >= 1e4;
  const double tail = 1.0 - p;
  const double dof = asymptotic ? kInfiniteDegreesOfFreedom : nu;
  double lo = 0.0;
  double hi = 1.0;
  while (two_sided_tail(dof, hi) > tail && hi < 1e12) {
    hi *= 2.0;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (two_sided_tail(dof, mid) > tail ? lo : hi) = mid;
  }
  const double z = 0.5 * (lo + hi);
  if (!asymptotic || std::isinf(nu)) {
    return z;
  }
  const double z2 = z * z;
  const double g1 = (z2 + 1.0) * z / 4.0;
  const double g2 = ((5.0 * z2 + 16.0) * z2 + 3.0) * z / 96.0;
  const double g3 = (((3.0 * z2 + 19.0) * z2 + 17.0) * z2 - 15.0) * z / 384.0;
  return z + (g1 + (g2 + g3 / nu) / nu) / nu;
}

}  // namespace sitfly::reduction
