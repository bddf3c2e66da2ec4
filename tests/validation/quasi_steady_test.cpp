// Quasi-steady prediction: moment transfer, trim, terminal velocity, fall from rest.
#include <gtest/gtest.h>

#include <cmath>

#include "atmosphere/atmosphere.hpp"
#include "common/units.hpp"
#include "validation/quasi_steady.hpp"
#include "validation/validate.hpp"

namespace sitfly::validation {
namespace {

aero::CoefficientModel polynomial(std::vector<double> p) {
  aero::CoefficientModel c;
  c.structure = {aero::StructureKind::kPolynomial, static_cast<int>(p.size()) - 1};
  for (std::size_t i = 0; i < p.size(); ++i) {
    c.parameter_names.push_back("p" + std::to_string(i));
  }
  c.parameters = Eigen::Map<Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
  c.covariance = Eigen::MatrixXd::Zero(c.parameters.size(), c.parameters.size());
  c.alpha_min_rad = deg_to_rad(-30.0);
  c.alpha_max_rad = deg_to_rad(40.0);
  return c;
}

/// Cx = 0.08, Cz = cz0 + 0.2 alpha, Cm = 0.01 - 0.1 alpha about the MRC at Ro.
aero::Model linear_model(double cz0) {
  aero::Model m;
  m.configuration = "L";
  m.reference.area_m2 = 0.25;
  m.reference.length_m = 0.5;
  m.coefficients[aero::Coefficient::Cx] = polynomial({0.08});
  m.coefficients[aero::Coefficient::Cz] = polynomial({cz0, 0.2});
  m.coefficients[aero::Coefficient::Cm] = polynomial({0.01, -0.1});
  return m;
}

const atmosphere::ConstantAtmosphere kAir({288.15, 101325.0, 1.225, 340.3, 1.79e-5});

TEST(QuasiSteady, MomentTransferToTheCentreOfMass) {
  const aero::Model m = linear_model(0.0);
  // CoM 0.1 m ahead of the MRC along x (r = p_RoP - p_RoBcm = (-0.1, 0, 0)): at alpha = 0
  // C_Z = -Cz = 0, so no transfer; at alpha = 0.1 rad, Cz = 0.02, and
  // C_Z = -0.08 sin 0.1 - 0.02 cos 0.1, Cm_G = Cm - r_x C_Z / L.
  const Eigen::Vector3d r(-0.1, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(pitching_moment_about_com(m, r, 1.7, 0.0), 0.01);
  const double a = 0.1;
  const double CZ = -0.08 * std::sin(a) - 0.02 * std::cos(a);
  EXPECT_NEAR(pitching_moment_about_com(m, r, 1.7, a), 0.01 - 0.1 * a + 0.1 * CZ / 1.7, 1e-15);
  // Offset along z: C_X = -Cx cos a + Cz sin a enters with r_z.
  const Eigen::Vector3d rz(0.0, 0.0, 0.2);
  const double CX = -0.08 * std::cos(a) + 0.02 * std::sin(a);
  EXPECT_NEAR(pitching_moment_about_com(m, rz, 1.7, a), 0.01 - 0.1 * a + 0.2 * CX / 1.7, 1e-15);
}

TEST(QuasiSteady, TrimResultantAndTerminalVelocity) {
  const aero::Model m = linear_model(0.0);
  FlightCase f;
  f.mass_kg = 70.0;
  f.stature_m = 1.7;
  f.drop_altitude_m = 2000.0;
  const QuasiSteadyResult r = predict_quasi_steady(m, f, kAir);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(r.trim_alpha_rad, 0.1, 1e-12);  // Cm = 0.01 - 0.1 alpha
  EXPECT_NEAR(r.dCm_dalpha_per_rad, -0.1, 1e-8);
  EXPECT_NEAR(r.area_m2, 0.25 * (1.7 / 0.5) * (1.7 / 0.5), 1e-12);  // 2.89 m^2
  EXPECT_NEAR(r.Cz, 0.02, 1e-12);
  EXPECT_NEAR(r.C_R, std::hypot(0.08, 0.02), 1e-12);
  EXPECT_NEAR(r.glide_angle_rad, std::atan(0.25), 1e-12);
  ASSERT_FALSE(r.table.empty());
  const auto& row = r.table.front();
  const double vt = std::sqrt(2 * 70.0 * atmosphere::gravity_mps2(row.altitude_m) /
                              (1.225 * 2.89 * std::hypot(0.08, 0.02)));
  EXPECT_NEAR(row.v_t_mps, vt, 1e-9);
  EXPECT_NEAR(row.horizontal_mps / row.vertical_mps, 0.25, 1e-12);
  // Pure quasi-steady drift: H tan(gamma).
  EXPECT_NEAR(r.drift_m, 2000.0 * 0.25, 1e-9);
}

TEST(QuasiSteady, NoLiftFallFromRestFollowsTheTanhLaw) {
  // Cz = 0 at trim: pure drag, the point-mass fall from rest has v = v_t tanh(g t / v_t),
  // h0 - h = (v_t^2 / g) ln cosh(g t / v_t). Gravity varies by 0.06 % over the 2 km of
  // the fall (inverse square); with g and v_t at mid-height the law holds to ~1e-4.
  aero::Model m = linear_model(-0.02);  // Cz(0.1) = 0
  FlightCase f;
  f.drop_altitude_m = 2000.0;
  const QuasiSteadyResult r = predict_quasi_steady(m, f, kAir);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(r.Cz, 0.0, 1e-12);
  const double g = atmosphere::gravity_mps2(1000.0);
  const double vt = std::sqrt(2 * f.mass_kg * g / (1.225 * r.area_m2 * 0.08));
  const double T = vt / g * std::acosh(std::exp(2000.0 * g / (vt * vt)));
  EXPECT_NEAR(r.point_mass_fall_time_s / T, 1.0, 2e-4);
  EXPECT_NEAR(r.point_mass_drift_m, 0.0, 1e-9);
}

TEST(QuasiSteady, NoStableTrimIsReported) {
  aero::Model m = linear_model(0.0);
  m.coefficients[aero::Coefficient::Cm] = polynomial({0.01, 0.1});  // destabilising slope
  const QuasiSteadyResult r = predict_quasi_steady(m, FlightCase{}, kAir);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "no stable trim about the centre of mass in [-30, 40] deg");
}

TEST(Consistency, RecordedTrimMustBeARootOfCm) {
  aero::Model m = linear_model(0.0);
  m.trim.found = true;
  m.trim.alpha_rad = 0.1;
  m.trim.dCm_dalpha_per_rad = -0.1;
  const auto ok = consistency_checks(m, Tolerances{}, nullptr);
  ASSERT_EQ(ok.size(), 2U);
  EXPECT_TRUE(ok[0].pass);
  EXPECT_TRUE(ok[1].pass);
  // The curve altered after the trim was recorded: the check fails and says which.
  m.coefficients[aero::Coefficient::Cm].parameters(0) = 0.012;
  const auto bad = consistency_checks(m, Tolerances{}, nullptr);
  EXPECT_FALSE(bad[0].pass);
  EXPECT_EQ(bad[0].name, "recorded trim alpha (MRC) is a root of Cm");
  EXPECT_NEAR(bad[0].simulated, rad_to_deg(0.12), 1e-9);
}

TEST(Consistency, TabulatedModelMustEqualTheModel) {
  const aero::Model m = linear_model(0.0);
  const CsvTable good =
      parse_csv("alpha_deg,Cx,Cz\n0,0.08,0\n10,0.08,0.034906585039886591\n", "L.csv");
  for (const auto& c : consistency_checks(m, Tolerances{}, &good)) {
    EXPECT_TRUE(c.pass) << c.name;
  }
  const CsvTable altered =
      parse_csv("alpha_deg,Cx,Cz\n0,0.08,0\n10,0.09,0.034906585039886591\n", "L.csv");
  const auto checks = consistency_checks(m, Tolerances{}, &altered);
  ASSERT_EQ(checks.size(), 2U);
  EXPECT_EQ(checks[0].name, "tabulated Cx equals the model");
  EXPECT_FALSE(checks[0].pass);
  EXPECT_EQ(checks[0].note, "worst row: line 3 of L.csv, alpha 10 deg");
  EXPECT_TRUE(checks[1].pass);
}

}  // namespace
}  // namespace sitfly::validation
