// The virtual tunnel's physics against the spec's reduction formulas written out
// literally here (the forward direction), so that every inverse is checked exactly.
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "common/units.hpp"
#include "synth/tunnel.hpp"

namespace sitfly::synth {
namespace {

FacilitySpec closed_section() {
  FacilitySpec f;
  f.width_m = 1.2;
  f.height_m = 1.2;
  return f;
}

ModelSpec model() {
  ModelSpec m;
  m.reference_area_m2 = 0.25;
  m.reference_length_m = 0.5;
  m.volume_m3 = 0.0021;
  m.mrc_from_bmc_m = Eigen::Vector3d(0.02, 0.0, -0.015);
  return m;
}

TEST(WallCorrections, ClosedSectionHandValues) {
  const WallCorrections w = wall_corrections(closed_section(), model());
  EXPECT_NEAR(w.eps_sb, 0.9 * 0.0021 / std::pow(1.44, 1.5), 1e-15);
  EXPECT_NEAR(w.wake_per_Cx, 1.25 * 0.25 / 1.44, 1e-15);
  EXPECT_NEAR(w.k_lift, 0.125 * 0.25 / 1.44, 1e-15);
}

TEST(WallCorrections, OpenSectionHasOnlyLiftInterference) {
  FacilitySpec f;
  f.closed = false;
  f.diameter_m = 2.0;
  f.lift_interference_delta = -0.25;
  const WallCorrections w = wall_corrections(f, model());
  EXPECT_EQ(w.eps_sb, 0.0);
  EXPECT_EQ(w.wake_per_Cx, 0.0);
  EXPECT_NEAR(w.k_lift, -0.25 * 0.25 / kPi, 1e-15);
}

TEST(CorrectedAlpha, SolvesTheLiftInterferenceEquation) {
  TruthModel t;
  t.series[Coefficient::Cz] = {{0.003},
                               {0.6, 0.0, -0.05}};  // a steep lift curve makes it non-trivial
  const double k = 0.03;
  for (const double ag : {-0.5, 0.0, 0.2, 0.7}) {
    const double a = corrected_alpha(t, ag, k, 0.001);
    EXPECT_NEAR(a, ag + k * (t.series[Coefficient::Cz].value(a) + 0.001), 1e-15);
  }
}

/// Spec step 8 forward: uncorrected -> corrected coefficients (alpha part aside).
PerCoefficient<double> correct(const PerCoefficient<double>& u, const FacilitySpec& f,
                               const ModelSpec& m) {
  const double C = f.section_area_m2();
  const double eps_sb = f.solid_blockage_factor * m.volume_m3 / std::pow(C, 1.5);
  const double eps_wb = (f.maskell_theta / 2.0) * u[Coefficient::Cx] * m.reference_area_m2 / C;
  const double qc_over_q = std::pow(1.0 + eps_sb + eps_wb, 2);
  PerCoefficient<double> c = u * (1.0 / qc_over_q);
  const double k = f.lift_interference_delta * m.reference_area_m2 / C;
  c[Coefficient::Cx] += k * c[Coefficient::Cz] * c[Coefficient::Cz];
  return c;
}

TEST(Uncorrect, IsTheExactInverseOfStep8) {
  const FacilitySpec f = closed_section();
  const ModelSpec m = model();
  PerCoefficient<double> truth;
  truth.values = {0.085, 0.001, 0.02, -0.0004, 0.012, 0.0003};
  const PerCoefficient<double> u = uncorrect(truth, wall_corrections(f, m));
  EXPECT_GT(u[Coefficient::Cx],
            truth[Coefficient::Cx] * 1.02);  // blockage is visible: a few percent
  const PerCoefficient<double> back = correct(u, f, m);
  for (const Coefficient k : kAllCoefficients) {
    EXPECT_NEAR(back[k], truth[k], 1e-16) << sitfly::name(k);
  }
}

TEST(BodyFromTunnel, FirstColumnIsTheSpecVelocityDirection) {
  const double a = 0.3;
  const double b = -0.1;
  const Eigen::Matrix3d C = body_from_tunnel(a, b);
  const Eigen::Vector3d v(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
  EXPECT_LT((C.col(0) - v).norm(), 1e-15);
  EXPECT_LT((C.transpose() * C - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(C.determinant(), 1.0, 1e-15);
}

TEST(AeroLoads, SpecFormulasAndMomentTransferRecoverTheCoefficients) {
  const ModelSpec m = model();
  PerCoefficient<double> u;
  u.values = {0.09, -0.004, 0.03, 0.001, -0.02, 0.002};
  const double q = 950.0;
  const double a = deg_to_rad(25.0);
  const double b = deg_to_rad(4.0);
  const Vector6d F = aero_loads_body(u, q, a, b, m);
  const double X = F[0];
  const double Y = F[1];
  const double Z = F[2];
  // Spec "Axes and signs", literally.
  const double D =
      -(X * std::cos(a) * std::cos(b) + Y * std::sin(b) + Z * std::sin(a) * std::cos(b));
  const double side =
      -X * std::cos(a) * std::sin(b) + Y * std::cos(b) - Z * std::sin(a) * std::sin(b);
  const double lift = X * std::sin(a) - Z * std::cos(a);
  const double qS = q * m.reference_area_m2;
  EXPECT_NEAR(D / qS, u[Coefficient::Cx], 1e-15);
  EXPECT_NEAR(side / qS, u[Coefficient::Cy], 1e-15);
  EXPECT_NEAR(lift / qS, u[Coefficient::Cz], 1e-15);
  // Spec step 5: M_mrc = M_bmc - d x F.
  const Eigen::Vector3d M_mrc = F.tail<3>() - m.mrc_from_bmc_m.cross(Eigen::Vector3d(F.head<3>()));
  const double qSh = qS * m.reference_length_m;
  EXPECT_NEAR(M_mrc[0] / qSh, u[Coefficient::Cl], 1e-15);
  EXPECT_NEAR(M_mrc[1] / qSh, u[Coefficient::Cm], 1e-15);
  EXPECT_NEAR(M_mrc[2] / qSh, u[Coefficient::Cn], 1e-15);
}

TEST(BalanceAxes, TunnelBalanceRotatesBackWithTheAttitude) {
  Vector6d body;
  body << -20.0, 1.0, -5.0, 0.1, 2.0, -0.3;
  EXPECT_EQ(to_balance_axes(body, BalanceAxes::kBody, 0.4, 0.1), body);
  const Vector6d tunnel = to_balance_axes(body, BalanceAxes::kTunnel, 0.4, 0.1);
  const Eigen::Matrix3d R_BT = body_from_tunnel(0.4, 0.1);
  EXPECT_LT((R_BT * tunnel.head<3>() - body.head<3>()).norm(), 1e-13);
  EXPECT_LT((R_BT * tunnel.tail<3>() - body.tail<3>()).norm(), 1e-13);
  // Pure alpha: the body x axis seen from the tunnel is (cos a, 0, -sin a)... i.e. the
  // tunnel x component of a pure body-X load is X cos a.
  Vector6d x_only = Vector6d::Zero();
  x_only[0] = 10.0;
  const Vector6d t = to_balance_axes(x_only, BalanceAxes::kTunnel, 0.5, 0.0);
  EXPECT_NEAR(t[0], 10.0 * std::cos(0.5), 1e-13);
  EXPECT_NEAR(t[2], -10.0 * std::sin(0.5), 1e-13);
}

TEST(GravityLoads, HandComputedForBodyAndTunnelBalances) {
  const double m = 2.0;
  const double W = m * kStandardGravity_mps2;
  const Eigen::Vector3d cg(0.01, 0.0, 0.02);
  EXPECT_LT(gravity_loads(m, cg, BalanceAxes::kBody, 0.0, 0.0).norm(), 1e-15);
  // Body balance, alpha = 90 deg: weight in body axes goes from (0,0,W) to (-W,0,0).
  const Vector6d g = gravity_loads(m, cg, BalanceAxes::kBody, kPi / 2.0, 0.0);
  EXPECT_NEAR(g[0], -W, 1e-12);
  EXPECT_NEAR(g[2], -W, 1e-12);
  // M_y: (cg x F)_y = z Fx - x Fz: at 90 deg 0.02 (-W) - 0, at 0 deg -0.01 W.
  EXPECT_NEAR(g[4], -0.02 * W + 0.01 * W, 1e-12);
  // Tunnel balance: the force never changes; the c.g. swings: at 90 deg the c.g. in
  // tunnel axes is R_TB cg = (0.01 c + 0.02 s, 0, -0.01 s + 0.02 c) = (0.02, 0, -0.01).
  const Vector6d t = gravity_loads(m, cg, BalanceAxes::kTunnel, kPi / 2.0, 0.0);
  EXPECT_NEAR(t.head<3>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(t[4], -(0.02 - 0.01) * W, 1e-12);
}

}  // namespace
}  // namespace sitfly::synth
