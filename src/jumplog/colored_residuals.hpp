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

/// The AR(1) coefficient of residuals whose lag-1 autocorrelation is r1: r1 in [0, 0.99]
/// (a negative r1 is white noise's sampling scatter; 0.99 caps the long-run variance
/// factor (1 + a) / (1 - a) at 199).
inline double ar1_coefficient(double lag1_autocorrelation) {
  return std::clamp(lag1_autocorrelation, 0.0, 0.99);
}

/// The sandwich covariance of least-squares estimates with colored residuals (Morelli &
/// Klein 1997, "Accuracy of aircraft parameter estimates from flight data with colored
/// residuals", J. Aircraft 34(1), eq. 16): C = M^-1 [sum_i sum_j J_i^T R(i - j) J_j] M^-1,
/// J_i the Jacobian rows of sample i (`components` rows each, of the weighted residuals),
/// M^-1 = (J^T J)^-1 (`information_inverse`), with R(k) modelled as AR(1), R(k) = R(0)
/// a^|k| at every lag, R(0) = 1/N sum_i r_i r_i^T and a the lag-1 coefficient per sample
/// (ar1_coefficient). For a receiver whose velocity errors are AR(1) that is their
/// correlation at every lag; the residuals' own R(k) summed to a cutoff is not: the
/// fitted parameters absorb the slow part of the noise, so its long-lag estimates are
/// biased low (negative), and the cutoff wanders between noise draws (in the 6-DOF round
/// trip with the sensor file it left the drag area 36 of 50 within 2 u). With white
/// residuals (a = 0) it is s^2 M^-1, s^2 the residual variance: it deflates as well as
/// inflates.
/// a in [0, 1). The double sum in O(N p^2)
/// by the recursion G_i = a G_(i-1) + J_i: sum_i sum_j a^|i-j| J_i^T R J_j = sum_i
/// (J_i^T R G_i + G_i^T R J_i - J_i^T R J_i).
inline Eigen::MatrixXd ar1_sandwich_covariance(const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                                               Eigen::Index components, double a,
                                               const Eigen::MatrixXd& information_inverse) {
  const Eigen::Index n = r.size() / components;
  const Eigen::Index p = J.cols();
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(components, components);
  for (Eigen::Index i = 0; i < n; ++i) {
    R += r.segment(components * i, components) * r.segment(components * i, components).transpose();
  }
  R /= static_cast<double>(n);
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(components, p);
  Eigen::MatrixXd cross = Eigen::MatrixXd::Zero(p, p);
  Eigen::MatrixXd diagonal = Eigen::MatrixXd::Zero(p, p);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto Ji = J.middleRows(components * i, components);
    G = a * G + Ji;
    cross += Ji.transpose() * R * G;
    diagonal += Ji.transpose() * R * Ji;
  }
  const Eigen::MatrixXd omega = cross + cross.transpose() - diagonal;
  const double dof = static_cast<double>(r.size()) / static_cast<double>(r.size() - p);
  Eigen::MatrixXd C = information_inverse * omega * information_inverse * dof;
  return 0.5 * (C + C.transpose());
}

}  // namespace sitfly::jumplog::detail
