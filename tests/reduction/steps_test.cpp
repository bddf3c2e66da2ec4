// Each reduction step against hand-computed values (spec "Reduction, in order").
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "common/units.hpp"
#include "reduction/steps.hpp"

namespace sitfly::reduction {
namespace {

constexpr double kG = kStandardGravity_mps2;

Vector6d v6(double a, double b, double c, double d, double e, double f) {
  Vector6d v;
  v << a, b, c, d, e, f;
  return v;
}

TEST(Zero, LinearDriftBetweenStartAndEndZero) {
  std::vector<ZeroPoint> zeros(2);
  zeros[0].time_s = 1.0;
  zeros[0].reading = v6(1, 2, 3, 4, 5, 6);
  zeros[1].time_s = 11.0;
  zeros[1].reading = v6(2, 2, 1, 4, 5, 16);
  // t = 3.5: a quarter of the way.
  EXPECT_TRUE(zero_at(zeros, 3.5).isApprox(v6(1.25, 2, 2.5, 4, 5, 8.5), 1e-15));
  EXPECT_EQ(zero_at(zeros, 0.0), zeros[0].reading);   // before the start zero: held
  EXPECT_EQ(zero_at(zeros, 20.0), zeros[1].reading);  // after the end zero: held
  EXPECT_EQ(zero_at(std::span(zeros).first(1), 5.0), zeros[0].reading);  // no end zero
}

TEST(Zero, PiecewiseWithIntermediateZero) {
  std::vector<ZeroPoint> zeros(3);
  zeros[0].time_s = 0.0;
  zeros[1].time_s = 10.0;
  zeros[1].reading = Vector6d::Constant(1.0);
  zeros[2].time_s = 20.0;
  zeros[2].reading = Vector6d::Constant(-1.0);
  EXPECT_DOUBLE_EQ(zero_at(zeros, 5.0)[0], 0.5);
  EXPECT_DOUBLE_EQ(zero_at(zeros, 15.0)[3], 0.0);
}

// dH/dv (21x6) entry by entry: the reference for calibration_jacobian().
Eigen::Matrix<double, 21, 6> quadratic_terms_jacobian(const Vector6d& v) {
  Eigen::Matrix<double, 21, 6> d = Eigen::Matrix<double, 21, 6>::Zero();
  int k = 0;
  for (int j = 0; j < 6; ++j) {
    for (int i = j; i < 6; ++i) {
      d(k, j) += v[i];  // d(v_j v_i)/dv_j
      d(k, i) += v[j];  // d(v_j v_i)/dv_i (both terms when i == j: 2 v_j)
      ++k;
    }
  }
  return d;
}

TEST(Calibration, QuadraticTermOrder) {
  const auto h = quadratic_terms(v6(1, 2, 3, 4, 5, 6));
  EXPECT_EQ(h[0], 1.0);    // (1,1)
  EXPECT_EQ(h[1], 2.0);    // (1,2)
  EXPECT_EQ(h[5], 6.0);    // (1,6)
  EXPECT_EQ(h[6], 4.0);    // (2,2)
  EXPECT_EQ(h[7], 6.0);    // (2,3)
  EXPECT_EQ(h[11], 9.0);   // (3,3)
  EXPECT_EQ(h[20], 36.0);  // (6,6)
}

TEST(Calibration, JacobianMatchesFiniteDifferences) {
  const Vector6d v = v6(0.3, -1.2, 2.0, 0.7, -0.4, 1.1);
  const auto J = quadratic_terms_jacobian(v);
  for (int k = 0; k < 6; ++k) {
    const double h = 1e-6;
    const Eigen::Matrix<double, 21, 1> fd =
        (quadratic_terms(v + h * Vector6d::Unit(k)) - quadratic_terms(v - h * Vector6d::Unit(k))) /
        (2 * h);
    EXPECT_LT((fd - J.col(k)).cwiseAbs().maxCoeff(), 1e-8) << k;
  }
}

TEST(Calibration, JacobianByColumnsEqualsTheDenseProduct) {
  // calibration_jacobian(L, Q, v) = L + Q dH/dv, formed without the 6x21 by 21x6 product.
  const Vector6d v = v6(0.3, -1.2, 2.0, 0.7, -0.4, 1.1);
  Matrix6d L;
  Eigen::Matrix<double, 6, 21> Q;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      L(i, j) = 1.0 + 0.1 * i - 0.3 * j;
    }
    for (int k = 0; k < 21; ++k) {
      Q(i, k) = 0.01 * (i + 1) - 0.002 * k * k;
    }
  }
  const Matrix6d dense = L + Q * quadratic_terms_jacobian(v);
  EXPECT_LT((calibration_jacobian(L, Q, v) - dense).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Calibration, SixBySixSolverAgreesWithEigenAndRefusesSingularSystems) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Matrix6d A;
    Vector6d b;
    for (int i = 0; i < 6; ++i) {
      b[i] = u(rng);
      for (int j = 0; j < 6; ++j) {
        A(i, j) = u(rng) + (i == j && trial % 2 == 0 ? 3.0 : 0.0);
      }
    }
    if (trial % 3 == 0) {
      A.row(0).swap(A.row(5));  // a zero-free pivot order is not needed
      A(0, 0) = 0.0;
    }
    Lu6 lu;
    ASSERT_TRUE(lu.factor(A)) << trial;
    const Vector6d x = lu.solve(b);
    const Eigen::FullPivLU<Matrix6d> reference(A);
    EXPECT_LT((x - reference.solve(b)).norm(), 1e-10 * (1.0 + x.norm())) << trial;
    EXPECT_NEAR(lu.determinant(), reference.determinant(),
                1e-10 * std::abs(reference.determinant()))
        << trial;
    const Matrix6d inverse = lu.inverse();
    EXPECT_LT((A * inverse - Matrix6d::Identity()).norm(), 1e-12 * A.norm() * inverse.norm())
        << trial;
  }
  Matrix6d singular = Matrix6d::Identity();
  singular.row(3) = 2.0 * singular.row(1);
  Lu6 lu;
  EXPECT_FALSE(lu.factor(singular));
  EXPECT_EQ(lu.determinant(), 0.0);
  Matrix6d huge = Matrix6d::Identity() * 1e200;
  EXPECT_FALSE(lu.factor(huge));  // det overflows
  Matrix6d with_nan = Matrix6d::Identity();
  with_nan(2, 4) = std::nan("");
  EXPECT_FALSE(lu.factor(with_nan));
}

