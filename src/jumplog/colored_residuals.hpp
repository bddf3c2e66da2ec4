// Parameter covariance of a least-squares fit whose residuals are correlated in time
// (colored): Geyer's integrated autocorrelation time of the residuals and the sandwich
// estimator of Morelli & Klein (1997). Shared by the freefall's output-error fit
// (fit.cpp) and the climb's and canopy's circle fits (wind_circling.cpp). Private to the
// jumplog stage.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>

#include <Eigen/Core>

#include "common/autocorrelation.hpp"

namespace sitfly::jumplog::detail {

/// The residuals' autocorrelation at lag k (in samples), pooled over the `components`
/// residuals of each sample (r holds sample j's components at [components j, ...)).
inline double pooled_autocorrelation(const Eigen::VectorXd& r, Eigen::Index components,
                                     Eigen::Index k) {
  const Eigen::Index n = r.size() / components;
  double num = 0.0;
  for (Eigen::Index j = k; j < n; ++j) {
    num += r.segment(components * j, components).dot(r.segment(components * (j - k), components));
  }
  const double den = r.squaredNorm();
  return den > 0.0 ? num / den : 0.0;
}

/// The integrated autocorrelation time tau = 1 + 2 sum_k rho_k by Geyer's initial
/// monotone sequence (Geyer 1992, Statistical Science 7(4), 473-483): the pair sums
/// Gamma_m = rho_2m + rho_2m+1 are added while positive and made non-increasing, tau =
/// -1 + 2 sum Gamma_m (for an AR(1) series of lag-1 correlation a, tau = (1 + a)/(1 - a)).
/// `cutoff_lag` receives the last lag summed: where the estimated correlations stop being
/// distinguishable from noise. At least 1.
inline double geyer_autocorrelation_time(const Eigen::VectorXd& r, Eigen::Index components,
                                         Eigen::Index* cutoff_lag = nullptr) {
  const auto n = static_cast<std::size_t>(r.size() / components);
  const auto rho = [&](std::size_t k) {
    return pooled_autocorrelation(r, components, static_cast<Eigen::Index>(k));
  };
  // Pairs while 2m + 1 < n/2 (common/autocorrelation.hpp's sum, correlations not
  // covariances: Gamma_0 = 1 + rho_1).
  const MonotoneSequence s = initial_monotone_sequence(
      (n / 2) / 2, [&](std::size_t m) { return (m == 0 ? 1.0 : rho(2 * m)) + rho(2 * m + 1); });
  if (cutoff_lag != nullptr) {
    *cutoff_lag = static_cast<Eigen::Index>(s.window_lags);
  }
  return std::max(2.0 * s.pair_sum - 1.0, 1.0);
}

/// The residuals' noise modelled as AR(1) in time: R(k) = a^|k| R0 between samples k
/// apart, R0 the components x components covariance of one sample.
struct Ar1Noise {
  double a = 0.0;
  Eigen::MatrixXd R0;
};

/// Y = Sigma X with Sigma = A(a) (x) R0, A(a)_ij = a^|i-j| (the AR(1) noise's covariance
/// of every residual entry; X's rows `components` per sample): the forward and backward
/// sums f_i = a f_(i-1) + X_i, b_i = a b_(i+1) + X_i give sum_j a^|i-j| X_j = f_i + b_i -
/// X_i in O(N) per column, then R0 per sample.
inline Eigen::MatrixXd ar1_times(const Eigen::MatrixXd& X, Eigen::Index components, double a,
                                 const Eigen::MatrixXd& R0) {
  const Eigen::Index n = X.rows() / components;
  Eigen::MatrixXd Y = X;
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(components, X.cols());
  for (Eigen::Index i = 1; i < n; ++i) {
    Y.middleRows(components * i, components) += a * Y.middleRows(components * (i - 1), components);
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    b = a * b;
    Y.middleRows(components * i, components) += b;
    b += X.middleRows(components * i, components);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    Y.middleRows(components * i, components) = R0 * Y.middleRows(components * i, components);
  }
  return Y;
}

/// The rows of X moved one sample later ((L X)_i = X_(i-1), zero at the first sample):
/// r^T L r = sum_i r_i^T r_(i-1), the residuals' lag-1 product.
inline Eigen::MatrixXd one_sample_later(const Eigen::MatrixXd& X, Eigen::Index components) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(X.rows(), X.cols());
  L.bottomRows(X.rows() - components) = X.topRows(X.rows() - components);
  return L;
}

