// `sitfly export MODEL_JSON --format csv|json|jsbsim -o PATH` (src/export/export.hpp) and
// `sitfly export MODEL_JSON --format jsbsim-aircraft -o DIR [flight options]`
// (src/export/jsbsim_flight.hpp, docs/jsbsim.md). The flight options are those of
// `sitfly simulate` (same names, same defaults, --rate-model and --Cy-beta ... --Cnr
// included): the aircraft is the flight simulate would fly.
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/flight_options.hpp"
#include "cli/options.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "export/export.hpp"
#include "export/jsbsim_flight.hpp"
#include "simulation/flight_request.hpp"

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
  po::variables_map vm;
  if (!parse_options_with_positional(
          args,
          "sitfly export MODEL_JSON --format csv|json|jsbsim|jsbsim-aircraft -o "
          "PATH (jsbsim-aircraft: a directory; flight options as sitfly simulate)",
          opts, "model", vm)) {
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

  // The flight `sitfly simulate` would fly, as an aircraft (export/jsbsim_flight.hpp).
  simulation::FlightRequest request = flight_arguments(vm, kGroups).request;
  request.aero.models = {aero::read_model_json(model_path)};
  request.aero.model_source = model_path;
  ac.tables = o;
  const exporting::JsbsimAircraft aircraft = exporting::jsbsim_aircraft_of_flight(request, ac);
  for (const auto& p : exporting::write_jsbsim_aircraft(aircraft, out)) {
    std::cout << fmt::format("wrote {}\n", p.string());
  }
  std::cout << fmt::format(
      "run: JSBSim --root={} --script=scripts/{}_drop.xml   (initial pitch {} deg)\n", out,
      aircraft.name, format_double(rad_to_deg(aircraft.theta_rad), 6));
  return 0;
}

}  // namespace sitfly::cli