campaign::BalanceCalibration calibration(campaign::CalibrationForm form) {
  campaign::BalanceCalibration cal;
  cal.form = form;
  cal.linear = Matrix6d::Identity() * 2.0;
  cal.linear(0, 1) = 0.5;
  cal.quadratic.setZero();
  cal.quadratic(0, 0) = 0.1;   // X += 0.1 r1^2
  cal.quadratic(2, 12) = 0.2;  // Z += 0.2 r3 r4   ((3,4) is index 6 + 5 + 1 = 12)
  return cal;
}

TEST(Calibration, DirectByHand) {
  const Calibrator c(calibration(campaign::CalibrationForm::kDirect));
  const auto out = c.loads(v6(1, 2, 3, 4, 5, 6));
  ASSERT_TRUE(out.ok);
  // X = 2*1 + 0.5*2 + 0.1*1 = 3.1 ; Z = 2*3 + 0.2*3*4 = 8.4
  EXPECT_TRUE(out.loads.isApprox(v6(3.1, 4, 8.4, 8, 10, 12), 1e-15));
}

TEST(Calibration, IterativeNewtonInvertsTheCalibration) {
  const auto cal = calibration(campaign::CalibrationForm::kIterative);
  const Calibrator c(cal);
  const Vector6d F = v6(12.0, -30.0, 55.0, 2.0, -3.0, 1.5);
  const Vector6d r = cal.linear * F + cal.quadratic * quadratic_terms(F);
  const auto out = c.loads(r);
  ASSERT_TRUE(out.ok) << out.message;
  EXPECT_LT((out.loads - F).cwiseAbs().maxCoeff(), 1e-9 * 55.0);
  EXPECT_LE(out.relative_change, 1e-10);
  EXPECT_GE(out.iterations, 2);
}

