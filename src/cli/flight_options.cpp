#include "cli/flight_options.hpp"

#include <array>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "aero/lateral.hpp"
#include "aero/model.hpp"
#include "atmosphere/wind.hpp"
#include "body/body.hpp"
#include "common/error.hpp"
#include "common/units.hpp"

namespace sitfly::cli {
namespace {

/// The value of option `key` when given or defaulted, else nullopt.
template <class T>
std::optional<T> get(const po::variables_map& vm, const char* key) {
  const auto it = vm.find(key);
  if (it == vm.end() || it->second.empty()) {
    return std::nullopt;
  }
  return it->second.as<T>();
}

/// `parse(text)` or an Error "--OPTION: 'TEXT' is not VOCABULARY".
template <class T, class Parse>
T from_name(const std::string& text, const char* option, const char* vocabulary, Parse parse) {
  const std::optional<T> v = parse(text);
  if (!v) {
    throw Error(fmt::format("--{}: '{}' is not {}", option, text, vocabulary));
  }
  return *v;
}

/// --Cy-beta ... --Cnr: an explicit derivative overrides the rate model's.
struct DerivativeOption {
  const char* option;
  double aero::Derivatives::*member;
  const char* help;
};
constexpr std::array<DerivativeOption, 8> kDerivativeOptions = {{
    {"Cy-beta", &aero::Derivatives::Cy_beta, "side-force derivative, 1/rad"},
    {"Cl-beta", &aero::Derivatives::Cl_beta, "rolling-moment derivative, 1/rad"},
    {"Cn-beta", &aero::Derivatives::Cn_beta, "yawing-moment derivative, 1/rad"},
    {"Clp", &aero::Derivatives::Clp, "roll damping"},
    {"Clr", &aero::Derivatives::Clr, "roll due to yaw rate"},
    {"Cmq", &aero::Derivatives::Cmq, "pitch damping"},
    {"Cnp", &aero::Derivatives::Cnp, "yaw due to roll rate"},
    {"Cnr", &aero::Derivatives::Cnr, "yaw damping"},
}};

}  // namespace

simulation::Integrator parse_integrator(const std::string& name, const char* option) {
  const auto i = simulation::integrator_from_name(name);
  if (!i) {
    throw Error(fmt::format("{}: '{}' is not rk4 or dormand-prince (dopri5)", option, name));
  }
  return *i;
}

void add_flight_options(po::options_description& od, unsigned groups) {
  auto add = od.add_options();
  // clang-format off
  if ((groups & kModels) != 0U) {
    add("model,m", po::value<std::vector<std::string>>()->composing(),
        "identified model <configuration>.json (repeat for a configuration schedule)")
       ("schedule", po::value<std::string>(),
        "configuration schedule TIME:CONF,... (weights linear between knots); default: the "
        "first model throughout");
  }
  if ((groups & kJumper) != 0U) {
    add("mass", checked<double>(nullptr, positive())->default_value(simulation::JumperRequest{}.mass_kg),
        "exit mass, body + rig, kg")
       ("height", checked<double>(nullptr, positive()),
        "stature L, m (default: the model's full_scale_length_m)")
       ("pose", po::value<std::string>(),
        "body pose: a name in data/poses or a .toml file (default: the model's pose)");
  }
  if ((groups & kBody) != 0U) {
    add("rig-mass", checked<double>(nullptr, non_negative())->default_value(body::Jumper::Options{}.rig_mass_kg),
        "parachute container mass, kg")
       ("table", po::value<std::string>()->default_value("paper"), "segment table: paper | de-leva")
       ("pose-dir", po::value<std::string>(), "pose directory (default: data/poses)");
  }
  if ((groups & kPoseSchedule) != 0U) {
    add("pose-schedule", po::value<std::string>(),
        "pose schedule .toml (limbs moving in flight; replaces --pose for the mass geometry)");
  }
  if ((groups & kAero) != 0U) {
    add("rate-model", po::value<std::string>()->default_value("body"),
        "rate and sideslip loads: body (the jumper's segments' cross-flow, docs/simulation.md) "
        "| strip (linear strip and axisymmetric estimates)")
       ("lateral-zero-beta", po::value<std::string>()->default_value("auto"),
        "identified Cy, Cl, Cn at beta = 0: auto (kept where > 3 u at trim) | identified | zero");
    for (const auto& d : kDerivativeOptions) {
      od.add_options()(d.option, checked<double>(nullptr, finite()),
                       (std::string(d.help) + " (default: the rate model's)").c_str());
    }
  }
  if ((groups & kReference) != 0U) {
    add("reference-area", checked<double>(nullptr, positive()), "full-scale S, m^2 (default S (L/h)^2)")
       ("reference-length", checked<double>(nullptr, positive()), "full-scale reference length, m (default L)");
  }
  if ((groups & kCompressibility) != 0U) {
    add("compressibility", po::value<std::string>()->default_value("none"),
        "none | bluff-body (drag rise of a sphere with Mach, docs/simulation.md)");
  }
  if ((groups & kEnvironment) != 0U) {
    add("earth", po::value<std::string>()->default_value("flat"), "flat | wgs84-rotating")
       ("gravity", po::value<std::string>(),
        "inverse-square | constant | j2 (default: inverse-square on the flat Earth, j2 on the round)")
       ("latitude", checked<double>(nullptr, interval(-90.0, 90.0))->default_value(0.0),
        "geodetic latitude of the drop point, deg (round Earth; flat: for the outputs)")
       ("longitude", checked<double>(nullptr, finite())->default_value(0.0), "longitude of the drop point, deg")
       ("wind", po::value<std::string>(),
        "wind profile: a name in data/winds (westerly-10mps) or a CSV file (docs/simulation.md); "
        "default: calm");
  }
  if ((groups & kDrop) != 0U) {
    add("altitude", checked<double>(nullptr, finite())->default_value(simulation::InitialConditions{}.altitude_m),
        "drop altitude, m")
       ("ground-altitude", checked<double>(nullptr, finite())->default_value(0.0), "ground elevation, m")
       ("pitch", checked<double>(nullptr, finite()),
        "initial pitch (ZYX theta), deg (default: vertical-fall trim)")
       ("heading", checked<double>(nullptr, finite())->default_value(0.0), "initial heading (ZYX psi), deg");
  }
  if ((groups & kThrow) != 0U) {
    add("open-altitude", checked<double>(nullptr, finite())->default_value(0.0), "opening altitude (stop), m")
       ("initial-speed", checked<double>(nullptr, non_negative())->default_value(0.0),
        "initial horizontal ground speed along the heading, m/s (aircraft throw)")
       ("roll", checked<double>(nullptr, finite())->default_value(0.0), "initial roll (ZYX phi), deg");
  }
  if ((groups & kMode) != 0U) {
    add("mode", po::value<std::string>()->default_value("6dof"), "6dof | longitudinal (vertical plane)");
  }
  if ((groups & kIntegrator) != 0U) {
    add("integrator", po::value<std::string>()->default_value("rk4"), "rk4 | dormand-prince (dopri5)")
       ("step", checked<double>(nullptr, positive())->default_value(kDefaultStep_s),
        "RK4 step (Dormand-Prince first step), s");
  }
  // clang-format on
}

void apply_integrator_options(const po::variables_map& vm, simulation::Options* numerics) {
  if (const auto name = get<std::string>(vm, "integrator")) {
    numerics->integrator = parse_integrator(*name, "--integrator");
  }
  if (const auto step = get<double>(vm, "step")) {
    numerics->step_s = *step;
  }
}

FlightArguments flight_arguments(const po::variables_map& vm, unsigned groups) {
  FlightArguments out;
  simulation::FlightRequest& r = out.request;
  if ((groups & kModels) != 0U) {
    out.model_files =
        get<std::vector<std::string>>(vm, "model").value_or(std::vector<std::string>{});
    for (const auto& f : out.model_files) {
      r.aero.models.push_back(aero::read_model_json(f));
    }
    if (!out.model_files.empty()) {
      r.aero.model_source = out.model_files.front();
    }
    if (const auto text = get<std::string>(vm, "schedule")) {
      r.aero.schedule = simulation::parse_configuration_schedule(*text, r.aero.models);
    }
  }
  if ((groups & kJumper) != 0U) {
    r.jumper.mass_kg = get<double>(vm, "mass").value_or(r.jumper.mass_kg);
    r.jumper.stature_m = get<double>(vm, "height").value_or(kNaN);
    r.jumper.pose = get<std::string>(vm, "pose").value_or("");
  }
  if ((groups & kBody) != 0U) {
    r.jumper.body.rig_mass_kg = get<double>(vm, "rig-mass").value_or(r.jumper.body.rig_mass_kg);
    r.jumper.body.table =
        from_name<body::TableSource>(get<std::string>(vm, "table").value_or("paper"), "table",
                                     "paper or de-leva", body::table_source_from_name);
    r.jumper.pose_directory = get<std::string>(vm, "pose-dir").value_or("");
  }
  if ((groups & kPoseSchedule) != 0U) {
    r.jumper.pose_schedule = get<std::string>(vm, "pose-schedule").value_or("");
  }
  if ((groups & kAero) != 0U) {
    r.aero.rate_model = from_name<simulation::RateModel>(
        get<std::string>(vm, "rate-model").value_or("body"), "rate-model", "body or strip",
        simulation::rate_model_from_name);
    r.aero.identified.lateral_at_zero_beta = from_name<aero::LateralAtZeroBeta>(
        get<std::string>(vm, "lateral-zero-beta").value_or("auto"), "lateral-zero-beta",
        "auto, identified or zero", aero::lateral_at_zero_beta_from_name);
    for (const auto& d : kDerivativeOptions) {
      r.aero.identified.derivatives.*d.member = get<double>(vm, d.option).value_or(kNaN);
    }
  }
  if ((groups & kReference) != 0U) {
    r.aero.identified.reference_area_m2 = get<double>(vm, "reference-area").value_or(kNaN);
    r.aero.identified.reference_length_m = get<double>(vm, "reference-length").value_or(kNaN);
  }
  if ((groups & kCompressibility) != 0U) {
    r.aero.compressibility = from_name<simulation::Compressibility>(
        get<std::string>(vm, "compressibility").value_or("none"), "compressibility",
        "none or bluff-body", simulation::compressibility_from_name);
  }
  if ((groups & kEnvironment) != 0U) {
    simulation::EnvironmentRequest& e = r.environment;
    e.earth = from_name<simulation::EarthModel>(get<std::string>(vm, "earth").value_or("flat"),
                                                "earth", "flat or wgs84-rotating",
                                                simulation::earth_model_from_name);
    if (const auto g = get<std::string>(vm, "gravity")) {
      e.gravity = from_name<simulation::GravityModel>(
          *g, "gravity", "inverse-square, constant or j2", simulation::gravity_model_from_name);
    }
    e.latitude_rad = deg_to_rad(get<double>(vm, "latitude").value_or(0.0));
    e.longitude_rad = deg_to_rad(get<double>(vm, "longitude").value_or(0.0));
    if (const auto w = get<std::string>(vm, "wind")) {
      out.wind_file = atmosphere::wind_file(*w, atmosphere::default_wind_directory()).string();
      e.wind = atmosphere::read_wind_csv(out.wind_file);
    }
  }
  if ((groups & kDrop) != 0U) {
    r.initial.altitude_m = get<double>(vm, "altitude").value_or(r.initial.altitude_m);
    r.ground_altitude_m = get<double>(vm, "ground-altitude").value_or(0.0);
    const auto pitch = get<double>(vm, "pitch");
    r.initial.theta_rad = pitch ? deg_to_rad(*pitch) : kNaN;
    r.initial.psi_rad = deg_to_rad(get<double>(vm, "heading").value_or(0.0));
  }
  if ((groups & kThrow) != 0U) {
    r.open_altitude_m = get<double>(vm, "open-altitude").value_or(0.0);
    const double speed_mps = get<double>(vm, "initial-speed").value_or(0.0);
    r.initial.v_WRo_W_mps = simulation::throw_velocity_W_mps(speed_mps, r.initial.psi_rad);
    r.initial.phi_rad = deg_to_rad(get<double>(vm, "roll").value_or(0.0));
  }
  if ((groups & kMode) != 0U) {
    r.mode = from_name<simulation::Mode>(get<std::string>(vm, "mode").value_or("6dof"), "mode",
                                         "6dof or longitudinal", simulation::mode_from_name);
  }
  // The environment's own rules (j2 needs a round Earth, ...), before any flight.
  (void)simulation::make_environment(r.environment, r.mode);
  return out;
}

}  // namespace sitfly::cli
