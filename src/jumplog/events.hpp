// The events of a jump in its log (events.cpp; the rules in docs/jumplog.md): the exit,
// the deployment, the landing, the steady stretch of the freefall, or no jump at all.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jumplog/reader.hpp"

namespace sitfly::jumplog {

struct EventOptions {
  double min_freefall_speed_mps = 20.0;  ///< peak v_D below this: no jump in the log
  double exit_speed_mps = 10.0;          ///< v_D crossed on the way out of the aircraft
  double canopy_speed_mps = 25.0;        ///< v_D below this after the peak: under canopy
  double deceleration_mps2 = 2.5;        ///< a_D below -this: the canopy decelerates
  double steady_rate_mps2 = 1.0;         ///< |d v_sl / dt| below this: steady fall
  double min_steady_s = 5.0;
  double landed_speed_mps = 3.0;  ///< |v| below this for landed_hold_s: landed
  double landed_hold_s = 5.0;
  double hop_and_pop_freefall_s = 15.0;  ///< no steady stretch and freefall below this
  double smoothing_half_window_s = 1.0;
};

struct EventPoint {
  double t_s = 0.0;
  double altitude_m = 0.0;  ///< hMSL
};

struct SteadyStretch {
  double t_start_s = 0.0, t_end_s = 0.0;
  double vertical_speed_mps = 0.0;                       ///< mean v_D
  double sea_level_equivalent_vertical_speed_mps = 0.0;  ///< mean v_D sqrt(rho/rho0)
};

struct Events {
  bool jump = false;  ///< false: no freefall in the log (the unit on the ground only)
  std::string statement;
  EventPoint exit, deployment;
  /// false: the log starts in freefall or the exit falls in a gap of usable solutions;
  /// the exit is then the first usable freefall sample (freefall time a lower bound).
  bool exit_observed = true;
  /// The jumper's velocity over the ground at the exit (NED): the aircraft's, the
  /// component medians of the usable samples 3-10 s before the v_D crossing, when the
  /// exit is observed and such samples exist; else the first freefall sample's.
  Eigen::Vector3d exit_velocity_W_mps = Eigen::Vector3d::Zero();
  std::optional<EventPoint> landing;  ///< none when the log ends in the air
  double freefall_time_s = 0.0;
  std::optional<SteadyStretch> steady;
  bool hop_and_pop = false;
  std::size_t exit_index = 0, deployment_index = 0;  ///< first/last sample of the freefall
};

/// Exit, deployment, landing, the steady stretch (events.cpp; rules in docs/jumplog.md).
Events find_events(const Track& track, const std::vector<double>& rho_kgm3,
                   const EventOptions& options = {});

}  // namespace sitfly::jumplog
