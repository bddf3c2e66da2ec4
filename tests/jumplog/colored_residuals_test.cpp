// The jump-log fits' colored-residual statistics (jumplog/colored_residuals.hpp), against
// truths of their own: Geyer's integrated autocorrelation time of AR(1) residuals against
// the closed form tau = (1 + phi) / (1 - phi), pooled over one and three components; the
// sandwich covariance against its white-residual closed form and against the double sum
// of Morelli & Klein (1997) written out; and its coverage of the mean of an AR(1) series
// over many seeds, where the white-residual covariance would not cover.
#include "jumplog/colored_residuals.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "common/random.hpp"

namespace sitfly::jumplog::detail {
namespace {

/// `n` samples of `components` independent stationary AR(1) series of coefficient phi and
/// unit innovations, interleaved as the fits store their residuals (sample j at
/// [components j, components (j + 1))).
Eigen::VectorXd ar1_residuals(Rng& rng, Eigen::Index n, Eigen::Index components, double phi) {
  Eigen::VectorXd r(n * components);
  for (Eigen::Index c = 0; c < components; ++c) {
    double v = rng.normal() / std::sqrt(1.0 - phi * phi);  // from the stationary law
    for (Eigen::Index j = 0; j < n; ++j) {
      v = phi * v + rng.normal();
      r[components * j + c] = v;
    }
  }
  return r;
}

// tau = (1 + phi) / (1 - phi): 3, 9 and 19 for phi = 0.5, 0.8, 0.9. Over 100 seeds of
// 20000 samples, the mean estimate within 4 of its standard errors of the closed form and
// within 3 % of it, for one component and for three pooled (the freefall fit's velocity
// residuals). Measured: 1.0 %, 1.4 %, 1.4 % high (one component), 0.6 %, 0.5 %, 0.5 %
// (three), each within 2 se. White noise: tau >= 1, its mean within 5 % above 1 (1.015).
TEST(JumpLogAutocorrelationTime, MatchesTheClosedFormOfAr1ProcessesPooledOverComponents) {
  constexpr int kSeeds = 100;
  constexpr Eigen::Index kN = 20000;
  for (const Eigen::Index components : {Eigen::Index{1}, Eigen::Index{3}}) {
    for (const double phi : {0.0, 0.5, 0.8, 0.9}) {
      const double truth = (1.0 + phi) / (1.0 - phi);
      double sum = 0.0, sum_sq = 0.0;
      Eigen::Index lag_min = kN, lag_max = 0;
      for (int seed = 1; seed <= kSeeds; ++seed) {
        Rng rng(static_cast<std::uint64_t>(seed) * 104729U + 7U);
        const Eigen::VectorXd r = ar1_residuals(rng, kN, components, phi);
        Eigen::Index lag = -1;
        const double tau = geyer_autocorrelation_time(r, components, &lag);
        EXPECT_GE(tau, 1.0);
        sum += tau;
        sum_sq += tau * tau;
        lag_min = std::min(lag_min, lag);
        lag_max = std::max(lag_max, lag);
      }
      const double mean = sum / kSeeds;
      const double se = std::sqrt((sum_sq - kSeeds * mean * mean) / (kSeeds - 1) / kSeeds);
      std::cout << fmt::format(
          "{} component(s), phi {}: tau {:.3f}, mean estimate {:.3f} (se {:.4f}), cutoff lag "
          "{}-{}\n",
          components, phi, truth, mean, se, lag_min, lag_max);
      if (phi == 0.0) {
        EXPECT_LT(mean, 1.05) << components;
        continue;
      }
      EXPECT_LT(std::abs(mean - truth), 4.0 * se) << components << " " << phi;
      EXPECT_NEAR(mean / truth, 1.0, 0.03) << components << " " << phi;
      // The cutoff: past the correlation's e-folding lag -1/ln(phi) (1.4, 4.5, 9.5).
      EXPECT_GT(static_cast<double>(lag_min), -1.0 / std::log(phi)) << components << " " << phi;
    }
  }
  EXPECT_EQ(geyer_autocorrelation_time(Eigen::VectorXd(), 1), 1.0);
  EXPECT_EQ(geyer_autocorrelation_time(Eigen::VectorXd::Zero(30), 3), 1.0);
}

TEST(JumpLogAutocorrelationTime, PooledOverComponentsTheLagIsInSamples) {
  // The pooled lag-k correlation of one component is sum r_j r_(j-k) / sum r_j^2.
  const Eigen::Vector4d r(1.0, 2.0, -1.0, 3.0);
  EXPECT_DOUBLE_EQ(pooled_autocorrelation(r, 1, 1), (2.0 - 2.0 - 3.0) / 15.0);
  EXPECT_DOUBLE_EQ(pooled_autocorrelation(r, 2, 1), (1.0 * -1.0 + 2.0 * 3.0) / 15.0);
}

/// A random Jacobian of n samples x components rows and p columns.
Eigen::MatrixXd random_jacobian(Rng& rng, Eigen::Index rows, Eigen::Index p) {
  Eigen::MatrixXd J(rows, p);
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index k = 0; k < p; ++k) {
      J(i, k) = rng.normal() + (k == 0 ? 1.0 : 0.0);
    }
  }
  return J;
}

