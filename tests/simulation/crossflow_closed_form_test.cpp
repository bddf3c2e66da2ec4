// The cross-flow derivatives of one circular cylinder held to their closed form, through
// the public body cross-flow API (simulation/body_crossflow.hpp), not through its own
// sums.
//
// A cylinder of diameter d = 2r and length l along the body x axis, its centre at x_c
// from Ro (s from -l/2 to l/2 about it), in a cross flow of speed V along z (the air
// moving past Ro at -V e_z: v_air_Ro_B = (0, 0, V)), the body rotating at w. Each
// section feels only the velocity normal to the axis (Allen & Perkins, NACA TR 1048,
// 1951; the independence principle, Hoerner, "Fluid-Dynamic Drag", 1965, ch. 3), with
// the finite cylinder's C_D:
//
//   dF = -1/2 rho C_D d |v_n| v_n dx,  v_n(x) = v_air + w x (x e_x)   (x = x_c + s)
//
// Pitch rate q (w = q e_y): w x x e_x = -q x e_z, so v_n = (V - q x) e_z and
//   F_z = -1/2 rho C_D d int (V - q x)^2 dx          (V - q x > 0 on the tube)
//   dF_z/dq|0 = rho C_D d V int x dx = rho C_D d V l x_c
//   M_y = -int x dF_z  ->  dM_y/dq|0 = -rho C_D d V int x^2 dx
//                                   = -rho C_D d V (l x_c^2 + l^3/12)
// Heave (v_air_z = V + w_z): dF_z/dw_z = -rho C_D d V l, dM_y/dw_z = rho C_D d V l x_c.
// Yaw rate r (w = r e_z): w x x e_x = r x e_y, v_n = (0, r x, V) out of the plane of the
// cross flow, |v_n| = V + O(r^2), so the side force is linear with half the in-plane
// slope (the |v_n| factor does not change to first order):
//   dF_y/dr|0 = -1/2 rho C_D d V l x_c,  dM_z/dr|0 = -1/2 rho C_D d V (l x_c^2 + l^3/12)
// Roll rate about the axis (w = p e_x): w x x e_x = 0: no load.
// The midpoint rule of N strips sums x^2 to l x_c^2 + l^3/12 (1 - 1/N^2) and x exactly;
// at N = 2000 the factor is 1 - 2.5e-7. Derivatives by central differences of the
// loads (steps 1e-4; the loads are quadratic in the rates, so the difference is exact
// to rounding).
#include <cmath>

#include <gtest/gtest.h>

#include "simulation/body_crossflow.hpp"

