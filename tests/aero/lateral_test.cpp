// Tests of the default lateral derivatives and of the lateral-at-zero-beta rule
// (src/aero/lateral.hpp).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aero/lateral.hpp"

namespace sitfly::aero {
namespace {

// One constant coefficient p0 with the 1-sigma band u (variance u^2), valid over
// [-0.5, 0.7] rad.
CoefficientModel constant(double p0, double u = 0.0) {
  CoefficientModel c;
  c.structure = {StructureKind::kPolynomial, 0};
  c.parameter_names = {"p0"};
  c.parameters = Eigen::VectorXd::Constant(1, p0);
  c.covariance = Eigen::MatrixXd::Constant(1, 1, u * u);
  c.alpha_min_rad = -0.5;
  c.alpha_max_rad = 0.7;
  return c;
}

CoefficientModel linear(double p0, double p1) {
  CoefficientModel c = constant(p0);
  c.structure = {StructureKind::kPolynomial, 1};
  c.parameter_names = {"p0", "p1"};
  c.parameters = Eigen::Vector2d(p0, p1);
  c.covariance = Eigen::Matrix2d::Zero();
  return c;
}

// Cx = 0.9, Cz = 0.5 alpha, Cm = 0.04 - 0.4 alpha: trim at 0.1 rad.
Model test_model() {
  Model m;
  m.reference.area_m2 = 0.25;
  m.reference.length_m = 0.5;
  m.coefficients[Coefficient::Cx] = constant(0.9);
  m.coefficients[Coefficient::Cz] = linear(0.0, 0.5);
  m.coefficients[Coefficient::Cm] = linear(0.04, -0.4);
  m.trim.found = true;
  m.trim.alpha_rad = 0.1;
  return m;
}

TEST(LateralRule, SignificantOnlyAboveThreeBands) {
  // |C| > 3 u: just above and just below the threshold, and exactly on it (not kept).
  EXPECT_TRUE(lateral_significant(3.01e-4, 1e-4, kLateralSignificanceSigma));
  EXPECT_FALSE(lateral_significant(2.99e-4, 1e-4, kLateralSignificanceSigma));
  EXPECT_FALSE(lateral_significant(3e-4, 1e-4, 3.0));
  EXPECT_TRUE(lateral_significant(-3.01e-4, 1e-4, 3.0));  // the magnitude counts
  EXPECT_FALSE(lateral_significant(-2.99e-4, 1e-4, 3.0));
  EXPECT_EQ(kLateralSignificanceSigma, 3.0);
}

TEST(LateralRule, DecidesEachCoefficientAtTheTrim) {
  Model m = test_model();
  m.coefficients[Coefficient::Cl] = constant(5e-5, 2e-5);    // 2.5 u: dropped
  m.coefficients[Coefficient::Cn] = constant(2e-3, 1e-4);    // 20 u: kept
  m.coefficients[Coefficient::Cy] = constant(3.3e-3, 1e-3);  // 3.3 u: kept
  const double a = default_derivative_alpha_rad(m);
  EXPECT_EQ(a, 0.1);
  const LateralDecision cl = lateral_decision(m, Coefficient::Cl, a, LateralAtZeroBeta::kAuto);
  EXPECT_FALSE(cl.use);
  EXPECT_EQ(cl.reason, "zero: |5e-05| <= 3 u = 6e-05 at the trim alpha");
  const LateralDecision cn = lateral_decision(m, Coefficient::Cn, a, LateralAtZeroBeta::kAuto);
  EXPECT_TRUE(cn.use);
  EXPECT_EQ(cn.reason, "identified: |0.002| > 3 u = 0.0003 at the trim alpha");
  EXPECT_TRUE(lateral_decision(m, Coefficient::Cy, a, LateralAtZeroBeta::kAuto).use);
  // A wider k drops the 3.3 u one.
  EXPECT_FALSE(lateral_decision(m, Coefficient::Cy, a, LateralAtZeroBeta::kAuto, 4.0).use);
  // The other rules do not look at the band.
  EXPECT_TRUE(lateral_decision(m, Coefficient::Cl, a, LateralAtZeroBeta::kIdentified).use);
  EXPECT_FALSE(lateral_decision(m, Coefficient::Cn, a, LateralAtZeroBeta::kZero).use);
  // Not identified: never flown.
  m.coefficients.erase(Coefficient::Cy);
  const LateralDecision cy =
      lateral_decision(m, Coefficient::Cy, a, LateralAtZeroBeta::kIdentified);
  EXPECT_FALSE(cy.use);
  EXPECT_EQ(cy.reason, "not identified: 0");
}

TEST(LateralDerivatives, DefaultsFollowTheDocumentedEstimates) {
  const Model m = test_model();
  const double a = 0.1;
  // By hand: CZb = -Cx sin a - Cz cos a with Cz = 0.5 a, so
  // dCZb/da = -0.9 cos a - 0.5 cos a + 0.5 a sin a; Cy_beta = dCZb/da + Cx;
  // Cn_beta = -dCm/da = 0.4; Cmq = Cnr = -|dCZb/da| 0.6^2 / 6; Clp = -|dCZb/da| 0.5^2 / 6.
  const double dCZb = -0.9 * std::cos(a) - 0.5 * std::cos(a) + 0.5 * a * std::sin(a);
  const Derivatives d = default_derivatives(m, a);
  EXPECT_NEAR(d.Cy_beta, dCZb + 0.9, 1e-7);
  EXPECT_NEAR(d.Cn_beta, 0.4, 1e-9);
  EXPECT_EQ(d.Cl_beta, 0.0);
  EXPECT_NEAR(d.Cmq, -std::abs(dCZb) * 0.36 / 6.0, 1e-7);
  EXPECT_EQ(d.Cnr, d.Cmq);
  EXPECT_NEAR(d.Clp, -std::abs(dCZb) * 0.25 / 6.0, 1e-7);
  EXPECT_EQ(d.Clr, 0.0);
  EXPECT_EQ(d.Cnp, 0.0);
  // The strip extents are parameters: twice l, four times Cmq.
  EXPECT_NEAR(default_derivatives(m, a, 1.2, 0.5).Cmq, 4.0 * d.Cmq, 1e-12);
}

TEST(LateralDerivatives, TakenAtTheTrimElseMidRange) {
  Model m = test_model();
  EXPECT_EQ(default_derivative_alpha_rad(m), 0.1);
  m.trim.found = false;
  EXPECT_DOUBLE_EQ(default_derivative_alpha_rad(m), 0.1);  // (-0.5 + 0.7) / 2
  for (auto& [c, cm] : m.coefficients) {
    cm.alpha_max_rad = 0.9;
  }
  EXPECT_DOUBLE_EQ(default_derivative_alpha_rad(m), 0.2);
}

}  // namespace
}  // namespace sitfly::aero
