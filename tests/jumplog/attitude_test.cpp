// The unit's attitude from SENSOR.CSV (attitude.cpp): the $IMU and $MAG rows read on the
// track's time axis in SI, and TRIAD recovering a known rotation of the unit, the dip,
// and refusing a magnetometer whose field magnitude changes as the unit turns, unless a
// hard-iron offset can be fitted (the unit turned about two axes) and removed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>

#include <Eigen/Geometry>

#include "atmosphere/atmosphere.hpp"
#include "common/random.hpp"
#include "common/units.hpp"
#include "jumplog/attitude.hpp"
#include "jumplog/reader.hpp"
#include "jumplog/round_trip.hpp"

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

/// The unit turning about the vertical and rocking about its roll axis (amplitude
/// `roll_rad`, period 50 s): C_WD(t) = R_z(0.5 + yaw_rate t) R_x(roll sin(2 pi t / 50)) M.
Eigen::Matrix3d rocking_attitude(double t_s, double yaw_rate_radps, double roll_rad) {
  return Eigen::AngleAxisd(0.5 + yaw_rate_radps * t_s, Eigen::Vector3d::UnitZ())
             .toRotationMatrix() *
         Eigen::AngleAxisd(roll_rad * std::sin(2.0 * kPi * t_s / 50.0), Eigen::Vector3d::UnitX())
             .toRotationMatrix() *
         mounting();
}

