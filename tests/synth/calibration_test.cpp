// Balance calibration: H order, true round trips in both forms, and the declared
// calibration's documented systematic error F' = diag(1 + e) F.
#include <gtest/gtest.h>

#include "synth/calibration.hpp"
#include "synth/spec.hpp"

namespace sitfly::synth {
namespace {

TEST(QuadraticTerms, FollowTheSpecOrder) {
  Vector6d v;
  v << 1, 2, 3, 4, 5, 6;
  const Vector21d h = quadratic_terms(v);
  EXPECT_EQ(h[0], 1.0);    // (1,1)
  EXPECT_EQ(h[1], 2.0);    // (1,2)
  EXPECT_EQ(h[5], 6.0);    // (1,6)
  EXPECT_EQ(h[6], 4.0);    // (2,2)
  EXPECT_EQ(h[11], 9.0);   // (3,3)
  EXPECT_EQ(h[19], 30.0);  // (5,6)
  EXPECT_EQ(h[20], 36.0);  // (6,6)
}

BalanceSpec balance(CalibrationForm form) {
  BalanceSpec b;
  b.form = form;
  if (form == CalibrationForm::kDirect) {
    b.linear << 0.6, -0.45, 83.3, 0.25, -0.15, 0.4,  //
        0.3, 0.2, -0.35, 100.0, 99.2, 0.55,          //
        125.0, 124.1, 0.9, -0.4, 0.3, -0.25,         //
        0.012, -0.01, 0.004, 0.02, -0.015, 8.33,     //
        7.5, -7.46, 0.03, 0.008, -0.006, 0.012,      //
        0.01, 0.006, -0.004, 6.02, -5.98, 0.02;
    b.quadratic(2, 0) = 2.0;
    b.quadratic(0, 11) = 1.2;
    b.quadratic(4, 1) = 0.05;
  } else {
    b.linear = Matrix6d::Identity() * 0.01;
    b.linear(0, 2) = 0.004;
    b.linear(1, 4) = 0.05;
    b.linear(2, 0) = -0.0002;
    b.quadratic(0, 0) = 2e-7;
    b.quadratic(2, 11) = 3e-7;
  }
  b.calibration_error_rel << 0.002, -0.001, 0.0015, 0.001, -0.002, 0.0005;
  return b;
}

Vector6d loads() {
  Vector6d F;
  F << -22.0, 0.8, -14.0, 0.05, 3.2, -0.1;
  return F;
}

TEST(Calibration, ReadingsAndLoadsRoundTripInBothForms) {
  for (const auto form : {CalibrationForm::kDirect, CalibrationForm::kIterative}) {
    const Calibration c = true_calibration(balance(form));
    const auto r = readings_from_loads(c, loads());
    ASSERT_TRUE(r.has_value());
    const auto F = loads_from_readings(c, *r);
    ASSERT_TRUE(F.has_value());
    EXPECT_LT((*F - loads()).norm(), 1e-11 * loads().norm());
  }
}

TEST(Calibration, DirectFormReadingsSatisfyTheCalibrationEquation) {
  const Calibration c = true_calibration(balance(CalibrationForm::kDirect));
  const Vector6d r = *readings_from_loads(c, loads());
  const Vector6d F = c.linear * r + c.quadratic * quadratic_terms(r);  // spec, literally
  EXPECT_LT((F - loads()).norm(), 1e-11 * loads().norm());
}

TEST(Calibration, DeclaredCalibrationScalesEveryLoadByOnePlusError) {
  for (const auto form : {CalibrationForm::kDirect, CalibrationForm::kIterative}) {
    const BalanceSpec b = balance(form);
    const Vector6d r = *readings_from_loads(true_calibration(b), loads());
    const Vector6d declared = *loads_from_readings(declared_calibration(b), r);
    const Vector6d expected = (Vector6d::Ones() + b.calibration_error_rel).cwiseProduct(loads());
    for (int i = 0; i < 6; ++i) {
      // Declared numbers carry 7 significant digits: relative rounding <= 5e-7 per term.
      EXPECT_NEAR(declared[i], expected[i], 2e-6 * loads().cwiseAbs().maxCoeff()) << i;
      EXPECT_NE(declared[i], loads()[i]) << i;
    }
  }
}

}  // namespace
}  // namespace sitfly::synth
