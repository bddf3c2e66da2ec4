// What a flight of an identified jumper says about itself in its summary.json (the
// "scenario" block, docs/simulation.md) and in its provenance (the input files with
// their SHA-256): the jumper, the pose, the drop, the Earth where it is not the default
// flat one, and the mass geometry flown at t = 0 (the longitudinal mode flies it
// symmetrised), from the request and the flight build_flight made of it.
#pragma once

#include <string>
#include <vector>

#include "common/json.hpp"
#include "simulation/flight_request.hpp"

namespace sitfly::simulation {

/// What the request was made from, as given (degrees at the edge, file names as typed).
struct FlightSources {
  std::vector<std::string> model_files;  ///< the models' files, in order
  std::string wind_file;                 ///< empty: calm
  double initial_speed_mps = 0.0;        ///< horizontal, along the heading
  double heading_deg = 0.0;
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  bool drop_point_given = false;  ///< latitude or longitude given (the Earth block is written)
};

/// summary.json's "scenario": pose (or pose_schedule), models, mass_kg, stature_m,
/// rig_mass_kg, segment_table, the drop, open and ground altitudes, initial_speed_mps,
/// heading_deg, wind; earth, gravity, latitude_deg and longitude_deg over the round Earth
/// or when the drop point is given; mass_properties_t0 (mass, CoM, inertia about Ro).
Json flight_scenario_json(const FlightRequest& request, const JumperFlight& flight,
                          const FlightSources& sources);

/// The provenance's "inputs": {file: SHA-256} of the model files, the pose (or pose
/// schedule) file read and the wind file.
Json flight_inputs_json(const JumperFlight& flight, const FlightSources& sources);

}  // namespace sitfly::simulation
