// The files of a jump log held against the tunnel model and of a flight written as a log:
//  - logged_jump(): one analysed log (jumplog::analyse) and, with an identified model, the
//    model flown from its exit and compared (compare_with_log): jump.json (with its
//    "comparison", null when the log gives nothing to compare with), jump.csv and
//    comparison.csv, as `sitfly log LOG -o DIR [--model M.json]` writes them
//    (docs/jumplog.md);
//  - flysight_session(): a simulated flight as a FlySight 2 session, TRACK.CSV and
//    SENSOR.CSV, noised when seeded (`sitfly simulate --flysight DIR`, the round trip).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "aero/model.hpp"
#include "common/json.hpp"
#include "jumplog/jumplog.hpp"
#include "simulation/flight_request.hpp"
#include "simulation/simulate.hpp"
#include "validation/log_comparison.hpp"

namespace sitfly::validation {

struct LoggedJump {
  std::optional<LogComparison> comparison;    ///< with a model and an identified flight
  Json jump_json;                             ///< jump.json
  std::string jump_csv;                       ///< jump.csv
  std::optional<std::string> comparison_csv;  ///< comparison.csv, with `comparison`
};

/// The files of `analysis` (provenance: jump.json's). With `model` (its file in
/// setup.flight.aero.model_source): compared when the log has a jump and a converged fit,
/// the model's file and the pose file flown added to the analysis's inputs; otherwise the
/// diagnostic no_comparison added to the analysis's diagnostics. Throws as
/// compare_with_log for a model that cannot be flown.
LoggedJump logged_jump(jumplog::Analysis& analysis, const aero::Model* model,
                       const LogComparisonSetup& setup, const Json& provenance);

struct FlysightSession {
  std::string track_csv;   ///< TRACK.CSV (flysight_track)
  std::string sensor_csv;  ///< SENSOR.CSV (flysight_sensor)
};

/// The FlySight 2 files of `flight`, flown as `request` asks (its exit mass; its wind and
/// ground altitude for the session around the freefall): the aircraft's climb from the
/// ground before it and the canopy's descent to the ground after it, in turns through the
/// flight's horizontal wind (jumplog::with_climb_and_canopy), the sensor rows on the same
/// clock. With `noise_seed`, the track carries jumplog::add_gnss_noise's noise of that
/// seed and the sensor add_sensor_noise's of seed + 1.
FlysightSession flysight_session(const simulation::Result& flight,
                                 const simulation::FlightRequest& request,
                                 std::optional<std::uint64_t> noise_seed);

}  // namespace sitfly::validation
