// Tests of the body-from-tunnel rotation (src/common/tunnel_axes.hpp) against the
// spec's matrix at a hand angle.
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "common/tunnel_axes.hpp"
#include "common/units.hpp"

namespace sitfly {
namespace {

TEST(TunnelAxes, BodyFromTunnelIsTheSpecMatrixAtAHandAngle) {
  // alpha = 30 deg, beta = 60 deg: cos a = sqrt3/2, sin a = 1/2, cos b = 1/2,
  // sin b = sqrt3/2, so R_BT = | sqrt3/4  -3/4     -1/2    |
  //                            | sqrt3/2   1/2      0      |
  //                            | 1/4      -sqrt3/4  sqrt3/2 |
  const double r3 = std::sqrt(3.0);
  Eigen::Matrix3d expected;
  expected << r3 / 4, -0.75, -0.5,  //
      r3 / 2, 0.5, 0.0,             //
      0.25, -r3 / 4, r3 / 2;
  const Eigen::Matrix3d R = body_from_tunnel(deg_to_rad(30.0), deg_to_rad(60.0));
  EXPECT_LT((R - expected).cwiseAbs().maxCoeff(), 1e-15);
  // A rotation: orthonormal, determinant +1.
  EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
}

TEST(TunnelAxes, FirstColumnIsTheUpstreamDirectionSeenFromTheBody) {
  // Spec "Axes and signs": v_air_B / V = (cos a cos b, sin b, sin a cos b).
  const double a = 0.4, b = -0.15;
  const Eigen::Vector3d x_T_in_B = body_from_tunnel(a, b) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x_T_in_B.x(), std::cos(a) * std::cos(b), 1e-15);
  EXPECT_NEAR(x_T_in_B.y(), std::sin(b), 1e-15);
  EXPECT_NEAR(x_T_in_B.z(), std::sin(a) * std::cos(b), 1e-15);
  // At zero attitude the body axes are the tunnel axes; a pure alpha turns about y.
  EXPECT_EQ(body_from_tunnel(0.0, 0.0), Eigen::Matrix3d::Identity());
  EXPECT_EQ(body_from_tunnel(0.3, 0.0).col(1), Eigen::Vector3d::UnitY());
}

}  // namespace
}  // namespace sitfly
