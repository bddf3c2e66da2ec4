#include "validation/flysight.hpp"

#include <Eigen/Geometry>

namespace sitfly::validation {

std::vector<jumplog::TrackPoint> flysight_track(const simulation::Result& flight, double lat0_deg,
                                                double lon0_deg) {
  std::vector<jumplog::TrackPoint> track;
  track.reserve(flight.trajectory.size());
  for (const auto& x : flight.trajectory) {
    track.push_back(jumplog::track_point(x.t_s, x.north_m, x.east_m, x.altitude_m, x.v_Bcm_W,
                                         lat0_deg, lon0_deg));
  }
  return track;
}

std::vector<jumplog::SensorPoint> flysight_sensor(const simulation::Result& flight, double mass_kg,
                                                  const Eigen::Vector3d& field_N_gauss) {
  std::vector<jumplog::SensorPoint> sensor;
  sensor.reserve(flight.trajectory.size());
  for (const auto& x : flight.trajectory) {
    // C_NB from the 3-2-1 Euler angles (psi, theta, phi) relative to NED.
    const Eigen::Matrix3d C_NB = (Eigen::AngleAxisd(x.euler_rad.z(), Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(x.euler_rad.y(), Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(x.euler_rad.x(), Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
    sensor.push_back({x.t_s, x.vel.w_WB_B, x.aero.F_B / mass_kg, C_NB.transpose() * field_N_gauss});
  }
  return sensor;
}

}  // namespace sitfly::validation