namespace sitfly::simulation {
namespace {

constexpr double kRho_kgm3 = 1.1;

struct Case {
  double l_m, r_m, x_c_m, V_mps;
};

class SingleCylinder : public ::testing::TestWithParam<Case> {
 protected:
  BodyCrossflow body() const {
    const Case& c = GetParam();
    CrossflowTube t;
    t.name = "cylinder";
    t.p_RoStart_B_m = Eigen::Vector3d(c.x_c_m - 0.5 * c.l_m, 0.0, 0.0);
    t.length_m = c.l_m;
    t.b_m = c.r_m;
    t.c_m = c.r_m;
    BodyCrossflow::Options o;
    o.strips_per_element = 2000;
    return BodyCrossflow({t}, o);
  }
  /// d(loads)/d(rate about `axis`) at w = 0 in the cross flow V e_z.
  BodyCrossflow::Loads rate_derivative(const BodyCrossflow& b, const Eigen::Vector3d& axis) const {
    const Eigen::Vector3d v(0.0, 0.0, GetParam().V_mps);
    const double h = 1e-4;
    const auto up = b.loads(v, h * axis, kRho_kgm3);
    const auto down = b.loads(v, -h * axis, kRho_kgm3);
    return {(up.F_B - down.F_B) / (2 * h), (up.M_Ro_B - down.M_Ro_B) / (2 * h)};
  }
  double cd() const {
    const Case& c = GetParam();
    return finite_cylinder_drag_coefficient(c.l_m / (2 * c.r_m));
  }
  /// int x^2 dx over the tube, as the midpoint rule of 2000 strips gives it.
  double second_moment_m3() const {
    const Case& c = GetParam();
    return c.l_m * c.x_c_m * c.x_c_m +
           c.l_m * c.l_m * c.l_m / 12.0 * (1.0 - 1.0 / (2000.0 * 2000.0));
  }
};

TEST_P(SingleCylinder, PitchDampingIsTheStripIntegralsClosedForm) {
  const Case& c = GetParam();
  const double d = 2 * c.r_m;
  const auto dq = rate_derivative(body(), Eigen::Vector3d::UnitY());
  const double Zq = kRho_kgm3 * cd() * d * c.V_mps * c.l_m * c.x_c_m;
  const double Mq = -kRho_kgm3 * cd() * d * c.V_mps * second_moment_m3();
  const double scale = kRho_kgm3 * cd() * d * c.V_mps * c.l_m * c.l_m;
  EXPECT_NEAR(dq.F_B.z(), Zq, 1e-9 * scale);
  EXPECT_NEAR(dq.M_Ro_B.y(), Mq, 1e-9 * scale * c.l_m);
  EXPECT_NEAR(dq.F_B.x(), 0.0, 1e-9 * scale);
  EXPECT_NEAR(dq.F_B.y(), 0.0, 1e-9 * scale);
}

TEST_P(SingleCylinder, HeaveDerivativesAreTheStripIntegralsClosedForm) {
  const Case& c = GetParam();
  const double d = 2 * c.r_m;
  const BodyCrossflow b = body();
  const double h = 1e-4;
  const auto up = b.loads(Eigen::Vector3d(0, 0, c.V_mps + h), Eigen::Vector3d::Zero(), kRho_kgm3);
  const auto down = b.loads(Eigen::Vector3d(0, 0, c.V_mps - h), Eigen::Vector3d::Zero(), kRho_kgm3);
  const double Zw = -kRho_kgm3 * cd() * d * c.V_mps * c.l_m;
  const double Mw = kRho_kgm3 * cd() * d * c.V_mps * c.l_m * c.x_c_m;
  EXPECT_NEAR((up.F_B.z() - down.F_B.z()) / (2 * h), Zw, 1e-9 * std::abs(Zw));
  EXPECT_NEAR((up.M_Ro_B.y() - down.M_Ro_B.y()) / (2 * h), Mw, 1e-9 * std::abs(Zw) * c.l_m);
}

TEST_P(SingleCylinder, YawDampingOutOfThePlaneOfTheCrossFlowIsHalfThePitchDamping) {
  const Case& c = GetParam();
  const double d = 2 * c.r_m;
  const auto dr = rate_derivative(body(), Eigen::Vector3d::UnitZ());
  const double Yr = -0.5 * kRho_kgm3 * cd() * d * c.V_mps * c.l_m * c.x_c_m;
  const double Nr = -0.5 * kRho_kgm3 * cd() * d * c.V_mps * second_moment_m3();
  const double scale = kRho_kgm3 * cd() * d * c.V_mps * c.l_m * c.l_m;
  EXPECT_NEAR(dr.F_B.y(), Yr, 1e-7 * scale);
  EXPECT_NEAR(dr.M_Ro_B.z(), Nr, 1e-7 * scale * c.l_m);
  EXPECT_NEAR(dr.F_B.z(), 0.0, 1e-7 * scale);  // |v_n| changes only at second order
}

TEST_P(SingleCylinder, RollAboutItsOwnAxisLoadsNothing) {
  const Case& c = GetParam();
  const BodyCrossflow b = body();
  const Eigen::Vector3d v(0.0, 0.0, c.V_mps);
  const auto still = b.loads(v, Eigen::Vector3d::Zero(), kRho_kgm3);
  const auto rolling = b.loads(v, Eigen::Vector3d(3.0, 0.0, 0.0), kRho_kgm3);
  EXPECT_LT((rolling.F_B - still.F_B).norm(), 1e-9 * still.F_B.norm());
  EXPECT_LT((rolling.M_Ro_B - still.M_Ro_B).norm(), 1e-9 * still.F_B.norm() * c.l_m);
}

// A forearm-sized tube on Ro, a thigh-sized one ahead of it, a trunk-sized one behind.
INSTANTIATE_TEST_SUITE_P(Cylinders, SingleCylinder,
                         ::testing::Values(Case{0.30, 0.04, 0.0, 40.0},
                                           Case{0.45, 0.08, 0.35, 55.0},
                                           Case{0.60, 0.15, -0.20, 25.0}));

}  // namespace
}  // namespace sitfly::simulation
