// A simulated jump as a FlySight 2 logs it: the GNSS solutions of TRACK.CSV and the IMU
// and magnetometer instants of SENSOR.CSV of a 6-DOF flight (simulation::Result), noise
// free (jumplog::add_gnss_noise and jumplog::add_sensor_noise add it, seeded), for
// jumplog's writers (the round trip of `sitfly simulate --flysight`: the simulated jump
// read back by the jump-log stage as a real one).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "jumplog/jumplog.hpp"
#include "simulation/simulate.hpp"

namespace sitfly::validation {

/// A mid-latitude Earth field, NED, gauss: 0.53 gauss at a dip of 70 deg and a
/// declination of -4 deg, the order of the World Magnetic Model's near the default drop
/// point (41.4 N, 88.8 W). Only its direction matters to the log's attitude.
inline const Eigen::Vector3d kMidLatitudeField_N_gauss(0.1808, -0.0126, 0.4980);

/// The simulated jump's SENSOR.CSV (the round trip of `sitfly simulate --flysight`): one
/// $IMU and $MAG instant per trajectory sample of a unit at the CoM with its axes the
/// body's (D = B): the body rate w_WB_B, the specific force F_aero_B / m (what an
/// accelerometer reads: the acceleration minus gravity, so the aerodynamic force alone),
/// and the Earth field turned into body axes by the attitude relative to NED (the
/// samples' Euler angles). Noise-free: jumplog::add_sensor_noise adds it, seeded.
std::vector<jumplog::SensorPoint> flysight_sensor(
    const simulation::Result& flight, double mass_kg,
    const Eigen::Vector3d& field_N_gauss = kMidLatitudeField_N_gauss);

/// The simulated jump as a FlySight logs it (the round trip of `sitfly simulate --flysight`):
/// one solution per trajectory sample, with the CoM's velocity over the ground
/// (NED; the point mass of jumplog's fit) at Ro's north, east and altitude (the CoM is
/// within a metre of Ro, below the receiver's position noise), mapped to latitude and
/// longitude from (lat0, lon0) by jumplog::track_point. Every accuracy 0: the GNSS noise,
/// seeded, is jumplog::add_gnss_noise's, so one flight can be noised per seed.
std::vector<jumplog::TrackPoint> flysight_track(const simulation::Result& flight,
                                                double lat0_deg = 41.4, double lon0_deg = -88.79);

}  // namespace sitfly::validation
