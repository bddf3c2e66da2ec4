// WGS-84 geometry and gravity (earth.hpp), and the round rotating Earth in the
// equations of motion.
#include "simulation/earth.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/units.hpp"
#include "simulation/simulate.hpp"
#include "test_support.hpp"

namespace sitfly::simulation {
namespace {

using namespace wgs84;

TEST(Wgs84, KnownPointsOfTheEllipsoid) {
  const Eigen::Vector3d eq = ecef_from_geodetic(0.0, 0.0, 0.0);
  EXPECT_NEAR((eq - Eigen::Vector3d(kA_m, 0.0, 0.0)).norm(), 0.0, 1e-9);
  const Eigen::Vector3d pole = ecef_from_geodetic(0.5 * kPi, 0.0, 100.0);
  EXPECT_NEAR(pole.z(), kB_m + 100.0, 1e-6);
  EXPECT_NEAR(kB_m, 6356752.314245, 1e-6);  // TR8350.2 table 3.3
  // Radii of curvature: M = b^2/a at the equator, N = a; at the pole both a^2/b.
  EXPECT_NEAR(meridian_radius_m(0.0), kB_m * kB_m / kA_m, 1e-6);
  EXPECT_NEAR(prime_vertical_radius_m(0.0), kA_m, 1e-9);
  EXPECT_NEAR(meridian_radius_m(0.5 * kPi), kA_m * kA_m / kB_m, 1e-6);
}

TEST(Wgs84, GeodeticRoundTripEverywhere) {
  double worst_h = 0.0, worst_angle = 0.0;
  for (int i = 0; i <= 36; ++i) {
    for (const double h : {-4000.0, 0.0, 9144.0, 86000.0}) {
      const double lat = deg_to_rad(-90.0 + 5.0 * i);
      const double lon = deg_to_rad(-170.0 + 9.7 * i);
      const Geodetic g = geodetic_from_ecef(ecef_from_geodetic(lat, lon, h));
      worst_h = std::max(worst_h, std::abs(g.height_m - h));
      worst_angle = std::max(worst_angle, std::abs(g.latitude_rad() - lat));
      if (std::abs(lat) < 0.5 * kPi - 1e-9) {
        worst_angle =
            std::max(worst_angle, std::abs(std::remainder(g.longitude_rad() - lon, 2 * kPi)));
      }
      EXPECT_NEAR(g.sin_lat, std::sin(g.latitude_rad()), 1e-15);
      EXPECT_NEAR(g.cos_lat, std::cos(g.latitude_rad()), 1e-15);
    }
  }
  EXPECT_LT(worst_h, 1e-6);       // m
  EXPECT_LT(worst_angle, 1e-13);  // rad: 0.6 micrometre on the ground
}

TEST(Wgs84, NedFrameIsOrthonormalAndPointsDownTheNormal) {
  const double lat = deg_to_rad(47.3), lon = deg_to_rad(8.5);
  const Eigen::Matrix3d R = R_EN(lat, lon);
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  // Down is the ellipsoid normal: stepping along it changes only the height.
  const Eigen::Vector3d p = ecef_from_geodetic(lat, lon, 1000.0);
  const Geodetic g = geodetic_from_ecef(p + 250.0 * R.col(2));
  EXPECT_NEAR(g.height_m, 750.0, 1e-7);
  EXPECT_NEAR(g.latitude_rad(), lat, 1e-14);
  // North increases the latitude, east the longitude.
  EXPECT_GT(geodetic_from_ecef(p + 10.0 * R.col(0)).latitude_rad(), lat);
  EXPECT_GT(geodetic_from_ecef(p + 10.0 * R.col(1)).longitude_rad(), lon);
}

TEST(Wgs84, J2GravityIsTheGradientOfItsPotentialAndMatchesNormalGravity) {
  const Eigen::Vector3d r(4.1e6, -2.3e6, 4.4e6);
  const Eigen::Vector3d g = gravitation_j2(r);
  for (int i = 0; i < 3; ++i) {
    const double d = 1.0;
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e(i) = d;
    const double grad = (potential_j2(r + e) - potential_j2(r - e)) / (2.0 * d);
    EXPECT_NEAR(-grad, g(i), 1e-9 * g.norm()) << i;
  }
  // Gravity (gravitation + centrifugal) on the ellipsoid: the WGS-84 normal gravity is
  // 9.7803253 m/s^2 at the equator and 9.8321849 at the poles (TR8350.2 table 3.4); the
  // J2 field alone reproduces them to the size of the higher harmonics (~1e-4).
  const double at_equator =
      gravitation_j2(Eigen::Vector3d(kA_m, 0, 0)).norm() - kOmega_radps * kOmega_radps * kA_m;
  EXPECT_NEAR(at_equator, 9.7803253, 2e-4);
  EXPECT_NEAR(gravitation_j2(Eigen::Vector3d(0, 0, kB_m)).norm(), 9.8321849, 2e-4);
  // J2 makes it differ from the point mass by about 3/2 J2 at the equator.
  const double pm = gravitation_point_mass(Eigen::Vector3d(kA_m, 0, 0)).norm();
  EXPECT_NEAR(gravitation_j2(Eigen::Vector3d(kA_m, 0, 0)).norm() / pm - 1.0, 1.5 * kJ2, 1e-12);
}

// ---- The round Earth in the equations of motion ------------------------------------

Scenario round_drop(GravityModel gravity, std::shared_ptr<const AeroModel> aero, double lat_deg) {
  Environment env;
  env.earth = EarthModel::kWgs84Rotating;
  env.gravity = gravity;
  env.latitude_rad = deg_to_rad(lat_deg);
  env.longitude_rad = deg_to_rad(-30.0);
  Scenario sc;
  sc.dynamics =
      std::make_shared<const Dynamics>(MassModel(testing::jumper_like()), std::move(aero), env);
  sc.initial.altitude_m = 3000.0;
  sc.initial.theta_rad = -1.2;
  sc.initial.psi_rad = 0.4;
  sc.initial.v_WRo_W_mps = {20.0, -5.0, 0.0};
  sc.initial.w_WB_B_radps = {0.3, -0.2, 0.5};
  return sc;
}

TEST(RoundEarth, InertialEnergyIsConservedInVacuum) {
  for (const GravityModel g : {GravityModel::kJ2, GravityModel::kInverseSquare}) {
    const Scenario sc = round_drop(g, nullptr, 35.0);
    Options opt;
    opt.step_s = 1e-2;
    opt.output_interval_s = 0.5;
    const Result r = simulate(sc, opt);
    ASSERT_EQ(r.status, Status::kOk) << r.message;
    const Sample& a = r.trajectory.front();
    double worst = 0.0;
    for (const Sample& s : r.trajectory) {
      const double e = s.kinetic_energy_J + s.potential_energy_J;
      worst = std::max(worst, std::abs(e - (a.kinetic_energy_J + a.potential_energy_J)));
    }
    // 70 kg falling 3 km: m g h = 2 MJ; the inertial kinetic energy is ~ 7.5 GJ.
    EXPECT_LT(worst, 1e-3) << name(g);
  }
}

TEST(RoundEarth, ConstantGravityIsTheGravityFeltOnTheEarth) {
  // g0 = 9.80665 m/s^2 is the gravity a plumb line feels (gravitation plus centrifugal),
  // so a ball released at rest relative to the Earth in vacuum falls g0 t^2 / 2 along
  // the ellipsoid normal. Counting the centrifugal term a second time would make it
  // fall Omega^2 R cos^2(lat) t^2 / 2 short (1.7 m in 10 s at the equator) and drift
  // toward the equator by Omega^2 R sin cos t^2 / 2 (0.85 m at 45 deg). What remains is
  // Coriolis: east, (1/3) Omega g t^3 cos(lat) (0.24 m), nothing north, and the
  // altitude it costs through the Earth's curvature (microns).
  for (const double lat_deg : {0.0, 45.0, -60.0}) {
    Environment env;
    env.earth = EarthModel::kWgs84Rotating;
    env.gravity = GravityModel::kConstant;
    env.latitude_rad = deg_to_rad(lat_deg);
    env.longitude_rad = deg_to_rad(20.0);
    Scenario sc;
    sc.dynamics = std::make_shared<const Dynamics>(MassModel(testing::jumper_like()), nullptr, env);
    sc.initial.altitude_m = 1000.0;
    sc.initial.theta_rad = 0.0;
    Options opt;
    opt.step_s = 1e-2;
    opt.max_time_s = 10.0;
    opt.end_at_max_time = true;
    const Result r = simulate(sc, opt);
    ASSERT_EQ(r.status, Status::kOk) << r.message;
    const Sample& e = r.trajectory.back();
    const double t = 10.0, g0 = 9.80665, lat = deg_to_rad(lat_deg);
    EXPECT_NEAR(e.altitude_m, 1000.0 - 0.5 * g0 * t * t, 2e-3) << lat_deg;
    EXPECT_NEAR(e.north_m, 0.0, 2e-3) << lat_deg;
    EXPECT_NEAR(e.east_m, wgs84::kOmega_radps * g0 * t * t * t * std::cos(lat) / 3.0, 2e-3)
        << lat_deg;
    EXPECT_EQ(e.gravity_mps2, g0);
  }
}

TEST(RoundEarth, InitialStateIsRelativeToTheEarthAndTheLocalNed) {
  const Scenario sc = round_drop(GravityModel::kJ2, nullptr, 35.0);
  Options opt;
  opt.max_time_s = 1e-9;
  const Result r = simulate(sc, opt);
  const Sample& s = r.trajectory.front();
  EXPECT_NEAR(rad_to_deg(s.latitude_rad), 35.0, 1e-12);
  EXPECT_NEAR(rad_to_deg(s.longitude_rad), -30.0, 1e-12);
  EXPECT_NEAR(s.altitude_m, 3000.0, 1e-8);
  EXPECT_LT((s.v_WRo_N_mps - sc.initial.v_WRo_W_mps).norm(), 1e-9);
  EXPECT_NEAR(s.euler_rad.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.euler_rad.y(), -1.2, 1e-12);
  EXPECT_NEAR(s.euler_rad.z(), 0.4, 1e-12);
  // Inertial rate = rate relative to the Earth + the Earth's rate, in body axes.
  const Eigen::Matrix3d R_NB = quaternion_from_euler_zyx(0.0, -1.2, 0.4).toRotationMatrix();
  const double lat = deg_to_rad(35.0);
  const Eigen::Vector3d omega_N(kOmega_radps * std::cos(lat), 0.0, -kOmega_radps * std::sin(lat));
  EXPECT_LT((s.vel.w_WB_B - sc.initial.w_WB_B_radps - R_NB.transpose() * omega_N).norm(), 1e-12);
  EXPECT_NEAR(s.north_m, 0.0, 1e-9);
  EXPECT_NEAR(s.east_m, 0.0, 1e-9);
}

TEST(RoundEarth, DroppedBodyIsDeflectedEastByTheEarthsRotation) {
  // A vacuum drop from rest relative to the Earth: to first order in Omega the body
  // lands east of the point below its release by (1/3) Omega g t^3 cos(lat)
  // (Goldstein 3rd ed., sec. 4.10), and there is no first-order north deflection.
  for (const double lat_deg : {0.0, 45.0}) {
    Environment env;
    env.earth = EarthModel::kWgs84Rotating;
    env.gravity = GravityModel::kJ2;  // with the centrifugal term: along the normal
    env.latitude_rad = deg_to_rad(lat_deg);
    Scenario sc;
    sc.dynamics = std::make_shared<const Dynamics>(
        MassModel(testing::rigid_body(10.0, Eigen::Matrix3d::Identity())), nullptr, env);
    sc.initial.altitude_m = 1000.0;
    sc.initial.theta_rad = 0.0;
    Options opt;
    opt.step_s = 1e-3;
    const Result r = simulate(sc, opt);
    ASSERT_EQ(r.status, Status::kOk) << r.message;
    const double t = r.final_time_s;
    const double g = 2.0 * 1000.0 / (t * t);  // the mean g of the fall
    const double expected = kOmega_radps * g * t * t * t * std::cos(env.latitude_rad) / 3.0;
    EXPECT_NEAR(r.summary.drift_east_m, expected, 0.02 * expected) << lat_deg;
    EXPECT_LT(std::abs(r.summary.drift_north_m), 0.05 * expected + 0.02) << lat_deg;
  }
}

// A pure rotary damper, M = -c w_air (w_air: the rate relative to the air mass), no
// force: only the rate the equations hand the aerodynamics matters.
class RotaryDamper final : public AeroModel {
 public:
  explicit RotaryDamper(double c_Nms) : c_Nms_(c_Nms) {}
  AeroLoads loads(const AirData& air) const override {
    AeroLoads l;
    l.M_Ro_B = -c_Nms_ * air.w_WB_B;
    return l;
  }
  Json describe() const override { return Json{{"kind", "rotary-damper"}}; }