TEST(Calibration, IterativeSolveThatCannotConvergeFails) {
  // r1 = F1 + F1^2 has no real solution for r1 < -1/4: Newton cannot converge.
  campaign::BalanceCalibration cal;
  cal.form = campaign::CalibrationForm::kIterative;
  cal.quadratic(0, 0) = 1.0;
  const Calibrator c(cal, NewtonOptions{30, 1e-10});
  const auto out = c.loads(v6(-1.0, 0, 0, 0, 0, 0));
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.message.rfind("calibration Newton solve did not converge in 30 steps", 0), 0U)
      << out.message;
}

TEST(Calibration, WarmStartedStreamGivesTheColdSolvesLoads) {
  // Along a stream of samples, chord steps with the previous solve's Jacobian: the same
  // loads as independent Newton solves (to the solve's tolerance), in a sweep whose loads
  // change by tens of percent from sample to sample and even change sign.
  campaign::BalanceCalibration cal;
  cal.form = campaign::CalibrationForm::kIterative;
  cal.linear = Matrix6d::Identity() * 2.0;
  cal.linear(0, 1) = 0.5;
  cal.linear(4, 2) = -0.3;
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 21; ++k) {
      cal.quadratic(i, k) = 0.004 * ((i + 2 * k) % 5 - 2);
    }
  }
  const Calibrator c(cal);
  NewtonWarmStart warm;
  int warm_steps = 0;
  int cold_steps = 0;
  for (int n = 0; n < 400; ++n) {
    const double t = 0.05 * n;
    const Vector6d r = v6(std::sin(t), 0.5 * std::cos(0.7 * t), 1.0 + 0.2 * t / 20.0, 0.1,
                          -0.3 * std::sin(1.3 * t), 0.05 * n / 400.0);
    const auto cold = c.loads(r);
    const auto hot = c.loads(r, &warm);
    ASSERT_TRUE(cold.ok && hot.ok) << n;
    EXPECT_TRUE(warm.valid);
    const double scale = cold.loads.cwiseAbs().maxCoeff();
    EXPECT_LE((hot.loads - cold.loads).cwiseAbs().maxCoeff(), 1e-9 * scale) << n;
    // Each is a solution: the calibration gives back the readings.
    EXPECT_LE((cal.linear * hot.loads + cal.quadratic * quadratic_terms(hot.loads) - r)
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9)
        << n;
    warm_steps += hot.iterations;
    cold_steps += cold.iterations;
  }
  RecordProperty("warm_steps", warm_steps);
  RecordProperty("cold_steps", cold_steps);
}

TEST(Calibration, WarmStartFromAFarJacobianFallsBackToNewton) {
  // A stored Jacobian from very different loads does not contract: the solve falls back to
  // Newton's method and converges all the same; one that cannot converge still fails with
  // the Newton message.
  campaign::BalanceCalibration cal;
  cal.form = campaign::CalibrationForm::kIterative;
  cal.quadratic(0, 0) = 1.0;  // r1 = F1 + F1^2
  const Calibrator c(cal, NewtonOptions{30, 1e-10});
  NewtonWarmStart warm;
  ASSERT_TRUE(c.loads(v6(1000.0, 0, 0, 0, 0, 0), &warm).ok);       // J11 = 1 + 2 F1 ~ 63
  const auto near_zero = c.loads(v6(0.01, 0, 0, 0, 0, 0), &warm);  // J11 ~ 1.02 there
  ASSERT_TRUE(near_zero.ok);
  const double F1 = 0.5 * (std::sqrt(1.0 + 4.0 * 0.01) - 1.0);
  EXPECT_NEAR(near_zero.loads[0], F1, 1e-14);
  const auto none = c.loads(v6(-1.0, 0, 0, 0, 0, 0), &warm);
  EXPECT_FALSE(none.ok);
  EXPECT_EQ(none.message.rfind("calibration Newton solve did not converge in 30 steps", 0), 0U)
      << none.message;
}

