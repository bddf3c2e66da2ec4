// The round trip's flight and files (round_trip.cpp): a point-mass flight (air_data.hpp's
// model) through a known wind, GNSS and sensor noise seeded as common/random.hpp draws it,
// and the FlySight 2 TRACK.CSV and SENSOR.CSV text a unit would write of it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/units.hpp"
#include "jumplog/wind.hpp"

namespace sitfly::jumplog {

/// A point-mass flight (the model above), RK4 at step_s, sampled every output_s.
struct PointMassFlight {
  double drag_area_per_kg_m2pkg = 0.01;
  double lift_area_per_kg_m2pkg = 0.0;
  double exit_altitude_m = 4000.0;
  Eigen::Vector3d v0_W_mps = Eigen::Vector3d::Zero();
  double deploy_altitude_m = 1000.0;
  double canopy_drag_area_per_kg_m2pkg = 0.4;  ///< after deployment (opens over open_s)
  double open_s = 3.0;
  double ground_altitude_m = 0.0;
  double before_exit_s = 10.0;  ///< in the aircraft at v0 before the exit
  double after_landing_s = 10.0;
  WindKnots wind;
  double output_s = 0.1;
  double step_s = 0.01;
};

/// One solution as a FlySight 2 $GNSS row would carry it.
struct TrackPoint {
  double t_s = 0.0;
  double lat_deg = 0.0, lon_deg = 0.0, hmsl_m = 0.0;
  Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();
  double hacc_m = 0.0, vacc_m = 0.0, sacc_mps = 0.0;
  int satellites = 0;
};

/// A solution at (north, east) metres from (lat0, lon0) on a sphere of the mean earth
/// radius (IUGG, 6371008.8 m; the flat-earth offsets of a few km are exact to ~1e-6),
/// every accuracy 0 and 20 satellites (a perfect track until add_gnss_noise).
TrackPoint track_point(double t_s, double north_m, double east_m, double altitude_m,
                       const Eigen::Vector3d& v_W_mps, double lat0_deg, double lon0_deg);

/// The inverse of track_point's mapping: (north, east) metres of (lat, lon) from
/// (lat0, lon0) on the same sphere.
Eigen::Vector2d north_east_m(double lat_deg, double lon_deg, double lat0_deg, double lon0_deg);

std::vector<TrackPoint> fly_point_mass(const PointMassFlight& flight, double lat0_deg = 41.4,
                                       double lon0_deg = -88.79);

/// GNSS noise after a u-blox M8/M9 receiver's stated accuracies (FlySight 2 uses a u-blox
/// M9N; data sheet: velocity 0.05 m/s, horizontal position 1.5 m CEP): white Gaussian
/// velocity noise of sd sacc_mps per component and position noise of sd hacc_m / vacc_m
/// (horizontal / vertical), with the rows' accuracy fields set to those values. Seeded:
/// the same seed gives the same track (common/random.hpp's Rng: std::mt19937_64 and sitfly's own
/// Box-Muller, identical on every platform).
struct NoiseModel {
  double sacc_mps = 0.3;
  double hacc_m = 2.5;
  double vacc_m = 4.0;
  int satellites = 14;
  /// Correlation time of the velocity errors, s: 0 white; else AR(1) (round_trip.cpp). A
  /// FlySight's receiver standing still (test-data-00, its first 3 minutes) has a lag-1
  /// (0.1 s) autocorrelation of 0.46-0.69 and 0.26-0.41 at 1 s: tau ~1 s.
  double velocity_correlation_s = 0.0;
};
std::vector<TrackPoint> add_gnss_noise(std::vector<TrackPoint> track, const NoiseModel& noise,
                                       std::uint64_t seed);
/// One instant of the unit's sensors as FlySight 2's SENSOR.CSV carries them ($IMU, $MAG),
/// in the unit's axes D: what a simulator writes beside its TRACK.CSV.
struct SensorPoint {
  double t_s = 0.0;
  Eigen::Vector3d w_D_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_D_mps2 = Eigen::Vector3d::Zero();  ///< specific force (ImuSample)
  Eigen::Vector3d B_D_gauss = Eigen::Vector3d::Zero();
};

/// White Gaussian noise per component after FlySight 2's sensors' data sheets (ST
/// LSM6DSO IMU: gyro 3.8 mdps/sqrt(Hz), accelerometer 70 ug/sqrt(Hz), so ~0.04 deg/s and
/// ~0.7 mg over a ~100 Hz band; ST LIS3MDL magnetometer: 3.2-4.1 mgauss RMS), rounded up.
/// Seeded as add_gnss_noise.
struct SensorNoise {
  double gyro_radps = 0.05 * kPi / 180.0;
  double accel_mps2 = 0.001 * kStandardGravity_mps2;
  double mag_gauss = 0.004;
};
std::vector<SensorPoint> add_sensor_noise(std::vector<SensorPoint> sensor, const SensorNoise& noise,
                                          std::uint64_t seed);
/// FlySight 2 SENSOR.CSV text ($IMU and $MAG rows, $TIME rows once a second tying the
/// uptime to GPS time), times from `start_utc` as flysight2_track_csv.
std::string flysight2_sensor_csv(const std::vector<SensorPoint>& sensor,
                                 const std::string& start_utc = "2026-01-01T12:00:00.000Z");
/// FlySight 2 TRACK.CSV text ($FLYS header, $GNSS rows, CRLF as the unit writes it),
/// times from `start_utc` (ISO 8601, e.g. "2026-01-01T12:00:00.000Z").
std::string flysight2_track_csv(const std::vector<TrackPoint>& track,
                                const std::string& start_utc = "2026-01-01T12:00:00.000Z");

}  // namespace sitfly::jumplog
