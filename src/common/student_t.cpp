#include "common/student_t.hpp"

#include <cmath>
#include <limits>

namespace sitfly {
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

/// Root t > 0 of P(|T_dof| > t) = tail, from the estimate `t0`, by Newton's method
/// safeguarded with a bracket (Press et al., Numerical Recipes, 3rd ed., 9.4 "rtsafe"):
/// the slope of the two-sided tail is minus twice the density (A&S 26.7.1). The tail is
/// convex and decreasing for t > 0, so the iteration converges from any start; from a good
/// one it takes two or three tail evaluations.
double two_sided_quantile(double dof, double tail, double t0) {
  // log of the density's constant factor: normal, or Gamma((nu+1)/2) / (Gamma(nu/2) sqrt(nu pi)).
  const bool normal = std::isinf(dof);
  const double log_c =
      normal ? -0.5 * std::log(2.0 * M_PI)
             : std::lgamma(0.5 * (dof + 1.0)) - std::lgamma(0.5 * dof) - 0.5 * std::log(dof * M_PI);
  auto density = [&](double t) {
    return normal ? std::exp(log_c - 0.5 * t * t)
                  : std::exp(log_c - 0.5 * (dof + 1.0) * std::log1p(t * t / dof));
  };
  double lo = 0.0;
  double hi = std::numeric_limits<double>::infinity();
  double t = t0;
  for (int i = 0; i < 200; ++i) {
    const double g = two_sided_tail(dof, t) - tail;  // decreasing in t
    if (g == 0.0) {
      break;
    }
    (g > 0.0 ? lo : hi) = t;
    double next = t + g / (2.0 * density(t));  // Newton: t - g / g'
    if (!(next > lo && next < hi)) {
      next = std::isinf(hi) ? 2.0 * t : 0.5 * (lo + hi);  // outside the bracket
    }
    const bool converged =
        std::abs(next - t) <= 1e-15 * t || (std::isfinite(hi) && hi - lo <= 1e-15 * hi);
    t = next;
    if (converged) {
      break;
    }
  }
  return t;
}

/// Cornish-Fisher expansion of the t quantile in 1/nu about the normal quantile z
/// (Abramowitz & Stegun 26.7.5, terms g1..g4).
double cornish_fisher_t(double z, double nu) {
  const double z2 = z * z;
  const double g1 = (z2 + 1.0) * z / 4.0;
  const double g2 = ((5.0 * z2 + 16.0) * z2 + 3.0) * z / 96.0;
  const double g3 = (((3.0 * z2 + 19.0) * z2 + 17.0) * z2 - 15.0) * z / 384.0;
  const double g4 =
      ((((79.0 * z2 + 776.0) * z2 + 1482.0) * z2 - 1920.0) * z2 - 945.0) * z / 92160.0;
  return z + (g1 + (g2 + (g3 + g4 / nu) / nu) / nu) / nu;
}

}  // namespace

double student_t_coverage_factor(double nu, double p) {
  // The normal quantile z first, then for nu >= 1e3 the Cornish-Fisher expansion (its
  // first neglected term, g5 / nu^5, is below 1e-13 there; and lgamma's cancellation
  // would cost digits in the density for very large nu), else the t quantile by
  // safeguarded Newton steps from that expansion (a close start for all but tiny nu).
  const double tail = 1.0 - p;
  const double z = two_sided_quantile(kInfiniteDegreesOfFreedom, tail, 2.0);
  if (std::isinf(nu)) {
    return z;
  }
  const double estimate = cornish_fisher_t(z, nu);
  if (nu >= 1e3) {
    return estimate;
  }
  return two_sided_quantile(nu, tail, estimate > z ? estimate : z);
}

}  // namespace sitfly