TEST(Calibration, CapacityCheck) {
  const Vector6d cap = v6(10, 10, 10, 1, 1, 1);
  EXPECT_FALSE(over_capacity(v6(10, -10, 0, 1, 0, -1), cap).has_value());  // at the limit: ok
  EXPECT_EQ(over_capacity(v6(0, 0, 0, 0, -1.0001, 0), cap), 4);
  EXPECT_STREQ(load_name(4), "M");
}

TEST(Tare, LinearInAlphaWithEndValueWithinTolerance) {
  const TareTable t({{-10, 0, Vector6d::Constant(-1.0)},
                     {0, 0, Vector6d::Zero()},
                     {10, 0, Vector6d::Constant(4.0)}},
                    0.05);
  std::string why;
  EXPECT_DOUBLE_EQ((*t.at(-5.0, 0.0, why))[0], -0.5);
  EXPECT_DOUBLE_EQ((*t.at(2.5, 0.0, why))[3], 1.0);
  EXPECT_DOUBLE_EQ((*t.at(10.04, 0.0, why))[0], 4.0);  // within tolerance: end value
  EXPECT_DOUBLE_EQ((*t.at(2.5, 7.0, why))[3], 1.0);    // single-beta sweep: any beta
  EXPECT_FALSE(t.at(10.06, 0.0, why).has_value());
  EXPECT_EQ(why, "alpha 10.06 deg is outside the tare sweep [-10, 10] deg (tolerance 0.05 deg)");
}

TEST(Tare, RepeatedAnglesAreAveraged) {
  const TareTable t({{0, 0, Vector6d::Constant(1.0)},
                     {0, 0, Vector6d::Constant(3.0)},
                     {10, 0, Vector6d::Constant(2.0)}},
                    0.05);
  std::string why;
  EXPECT_DOUBLE_EQ((*t.at(0.0, 0.0, why))[0], 2.0);
}

TEST(Tare, BilinearWhenBetaVaries) {
  // f = alpha + 10 beta on a 2x2 grid.
  const TareTable t({{0, 0, Vector6d::Constant(0.0)},
                     {10, 0, Vector6d::Constant(10.0)},
                     {0, 2, Vector6d::Constant(20.0)},
                     {10, 2, Vector6d::Constant(30.0)}},
                    0.05);
  std::string why;
  EXPECT_DOUBLE_EQ((*t.at(4.0, 0.5, why))[0], 9.0);
  EXPECT_FALSE(t.at(4.0, 2.1, why).has_value());
  EXPECT_EQ(why, "beta 2.1 deg is outside the tare sweep [0, 2] deg (tolerance 0.05 deg)");
}

TEST(Tare, AnalyticWeightBodyAxes) {
  const double m = 2.0;
  const Eigen::Vector3d c(0.1, 0.0, 0.2);
  const double W = m * kG;
  // Zero attitude: nothing (the zero reading holds the weight).
  EXPECT_TRUE(analytic_weight_tare(m, c, 0, 0, campaign::BalanceAxes::kBody).isZero(1e-15));
  // alpha = 90 deg: body gravity (-W, 0, 0) instead of (0, 0, W).
  const Vector6d t = analytic_weight_tare(m, c, kPi / 2, 0.3, campaign::BalanceAxes::kBody);
  // F = (-W, 0, -W); M = c x (-W,0,0) - c x (0,0,W) = (0, -0.2 W, 0) - (0, -0.1 W, 0).
  EXPECT_NEAR(t[0], -W, 1e-12);
  EXPECT_NEAR(t[1], 0.0, 1e-12);
  EXPECT_NEAR(t[2], -W, 1e-12);
  EXPECT_NEAR(t[3], 0.0, 1e-12);
  EXPECT_NEAR(t[4], -0.1 * W, 1e-12);
  EXPECT_NEAR(t[5], 0.0, 1e-12);
}

