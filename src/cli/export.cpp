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
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "export/export.hpp"
#include "export/jsbsim_aircraft.hpp"
#include "simulation/identified_aero.hpp"
#include "simulation/jumper_flight.hpp"
#include "simulation/simulate.hpp"

namespace sitfly::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool looks_like_file(const std::string& arg) {
  return arg.find('/') != std::string::npos || std::filesystem::path(arg).extension() == ".toml";
}

}  // namespace

int run_export(const Args& args) {
  po::options_description opts("export options");
  std::string model_path;
  std::string format;
  std::string out;
  exporting::ExportOptions o;
  exporting::JsbsimAircraftOptions ac;
  std::string pose_arg, pose_dir_arg, table_name = "paper", lateral_arg = "auto";
  std::string rate_model_arg = "body";
  simulation::IdentifiedAero::Options aopt;
  double mass_kg = 70.0, height_m = kNaN, rig_kg = 8.0, pitch_deg = kNaN;
  // clang-format off
  opts.add_options()
    ("model", po::value(&model_path)->required(), "<configuration>.json")
    ("format", po::value(&format)->required(), "csv | json | jsbsim | jsbsim-aircraft")
    ("output,o", po::value(&out)->required(), "output file (jsbsim-aircraft: directory)")
    ("step", checked(&o.step_deg, positive())->default_value(1.0), "table step, deg")
    // jsbsim-aircraft only: the body and the drop, as `sitfly simulate` takes them.
    ("name", po::value(&ac.name), "jsbsim-aircraft: aircraft name (default <campaign>-<configuration>)")
    ("pose", po::value(&pose_arg), "jsbsim-aircraft: body pose name or .toml file (default: the model's pose)")
    ("pose-dir", po::value(&pose_dir_arg), "jsbsim-aircraft: pose directory (default: data/poses)")
    ("mass", checked(&mass_kg, positive())->default_value(70.0), "jsbsim-aircraft: exit mass, body + rig, kg")
    ("height", checked(&height_m, positive()), "jsbsim-aircraft: stature L, m (default: the model's full_scale_length_m)")
    ("rig-mass", checked(&rig_kg, non_negative())->default_value(8.0), "jsbsim-aircraft: parachute container mass, kg")
    ("table", po::value(&table_name)->default_value("paper"), "jsbsim-aircraft: segment table: paper | de-leva")
    ("altitude", checked(&ac.drop_altitude_m, finite())->default_value(2000.0), "jsbsim-aircraft: drop altitude, m")
    ("ground-altitude", checked(&ac.ground_altitude_m, finite())->default_value(0.0), "jsbsim-aircraft: ground elevation, m")
    ("pitch", checked(&pitch_deg, finite()), "jsbsim-aircraft: initial pitch (ZYX theta), deg (default: vertical-fall trim)")
    ("heading", checked(&ac.heading_deg, finite())->default_value(0.0), "jsbsim-aircraft: initial heading, deg")
    ("lateral-zero-beta", po::value(&lateral_arg)->default_value("auto"),
     "jsbsim-aircraft: identified Cy, Cl, Cn tables: auto (kept where > 3 u at trim) | identified | zero")
    ("dt", checked(&ac.dt_s, positive())->default_value(ac.dt_s), "jsbsim-aircraft: JSBSim script step, s")
    ("rate-model", po::value(&rate_model_arg)->default_value("body"),
     "jsbsim-aircraft: derivatives of body (the segments' cross-flow, linearised at trim) | strip (linear estimates)");
  // clang-format on
  add_derivative_options(opts, aopt.derivatives, "jsbsim-aircraft: ");
  po::positional_options_description pos;
  pos.add("model", 1);
  po::variables_map vm;
  if (!parse_options(args,
                     "sitfly export MODEL_JSON --format csv|json|jsbsim|jsbsim-aircraft -o "
                     "PATH (jsbsim-aircraft: a directory; body options as sitfly simulate)",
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

  // The body, as `sitfly simulate` builds it.
  const aero::Model model = aero::read_model_json(model_path);
  if (std::isnan(height_m)) {
    height_m = model.reference.full_scale_length_m;
  }
  const body::Jumper jumper = make_jumper_from_options(mass_kg, height_m, table_name, rig_kg);
  const std::filesystem::path pose_dir =
      pose_dir_arg.empty() ? body::default_pose_directory() : std::filesystem::path(pose_dir_arg);
  const std::string pose_name = pose_arg.empty() ? model.pose : pose_arg;
  if (pose_name.empty()) {
    throw Error(fmt::format("{}: the model names no pose; give --pose", model_path));
  }
  const body::Pose pose = looks_like_file(pose_name) ? body::read_pose(pose_name)
                                                     : body::find_pose(pose_name, pose_dir);
  ac.pose_source = looks_like_file(pose_name) ? pose_name : "data/poses/" + pose_name + ".toml";

  // What the simulator would fly (simulation/jumper_flight.cpp): the lateral decisions
  // (aero/lateral.hpp, through the export library), the derivatives of its rate model
  // with any explicit override, and the initial trim pitch, the simulator's own static
  // trim about the CoM.
  const aero::LateralAtZeroBeta lateral = parse_lateral_at_zero_beta(lateral_arg);
  const simulation::RateModel rate_model = parse_rate_model(rate_model_arg);
  ac.aero = exporting::simulator_aero_options(model, lateral);
  body::MassState ms;
  ms.properties = body::mass_properties(jumper, pose);
  aopt.stature_m = height_m;
  aopt.lateral_at_zero_beta = lateral;
  if (rate_model == simulation::RateModel::kBody) {
    aopt = simulation::with_body_rate_model(aopt, jumper, pose.angles_rad, ms.properties.com_m);
  }
  const simulation::IdentifiedAero flown(model, aopt);
  ac.aero.derivatives = flown.derivatives();
  std::string overridden;
  for (const auto& [key, v] : aero::named(aopt.derivatives)) {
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
  if (std::isnan(pitch_deg)) {
    const double trim = simulation::static_trim_alpha_rad(flown, ms);
    ac.theta_rad = (std::isnan(trim) ? 0.0 : trim) - 0.5 * kPi;  // simulate.hpp's default
  } else {
    ac.theta_rad = deg_to_rad(pitch_deg);
  }
  ac.tables = o;

  const exporting::JsbsimAircraft aircraft = exporting::jsbsim_aircraft(model, jumper, pose, ac);
  for (const auto& p : exporting::write_jsbsim_aircraft(aircraft, out)) {
    std::cout << fmt::format("wrote {}\n", p.string());
  }
  std::cout << fmt::format(
      "run: JSBSim --root={} --script=scripts/{}_drop.xml   (initial pitch {} deg)\n", out,
      aircraft.name, format_double(rad_to_deg(ac.theta_rad), 6));
  return 0;
}

}  // namespace sitfly::cli
