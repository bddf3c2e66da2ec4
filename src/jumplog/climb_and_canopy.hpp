// The round trip's climb to altitude and canopy descent (round_trip.cpp): an aircraft
// climbing in turns at a steady equivalent airspeed through a known wind, its level jump
// run at the exit's ground velocity, then a given freefall track, then the canopy's
// opening and its descent in turns at a steady equivalent airspeed to the ground: the
// truth the circling wind (wind_circling.hpp) is tested against. Both fly at V_e
// sqrt(rho0 / rho) through the air (wind_circling.hpp), their heading turning at a
// constant rate, over the ground at that airspeed plus the wind at their altitude.
#pragma once

#include <vector>

#include "jumplog/round_trip.hpp"
#include "jumplog/wind.hpp"

namespace sitfly::jumplog {

struct ClimbAndCanopy {
  double ground_altitude_m = 200.0;
  double aircraft_airspeed_mps = 40.0;  ///< equivalent (sea-level) airspeed
  double climb_rate_mps = 5.0;
  double aircraft_turn_rate_dps = 3.0;
  double jump_run_s = 10.0;          ///< level at the exit's ground velocity
  double opening_s = 3.0;            ///< from the freefall's last velocity to the canopy's
  double canopy_airspeed_mps = 9.0;  ///< equivalent horizontal airspeed
  double canopy_descent_mps = 5.0;   ///< equivalent descent rate
  double canopy_turn_rate_dps = 5.0;
  double after_landing_s = 10.0;  ///< standing still
  double output_s = 0.1;
};

/// `freefall` (its first point the exit, its last the opening; positions from lat0/lon0
/// as track_point writes them) with the climb before and the canopy after, through
/// `wind`, times from the takeoff (`time_shift_s`, when given, receives what was added to
/// the freefall's times). Noise-free: add_gnss_noise adds it.
std::vector<TrackPoint> with_climb_and_canopy(const std::vector<TrackPoint>& freefall,
                                              const WindKnots& wind, const ClimbAndCanopy& options,
                                              double* time_shift_s = nullptr,
                                              double lat0_deg = 41.4, double lon0_deg = -88.79);

}  // namespace sitfly::jumplog
