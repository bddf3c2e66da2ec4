#include "validation/log_files.hpp"

#include <filesystem>
#include <utility>
#include <vector>

#include "atmosphere/wind.hpp"
#include "common/sha256.hpp"
#include "jumplog/climb_and_canopy.hpp"
#include "validation/flysight.hpp"

namespace sitfly::validation {

LoggedJump logged_jump(jumplog::Analysis& a, const aero::Model* model,
                       const LogComparisonSetup& setup, const Json& provenance) {
  LoggedJump out;
  if (model != nullptr && a.fit && a.fit->ok) {
    out.comparison = compare_with_log(*model, a, setup);
    for (const auto& f :
         {std::filesystem::path(setup.flight.aero.model_source), out.comparison->pose_file}) {
      a.track.inputs.push_back({f.string(), sha256_hex_of_file(f)});
    }
  } else if (model != nullptr) {
    a.diagnostics.push_back({a.track.source, 0, "", "no_comparison",
                             a.events.jump ? "--model: no identified flight to compare with"
                                           : "--model: no jump in the log to compare with"});
  }
  out.jump_json = jumplog::jump_json(a, provenance);
  if (model != nullptr) {
    out.jump_json["comparison"] = out.comparison ? comparison_json(*out.comparison) : Json(nullptr);
  }
  out.jump_csv = jumplog::jump_csv(a);
  if (out.comparison) {
    out.comparison_csv = comparison_csv(*out.comparison);
  }
  return out;
}

FlysightSession flysight_session(const simulation::Result& flight,
                                 const simulation::FlightRequest& request,
                                 std::optional<std::uint64_t> noise_seed) {
  const simulation::EnvironmentRequest& env = request.environment;
  const atmosphere::WindProfile flown =
      atmosphere::transformed_wind(env.wind, env.wind_scale, env.wind_direction_rad);
  jumplog::WindKnots wind;
  for (const atmosphere::WindKnot& k : flown.knots()) {
    wind.altitude_m.push_back(k.altitude_m);
    wind.wind_NE_mps.emplace_back(k.wind_W_mps.x(), k.wind_W_mps.y());
  }
  jumplog::ClimbAndCanopy flights;
  flights.ground_altitude_m = request.ground_altitude_m;
  double shift_s = 0.0;
  std::vector<jumplog::TrackPoint> track =
      jumplog::with_climb_and_canopy(flysight_track(flight), wind, flights, &shift_s);
  std::vector<jumplog::SensorPoint> sensor = flysight_sensor(flight, request.jumper.mass_kg);
  for (jumplog::SensorPoint& p : sensor) {
    p.t_s += shift_s;
  }
  if (noise_seed) {
    track = jumplog::add_gnss_noise(std::move(track), {}, *noise_seed);
    sensor = jumplog::add_sensor_noise(std::move(sensor), {}, *noise_seed + 1);
  }
  return {jumplog::flysight2_track_csv(track), jumplog::flysight2_sensor_csv(sensor)};
}

}  // namespace sitfly::validation
