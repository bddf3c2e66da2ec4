// The step functions on the reduction's per-sample path (spec "Reduction, in order",
// steps 3-9): the wind-axis rows, the coefficients at them, the tare lookup, the
// per-sample composition of steps 5-8 and the uncertainty of a point, each against the
// steps it composes or against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "common/units.hpp"
#include "reduction/statistics.hpp"
#include "reduction/steps.hpp"

namespace sitfly::reduction {
namespace {

Vector6d v6(double a, double b, double c, double d, double e, double f) {
  Vector6d v;
  v << a, b, c, d, e, f;
  return v;
}

/// (Cx, Cy, Cz, Cl, Cm, Cn).
PerCoefficient<double> per(double cx, double cy, double cz, double cl, double cm, double cn) {
  return {{cx, cy, cz, cl, cm, cn}};
}

// A closed section 1.5 m x 1.5 m, upflow 0.3 deg, an offset MRC.
campaign::Campaign campaign_with(campaign::BalanceAxes axes) {
  campaign::Campaign c;
  c.balance.axes = axes;
  c.facility.test_section = campaign::TestSection::kClosed;
  c.facility.width_m = 1.5;
  c.facility.height_m = 1.5;
  c.facility.upflow_deg = 0.3;
  c.facility.q_uncertainty_rel = 0.01;
  c.facility.alpha_uncertainty_deg = 0.1;
  c.model.reference_area_m2 = 0.25;
  c.model.reference_length_m = 0.5;
  c.model.volume_m3 = 0.0105;
  c.model.mrc_from_bmc_m = Eigen::Vector3d(0.02, 0.0, -0.05);
  c.model.mass_kg = 12.0;
  c.model.cg_from_bmc_m = Eigen::Vector3d(0.01, 0.0, 0.03);
  c.balance.load_uncertainty = v6(0.5, 0.5, 0.5, 0.05, 0.05, 0.05);
  return c;
}

TEST(WindAxes, RowsGiveTheSpecFormulas) {
  // Spec "Axes and signs": D = -(X cos a cos b + Y sin b + Z sin a cos b),
  // Side = -X cos a sin b + Y cos b - Z sin a sin b, Lift = X sin a - Z cos a.
  const double a = 0.7;
  const double b = 0.2;
  const Vector6d F = v6(-30, 4, -12, 1, 2, 3);
  const Eigen::Vector3d w = wind_axis_forces(F, wind_axis_rows(a, b));
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  EXPECT_NEAR(w[0], -(F[0] * ca * cb + F[1] * sb + F[2] * sa * cb), 1e-12);
  EXPECT_NEAR(w[1], -F[0] * ca * sb + F[1] * cb - F[2] * sa * sb, 1e-12);
  EXPECT_NEAR(w[2], F[0] * sa - F[2] * ca, 1e-12);
}

TEST(Coefficients, AtTheWindRowsAreTheCoefficientsAtTheAngles) {
  const double a = 0.4;
  const double b = -0.1;
  const Vector6d F = v6(-49, 24.5, -122.5, 12.25, -6.125, 24.5);
  const PerCoefficient<double> at_rows = coefficients(F, wind_axis_rows(a, b), 980.0, 0.25, 0.5);
  const PerCoefficient<double> at_angles = coefficients(F, a, b, 980.0, 0.25, 0.5);
  EXPECT_EQ(at_rows, at_angles);
  const Eigen::Vector3d w = wind_axis_forces(F, a, b);
  EXPECT_NEAR(at_rows[Coefficient::Cx], w[0] / 245.0, 1e-15);   // D
  EXPECT_NEAR(at_rows[Coefficient::Cy], w[1] / 245.0, 1e-15);   // Side
  EXPECT_NEAR(at_rows[Coefficient::Cz], w[2] / 245.0, 1e-15);   // Lift
  EXPECT_NEAR(at_rows[Coefficient::Cl], 12.25 / 122.5, 1e-15);  // moments over q S h
  EXPECT_NEAR(at_rows[Coefficient::Cm], -6.125 / 122.5, 1e-15);
  EXPECT_NEAR(at_rows[Coefficient::Cn], 24.5 / 122.5, 1e-15);
}

// SampleReduction::evaluate is steps 5-8 in order, for both balance kinds.
void expect_composition(campaign::BalanceAxes axes) {
  const campaign::Campaign c = campaign_with(axes);
  SampleReduction sample(c);
  const Vector6d net = v6(-40, 3, -110, 1.5, -4, 0.7);
  const double a = deg_to_rad(25.0);
  const double b = deg_to_rad(-4.0);
  const double q = 950.0;
  const double up = deg_to_rad(0.3);
  Vector6d F =
      axes == campaign::BalanceAxes::kTunnel ? rotate_loads(body_from_tunnel(a, b), net) : net;
  F = transfer_moments(F, c.model.mrc_from_bmc_m);
  const WallGeometry g{c.facility.test_section, c.facility.section_area_m2(), c.model.volume_m3,
                       c.model.reference_area_m2, c.facility.corrections};
  const WallCorrected expected = correct_for_walls(coefficients(F, a + up, b, q, 0.25, 0.5), q, g);
  for (int twice = 0; twice < 2; ++twice) {  // the second call uses the cached attitude
    const auto out = sample.evaluate(net, a, b, q);
    EXPECT_EQ(out.wc.C, expected.C);
    EXPECT_EQ(out.wc.q_corr_Pa, expected.q_corr_Pa);
    EXPECT_EQ(out.alpha_rad, a + up + expected.dalpha_rad);
  }
}

TEST(SampleReduction, IsStepsFiveToEightForABodyAxisBalance) {
  expect_composition(campaign::BalanceAxes::kBody);
}

TEST(SampleReduction, IsStepsFiveToEightForATunnelAxisBalance) {
  expect_composition(campaign::BalanceAxes::kTunnel);
}

TEST(SampleReduction, ANewSetAngleIsNotServedFromTheCache) {
  const campaign::Campaign c = campaign_with(campaign::BalanceAxes::kBody);
  SampleReduction sample(c);
  const Vector6d net = v6(-40, 3, -110, 1.5, -4, 0.7);
  const auto first = sample.evaluate(net, 0.1, 0.0, 900.0);
  const auto second = sample.evaluate(net, 0.5, 0.0, 900.0);
  SampleReduction fresh(c);
  const auto expected = fresh.evaluate(net, 0.5, 0.0, 900.0);
  EXPECT_NE(first.wc.C[Coefficient::Cx], second.wc.C[Coefficient::Cx]);
  EXPECT_EQ(second.wc.C[Coefficient::Cx], expected.wc.C[Coefficient::Cx]);
  EXPECT_EQ(second.wc.C[Coefficient::Cz], expected.wc.C[Coefficient::Cz]);
}

TEST(TareLookup, TablesInterpolatedAndSupportScaledByQ) {
  const campaign::Campaign c = campaign_with(campaign::BalanceAxes::kBody);
  campaign::RunSpec run;
  run.tare = "tare1";
  run.support = "support1";
  const TareTable weight({{0.0, 0.0, v6(0, 0, 10, 0, 1, 0)}, {10.0, 0.0, v6(2, 0, 12, 0, 3, 0)}},
                         0.05);
  const TareTable support(
      {{0.0, 0.0, v6(0.001, 0, 0, 0, 0, 0)}, {10.0, 0.0, v6(0.003, 0, 0, 0, 0, 0)}}, 0.05);
  TareLookup tares(c, run, &weight, &support);
  ASSERT_FALSE(tares.at(2.5, 0.0));
  // Weight at 2.5 deg: (0.5, 0, 10.5, 0, 1.5, 0); support 0.0015 N/Pa times q = 800 Pa.
  const Vector6d net = tares.net(v6(5, 1, 20, 0, 2, 0), 800.0);
  EXPECT_TRUE(net.isApprox(v6(5 - 0.5 - 1.2, 1, 20 - 10.5, 0, 2 - 1.5, 0), 1e-14))
      << net.transpose();
}

TEST(TareLookup, AnAngleOutsideTheSweepIsAMissNamingTheRun) {
  const campaign::Campaign c = campaign_with(campaign::BalanceAxes::kBody);
  campaign::RunSpec run;
  run.tare = "tare1";
  const TareTable weight({{0.0, 0.0, v6(0, 0, 10, 0, 1, 0)}, {10.0, 0.0, v6(2, 0, 12, 0, 3, 0)}},
                         0.05);
  TareLookup tares(c, run, &weight, nullptr);
  const auto miss = tares.at(10.5, 0.0);
  ASSERT_TRUE(miss);
  EXPECT_EQ(miss->rule, "outside_tare_sweep");
  EXPECT_NE(miss->message.find("tare run 'tare1'"), std::string::npos) << miss->message;
  EXPECT_FALSE(tares.at(10.0, 0.0));
}

TEST(TareLookup, WithoutATareRunTheWeightIsAnalytic) {
  const campaign::Campaign c = campaign_with(campaign::BalanceAxes::kBody);
  campaign::RunSpec run;
  TareLookup tares(c, run, nullptr, nullptr);
  ASSERT_FALSE(tares.at(20.0, 3.0));
  const Vector6d loads = v6(5, 1, 20, 0, 2, 0);
  const Vector6d expected =
      loads - analytic_weight_tare(12.0, *c.model.cg_from_bmc_m, deg_to_rad(20.0), deg_to_rad(3.0),
                                   campaign::BalanceAxes::kBody);
  EXPECT_TRUE(tares.net(loads, 900.0).isApprox(expected, 1e-15));
}

TEST(Uncertainty, TypeAIsEachSeriesMeanInCoefficientOrder) {
  PerCoefficient<std::vector<double>> series;
  for (const Coefficient c : kAllCoefficients) {
    const auto k = static_cast<double>(index(c));
    for (int i = 0; i < 40; ++i) {
      series[c].push_back(k + 0.01 * std::sin(1.7 * i + k));
    }
  }
  const TypeA a = type_a(series);
  for (const Coefficient c : kAllCoefficients) {
    const SeriesStatistics st = autocorrelated_mean(series[c]);
    EXPECT_EQ(a.mean[c], st.mean) << name(c);
    EXPECT_EQ(a.u[c], st.standard_uncertainty) << name(c);
    EXPECT_EQ(a.tau[c], st.autocorrelation_time) << name(c);
    EXPECT_EQ(a.nu[c], st.degrees_of_freedom) << name(c);
  }
}

TEST(Uncertainty, TypeBOfQAloneIsTheRelativeUncertaintyOfTheCoefficients) {
  // With only q uncertain and no blockage (open section, no lift interference):
  // C ~ 1/q, so u(C) = C u_rel / (1 - u_rel^2) by the central difference.
  campaign::Campaign c = campaign_with(campaign::BalanceAxes::kBody);
  c.facility.test_section = campaign::TestSection::kOpen;
  c.facility.corrections.lift_interference_delta = 0.0;
  c.facility.alpha_uncertainty_deg = 0.0;
  c.balance.load_uncertainty.setZero();
  SampleReduction sample(c);
  const Vector6d net = v6(-40, 3, -110, 1.5, -4, 0.7);
  const double q = 1000.0;
  const PerCoefficient<double> C = sample.evaluate(net, 0.2, 0.0, q).wc.C;
  const PerCoefficient<double> var =
      type_b_variance(sample, net, 0.2, 0.0, q, c.balance, c.facility);
  const double r = 0.01;
  for (const Coefficient k : kAllCoefficients) {
    EXPECT_NEAR(std::sqrt(var[k]), std::abs(C[k]) * r / (1 - r * r), 1e-12 * std::abs(C[k]))
        << name(k);
  }
  c.facility.q_uncertainty_rel = 0.0;
  EXPECT_EQ(type_b_variance(sample, net, 0.2, 0.0, q, c.balance, c.facility),
            PerCoefficient<double>{});
}

TEST(Uncertainty, CombinedIsTheRootSumOfSquares) {
  const PerCoefficient<double> u =
      combined_uncertainty(per(3, 0, 1, 0, 0, 2), per(16, 4, 0, 0, 1, 0));
  EXPECT_EQ(u, per(5, 2, 1, 0, 1, 2));  // exact: every root is of a perfect square
}

}  // namespace
}  // namespace sitfly::reduction
