// The command-line options of a flight, declared once for every command that flies a
// jumper (simulate, validate, sweep, export's JSBSim aircraft): add_flight_options()
// puts them in a Boost.Program_options description, flight_arguments() turns the parsed
// map into a simulation::FlightRequest (simulation/flight_request.hpp). The same name
// means the same quantity with the same default in every command (README, "Options").
//
//   group            options
//   kModels          --model/-m FILE.json (repeatable), --schedule TIME:CONF,...
//   kJumper          --mass KG, --height M, --pose NAME|FILE
//   kBody            --rig-mass KG, --table paper|de-leva, --pose-dir DIR
//   kPoseSchedule    --pose-schedule FILE
//   kAero            --rate-model body|strip, --lateral-zero-beta auto|identified|zero,
//                    --Cy-beta ... --Cnr
//   kReference       --reference-area M2, --reference-length M
//   kCompressibility --compressibility none|bluff-body
//   kEnvironment     --earth flat|wgs84-rotating, --gravity inverse-square|constant|j2,
//                    --latitude DEG, --longitude DEG, --wind NAME|FILE
//   kDrop            --altitude M, --ground-altitude M, --pitch DEG, --heading DEG
//   kThrow           --open-altitude M, --initial-speed MPS, --roll DEG
//   kMode            --mode 6dof|longitudinal
//   kIntegrator      --integrator rk4|dormand-prince|dopri5, --step S (RK4 step, 0.002)
//
// Names (--pose sitfly-a, --wind westerly-10mps) resolve in the bundled data/ directory
// (common/data_directory.hpp); an argument with a '/' or the file's extension is a file.
#pragma once

#include <string>
#include <vector>

#include "cli/options.hpp"
#include "simulation/flight_request.hpp"
#include "simulation/simulate.hpp"

namespace sitfly::cli {

enum FlightOptionGroup : unsigned {
  kModels = 1U << 0U,
  kJumper = 1U << 1U,
  kBody = 1U << 2U,
  kPoseSchedule = 1U << 3U,
  kAero = 1U << 4U,
  kReference = 1U << 5U,
  kCompressibility = 1U << 6U,
  kEnvironment = 1U << 7U,
  kDrop = 1U << 8U,
  kThrow = 1U << 9U,
  kMode = 1U << 10U,
  kIntegrator = 1U << 11U,
  /// Every option of a flight (simulate).
  kAllFlightOptions = (1U << 12U) - 1U,
};

/// The RK4 step of every command's --step (docs/validation.md, "Speed": the outputs at
/// 2 ms are within 1e-6 of the converged ones).
inline constexpr double kDefaultStep_s = 2e-3;

/// Add the options of `groups` (header) to `od`.
void add_flight_options(po::options_description& od, unsigned groups);

/// What the parsed options say, and the files they name.
struct FlightArguments {
  simulation::FlightRequest request;
  std::vector<std::string> model_files;  ///< as given, in order (empty: no --model)
  std::string wind_file;                 ///< the wind profile read; empty: calm
};

/// The request of the options of `groups` in `vm` (unlisted groups keep
/// FlightRequest{}'s values). Reads the --model files and the wind profile. Throws
/// sitfly::Error naming the option for a value outside its vocabulary, and the
/// environment rules of simulation::make_environment.
FlightArguments flight_arguments(const po::variables_map& vm, unsigned groups);

/// --integrator and --step into `numerics`.
void apply_integrator_options(const po::variables_map& vm, simulation::Options* numerics);

/// rk4 | dormand-prince | dopri5; `option` names the option in the message.
simulation::Integrator parse_integrator(const std::string& name, const char* option);

}  // namespace sitfly::cli