TEST(JumpLogSandwichCovariance, WhiteNoiseGivesItsVarianceTimesTheInverseInformation) {
  // a = 0, one component: C = R0 (J^T J)^-1; R0 below 1 deflates it below (J^T J)^-1.
  Rng rng(5);
  const Eigen::Index n = 200, p = 3;
  const Eigen::MatrixXd J = random_jacobian(rng, n, p);
  const Eigen::MatrixXd M_inv = (J.transpose() * J).inverse();
  for (const double variance : {0.09, 6.25}) {
    const Ar1Noise white{0.0, Eigen::MatrixXd::Constant(1, 1, variance)};
    const Eigen::MatrixXd C = ar1_sandwich_covariance(J, 1, white, M_inv);
    EXPECT_LT((C - variance * M_inv).norm(), 1e-12 * variance * M_inv.norm()) << variance;
    EXPECT_EQ(C(0, 0) < M_inv(0, 0), variance < 1.0) << variance;  // deflates and inflates
  }
}

/// Sigma = A(a) (x) R0 written out, A(a)_ij = a^|i-j|.
Eigen::MatrixXd dense_ar1_covariance(Eigen::Index n, double a, const Eigen::MatrixXd& R0) {
  const Eigen::Index c = R0.rows();
  Eigen::MatrixXd S(n * c, n * c);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      S.block(c * i, c * j, c, c) = std::pow(a, static_cast<double>(std::abs(i - j))) * R0;
    }
  }
  return S;
}

TEST(JumpLogSandwichCovariance, IsMorelliAndKleinsDoubleSum) {
  // C = M^-1 [sum_i sum_j a^|i-j| J_i^T R0 J_j] M^-1 (Morelli & Klein 1997, eq. 16 with
  // R(k) = R0 a^|k|), written out in O(N^2) for two components.
  Rng rng(11);
  const Eigen::Index n = 60, components = 2, p = 3;
  const Eigen::MatrixXd J = random_jacobian(rng, n * components, p);
  const Eigen::MatrixXd M_inv = (J.transpose() * J).inverse();
  Eigen::Matrix2d R0;
  R0 << 1.3, -0.4, -0.4, 0.7;
  for (const double a : {0.0, 0.35, 0.9}) {
    Eigen::MatrixXd omega = Eigen::MatrixXd::Zero(p, p);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        omega += std::pow(a, static_cast<double>(std::abs(i - j))) *
                 J.middleRows(components * i, components).transpose() * R0 *
                 J.middleRows(components * j, components);
      }
    }
    const Eigen::MatrixXd expected = M_inv * omega * M_inv;
    const Eigen::MatrixXd C = ar1_sandwich_covariance(J, components, Ar1Noise{a, R0}, M_inv);
    EXPECT_LT((C - expected).norm(), 1e-10 * expected.norm()) << a;
  }
}

TEST(JumpLogAr1Noise, TheResidualMomentsAreTheTracesOfTheProjectedNoiseCovariance) {
  // E[r^T r] = tr(P Sigma P) and E[r^T L r] = tr(L P Sigma P), P = I - J M^-1 J^T, with
  // every matrix written out (three components, as the freefall fit's velocities).
  Rng rng(17);
  const Eigen::Index n = 40, components = 3, p = 4;
  const Eigen::MatrixXd J = random_jacobian(rng, n * components, p);
  const Eigen::MatrixXd M_inv = (J.transpose() * J).inverse();
  Eigen::Matrix3d R0;
  R0 << 1.0, 0.3, -0.2, 0.3, 2.0, 0.1, -0.2, 0.1, 0.5;
  const Eigen::MatrixXd P =
      Eigen::MatrixXd::Identity(n * components, n * components) - J * M_inv * J.transpose();
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n * components, n * components);
  for (Eigen::Index i = 1; i < n; ++i) {
    L.block(components * i, components * (i - 1), components, components).setIdentity();
  }
  for (const double a : {0.0, 0.5, 0.95}) {
    const Eigen::MatrixXd PSP = P * dense_ar1_covariance(n, a, R0) * P;
    const ResidualMoments m = ar1_residual_moments(J, components, a, R0, M_inv);
    EXPECT_NEAR(m.lag0, PSP.trace(), 1e-10 * PSP.trace()) << a;
    EXPECT_NEAR(m.lag1, (L * PSP).trace(), 1e-10 * PSP.trace()) << a;
    const Eigen::MatrixXd SJ = dense_ar1_covariance(n, a, R0) * J;
    EXPECT_LT((ar1_times(J, components, a, R0) - SJ).norm(), 1e-12 * SJ.norm()) << a;
  }
}

