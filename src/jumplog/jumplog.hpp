// Real jump logs: FlySight GNSS tracks read, cut into events, turned into air data, and
// the jumper's drag and lift areas and the wind identified from them (docs/jumplog.md).
//
// This header only gathers the stage's public headers, one per concept, for the stages
// downstream (validation, the CLI, the Python module); the stage's own files include the
// concept headers they use:
//
//   reader.hpp           FlySight 1/2 tracks and FlySight 2 sensor files (read_track)
//   smoother.hpp         the acceleration of a track (smoothed_acceleration)
//   events.hpp           exit, deployment, landing, the steady stretch (find_events)
//   wind.hpp             a wind with its covariance, a profile of wind knots
//   air_data.hpp         density, airspeed, drag and lift areas per sample; the physics
//   attitude.hpp         the unit's attitude and the magnetometer's hard-iron fit
//   fit.hpp              the output-error fit of the freefall (fit_flight)
//   wind_circling.hpp    the climb's and the canopy's winds by the circling method
//   phases.hpp           the freefall's flight phases
//   analysis.hpp         the whole analysis of one log (analyse)
//   output.hpp           jump.csv and jump.json
//   wind_comparison.hpp  the winds of several jumps side by side
//   round_trip.hpp       a point-mass flight, GNSS and sensor noise, FlySight 2 files
#pragma once

#include "jumplog/air_data.hpp"
#include "jumplog/analysis.hpp"
#include "jumplog/attitude.hpp"
#include "jumplog/events.hpp"
#include "jumplog/fit.hpp"
#include "jumplog/output.hpp"
#include "jumplog/phases.hpp"
#include "jumplog/reader.hpp"
#include "jumplog/round_trip.hpp"
#include "jumplog/smoother.hpp"
#include "jumplog/wind.hpp"
#include "jumplog/wind_circling.hpp"
#include "jumplog/wind_comparison.hpp"