/// The sensors of that unit in the steady fall: the specific force is up (-g e_D), the
/// field (cos I, 0, sin I) 0.5 gauss; `hard_iron` added to the field in the unit's axes,
/// the field distorted by `soft_iron` and given white noise of `noise_gauss` per axis
/// (seeded: Rng, the same draws on every platform).
std::vector<SensorPoint> sensors(double yaw_rate_radps, const Eigen::Vector3d& hard_iron,
                                 double roll_rad = 0.0,
                                 const Eigen::Matrix3d& soft_iron = Eigen::Matrix3d::Identity(),
                                 double noise_gauss = 0.0, std::uint64_t seed = 1) {
  std::vector<SensorPoint> s;
  Rng rng(seed);
  const Eigen::Vector3d B_W = 0.5 * Eigen::Vector3d(std::cos(kDip_rad), 0.0, std::sin(kDip_rad));
  for (int i = 0; i <= 600; ++i) {
    const double t = 0.1 * i;
    const Eigen::Matrix3d C_WD = rocking_attitude(t, yaw_rate_radps, roll_rad);
    Eigen::Vector3d noise;
    for (int k = 0; k < 3; ++k) {
      noise[k] = noise_gauss * rng.normal();
    }
    const double g = atmosphere::gravity_mps2(3000.0 - 50.0 * t);
    s.push_back({t, Eigen::Vector3d(0.0, 0.0, yaw_rate_radps),
                 C_WD.transpose() * Eigen::Vector3d(0.0, 0.0, -g),
                 soft_iron * (C_WD.transpose() * B_W) + hard_iron + noise});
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

// A unit that turns about the vertical and rocks +-0.7 rad about its roll axis over the
// window: its rows cover the sphere enough for the hard-iron offset (0.25 gauss, larger
// than the field's horizontal part) to be fitted, and the attitude with the offset
// removed is the calibrated unit's.
TEST(LogAttitude, AHardIronOffsetIsFittedAndRemovedWhenTheUnitTurnedAboutTwoAxes) {
  const Eigen::Vector3d offset(0.15, -0.2, 0.05);
  const double yaw = 2.0 * kPi / 50.0;
  const Track calibrated = read(sensors(yaw, Eigen::Vector3d::Zero(), 1.2));
  const Track offset_unit = read(sensors(yaw, offset, 1.2));
  const LiftReference ref = lift_reference(calibrated, 5.0, 55.0);
  const LiftReference r = lift_reference(offset_unit, 5.0, 55.0);
  ASSERT_TRUE(ref.available) << ref.statement;
  EXPECT_FALSE(ref.hard_iron) << "a calibrated unit is not re-calibrated";
  ASSERT_TRUE(r.available) << r.statement;
  ASSERT_TRUE(r.hard_iron);
  EXPECT_TRUE(r.hard_iron->observable);
  EXPECT_GT(r.field_spread_as_written, AttitudeOptions{}.max_field_spread);
  EXPECT_LT(r.field_spread, 0.05);
  // The rows are written to 1e-4 gauss: the offset to a few 1e-5.
  EXPECT_LT((r.hard_iron->offset_D_gauss - offset).norm(), 1e-4)
      << r.hard_iron->offset_D_gauss.transpose();
  EXPECT_NEAR(r.hard_iron->radius_gauss, 0.5, 1e-4);
  EXPECT_LT(r.hard_iron->residual_spread, 1e-3);
  EXPECT_NE(r.statement.find("after the hard-iron offset"), std::string::npos) << r.statement;
  EXPECT_NEAR(r.dip_rad, ref.dip_rad, 1e-4);
  EXPECT_LT((r.r_D - ref.r_D).norm(), 1e-12);
  int checked = 0;
  for (std::size_t i = 0; i < r.r_W.size(); ++i) {
    if (ref.r_W[i] != Eigen::Vector3d::Zero()) {
      EXPECT_LT((r.r_W[i] - ref.r_W[i]).norm(), 1e-3) << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 490);
}

// The same offset on a unit that turns about the vertical only: its rows lie on a circle,
// whose offset along the turn's axis no sphere gives. Refused, and why.
TEST(LogAttitude, AHardIronOffsetIsNotFittedOnAUnitTurnedAboutOneAxis) {
  const Track t = read(sensors(2.0 * kPi / 50.0, Eigen::Vector3d(0.15, -0.2, 0.05)));
  const LiftReference r = lift_reference(t, 5.0, 55.0);
  EXPECT_FALSE(r.available);
  ASSERT_TRUE(r.hard_iron);
  EXPECT_FALSE(r.hard_iron->observable);
  EXPECT_LT(r.hard_iron->turn, AttitudeOptions{}.min_calibration_turn);
  EXPECT_NE(r.statement.find("did not turn enough"), std::string::npos) << r.statement;
}

// A field that changed within the window (the offset steps by 0.21 gauss at t = 30 s, as
// when the unit's surroundings change): no one sphere holds the rows, their |B| spread
// about the fitted one stays above the bound, and the attitude is refused.
TEST(LogAttitude, AFieldThatChangedIsRefusedAfterTheHardIronFit) {
  auto s = sensors(2.0 * kPi / 50.0, Eigen::Vector3d(0.15, -0.2, 0.05), 1.2);
  for (auto& p : s) {
    if (p.t_s >= 30.0) {
      p.B_D_gauss += Eigen::Vector3d(0.12, 0.12, -0.12);
    }
  }
  const LiftReference r = lift_reference(read(s), 5.0, 55.0);
  EXPECT_FALSE(r.available);
  ASSERT_TRUE(r.hard_iron);
  EXPECT_GT(r.hard_iron->residual_spread, AttitudeOptions{}.max_field_spread);
  EXPECT_NE(r.statement.find("or a field that changed?): no attitude"), std::string::npos)
      << r.statement;
}

// The offset's standard uncertainty is the scatter of the fitted offset over noise
// realisations. 100 seeds of 3 mgauss white noise per axis (the LIS3MDL's order at its
// 80 Hz rate): each component within 2 u of the truth in at least 90 % of the 300 cases
// (expected 95.4 %; 90 % is 3.8 binomial standard deviations below) and the z RMS in
// [0.8, 1.2] (its standard deviation over 300 cases is ~0.04): a u too large or too
// small fails.
TEST(LogAttitude, TheHardIronOffsetsUncertaintyCoversItsScatterOverAHundredSeeds) {
  const Eigen::Vector3d offset(0.15, -0.2, 0.05);
  int within = 0;
  int n = 0;
  double z2 = 0.0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const auto s = sensors(2.0 * kPi / 50.0, offset, 1.2, Eigen::Matrix3d::Identity(), 3e-3, seed);
    std::vector<MagSample> mag;
    for (const auto& p : s) {
      mag.push_back({0, p.t_s, p.B_D_gauss});
    }
    const HardIronFit h = fit_hard_iron(mag, 5.0, 55.0);
    ASSERT_TRUE(h.observable) << h.statement;
    for (int k = 0; k < 3; ++k) {
      const double z = (h.offset_D_gauss[k] - offset[k]) / h.u_offset_D_gauss[k];
      within += std::abs(z) <= 2.0 ? 1 : 0;
      z2 += z * z;
      ++n;
    }
  }
  const double z_rms = std::sqrt(z2 / n);
  EXPECT_EQ(n, 300);
  EXPECT_GE(within, 270) << "of " << n;
  EXPECT_GT(z_rms, 0.8);
  EXPECT_LT(z_rms, 1.2);
  std::cout << "hard-iron offset within 2 u in " << within << " of " << n << ", z RMS " << z_rms
            << "\n";
}

TEST(LogAttitude, WithoutTheSensorRowsThereIsNone) {
  const Track t = parse_track(flysight2_track_csv(steady_fall()), "TRACK.CSV", {});
  const LiftReference r = lift_reference(t, 5.0, 55.0);
  EXPECT_FALSE(r.available);
  EXPECT_EQ(r.statement, "no $IMU and $MAG rows: no attitude");
}

}  // namespace
}  // namespace sitfly::jumplog