/// The expected lag-0 and lag-1 products of the residuals r = P e of a least-squares fit
/// of Jacobian J (rows of the weighted residuals, `components` per sample; M^-1 = (J^T
/// J)^-1, P = I - J M^-1 J^T) when the noise e is AR(1) of covariance Sigma = A(a) (x)
/// R0 (ar1_times). E[e^T B e] = tr(B Sigma) for zero-mean e (the expected value of a
/// quadratic form; Searle, "Linear Models", Wiley 1971, ch. 2), so with Y = Sigma J,
/// Omega = J^T Y and L the one-sample shift (one_sample_later):
///   E[r^T r]   = tr(Sigma) - tr(M^-1 Omega),
///   E[r^T L r] = tr(L Sigma) - tr(M^-1 Y^T (L J)) - tr(M^-1 (L^T J)^T Y)
///                + tr(M^-1 Omega M^-1 J^T L J),
/// tr(Sigma) = N tr R0, tr(L Sigma) = (N - 1) a tr R0. O(N p^2).
struct ResidualMoments {
  double lag0 = 0.0;  ///< E[sum_i r_i^T r_i]
  double lag1 = 0.0;  ///< E[sum_i r_i^T r_(i-1)]
};
/// The terms of ar1_residual_moments that do not depend on the noise, made once for a
/// root search over a.
class Ar1ResidualMoments {
 public:
  Ar1ResidualMoments(const Eigen::MatrixXd& J, Eigen::Index components,
                     const Eigen::MatrixXd& information_inverse)
      : J_(J),
        components_(components),
        Minv(information_inverse),
        LJ(one_sample_later(J, components)),
        earlier(Eigen::MatrixXd::Zero(J.rows(), J.cols())) {
    earlier.topRows(J.rows() - components) = J.bottomRows(J.rows() - components);  // J_(i+1)
    JtLJ = J.transpose() * LJ;
  }

  ResidualMoments operator()(double a, const Eigen::MatrixXd& R0) const {
    const Eigen::Index n = J_.rows() / components_;
    const Eigen::MatrixXd Y = ar1_times(J_, components_, a, R0);
    const Eigen::MatrixXd MO = Minv * (J_.transpose() * Y);
    ResidualMoments m;
    m.lag0 = static_cast<double>(n) * R0.trace() - MO.trace();
    m.lag1 = static_cast<double>(n - 1) * a * R0.trace() - (Minv * (Y.transpose() * LJ)).trace() -
             (Minv * (earlier.transpose() * Y)).trace() + (MO * Minv * JtLJ).trace();
    return m;
  }

 private:
  const Eigen::MatrixXd& J_;
  Eigen::Index components_;
  const Eigen::MatrixXd& Minv;
  Eigen::MatrixXd LJ, earlier, JtLJ;  // L J, L^T J, J^T L J
};

inline ResidualMoments ar1_residual_moments(const Eigen::MatrixXd& J, Eigen::Index components,
                                            double a, const Eigen::MatrixXd& R0,
                                            const Eigen::MatrixXd& information_inverse) {
  return Ar1ResidualMoments(J, components, information_inverse)(a, R0);
}