TEST(Tare, AnalyticWeightTunnelAxes) {
  const double m = 2.0;
  const Eigen::Vector3d c(0.1, 0.0, 0.0);
  const double W = m * kG;
  // Pitch by 90 deg: the c.g. at 0.1 m along body x moves to tunnel (0, 0, -0.1)... the
  // force is unchanged, the moment arm along x is lost: M_y = -(c_x W) -> 0.
  const Vector6d t = analytic_weight_tare(m, c, kPi / 2, 0.0, campaign::BalanceAxes::kTunnel);
  EXPECT_TRUE(t.head<3>().isZero(1e-12));
  // M(0) = (0.1,0,0) x (0,0,W) = (0, -0.1 W, 0); M(90) = 0 -> tare (0, +0.1 W, 0).
  EXPECT_NEAR(t[4], 0.1 * W, 1e-12);
  EXPECT_NEAR(t[3], 0.0, 1e-12);
  EXPECT_NEAR(t[5], 0.0, 1e-12);
}

TEST(Axes, RotationMatchesTheSpecVelocity) {
  const double a = 0.4;
  const double b = -0.25;
  const Eigen::Matrix3d R = body_from_tunnel(a, b);
  EXPECT_TRUE((R * R.transpose()).isIdentity(1e-15));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  const Eigen::Vector3d v(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
  EXPECT_TRUE(R.col(0).isApprox(v, 1e-15));
  // Gravity (tunnel z) stays in the body x-z plane.
  EXPECT_NEAR(R.col(2)[1], 0.0, 1e-15);
  // The spec's D, Side, Lift are -X_T, Y_T, -Z_T of the loads rotated to tunnel axes.
  const Vector6d F = v6(-30, 4, -12, 0, 0, 0);
  const Eigen::Vector3d F_T = R.transpose() * F.head<3>();
  const Eigen::Vector3d w = wind_axis_forces(F, a, b);
  EXPECT_NEAR(w[0], -F_T[0], 1e-12);
  EXPECT_NEAR(w[1], F_T[1], 1e-12);
  EXPECT_NEAR(w[2], -F_T[2], 1e-12);
}

TEST(Axes, TunnelLoadsRotatedIntoBodyAxes) {
  // alpha = 90 deg: tunnel drag force (-X_T) points along body -z... R_BT e_x = (0,0,1).
  const Eigen::Matrix3d R = body_from_tunnel(kPi / 2, 0.0);
  const Vector6d F_T = v6(-10, 0, 0, 0, 2, 0);
  const Vector6d F_B = rotate_loads(R, F_T);
  EXPECT_TRUE(F_B.isApprox(v6(0, 0, -10, 0, 2, 0), 1e-12)) << F_B.transpose();
}

TEST(Transfer, MomentsAboutTheMrc) {
  // F = (1, 2, 3) N; d = (0.1, 0, -0.2) m; d x F = (0*3 - (-0.2)*2, -0.2*1 - 0.1*3, 0.1*2 - 0)
  //                                           = (0.4, -0.5, 0.2).
  const Vector6d out = transfer_moments(v6(1, 2, 3, 1, 1, 1), Eigen::Vector3d(0.1, 0, -0.2));
  EXPECT_TRUE(out.isApprox(v6(1, 2, 3, 0.6, 1.5, 0.8), 1e-15));
}

TEST(Coefficients, ByHand) {
  // alpha = beta = 0: D = -X, Side = Y, Lift = -Z; qS = 980*0.25 = 245, qSh = 122.5.
  const PerCoefficient<double> C =
      coefficients(v6(-49, 24.5, -122.5, 12.25, -6.125, 24.5), 0, 0, 980, 0.25, 0.5);
  // (Cx, Cy, Cz, Cl, Cm, Cn) in the spec's order.
  EXPECT_TRUE(Eigen::Map<const Vector6d>(C.values.data())
                  .isApprox(v6(0.2, 0.1, 0.5, 0.1, -0.05, 0.2), 1e-15));
  // alpha = 90 deg: D = -Z, Lift = X.
  const PerCoefficient<double> C90 =
      coefficients(v6(-49, 0, -122.5, 0, 0, 0), kPi / 2, 0, 980, 0.25, 0.5);
  EXPECT_NEAR(C90[Coefficient::Cx], 0.5, 1e-15);
  EXPECT_NEAR(C90[Coefficient::Cz], -0.2, 1e-15);
}

TEST(WallCorrections, ClosedSectionByHand) {
  WallGeometry g;
  g.section = campaign::TestSection::kClosed;
  g.section_area_m2 = 2.25;
  g.volume_m3 = 0.0105;
  g.reference_area_m2 = 0.25;
  g.corrections = {0.9, 2.5, 0.125};
  const PerCoefficient<double> Cu{{0.5, 0.1, 0.3, 0.01, 0.05, 0.02}};
  const WallCorrected w = correct_for_walls(Cu, 980.0, g);
  const double eps_sb = 0.9 * 0.0105 / std::pow(2.25, 1.5);  // = 0.0028
  const double eps_wb = 1.25 * 0.5 * 0.25 / 2.25;            // = 0.069444...
  EXPECT_NEAR(eps_sb, 0.0028, 1e-15);
  EXPECT_DOUBLE_EQ(w.eps_sb, eps_sb);
  EXPECT_DOUBLE_EQ(w.eps_wb, eps_wb);
  const double f2 = std::pow(1 + eps_sb + eps_wb, 2);
  EXPECT_DOUBLE_EQ(w.q_corr_Pa, 980.0 * f2);
  const double k = 0.125 * 0.25 / 2.25;
  const double Cz = 0.3 / f2;
  EXPECT_DOUBLE_EQ(w.C[Coefficient::Cz], Cz);
  EXPECT_DOUBLE_EQ(w.dalpha_rad, k * Cz);
  EXPECT_DOUBLE_EQ(w.dCx_lift, k * Cz * Cz);
  EXPECT_DOUBLE_EQ(w.C[Coefficient::Cx], 0.5 / f2 + k * Cz * Cz);
  EXPECT_DOUBLE_EQ(w.C[Coefficient::Cm], 0.05 / f2);
}

TEST(WallCorrections, OpenSectionHasNoBlockage) {
  WallGeometry g;
  g.section = campaign::TestSection::kOpen;
  g.section_area_m2 = 4.0;
  g.volume_m3 = 0.0105;
  g.reference_area_m2 = 0.25;
  g.corrections = {0.9, 2.5, -0.125};
  const WallCorrected w =
      correct_for_walls(PerCoefficient<double>{{0.5, 0, 0.4, 0, 0, 0}}, 980.0, g);
  EXPECT_EQ(w.eps_sb, 0.0);
  EXPECT_EQ(w.eps_wb, 0.0);
  EXPECT_EQ(w.q_corr_Pa, 980.0);
  const double k = -0.125 * 0.25 / 4.0;
  EXPECT_DOUBLE_EQ(w.dalpha_rad, k * 0.4);
  EXPECT_DOUBLE_EQ(w.C[Coefficient::Cx], 0.5 + k * 0.16);
}

TEST(Air, DensityAndSutherland) {
  // US Standard Atmosphere 1976 sea level: rho = 1.2250 kg/m^3, mu = 1.7894e-5 Pa s.
  EXPECT_NEAR(air_density_kgm3(101325.0, 288.15), 1.2250, 5e-5);
  EXPECT_NEAR(sutherland_viscosity_Pas(288.15), 1.7894e-5, 5e-9);
}

}  // namespace
}  // namespace sitfly::reduction