/// Hat functions of time: `knots` per component, linear between knots spread evenly over
/// the n samples (the shape of the freefall fit's per-band parameters).
Eigen::MatrixXd hat_jacobian(Eigen::Index n, Eigen::Index components, Eigen::Index knots) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n * components, components * knots);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x =
        static_cast<double>(i) / static_cast<double>(n - 1) * static_cast<double>(knots - 1);
    const auto k = std::min(static_cast<Eigen::Index>(x), knots - 2);
    const double w = x - static_cast<double>(k);
    for (Eigen::Index c = 0; c < components; ++c) {
      J(components * i + c, components * k + c) = 1.0 - w;
      J(components * i + c, components * (k + 1) + c) = w;
    }
  }
  return J;
}

// Parameters that absorb the noise's slow part: 3 components of AR(1) noise (phi = 0.9,
// unit innovations, 600 samples), each fitted by 8 hat functions of time (p = 24; the
// truth is 0). Over 200 seeds the moment estimator's a lies within 0.01 of phi on the
// mean, and the sandwich with it covers the parameters: z RMS within [0.9, 1.1], at least
// 92 % within 2 u (95.45 % expected). The residuals' own lag-1 correlation and variance
// (the estimator that ignores the absorption) give a below phi and z RMS above 1.2.
// Measured: see the printed line.
TEST(JumpLogAr1Noise, FindsTheNoiseThatTheFittedParametersPartlyAbsorbed) {
  constexpr int kSeeds = 200;
  constexpr Eigen::Index kN = 600, kComponents = 3, kKnots = 8;
  constexpr double kPhi = 0.9;
  const Eigen::MatrixXd J = hat_jacobian(kN, kComponents, kKnots);
  const Eigen::MatrixXd M_inv = (J.transpose() * J).inverse();
  const auto p = J.cols();
  double a_sum = 0.0, a_naive_sum = 0.0, z2 = 0.0, z2_naive = 0.0;
  int within = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed) * 6151U + 1U);
    const Eigen::VectorXd e = ar1_residuals(rng, kN, kComponents, kPhi);
    const Eigen::VectorXd theta = M_inv * (J.transpose() * e);
    const Eigen::VectorXd r = e - J * theta;
    const Ar1Noise noise = ar1_noise_of_residuals(J, r, kComponents, M_inv);
    const Eigen::MatrixXd C = ar1_sandwich_covariance(J, kComponents, noise, M_inv);
    Ar1Noise naive{std::clamp(pooled_autocorrelation(r, kComponents, 1), 0.0, 0.99),
                   Eigen::MatrixXd::Zero(kComponents, kComponents)};
    for (Eigen::Index i = 0; i < kN; ++i) {
      naive.R0 += r.segment(kComponents * i, kComponents) *
                  r.segment(kComponents * i, kComponents).transpose() /
                  static_cast<double>(kN - p / kComponents);
    }
    const Eigen::MatrixXd C_naive = ar1_sandwich_covariance(J, kComponents, naive, M_inv);
    a_sum += noise.a;
    a_naive_sum += naive.a;
    for (Eigen::Index k = 0; k < p; ++k) {
      const double z = theta[k] / std::sqrt(C(k, k));
      z2 += z * z;
      within += std::abs(z) <= 2.0 ? 1 : 0;
      z2_naive += theta[k] * theta[k] / C_naive(k, k);
    }
  }
  const double n_z = static_cast<double>(kSeeds * p);
  const double rms = std::sqrt(z2 / n_z), rms_naive = std::sqrt(z2_naive / n_z);
  std::cout << fmt::format(
      "AR(1) phi {} behind {} hat parameters, {} seeds: a {:.4f} (residuals' own lag-1: "
      "{:.4f}); z RMS {:.3f}, within 2 u {}/{}; the residuals' own: z RMS {:.3f}\n",
      kPhi, p, kSeeds, a_sum / kSeeds, a_naive_sum / kSeeds, rms, within, static_cast<int>(n_z),
      rms_naive);
  EXPECT_NEAR(a_sum / kSeeds, kPhi, 0.01);
  EXPECT_GT(rms, 0.9);
  EXPECT_LT(rms, 1.1);
  EXPECT_GE(within, static_cast<int>(0.92 * n_z));
  EXPECT_LT(a_naive_sum / kSeeds, kPhi - 0.02);
  EXPECT_GT(rms_naive, 1.2);
}