/// The AR(1) noise behind the residuals r of a least-squares fit (J, M^-1 as in
/// ar1_residual_moments). The residuals are not the noise: the fitted parameters absorb
/// the part of it that J's columns span, the slow part of colored noise most of all, so
/// the residuals' lag-0 and lag-1 products are both biased low as estimates of the
/// noise's (with 20-odd parameters and a 1 s correlation the stated u came out ~1.5x
/// small). The noise is found by the method of moments instead: R0 = s R, R = 1/N sum
/// r_i r_i^T the residuals' own covariance; a the root in [0, 0.99] of E[r^T L r] / E[r^T
/// r] = the observed ratio (pooled_autocorrelation at lag 1; the ratio's
/// expectation does not depend on s); then s makes E[r^T r] the observed r^T r. At a = 0
/// and one component s = N / (N - p). An observed ratio below white noise's expectation
/// gives a = 0; 0.99 caps the long-run variance factor (1 + a) / (1 - a) at 199.
inline Ar1Noise ar1_noise_of_residuals(const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                                       Eigen::Index components,
                                       const Eigen::MatrixXd& information_inverse) {
  const Eigen::Index n = r.size() / components;
  Ar1Noise out;
  out.R0 = Eigen::MatrixXd::Zero(components, components);
  for (Eigen::Index i = 0; i < n; ++i) {
    out.R0 +=
        r.segment(components * i, components) * r.segment(components * i, components).transpose();
  }
  out.R0 /= static_cast<double>(n);
  if (!(out.R0.trace() > 0.0)) {
    return out;
  }
  const Ar1ResidualMoments moments(J, components, information_inverse);
  const auto ratio = [&](double a) {
    const ResidualMoments m = moments(a, out.R0);
    return m.lag1 / m.lag0;
  };
  const double observed = pooled_autocorrelation(r, components, 1);
  // The root by the Illinois method (regula falsi with the stale end's value halved;
  // Dowell & Jarratt 1971, BIT 11, 168-174): the ratio rises with a.
  double lo = 0.0, hi = 0.99;
  double f_lo = ratio(lo) - observed, f_hi = ratio(hi) - observed;
  if (f_lo >= 0.0) {
    out.a = lo;
  } else if (f_hi <= 0.0) {
    out.a = hi;
  } else {
    int side = 0;
    for (int k = 0; k < 100 && hi - lo > 1e-9; ++k) {
      const double a = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
      const double f = ratio(a) - observed;
      if (f == 0.0) {
        lo = hi = a;
        break;
      }
      if (f < 0.0) {
        lo = a;
        f_lo = f;
        f_hi *= side == -1 ? 0.5 : 1.0;
        side = -1;
      } else {
        hi = a;
        f_hi = f;
        f_lo *= side == 1 ? 0.5 : 1.0;
        side = 1;
      }
    }
    out.a = 0.5 * (lo + hi);
  }
  out.R0 *= r.squaredNorm() / moments(out.a, out.R0).lag0;
  return out;
}

/// The sandwich covariance of least-squares estimates with colored residuals (Morelli &
/// Klein 1997, "Accuracy of aircraft parameter estimates from flight data with colored
/// residuals", J. Aircraft 34(1), eq. 16): C = M^-1 [sum_i sum_j J_i^T R(i - j) J_j] M^-1,
/// J_i the Jacobian rows of sample i (`components` rows each, of the weighted residuals),
/// M^-1 = (J^T J)^-1 (`information_inverse`), with R(k) = R0 a^|k| at every lag, the
/// noise of ar1_noise_of_residuals. For a receiver whose velocity errors are AR(1) that
/// is their correlation at every lag; the residuals' own R(k) summed to a cutoff is not:
/// the fitted parameters absorb the slow part of the noise, so its long-lag estimates are
/// biased low (negative), and the cutoff wanders between noise draws (in the 6-DOF round
/// trip with the sensor file it left the drag area 36 of 50 within 2 u). With white noise
/// (a = 0) it is R0 M^-1 for one component: it deflates as well as inflates. The double
/// sum in O(N p^2) as J^T (Sigma J) (ar1_times).
inline Eigen::MatrixXd ar1_sandwich_covariance(const Eigen::MatrixXd& J, Eigen::Index components,
                                               const Ar1Noise& noise,
                                               const Eigen::MatrixXd& information_inverse) {
  const Eigen::MatrixXd omega = J.transpose() * ar1_times(J, components, noise.a, noise.R0);
  Eigen::MatrixXd C = information_inverse * omega * information_inverse;
  return 0.5 * (C + C.transpose());
}

}  // namespace sitfly::jumplog::detail
