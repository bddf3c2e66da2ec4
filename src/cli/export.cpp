// `sitfly export MODEL_JSON --format csv|json|jsbsim -o PATH` (src/export/export.hpp) and
// `sitfly export MODEL_JSON --format jsbsim-aircraft -o DIR [body options]`
// (src/export/jsbsim_aircraft.hpp, docs/jsbsim.md). The body options are those of
// `sitfly simulate` (same names, same defaults, --rate-model and --Cy-beta ... --Cnr
// included); the aircraft flies the lateral-at-zero-beta decisions (aero/lateral.hpp,
// exporting::simulator_aero_options), the derivatives the simulator flies (the body
// model's linearised at the static trim about the CoM by default, or the strip
// estimates, either overridden by an explicit value: simulation::IdentifiedAero::
// derivatives()) and the initial trim pitch it would use (static_trim_alpha_rad).
#include <cmath>
#include <iostream>
#include <limits>

#include <fmt/format.h>

#include "body/body.hpp"
#include "cli/commands.hpp"
#include "cli/flight_options.hpp"
#include "cli/options.hpp"
#include "common/data_directory.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "export/export.hpp"
#include "export/jsbsim_aircraft.hpp"
#include "simulation/flight_request.hpp"
#include "simulation/identified_aero.hpp"
#include "simulation/simulate.hpp"

namespace sitfly::cli {

int run_export(const Args& args) {
  po::options_description opts("export options");
  std::string model_path;
  std::string format;
  std::string out;
  exporting::ExportOptions o;
  exporting::JsbsimAircraftOptions ac;
  // The flight options the aircraft carries (jsbsim-aircraft only): the jumper, its
  // aerodynamic choices and the drop, as `sitfly simulate` takes them.
  constexpr unsigned kGroups = kJumper | kBody | kAero | kDrop;
  // clang-format off
  opts.add_options()
    ("model", po::value(&model_path)->required(), "<configuration>.json")
    ("format", po::value(&format)->required(), "csv | json | jsbsim | jsbsim-aircraft")
    ("output,o", po::value(&out)->required(), "output file (jsbsim-aircraft: directory)")
    ("alpha-step", checked(&o.step_deg, positive())->default_value(1.0), "table step in alpha, deg")
    ("name", po::value(&ac.name), "jsbsim-aircraft: aircraft name (default <campaign>-<configuration>)")
    ("dt", checked(&ac.dt_s, positive())->default_value(ac.dt_s), "jsbsim-aircraft: JSBSim script step, s");
  // clang-format on
  add_flight_options(opts, kGroups);
  po::positional_options_description pos;
  pos.add("model", 1);
  po::variables_map vm;
  if (!parse_options(args,
                     "sitfly export MODEL_JSON --format csv|json|jsbsim|jsbsim-aircraft -o "
                     "PATH (jsbsim-aircraft: a directory; flight options as sitfly simulate)",
                     opts, pos, vm)) {
    return 0;
  }
  const auto f = exporting::format_from_name(format);
  if (!f) {
    throw Error(fmt::format("--format: unknown '{}' (csv, json, jsbsim, jsbsim-aircraft)", format));
  }
  if (*f != exporting::Format::kJsbsimAircraft) {
    exporting::export_file(model_path, *f, out, o);
    std::cout << fmt::format("wrote {}\n", out);
    return 0;
  }

  // The flight `sitfly simulate` would fly (simulation/flight_request.hpp): the body, the
  // pose, the derivatives of its rate model with any explicit override, and the initial
  // trim pitch, the simulator's own static trim about the CoM; the lateral decisions
  // through the export library (aero/lateral.hpp).
  simulation::FlightRequest request = flight_arguments(vm, kGroups).request;
  const aero::Model model = aero::read_model_json(model_path);
  request.aero.models = {model};
  request.aero.model_source = model_path;
  const simulation::JumperFlight flight = simulation::build_flight(request);
  const std::string& pose_arg = request.jumper.pose.empty() ? model.pose : request.jumper.pose;
  ac.pose_source = names_a_file(pose_arg, ".toml") ? pose_arg : "data/poses/" + pose_arg + ".toml";
  ac.drop_altitude_m = request.initial.altitude_m;
  ac.ground_altitude_m = request.ground_altitude_m;
  ac.heading_deg = vm["heading"].as<double>();
  const aero::LateralAtZeroBeta lateral = request.aero.identified.lateral_at_zero_beta;
  const simulation::RateModel rate_model = request.aero.rate_model;
  ac.aero = exporting::simulator_aero_options(model, lateral);
  const simulation::IdentifiedAero& flown = *flight.identified;
  ac.aero.derivatives = flown.derivatives();
  std::string overridden;
  for (const auto& [key, v] : aero::named(request.aero.identified.derivatives)) {
    if (!std::isnan(v)) {
      overridden += (overridden.empty() ? "" : ", ") + std::string(key);
    }
  }
  ac.derivatives_source =
      fmt::format("{} alpha = {} deg",
                  rate_model == simulation::RateModel::kBody
                      ? "the body's segment cross-flow model (sitfly --rate-model body) "
                        "linearised at the static trim about the CoM,"
                      : "the strip and axisymmetric estimates (sitfly --rate-model strip) at",
                  format_double(rad_to_deg(flown.derivative_alpha_rad()), 6)) +
      (overridden.empty() ? "" : "; given explicitly: " + overridden);
  if (std::isnan(request.initial.theta_rad)) {
    body::MassState ms;
    ms.properties = flight.mass;
    const double trim = simulation::static_trim_alpha_rad(flown, ms);
    ac.theta_rad = (std::isnan(trim) ? 0.0 : trim) - 0.5 * kPi;  // simulate.hpp's default
  } else {
    ac.theta_rad = request.initial.theta_rad;
  }
  ac.tables = o;

  const exporting::JsbsimAircraft aircraft =
      exporting::jsbsim_aircraft(model, *flight.jumper, *flight.pose, ac);
  for (const auto& p : exporting::write_jsbsim_aircraft(aircraft, out)) {
    std::cout << fmt::format("wrote {}\n", p.string());
  }
  std::cout << fmt::format(
      "run: JSBSim --root={} --script=scripts/{}_drop.xml   (initial pitch {} deg)\n", out,
      aircraft.name, format_double(rad_to_deg(ac.theta_rad), 6));
  return 0;
}

}  // namespace sitfly::cli
