// The unit's attitude from SENSOR.CSV (attitude.cpp): the $IMU and $MAG rows read on the
// track's time axis in SI, and TRIAD recovering a known rotation of the unit, the dip,
// and refusing a magnetometer whose field magnitude changes as the unit turns.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "common/units.hpp"
#include "jumplog/jumplog.hpp"

namespace sitfly::jumplog {
namespace {

constexpr double kDip_rad = 70.0 * kPi / 180.0;

/// A steady vertical fall at 50 m/s from 3000 m, 10 Hz for 60 s (GNSS noise-free).
std::vector<TrackPoint> steady_fall() {
  std::vector<TrackPoint> t;
  for (int i = 0; i <= 600; ++i) {
    const double ts = 0.1 * i;
    t.push_back(track_point(ts, 0.0, 0.0, 3000.0 - 50.0 * ts, Eigen::Vector3d(0.0, 0.0, 50.0), 41.4,
                            -88.79));
  }
  return t;
}

/// The unit's fixed mounting rotation M (a sit-flyer's body pitched up, rolled a little).
Eigen::Matrix3d mounting() {
  return (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

/// The unit turning about the vertical at `yaw_rate`: C_WD(t) = R_z(0.5 + yaw_rate t) M.
Eigen::Matrix3d unit_attitude(double t_s, double yaw_rate_radps) {
  const Eigen::Matrix3d M = mounting();
  return Eigen::AngleAxisd(0.5 + yaw_rate_radps * t_s, Eigen::Vector3d::UnitZ())
             .toRotationMatrix() *
         M;
}

/// The sensors of that unit in the steady fall: the specific force is up (-g e_D), the
/// field (cos I, 0, sin I) 0.5 gauss; `hard_iron` added to the field in the unit's axes.
std::vector<SensorPoint> sensors(double yaw_rate_radps, const Eigen::Vector3d& hard_iron) {
  std::vector<SensorPoint> s;
  const Eigen::Vector3d B_W = 0.5 * Eigen::Vector3d(std::cos(kDip_rad), 0.0, std::sin(kDip_rad));
  for (int i = 0; i <= 600; ++i) {
    const double t = 0.1 * i;
    const Eigen::Matrix3d C_WD = unit_attitude(t, yaw_rate_radps);
    const double g = atmosphere::gravity_mps2(3000.0 - 50.0 * t);
    s.push_back({t, Eigen::Vector3d(0.0, 0.0, yaw_rate_radps),
                 C_WD.transpose() * Eigen::Vector3d(0.0, 0.0, -g),
                 C_WD.transpose() * B_W + hard_iron});
  }
  return s;
}

Track read(const std::vector<SensorPoint>& s) {
  return parse_track(flysight2_track_csv(steady_fall()), "TRACK.CSV", {}, flysight2_sensor_csv(s),
                     "SENSOR.CSV");
}

TEST(FlySightSensor, ImuAndMagnetometerRowsAreReadInSiOnTheTrackTime) {
  const auto s = sensors(0.02, Eigen::Vector3d::Zero());
  const Track t = read(s);
  ASSERT_EQ(t.imu.size(), s.size());
  ASSERT_EQ(t.mag.size(), s.size());
  for (std::size_t i = 0; i < s.size(); i += 97) {
    EXPECT_NEAR(t.imu[i].t_s, s[i].t_s, 1e-6) << i;
    EXPECT_NEAR(t.mag[i].t_s, s[i].t_s, 1e-6) << i;
    // Written with 3 decimals of deg/s, 5 of g and 4 of gauss.
    EXPECT_LT((t.imu[i].w_D_radps - s[i].w_D_radps).norm(), 1e-3 * kPi / 180.0) << i;
    EXPECT_LT((t.imu[i].f_D_mps2 - s[i].f_D_mps2).norm(), 1e-5 * kStandardGravity_mps2) << i;
    EXPECT_LT((t.mag[i].B_D_gauss - s[i].B_D_gauss).norm(), 1e-4) << i;
  }
}

TEST(LogAttitude, TriadRecoversTheUnitsRotationAndTheDip) {
  const Track t = read(sensors(0.02, Eigen::Vector3d::Zero()));
  const LiftReference r = lift_reference(t, 5.0, 55.0);
  ASSERT_TRUE(r.available) << r.statement;
  EXPECT_NEAR(r.dip_rad, kDip_rad, 1e-3);
  EXPECT_LT(r.field_spread, 1e-3);
  EXPECT_NEAR(r.r_D.norm(), 1.0, 1e-12);
  int checked = 0;
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    const double ts = t.samples[i].t_s;
    if (ts < 5.0 || ts > 55.0) {
      EXPECT_EQ(r.r_W[i], Eigen::Vector3d::Zero()) << i;  // outside the window: none
      continue;
    }
    // The sensors' 2 s means lag a turning unit by nothing at the window's centre (the
    // rows are symmetric about it) but average the turn: 0.02 rad/s over +-1 s.
    EXPECT_LT((r.r_W[i] - unit_attitude(ts, 0.02) * r.r_D).norm(), 2e-3) << ts;
    ++checked;
  }
  EXPECT_GT(checked, 490);
}

TEST(LogAttitude, AMagnetometerWhoseFieldChangesAsTheUnitTurnsIsRefused) {
  // A hard-iron offset of 0.25 gauss in the unit's axes along a direction that is
  // horizontal in the fall: as the unit turns once round in the window, the field's
  // horizontal 0.17 gauss sweeps it and |B| spans ~0.47-0.63 gauss.
  const Eigen::Vector3d offset = 0.25 * (mounting().transpose() * Eigen::Vector3d::UnitX());
  const Track t = read(sensors(2.0 * kPi / 50.0, offset));
  const LiftReference r = lift_reference(t, 5.0, 55.0);
  EXPECT_FALSE(r.available);
  EXPECT_GT(r.field_spread, AttitudeOptions{}.max_field_spread);
  EXPECT_NE(r.statement.find("hard-iron"), std::string::npos) << r.statement;
  for (const auto& x : r.r_W) {
    EXPECT_EQ(x, Eigen::Vector3d::Zero());
  }
}

TEST(LogAttitude, WithoutTheSensorRowsThereIsNone) {
  const Track t = parse_track(flysight2_track_csv(steady_fall()), "TRACK.CSV", {});
  const LiftReference r = lift_reference(t, 5.0, 55.0);
  EXPECT_FALSE(r.available);
  EXPECT_EQ(r.statement, "no $IMU and $MAG rows: no attitude");
}

}  // namespace
}  // namespace sitfly::jumplog
