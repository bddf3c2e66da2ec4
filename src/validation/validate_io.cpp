// validation.json and the files written beside it (keys documented in docs/validation.md).
#include <cmath>

#include <fmt/format.h>

#include "common/atomic_write.hpp"
#include "common/sha256.hpp"
#include "common/units.hpp"
#include "common/version.hpp"
#include "simulation/output.hpp"
#include "validation/validate.hpp"

namespace sitfly::validation {
namespace {

Json check_json(const Check& c) {
  Json j;
  j["name"] = c.name;
  j["unit"] = c.unit;
  j["identified"] = number_or_null(c.identified);
  j["simulated"] = number_or_null(c.simulated);
  j["deviation"] = number_or_null(c.deviation);
  j["tolerance"] = c.tolerance;
  j["tolerance_kind"] = c.tolerance_kind;
  j["pass"] = c.pass;
  j["note"] = c.note;
  return j;
}

Json quasi_steady_json(const QuasiSteadyResult& q) {
  Json j;
  j["ok"] = q.ok;
  j["message"] = q.message;
  j["trim_alpha_deg"] = rad_to_deg(q.trim_alpha_rad);
  j["dCm_dalpha_per_rad"] = q.dCm_dalpha_per_rad;
  Json others = Json::array();
  for (const double a : q.other_trims_rad) {
    others.push_back(rad_to_deg(a));
  }
  j["other_trims_deg"] = others;
  j["Cx"] = q.Cx;
  j["Cy"] = q.Cy;
  j["Cz"] = q.Cz;
  j["C_R"] = q.C_R;
  j["lift_to_drag"] = q.lift_to_drag;
  j["glide_angle_deg"] = rad_to_deg(q.glide_angle_rad);
  j["area_m2"] = q.area_m2;
  j["mrc_m"] = to_json_array(q.p_RoMrc_B_m);
  Json table = Json::array();
  for (const auto& row : q.table) {
    table.push_back({{"altitude_m", row.altitude_m},
                     {"rho_kgm3", row.density_kgm3},
                     {"v_t_mps", row.v_t_mps},
                     {"vertical_mps", row.vertical_mps},
                     {"horizontal_mps", row.horizontal_mps},
                     {"point_mass_speed_mps", row.point_mass_speed_mps}});
  }
  j["table"] = table;
  j["fall_time_s"] = q.fall_time_s;
  j["drift_m"] = q.drift_m;
  j["point_mass_fall_time_s"] = q.point_mass_fall_time_s;
  j["point_mass_drift_m"] = q.point_mass_drift_m;
  return j;
}

Json stability_json(const StabilityResult& s) {
  Json j;
  j["ok"] = s.ok;
  j["message"] = s.message;
  j["altitude_m"] = s.altitude_m;
  j["airspeed_mps"] = s.airspeed_mps;
  j["alpha_deg"] = rad_to_deg(s.alpha_rad);
  j["theta_deg"] = rad_to_deg(s.theta_rad);
  j["equilibrium_residual"] = s.equilibrium_residual;
  j["state"] = {"dtheta_x_rad", "dtheta_y_rad", "dtheta_z_rad", "du_mps",  "dv_mps",
                "dw_mps",       "dp_radps",     "dq_radps",     "dr_radps"};
  j["A"] = to_json_array(s.A);
  Json modes = Json::array();
  for (const auto& m : s.modes) {
    modes.push_back({{"re_per_s", m.re_per_s},
                     {"im_rad_per_s", m.im_radps},
                     {"period_s", m.period_s},
                     {"time_to_half_s", m.time_to_half_s},
                     {"time_to_double_s", m.time_to_double_s},
                     {"kind", m.kind}});
  }
  j["modes"] = modes;
  j["static_stable"] = s.static_stable;
  j["dynamic_stable"] = s.dynamic_stable;
  j["statement"] = s.statement;
  return j;
}

Json simulation_json(const simulation::Result& r) {
  const auto& s = r.summary;
  Json table = Json::array();
  for (const auto& row : s.speed_at) {
    table.push_back({{"altitude_m", row.altitude_m},
                     {"time_s", row.t_s},
                     {"airspeed_mps", row.airspeed_mps},
                     {"vertical_speed_mps", row.vertical_speed_mps},
                     {"alpha_deg", row.alpha_deg}});
  }
  return {{"status", std::string(simulation::name(r.status))},
          {"message", r.message},
          {"fall_time_s", s.fall_time_s},
          {"drift_m", s.drift_m},
          {"max_speed_mps", s.max_speed_mps},
          {"mean_alpha_last_5s_deg", number_or_null(s.mean_alpha_last_5s_deg)},
          {"time_outside_alpha_range_s", s.time_outside_alpha_range_s},
          {"time_outside_beta_range_s", s.time_outside_beta_range_s},
          {"time_above_max_mach_s", s.time_above_max_mach_s},
          {"max_mach", s.max_mach},
          {"lateral_divergence", s.lateral.statement},
          {"table", table}};
}

}  // namespace

Json validation_json(const aero::Model& model, const ValidationResult& r, const ValidateOptions& o,
                     const Json& provenance) {
  Json j;
  j["format"] = "sitfly-validation/1";
  j["campaign"] = model.campaign;
  j["configuration"] = model.configuration;
  j["pose"] = r.flight.pose;
  j["verdict"] = r.pass ? "pass" : "fail";
  const simulation::FlightRequest& f = o.flight.request;
  const simulation::Options& n = o.flight.numerics;
  j["jumper"] = {{"mass_kg", r.flight.flight_case.mass_kg},
                 {"stature_m", r.flight.stature_m},
                 {"com_m", to_json_array(r.flight.mass.com_m)},
                 {"drop_altitude_m", r.flight.flight_case.drop_altitude_m},
                 {"ground_altitude_m", r.flight.flight_case.ground_altitude_m}};
  j["numerics"] = {{"integrator", std::string(simulation::name(n.integrator))},
                   {"step_s", n.step_s},
                   {"mode", std::string(simulation::name(f.mode))},
                   {"max_mach_limit", n.max_mach},
                   {"compressibility", std::string(simulation::name(f.aero.compressibility))}};
  j["quasi_steady"] = quasi_steady_json(r.quasi_steady);
  j["simulation"] = simulation_json(r.simulation);
  j["longitudinal_simulation"] = simulation_json(r.longitudinal_simulation);
  Json checks = Json::array();
  for (const auto& c : r.checks) {
    checks.push_back(check_json(c));
  }
  j["checks"] = checks;
  j["stability"] = stability_json(r.stability);
  Json diagnostics = Json::array();
  for (const auto& d : r.diagnostics) {
    diagnostics.push_back(diagnostic_json(d));
  }
  j["diagnostics"] = diagnostics;
  j["provenance"] = provenance;
  return j;
}

void write_validation(const std::filesystem::path& dir, const aero::Model& model,
                      const ValidationResult& r, const ValidateOptions& o, const Json& provenance) {
  OutputSet out(dir, "validate");
  out.stage(dir / "validation.json", dump_json(validation_json(model, r, o, provenance)));
  out.stage(dir / "trajectory.csv", simulation::trajectory_csv(r.simulation));
  const Json scenario = {{"configuration", model.configuration},
                         {"pose", r.flight.pose},
                         {"mass_kg", r.flight.flight_case.mass_kg},
                         {"stature_m", r.flight.stature_m}};
  out.stage(dir / "summary.json",
            dump_json(simulation::summary_json(r.simulation, r.flight.scenario, r.flight.options,
                                               scenario, provenance)));
  out.commit();
}

Json validation_provenance(const aero::Model& model, const std::filesystem::path& model_file,
                           const std::filesystem::path& table_file,
                           const std::filesystem::path& out_dir, const FlightSetup& setup) {
  Json inputs = Json::object();
  for (const auto& f : {model_file, table_file}) {
    if (!f.empty()) {
      inputs[std::filesystem::relative(f, out_dir).generic_string()] = sha256_hex_of_file(f);
    }
  }
  return {{"tool", std::string(kToolName)},
          {"version", std::string(kToolVersion)},
          {"inputs", inputs},
          {"flight", flight_setup_json(model, setup)}};
}

}  // namespace sitfly::validation
