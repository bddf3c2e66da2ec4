// `sitfly simulate`: fly an identified jumper in the 6-DOF simulator, over the flat or the
// round rotating Earth, or a rigid-body scenario file (--scenario). Parses options, builds
// the Scenario through the simulation stage's builders (jumper_flight.hpp,
// check_case.hpp) and writes DIR/trajectory.csv and DIR/summary.json. No physics here.
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "aero/model.hpp"
#include "atmosphere/wind.hpp"
#include "body/body.hpp"
#include "cli/commands.hpp"
#include "cli/flight_options.hpp"
#include "cli/options.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/sha256.hpp"
#include "common/units.hpp"
#include "common/version.hpp"
#include "jumplog/jumplog.hpp"
#include "simulation/check_case.hpp"
#include "simulation/compressibility.hpp"
#include "simulation/flight_request.hpp"
#include "simulation/identified_aero.hpp"
#include "simulation/output.hpp"
#include "simulation/simulate.hpp"
#include "validation/flysight.hpp"

namespace sitfly::cli {
namespace {

// `--scenario FILE.json`: a rigid body with constant coefficients (check_case.hpp).
int run_scenario(const std::string& file, const simulation::Options& numerics,
                 const std::string& output_dir, const Args& args) {
  const simulation::CheckCase c = simulation::read_check_case(file);
  const simulation::CheckCaseFlight f = simulation::make_check_case_flight(c, numerics);
  const simulation::Result result = simulation::simulate(f.scenario, f.options);
  Json provenance{{"tool", std::string(kToolName)},
                  {"version", std::string(kToolVersion)},
                  {"inputs", Json{{file, sha256_hex_of_file(file)}}},
                  {"arguments", args}};
  simulation::write_outputs(output_dir, result, f.scenario, f.options, simulation::describe(c),
                            provenance);
  const auto& s = result.summary;
  std::cout << fmt::format(
      "{}: {}\n{} s, drift {} m, max speed {} m/s, end altitude {} m\n",
      simulation::name(result.status), result.message, format_double(s.fall_time_s, 6),
      format_double(s.drift_m, 6), format_double(s.max_speed_mps, 5),
      format_double(result.trajectory.empty() ? 0.0 : result.trajectory.back().altitude_m, 8));
  std::cout << fmt::format("wrote {}/trajectory.csv and {}/summary.json\n", output_dir, output_dir);
  return result.status == simulation::Status::kFailed ? 1 : 0;
}

}  // namespace

int run_simulate(const Args& args) {
  po::options_description options("sitfly simulate options");
  std::string output_arg, flysight_arg, scenario_arg;
  std::uint64_t gnss_seed = 0;
  simulation::Options sim;
  // clang-format off
  options.add_options()
    ("scenario", po::value(&scenario_arg),
     "rigid-body scenario FILE.json (check-case format, docs/simulation.md) instead of --model");
  add_flight_options(options, kAllFlightOptions);
  options.add_options()
    ("rtol", checked(&sim.relative_tolerance, positive())->default_value(1e-9), "Dormand-Prince relative tolerance")
    ("atol", checked(&sim.absolute_tolerance, positive())->default_value(1e-9), "Dormand-Prince absolute tolerance")
    ("max-step", checked(&sim.max_step_s, positive())->default_value(0.5), "Dormand-Prince largest step, s")
    ("output-interval", checked(&sim.output_interval_s, non_negative())->default_value(0.1),
     "trajectory sampling, s (0: every step)")
    ("max-time", checked(&sim.max_time_s, positive())->default_value(600.0), "longest flight, s")
    ("speed-interval", checked(&sim.speed_report_interval_m, positive())->default_value(250.0),
     "speed_at table every this many m")
    ("divergence-beta", checked(&sim.divergence_beta_deg, interval(0.0, 90.0, true, false))->default_value(15.0),
     "report lateral divergence when |beta| exceeds this, deg")
    ("max-mach", checked(&sim.max_mach, positive())->default_value(0.6),
     "report the time above this Mach number (the coefficients are low-speed data)")
    ("output,o", po::value(&output_arg), "output directory (required)")
    ("flysight", po::value(&flysight_arg), "also write the flight as a FlySight 2 DIR/TRACK.CSV and DIR/SENSOR.CSV (IMU, magnetometer)")
    ("gnss-noise-seed", checked(&gnss_seed, integer_at_least(0)), "seeded GNSS noise on --flysight's track, and sensor noise (seed + 1) on its SENSOR.CSV (docs/jumplog.md)");
  // clang-format on
  po::variables_map vm;
  if (!parse_options(args,
                     "sitfly simulate (--model FILE.json | --scenario FILE.json) [options] -o DIR",
                     options, {}, vm)) {
    return 0;
  }
  if (scenario_arg.empty() == (vm.count("model") == 0U)) {
    throw Error(scenario_arg.empty() ? "the option '--model' is required but missing"
                                     : "--scenario and --model exclude each other: give one");
  }
  if (output_arg.empty()) {
    throw Error("the option '--output' is required but missing");
  }
  apply_integrator_options(vm, &sim);
  if (!scenario_arg.empty()) {
    (void)flight_arguments(vm, kMode);  // --mode's vocabulary, as with --model
    return run_scenario(scenario_arg, sim, output_arg, args);
  }
  const FlightArguments arguments = flight_arguments(vm, kAllFlightOptions);
  const simulation::FlightRequest& request = arguments.request;
  Json inputs = Json::object();
  for (const auto& f : arguments.model_files) {
    inputs[f] = sha256_hex_of_file(f);
  }
  const simulation::JumperFlight flight = simulation::build_flight(request);
  inputs[flight.mass_input_file.string()] = sha256_hex_of_file(flight.mass_input_file);
  if (!arguments.wind_file.empty()) {
    inputs[arguments.wind_file] = sha256_hex_of_file(arguments.wind_file);
  }
  Json scenario_json;
  if (flight.pose) {
    scenario_json["pose"] = flight.pose->name;
  } else {
    scenario_json["pose_schedule"] = request.jumper.pose_schedule.string();
  }
  const simulation::Scenario& scenario = flight.scenario;

  simulation::Result result = simulation::simulate(scenario, sim);
  result.diagnostics.insert(result.diagnostics.begin(), flight.diagnostics.begin(),
                            flight.diagnostics.end());

  const simulation::EnvironmentRequest& env = request.environment;
  scenario_json["models"] = arguments.model_files;
  scenario_json["mass_kg"] = request.jumper.mass_kg;
  scenario_json["stature_m"] = flight.stature_m;
  scenario_json["rig_mass_kg"] = request.jumper.body.rig_mass_kg;
  scenario_json["segment_table"] = std::string(body::name(request.jumper.body.table));
  scenario_json["drop_altitude_m"] = request.initial.altitude_m;
  scenario_json["open_altitude_m"] = request.open_altitude_m;
  scenario_json["ground_altitude_m"] = request.ground_altitude_m;
  scenario_json["initial_speed_mps"] = vm["initial-speed"].as<double>();
  scenario_json["heading_deg"] = vm["heading"].as<double>();
  scenario_json["wind"] = arguments.wind_file.empty() ? Json(nullptr) : Json(arguments.wind_file);
  if (env.earth != simulation::EarthModel::kFlat || !vm["latitude"].defaulted() ||
      !vm["longitude"].defaulted()) {
    scenario_json["earth"] = std::string(simulation::name(env.earth));
    scenario_json["gravity"] =
        std::string(simulation::name(scenario.dynamics->environment().gravity));
    scenario_json["latitude_deg"] = vm["latitude"].as<double>();
    scenario_json["longitude_deg"] = vm["longitude"].as<double>();
  }
  // The mass geometry flown (the longitudinal mode flies it symmetrised).
  const body::MassProperties mp0 = scenario.dynamics->mass_state(0.0).properties;
  scenario_json["mass_properties_t0"] =
      Json{{"mass_kg", mp0.mass_kg},
           {"com_m", to_json_array(mp0.com_m)},
           {"inertia_about_ref_kgm2", to_json_array(mp0.inertia_about_ref_kgm2)}};
  Json provenance{{"tool", std::string(kToolName)},
                  {"version", std::string(kToolVersion)},
                  {"inputs", inputs},
                  {"arguments", args}};
  simulation::write_outputs(output_arg, result, scenario, sim, scenario_json, provenance);
  if (!flysight_arg.empty()) {  // the round trip of `sitfly log` (docs/jumplog.md)
    std::vector<jumplog::TrackPoint> track = validation::flysight_track(result);
    std::vector<jumplog::SensorPoint> sensor =
        validation::flysight_sensor(result, request.jumper.mass_kg);
    if (vm.count("gnss-noise-seed") != 0U) {
      track = jumplog::add_gnss_noise(std::move(track), {}, gnss_seed);
      sensor = jumplog::add_sensor_noise(std::move(sensor), {}, gnss_seed + 1);
    }
    // the two files of one unit's session, published together
    OutputSet out(flysight_arg, "flysight");
    out.stage(std::filesystem::path(flysight_arg) / "TRACK.CSV",
              jumplog::flysight2_track_csv(track));
    out.stage(std::filesystem::path(flysight_arg) / "SENSOR.CSV",
              jumplog::flysight2_sensor_csv(sensor));
    out.commit();
  }

  const auto& s = result.summary;
  std::cout << fmt::format(
      "{}: {}\nfall time {} s, drift {} m, max speed {} m/s at {} m, end speed {} m/s, trim "
      "alpha {} deg, {} s outside the alpha range\n",
      simulation::name(result.status), result.message, format_double(s.fall_time_s, 6),
      format_double(s.drift_m, 6), format_double(s.max_speed_mps, 5),
      format_double(s.max_speed_altitude_m, 5), format_double(s.end_speed_mps, 5),
      format_double(s.trim_alpha_deg, 4), format_double(s.time_outside_alpha_range_s, 4));
  if (s.time_outside_beta_range_s > 0.0 || s.time_above_max_mach_s > 0.0) {
    std::cout << fmt::format(
        "{} s outside the identified beta range, {} s above Mach {} (max Mach {})\n",
        format_double(s.time_outside_beta_range_s, 4), format_double(s.time_above_max_mach_s, 4),
        format_double(sim.max_mach), format_double(s.max_mach, 4));
  }
  if (s.lateral.detected) {
    std::cout << s.lateral.statement << "\n";
  }
  for (const auto& d : flight.diagnostics) {
    std::cout << d.message << " (" << d.rule << ")\n";
  }
  std::cout << fmt::format("wrote {}/trajectory.csv and {}/summary.json\n", output_arg, output_arg);
  return result.status == simulation::Status::kFailed ? 1 : 0;
}

}  // namespace sitfly::cli
