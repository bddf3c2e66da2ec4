#include "simulation/flight_scenario.hpp"

#include "common/sha256.hpp"

namespace sitfly::simulation {

Json flight_scenario_json(const FlightRequest& request, const JumperFlight& flight,
                          const FlightSources& sources) {
  Json s;
  if (flight.pose) {
    s["pose"] = flight.pose->name;
  } else {
    s["pose_schedule"] = request.jumper.pose_schedule.string();
  }
  s["models"] = sources.model_files;
  s["mass_kg"] = request.jumper.mass_kg;
  s["stature_m"] = flight.stature_m;
  s["rig_mass_kg"] = request.jumper.body.rig_mass_kg;
  s["segment_table"] = std::string(body::name(request.jumper.body.table));
  s["drop_altitude_m"] = request.initial.altitude_m;
  s["open_altitude_m"] = request.open_altitude_m;
  s["ground_altitude_m"] = request.ground_altitude_m;
  s["initial_speed_mps"] = sources.initial_speed_mps;
  s["heading_deg"] = sources.heading_deg;
  s["wind"] = sources.wind_file.empty() ? Json(nullptr) : Json(sources.wind_file);
  const Scenario& scenario = flight.scenario;
  if (request.environment.earth != EarthModel::kFlat || sources.drop_point_given) {
    s["earth"] = std::string(name(request.environment.earth));
    s["gravity"] = std::string(name(scenario.dynamics->environment().gravity));
    s["latitude_deg"] = sources.latitude_deg;
    s["longitude_deg"] = sources.longitude_deg;
  }
  // The mass geometry flown (the longitudinal mode flies it symmetrised).
  const body::MassProperties mp0 = scenario.dynamics->mass_state(0.0).properties;
  s["mass_properties_t0"] =
      Json{{"mass_kg", mp0.mass_kg},
           {"com_m", to_json_array(mp0.com_m)},
           {"inertia_about_ref_kgm2", to_json_array(mp0.inertia_about_ref_kgm2)}};
  return s;
}

Json flight_inputs_json(const JumperFlight& flight, const FlightSources& sources) {
  Json inputs = Json::object();
  for (const auto& f : sources.model_files) {
    inputs[f] = sha256_hex_of_file(f);
  }
  if (!flight.mass_input_file.empty()) {  // empty: the pose came as joint angles
    inputs[flight.mass_input_file.string()] = sha256_hex_of_file(flight.mass_input_file);
  }
  if (!sources.wind_file.empty()) {
    inputs[sources.wind_file] = sha256_hex_of_file(sources.wind_file);
  }
  return inputs;
}

}  // namespace sitfly::simulation
