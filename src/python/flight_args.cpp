#include "python/flight_args.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <map>

#include <fmt/format.h>

#include "aero/lateral.hpp"
#include "atmosphere/wind.hpp"
#include "common/units.hpp"
#include "python/options.hpp"

namespace sitfly::python {

namespace py = pybind11;

namespace {

/// The explicit derivatives of `derivatives={...}` (aero/lateral.hpp names).
const std::map<std::string, double aero::Derivatives::*>& derivative_members() {
  static const std::map<std::string, double aero::Derivatives::*> kMembers = {
      {"Cy_beta", &aero::Derivatives::Cy_beta}, {"Cl_beta", &aero::Derivatives::Cl_beta},
      {"Cn_beta", &aero::Derivatives::Cn_beta}, {"Clp", &aero::Derivatives::Clp},
      {"Clr", &aero::Derivatives::Clr},         {"Cmq", &aero::Derivatives::Cmq},
      {"Cnp", &aero::Derivatives::Cnp},         {"Cnr", &aero::Derivatives::Cnr}};
  return kMembers;
}

}  // namespace

Keywords::Keywords(py::kwargs kwargs, std::string function)
    : left_(py::dict(kwargs)), function_(std::move(function)) {}

double Keywords::number(const char* key, double fallback) {
  return take<double>(key).value_or(fallback);
}

std::string Keywords::text(const char* key, const std::string& fallback) {
  return take<std::string>(key).value_or(fallback);
}

void Keywords::finish() const {
  if (left_.empty()) {
    return;
  }
  std::string names;
  for (const auto& item : left_) {
    names += (names.empty() ? "'" : ", '") + item.first.cast<std::string>() + "'";
  }
  throw py::type_error(fmt::format("{}() got unexpected keyword(s) {}", function_, names));
}

simulation::FlightRequest flight_request(std::vector<aero::Model> models, Keywords& kw) {
  simulation::FlightRequest r;
  r.aero.model_source = models.empty() ? "" : "configuration " + models.front().configuration;
  r.aero.models = std::move(models);
  if (const auto s = kw.take<std::string>("schedule")) {
    r.aero.schedule = simulation::parse_configuration_schedule(*s, r.aero.models);
  }
  // The jumper.
  r.jumper.mass_kg = positive(kw.number("mass_kg", r.jumper.mass_kg), "mass_kg");
  if (const auto L = kw.take<double>("stature_m")) {
    r.jumper.stature_m = positive(*L, "stature_m");
  }
  r.jumper.body.rig_mass_kg =
      non_negative(kw.number("rig_mass_kg", r.jumper.body.rig_mass_kg), "rig_mass_kg");
  r.jumper.body.table =
      by_name(body::table_source_from_name, kw.text("table", "paper"), "table", "paper, de-leva");
  r.jumper.pose = kw.text("pose", "");
  r.jumper.pose_schedule = kw.take<std::filesystem::path>("pose_schedule").value_or("");
  r.jumper.pose_directory = kw.take<std::filesystem::path>("pose_dir").value_or("");
  // The aerodynamics.
  r.aero.rate_model = by_name(simulation::rate_model_from_name, kw.text("rate_model", "body"),
                              "rate_model", "body, strip");
  r.aero.identified.lateral_at_zero_beta =
      by_name(aero::lateral_at_zero_beta_from_name, kw.text("lateral_zero_beta", "auto"),
              "lateral_zero_beta", "auto, identified, zero");
  r.aero.compressibility =
      by_name(simulation::compressibility_from_name, kw.text("compressibility", "none"),
              "compressibility", "none, bluff-body");
  if (const auto S = kw.take<double>("reference_area_m2")) {
    r.aero.identified.reference_area_m2 = positive(*S, "reference_area_m2");
  }
  if (const auto h = kw.take<double>("reference_length_m")) {
    r.aero.identified.reference_length_m = positive(*h, "reference_length_m");
  }
  for (const auto& [key, value] : kw.take<std::map<std::string, double>>("derivatives")
                                      .value_or(std::map<std::string, double>{})) {
    const auto it = derivative_members().find(key);
    if (it == derivative_members().end()) {
      throw Error(fmt::format(
          "derivatives: unknown '{}' (Cy_beta, Cl_beta, Cn_beta, Clp, Clr, Cmq, Cnp, Cnr)", key));
    }
    r.aero.identified.derivatives.*(it->second) = finite(value, "derivatives");
  }
  // The environment.
  auto& e = r.environment;
  e.earth = by_name(simulation::earth_model_from_name, kw.text("earth", "flat"), "earth",
                    "flat, wgs84-rotating");
  if (const auto g = kw.take<std::string>("gravity")) {
    e.gravity =
        by_name(simulation::gravity_model_from_name, *g, "gravity", "inverse-square, constant, j2");
  }
  const double lat = kw.number("latitude_deg", 0.0);
  require(std::isfinite(lat) && std::abs(lat) <= 90.0, "latitude_deg", lat,
          "a number in [-90, 90]");
  e.latitude_rad = deg_to_rad(lat);
  e.longitude_rad = deg_to_rad(finite(kw.number("longitude_deg", 0.0), "longitude_deg"));
  if (const auto w = kw.take<std::filesystem::path>("wind")) {
    e.wind = atmosphere::read_wind_csv(
        atmosphere::wind_file(w->string(), atmosphere::default_wind_directory()));
  }
  // The drop: initial state and stops.
  r.initial.altitude_m = finite(kw.number("altitude_m", r.initial.altitude_m), "altitude_m");
  r.open_altitude_m = finite(kw.number("open_altitude_m", 0.0), "open_altitude_m");
  r.ground_altitude_m = finite(kw.number("ground_altitude_m", 0.0), "ground_altitude_m");
  const double speed_mps = non_negative(kw.number("initial_speed_mps", 0.0), "initial_speed_mps");
  const double psi = deg_to_rad(finite(kw.number("heading_deg", 0.0), "heading_deg"));
  r.initial.v_WRo_W_mps = simulation::throw_velocity_W_mps(speed_mps, psi);
  r.initial.psi_rad = psi;
  r.initial.phi_rad = deg_to_rad(finite(kw.number("roll_deg", 0.0), "roll_deg"));
  const auto pitch = kw.take<double>("pitch_deg");
  r.initial.theta_rad = pitch ? deg_to_rad(finite(*pitch, "pitch_deg")) : kNaN;
  r.mode =
      by_name(simulation::mode_from_name, kw.text("mode", "6dof"), "mode", "6dof, longitudinal");
  (void)simulation::make_environment(r.environment, r.mode);  // its rules, before a flight
  return r;
}

simulation::Options flight_numerics(Keywords& kw, simulation::Options o) {
  if (const auto i = kw.take<std::string>("integrator")) {
    o.integrator =
        by_name(simulation::integrator_from_name, *i, "integrator", "rk4, dormand-prince");
  }
  o.step_s = positive(kw.number("step_s", o.step_s), "step_s");
  o.relative_tolerance = positive(kw.number("rtol", o.relative_tolerance), "rtol");
  o.absolute_tolerance = positive(kw.number("atol", o.absolute_tolerance), "atol");
  o.max_step_s = positive(kw.number("max_step_s", o.max_step_s), "max_step_s");
  o.output_interval_s =
      non_negative(kw.number("output_interval_s", o.output_interval_s), "output_interval_s");
  o.max_time_s = positive(kw.number("max_time_s", o.max_time_s), "max_time_s");
  o.speed_report_interval_m =
      positive(kw.number("speed_interval_m", o.speed_report_interval_m), "speed_interval_m");
  const double beta = kw.number("divergence_beta_deg", o.divergence_beta_deg);
  require(beta > 0.0 && beta <= 90.0, "divergence_beta_deg", beta, "a number in (0, 90]");
  o.divergence_beta_deg = beta;
  o.max_mach = positive(kw.number("max_mach", o.max_mach), "max_mach");
  return o;
}

const char* const kFlightKeywords =
    R"(Flight keywords (those of `sitfly simulate`; SI, degrees at the edges):
  jumper: mass_kg=70 (exit mass, body + rig), stature_m (default: the model's
    full_scale_length_m), rig_mass_kg=8, table='paper'|'de-leva', pose (name in pose_dir or
    .toml file; default: the model's), pose_schedule (.toml: limbs moving), pose_dir
  aerodynamics: schedule='t:CONF,...' (several models), rate_model='body'|'strip',
    lateral_zero_beta='auto'|'identified'|'zero', compressibility='none'|'bluff-body',
    reference_area_m2, reference_length_m (full scale), derivatives={'Cmq': ..., ...}
    (per rad; Cy_beta, Cl_beta, Cn_beta, Clp, Clr, Cmq, Cnp, Cnr)
  environment: earth='flat'|'wgs84-rotating', gravity='inverse-square'|'constant'|'j2',
    latitude_deg, longitude_deg, wind (profile CSV, docs/simulation.md; default calm)
  drop: altitude_m=2000, open_altitude_m=0, ground_altitude_m=0, initial_speed_mps=0 (along
    the heading), pitch_deg (default: vertical-fall trim), roll_deg=0, heading_deg=0,
    mode='6dof'|'longitudinal')";

const char* const kNumericsKeywords =
    R"(Numerics keywords: integrator='rk4'|'dormand-prince', step_s (RK4 step, s),
  rtol, atol, max_step_s (Dormand-Prince), output_interval_s=0.1 (trajectory sampling, s;
  0: every step), max_time_s=600, speed_interval_m=250, divergence_beta_deg=15,
  max_mach=0.6)";

}  // namespace sitfly::python
