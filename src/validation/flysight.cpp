#include "validation/flysight.hpp"

#include "simulation/euler_angles.hpp"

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
    const Eigen::Matrix3d R_NB = simulation::rotation_from_euler_zyx(x.euler_rad);
    sensor.push_back({x.t_s, x.vel.w_WB_B, x.aero.F_B / mass_kg, R_NB.transpose() * field_N_gauss});
  }
  return sensor;
}

}  // namespace sitfly::validation