// The mean of an AR(1) series (phi = 0.8, 2000 samples; J a column of ones): the sandwich
// with the moment estimator's noise states u = sqrt(C), and over 400 seeds the errors' z
// RMS lies within 1 +- 0.1 (its standard error 1/sqrt(800) = 0.035, plus the
// coefficient's own scatter through the long-run factor 9 +- 0.7) with at least 92 %
// within 2 u (95.45 % expected, binomial sd 1.0 %). The white covariance (a = 0) of the
// same fits understates u by sqrt(9): z RMS near 3. Measured: see the printed line.
TEST(JumpLogSandwichCovariance, CoversTheMeanOfAnAr1SeriesOverManySeeds) {
  constexpr int kSeeds = 400;
  constexpr Eigen::Index kN = 2000;
  const Eigen::MatrixXd J = Eigen::MatrixXd::Ones(kN, 1);
  const Eigen::MatrixXd M_inv = Eigen::MatrixXd::Constant(1, 1, 1.0 / kN);
  double z2 = 0.0, z2_white = 0.0;
  int within = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed) * 7907U + 3U);
    const Eigen::VectorXd x = ar1_residuals(rng, kN, 1, 0.8);
    const double mean = x.mean();  // the truth is 0
    const Eigen::VectorXd r = x.array() - mean;
    const Ar1Noise noise = ar1_noise_of_residuals(J, r, 1, M_inv);
    const double u = std::sqrt(ar1_sandwich_covariance(J, 1, noise, M_inv)(0, 0));
    const double u_white =
        std::sqrt(ar1_sandwich_covariance(J, 1, Ar1Noise{0.0, noise.R0}, M_inv)(0, 0));
    z2 += (mean / u) * (mean / u);
    z2_white += (mean / u_white) * (mean / u_white);
    within += std::abs(mean) <= 2.0 * u ? 1 : 0;
  }
  const double rms = std::sqrt(z2 / kSeeds), rms_white = std::sqrt(z2_white / kSeeds);
  std::cout << fmt::format(
      "AR(1) mean over {} seeds: z RMS {:.3f}, within 2 u {}; white covariance z RMS {:.3f}\n",
      kSeeds, rms, within, rms_white);
  EXPECT_GT(rms, 0.9);
  EXPECT_LT(rms, 1.1);
  EXPECT_GE(within, static_cast<int>(0.92 * kSeeds));
  EXPECT_GT(rms_white, 2.5);
}

// White residuals of a fit: a = 0 when their lag-1 product lies below white noise's
// expectation, and then R0 is their variance times N / (N - p) (one component).
TEST(JumpLogAr1Noise, WhiteResidualsBelowTheirExpectationGiveTheDegreesOfFreedomFactor) {
  Rng rng(23);
  const Eigen::Index n = 300, p = 4;
  const Eigen::MatrixXd J = random_jacobian(rng, n, p);
  const Eigen::MatrixXd M_inv = (J.transpose() * J).inverse();
  int zero = 0;
  for (int seed = 0; seed < 40; ++seed) {
    Eigen::VectorXd e(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      e[i] = 0.7 * rng.normal();
    }
    const Eigen::VectorXd r = e - J * (M_inv * (J.transpose() * e));
    const Ar1Noise noise = ar1_noise_of_residuals(J, r, 1, M_inv);
    const double white_ratio = ar1_residual_moments(J, 1, 0.0, noise.R0, M_inv).lag1 /
                               ar1_residual_moments(J, 1, 0.0, noise.R0, M_inv).lag0;
    if (pooled_autocorrelation(r, 1, 1) <= white_ratio) {
      ++zero;
      EXPECT_EQ(noise.a, 0.0);
      EXPECT_NEAR(noise.R0(0, 0), r.squaredNorm() / static_cast<double>(n - p),
                  1e-12 * noise.R0(0, 0));
    } else {
      EXPECT_GT(noise.a, 0.0);
    }
  }
  EXPECT_GT(zero, 5);  // about half the seeds fall below their expectation
}

}  // namespace
}  // namespace sitfly::jumplog::detail