 private:
  double c_Nms_;
};

TEST(RoundEarth, AirDampsOnlyTheRateRelativeToTheAirMass) {
  // Released at rest relative to the Earth, the body turns with it at Omega (7.29e-5
  // rad/s) in inertial space, and so does the air around it: the air-relative rate is
  // 0, the damper exerts no moment, and the attitude relative to the local NED holds.
  // Damping on the inertial rate would brake the Earth's rotation out of the body: its
  // attitude relative to NED would then drift at ~Omega (4e-3 rad in 60 s).
  for (const double lat_deg : {0.0, 50.0}) {
    Scenario sc =
        round_drop(GravityModel::kJ2, std::make_shared<const RotaryDamper>(200.0), lat_deg);
    sc.initial.altitude_m = 30000.0;  // 60 s of a 78 s fall (the damper has no force)
    sc.initial.v_WRo_W_mps = Eigen::Vector3d::Zero();
    sc.initial.w_WB_B_radps = Eigen::Vector3d::Zero();
    Options opt;
    opt.step_s = 1e-2;
    opt.max_time_s = 60.0;
    opt.output_interval_s = 1.0;
    const Result r = simulate(sc, opt);
    ASSERT_FALSE(r.trajectory.empty());
    const Sample& first = r.trajectory.front();
    // Round-off bounds: the rate recovered from the momenta (H - S x P / m cancels
    // |S| |v| ~ 8 kg m x 465 m/s down to J Omega ~ 1e-3: eps |S| |v| / J ~ 1e-13 rad/s),
    // 1e-12 rad/s; the damper's 200 N m s times that.
    EXPECT_LT(first.air.w_WB_B.norm(), 1e-12) << lat_deg;
    EXPECT_LT(first.aero.M_Ro_B.norm(), 200.0 * 1e-12) << lat_deg;
    EXPECT_GT(first.vel.w_WB_B.norm(), 0.9 * kOmega_radps) << lat_deg;  // inertial: ~Omega
    const Sample& last = r.trajectory.back();
    ASSERT_GT(last.t_s, 59.0) << lat_deg;  // 60 s (max_time)
    // What turns the local NED under the body is the fall's eastward Coriolis deflection,
    // Omega g t^3 cos(lat) / 3 over the Earth's radius: g t^2 / (3 R) ~ 2e-3 of Omega t
    // at 60 s. Bound: 5 % of the Omega t of damping on the inertial rate.
    EXPECT_LT((last.euler_rad - first.euler_rad).norm(), 0.05 * kOmega_radps * last.t_s) << lat_deg;
  }
}

TEST(RoundEarth, RefusesTheCombinationsItCannotFly) {
  Environment flat;
  flat.gravity = GravityModel::kJ2;
  EXPECT_THROW(Dynamics(MassModel(testing::jumper_like()), nullptr, flat), Error);
  Environment round;
  round.earth = EarthModel::kWgs84Rotating;
  EXPECT_THROW(Dynamics(MassModel(testing::jumper_like()), nullptr, round, Mode::kLongitudinal),
               Error);
  round.latitude_rad = 2.0;
  EXPECT_THROW(Dynamics(MassModel(testing::jumper_like()), nullptr, round), Error);
}

}  // namespace
}  // namespace sitfly::simulation
