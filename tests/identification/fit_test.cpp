// Tests of one Ceres fit (src/identification/fit.hpp).
#include <gtest/gtest.h>

#include "identification/fit.hpp"
#include "synthetic.hpp"

namespace sitfly::identification {
namespace {

using aero::Coefficient;
using aero::Structure;
using aero::StructureKind;

FitData line_data(int n, double u) {
  FitData d;
  d.alpha_rad.resize(n);
  d.y.resize(n);
  d.u = Eigen::VectorXd::Constant(n, u);
  for (int i = 0; i < n; ++i) {
    d.alpha_rad[i] = -0.5 + i * (1.0 / (n - 1));
    d.y[i] = 0.2 + 0.7 * d.alpha_rad[i];
  }
  return d;
}

TEST(Fit, ExactLineByHand) {
  FitData d = line_data(11, 0.01);
  const FitResult r =
      fit_structure({StructureKind::kPolynomial, 1}, Coefficient::Cz, d, FitOptions{});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.termination, "CONVERGENCE");
  EXPECT_NEAR(r.parameters[0], 0.2, 1e-12);
  EXPECT_NEAR(r.parameters[1], 0.7, 1e-12);
  EXPECT_FALSE(r.covariance_scaled);
  // (A^T W A)^-1 for a line, by hand: var(p0) = u^2 / n when the alphas average to 0.
  EXPECT_NEAR(r.covariance(0, 0), 1e-4 / 11.0, 1e-12);
  double sxx = 0;
  for (int i = 0; i < 11; ++i) {
    sxx += d.alpha_rad[i] * d.alpha_rad[i];
  }
  EXPECT_NEAR(r.covariance(1, 1), 1e-4 / sxx, 1e-12);
  EXPECT_NEAR(r.covariance(0, 1), 0.0, 1e-14);
}

TEST(Fit, ScalesCovarianceWhenStatedUTooSmall) {
  FitData d = line_data(21, 0.01);
  testing::Normal noise(7);
  for (int i = 0; i < 21; ++i) {
    d.y[i] += 0.05 * noise();  // true scatter 5x the stated u
  }
  const FitResult r =
      fit_structure({StructureKind::kPolynomial, 1}, Coefficient::Cz, d, FitOptions{});
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.covariance_scaled);
  EXPECT_NEAR(r.scale, r.chi2 / 19.0, 1e-12);
  EXPECT_GT(r.scale, 5.0);
  EXPECT_NEAR(r.covariance(0, 0), r.scale * r.covariance_stated_u(0, 0), 1e-15);
}

TEST(Fit, RankDeficientIsRefused) {
  FitData d = line_data(8, 0.01);
  d.alpha_rad.setConstant(0.3);  // duplicated alpha only
  const FitResult r = fit_structure({StructureKind::kFourier, 1}, Coefficient::Cm, d, FitOptions{});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("rank deficient"), std::string::npos) << r.message;
  EXPECT_EQ(r.covariance.size(), 0);
}

TEST(Fit, TooFewPointsIsRefused) {
  const FitData d = line_data(3, 0.01);
  const FitResult r =
      fit_structure({StructureKind::kPolynomial, 3}, Coefficient::Cm, d, FitOptions{});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "too few points: 3 points for 4 parameters");
}

TEST(Fit, PolarRecoversNonlinearParameters) {
  FitData d;
  const int n = 25;
  d.alpha_rad.resize(n);
  d.y.resize(n);
  d.cz.resize(n);
  d.u = Eigen::VectorXd::Constant(n, 1e-3);
  for (int i = 0; i < n; ++i) {
    d.alpha_rad[i] = -0.6 + 1.2 * i / (n - 1);
    d.cz[i] = 0.8 * std::sin(d.alpha_rad[i]) + 0.05;
    d.y[i] = 0.9 + 0.6 * (d.cz[i] - 0.1) * (d.cz[i] - 0.1);
  }
  const FitResult r = fit_structure({StructureKind::kPolar, 0}, Coefficient::Cx, d, FitOptions{});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(r.parameters[0], 0.9, 1e-9);
  EXPECT_NEAR(r.parameters[1], 0.6, 1e-9);
  EXPECT_NEAR(r.parameters[2], 0.1, 1e-9);
}

TEST(Fit, RobustLossResistsOneOutlier) {
  FitData d = line_data(21, 0.01);
  testing::Normal noise(11);
  for (int i = 0; i < 21; ++i) {
    d.y[i] += 0.01 * noise();
  }
  d.y[10] += 0.5;  // one gross outlier, 50 sigma
  FitOptions plain;
  FitOptions huber;
  huber.loss = Loss::kHuber;
  huber.loss_scale = 2.0;
  FitOptions cauchy;
  cauchy.loss = Loss::kCauchy;
  cauchy.loss_scale = 2.0;
  const Structure s{StructureKind::kPolynomial, 1};
  const FitResult rp = fit_structure(s, Coefficient::Cz, d, plain);
  const FitResult rh = fit_structure(s, Coefficient::Cz, d, huber);
  const FitResult rc = fit_structure(s, Coefficient::Cz, d, cauchy);
  ASSERT_TRUE(rp.ok && rh.ok && rc.ok);
  const double shift_plain = std::abs(rp.parameters[0] - 0.2);
  const double shift_huber = std::abs(rh.parameters[0] - 0.2);
  const double shift_cauchy = std::abs(rc.parameters[0] - 0.2);
  EXPECT_GT(shift_plain, 0.02);  // 0.5 / 21
  EXPECT_LT(shift_huber, 0.25 * shift_plain);
  EXPECT_LT(shift_cauchy, 0.1 * shift_plain);
}

TEST(Fit, TQuantile) {
  // Tables of the t distribution (e.g. Abramowitz & Stegun table 26.10): t(0.975, nu).
  EXPECT_NEAR(t_quantile_975(0), 1.959963984540054, 1e-14);
  EXPECT_NEAR(t_quantile_975(-3), 1.959963984540054, 1e-14);
  EXPECT_NEAR(t_quantile_975(5), 2.5705818356, 1e-9);
  EXPECT_NEAR(t_quantile_975(10), 2.2281388520, 1e-9);
  EXPECT_NEAR(t_quantile_975(12), 2.1788128297, 1e-9);
  EXPECT_NEAR(t_quantile_975(60), 2.0002978220, 1e-9);
  EXPECT_NEAR(t_quantile_975(120), 1.9799304050, 1e-9);
}

}  // namespace
}  // namespace sitfly::identification
