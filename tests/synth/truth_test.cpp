// Truth model: Fourier series values and derivatives, and the plausibility of the
// bundled campaign's truths (contract 6: C_R ~ 0.07-0.10 and L/D ~ 0.1-0.2 at trim).
#include <cmath>

#include <gtest/gtest.h>

#include "common/units.hpp"
#include "synth/spec.hpp"
#include "synth/truth.hpp"

namespace sitfly::synth {
namespace {

TEST(FourierSeries, ValueIsHandComputed) {
  const FourierSeries s{{1.0, 2.0, -0.5}, {3.0}};
  const double a = kPi / 3.0;
  // 1 + 2 cos(a) - 0.5 cos(2a) + 3 sin(a) = 1 + 1 + 0.25 + 3 sqrt(3)/2
  EXPECT_NEAR(s.value(a), 2.25 + 1.5 * std::sqrt(3.0), 1e-15);
  EXPECT_EQ(FourierSeries{}.value(0.7), 0.0);
}

TEST(FourierSeries, DerivativeMatchesCentralDifference) {
  const FourierSeries s{{0.1, 0.2, -0.05, 0.01}, {0.3, 0.0, -0.02}};
  for (const double a : {-1.0, -0.2, 0.0, 0.4, 1.3}) {
    const double h = 1e-6;
    const double fd = (s.value(a + h) - s.value(a - h)) / (2.0 * h);
    EXPECT_NEAR(s.derivative(a), fd, 1e-9) << a;
  }
}

TEST(TruthModel, EvaluateOrdersCoefficientsAsTheSpec) {
  TruthModel t;
  t.series[Coefficient::Cx].cos = {0.08};
  t.series[Coefficient::Cz].sin = {0.07};
  t.series[Coefficient::Cm].cos = {0.01};
  const PerCoefficient<double> c = truth(t, kPi / 2.0);
  EXPECT_DOUBLE_EQ(c[Coefficient::Cx], 0.08);
  EXPECT_DOUBLE_EQ(c[Coefficient::Cz], 0.07);
  EXPECT_DOUBLE_EQ(c[Coefficient::Cm], 0.01);
  EXPECT_EQ(c[Coefficient::Cy], 0.0);
  EXPECT_EQ(c[Coefficient::Cl], 0.0);
  EXPECT_EQ(c[Coefficient::Cn], 0.0);
}

TEST(BundledTruth, EachConfigurationTrimsStablyAtAPlausibleSitFlySpeed) {
  const Spec spec = read_spec(SITFLY_SOURCE_DIR "/tunnel_data/sitfly-2010.synth.toml");
  ASSERT_EQ(spec.configurations.size(), 3U);
  double previous_trim = -1.0;
  for (const auto& c : spec.configurations) {
    // Trim: Cm = 0 with dCm/dalpha < 0, searched on a 0.01 deg grid in the sweep.
    double trim_deg = NAN;
    for (double a = -30.0; a < 40.0; a += 0.01) {
      const double m0 = c.truth.evaluate(deg_to_rad(a))[Coefficient::Cm];
      const double m1 = c.truth.evaluate(deg_to_rad(a + 0.01))[Coefficient::Cm];
      if (m0 >= 0.0 && m1 < 0.0) {
        trim_deg = a;
      }
    }
    ASSERT_FALSE(std::isnan(trim_deg)) << c.id;
    EXPECT_GT(trim_deg, 0.0) << c.id;
    EXPECT_LT(trim_deg, 15.0) << c.id;
    EXPECT_NE(trim_deg, previous_trim);
    previous_trim = trim_deg;
    const PerCoefficient<double> t = c.truth.evaluate(deg_to_rad(trim_deg));
    const double c_r = std::hypot(t[Coefficient::Cx], t[Coefficient::Cz]);
    const double lift_to_drag = t[Coefficient::Cz] / t[Coefficient::Cx];
    // Full scale: 70 kg, S = 0.25 (1.7/0.5)^2 = 2.89 m^2, sea-level rho = 1.225 kg/m^3.
    const double v_mps = std::sqrt(2.0 * 70.0 * kStandardGravity_mps2 / (1.225 * 2.89 * c_r));
    EXPECT_GT(v_mps, 65.0) << c.id;
    EXPECT_LT(v_mps, 75.0) << c.id;
    EXPECT_GE(lift_to_drag, 0.1) << c.id;
    EXPECT_LE(lift_to_drag, 0.2) << c.id;
    EXPECT_EQ(t[Coefficient::Cy], 0.0);  // symmetric body at beta = 0
  }
}

}  // namespace
}  // namespace sitfly::synth
