#include "simulation/output.hpp"

#include <cmath>
#include <initializer_list>

#include "common/atomic_write.hpp"
#include "common/json.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"

namespace sitfly::simulation {

std::string trajectory_csv_header() {
  return "t_s,north_m,east_m,altitude_m,U_mps,V_mps,W_mps,v_north_mps,v_east_mps,v_down_mps,"
         "vertical_speed_mps,P_radps,Q_radps,R_radps,phi_deg,theta_deg,psi_deg,alpha_deg,"
         "beta_deg,airspeed_mps,q_Pa,rho_kgm3,mach";
}

std::string geodetic_trajectory_csv_header() {
  return "t_s,latitude_deg,longitude_deg,altitude_m,v_north_mps,v_east_mps,v_down_mps,phi_deg,"
         "theta_deg,psi_deg,P_radps,Q_radps,R_radps,north_m,east_m,U_mps,V_mps,W_mps,alpha_deg,"
         "beta_deg,airspeed_mps,q_Pa,rho_kgm3,mach";
}

namespace {

void append_row(std::string& out, std::initializer_list<double> values) {
  bool first = true;
  for (double v : values) {
    if (!first) {
      out += ',';
    }
    first = false;
    out += format_double(v);
  }
  out += '\n';
}

std::string geodetic_trajectory_csv(const Result& result) {
  std::string out = geodetic_trajectory_csv_header() + "\n";
  out.reserve(out.size() + result.trajectory.size() * 400);
  for (const Sample& s : result.trajectory) {
    append_row(out, {s.t_s,
                     rad_to_deg(s.latitude_rad),
                     rad_to_deg(s.longitude_rad),
                     s.altitude_m,
                     s.v_WRo_N_mps.x(),
                     s.v_WRo_N_mps.y(),
                     s.v_WRo_N_mps.z(),
                     rad_to_deg(s.euler_rad.x()),
                     rad_to_deg(s.euler_rad.y()),
                     rad_to_deg(s.euler_rad.z()),
                     s.vel.w_WB_B.x(),
                     s.vel.w_WB_B.y(),
                     s.vel.w_WB_B.z(),
                     s.north_m,
                     s.east_m,
                     s.v_ERo_B_mps.x(),
                     s.v_ERo_B_mps.y(),
                     s.v_ERo_B_mps.z(),
                     rad_to_deg(s.air.alpha_rad),
                     rad_to_deg(s.air.beta_rad),
                     s.air.airspeed_mps,
                     s.air.dynamic_pressure_Pa,
                     s.atmosphere.density_kgm3,
                     s.mach});
  }
  return out;
}

}  // namespace

std::string trajectory_csv(const Result& result) {
  if (result.geodetic_trajectory) {
    return geodetic_trajectory_csv(result);
  }
  std::string out = trajectory_csv_header() + "\n";
  out.reserve(out.size() + result.trajectory.size() * 300);
  for (const Sample& s : result.trajectory) {
    const double values[] = {s.t_s,
                             s.state.p_WRo_W.x(),
                             s.state.p_WRo_W.y(),
                             s.altitude_m,
                             s.vel.v_WRo_B.x(),
                             s.vel.v_WRo_B.y(),
                             s.vel.v_WRo_B.z(),
                             s.v_WRo_N_mps.x(),
                             s.v_WRo_N_mps.y(),
                             s.v_WRo_N_mps.z(),
                             s.v_Bcm_W.z(),
                             s.vel.w_WB_B.x(),
                             s.vel.w_WB_B.y(),
                             s.vel.w_WB_B.z(),
                             rad_to_deg(s.euler_rad.x()),
                             rad_to_deg(s.euler_rad.y()),
                             rad_to_deg(s.euler_rad.z()),
                             rad_to_deg(s.air.alpha_rad),
                             rad_to_deg(s.air.beta_rad),
                             s.air.airspeed_mps,
                             s.air.dynamic_pressure_Pa,
                             s.atmosphere.density_kgm3,
                             s.mach};
    bool first = true;
    for (double v : values) {
      if (!first) {
        out += ',';
      }
      first = false;
      out += format_double(v);
    }
    out += '\n';
  }
  return out;
}

Json summary_json(const Result& result, const Scenario& scenario, const Options& options,
                  const Json& scenario_description, const Json& provenance) {
  const Summary& s = result.summary;
  Json j;
  j["status"] = std::string(name(result.status));
  j["message"] = result.message;
  j["end_event"] = result.end_event;
  j["fall_time_s"] = s.fall_time_s;
  j["drift_m"] = s.drift_m;
  j["drift_north_m"] = s.drift_north_m;
  j["drift_east_m"] = s.drift_east_m;
  j["max_speed_mps"] = s.max_speed_mps;
  j["max_speed_time_s"] = s.max_speed_time_s;
  j["max_speed_altitude_m"] = s.max_speed_altitude_m;
  j["end_speed_mps"] = s.end_speed_mps;
  j["end_airspeed_mps"] = s.end_airspeed_mps;
  j["max_airspeed_mps"] = s.max_airspeed_mps;
  j["max_mach"] = s.max_mach;
  Json table = Json::array();
  for (const auto& row : s.speed_at) {
    table.push_back(Json{{"altitude_m", row.altitude_m},
                         {"t_s", row.t_s},
                         {"speed_mps", row.speed_mps},
                         {"vertical_speed_mps", row.vertical_speed_mps},
                         {"airspeed_mps", row.airspeed_mps},
                         {"alpha_deg", row.alpha_deg}});
  }
  j["speed_at"] = table;
  j["trim_alpha_deg"] = number_or_null(s.trim_alpha_deg);
  j["initial_pitch_deg"] = number_or_null(s.initial_pitch_deg);
  j["mean_alpha_last_5s_deg"] = number_or_null(s.mean_alpha_last_5s_deg);
  j["time_outside_alpha_range_s"] = s.time_outside_alpha_range_s;
  const auto [lo, hi] = scenario.dynamics->aero().alpha_range_rad();
  j["alpha_range_deg"] = Json::array({rad_to_deg(lo), rad_to_deg(hi)});
  j["time_outside_beta_range_s"] = s.time_outside_beta_range_s;
  const auto [beta_lo, beta_hi] = scenario.dynamics->aero().beta_range_rad();
  j["beta_range_deg"] = Json::array({rad_to_deg(beta_lo), rad_to_deg(beta_hi)});
  j["time_above_max_mach_s"] = s.time_above_max_mach_s;
  j["max_mach_limit"] = options.max_mach;
  j["lateral_divergence"] = Json{{"detected", s.lateral.detected},
                                 {"t_s", number_or_null(s.lateral.t_s)},
                                 {"cause", std::string(name(s.lateral.cause))},
                                 {"growth_detected", s.lateral.growth_detected},
                                 {"growth_t_s", number_or_null(s.lateral.growth_t_s)},
                                 {"settled_t_s", number_or_null(s.lateral.settled_t_s)},
                                 {"max_abs_beta_deg", s.lateral.max_abs_beta_deg},
                                 {"threshold_deg", s.lateral.threshold_deg},
                                 {"statement", s.lateral.statement}};
  Json events = Json::array();
  for (const auto& e : result.events) {
    if (e.name != "altitude") {
      events.push_back(Json{{"name", e.name},
                            {"t_s", e.t_s},
                            {"altitude_m", e.altitude_m},
                            {"speed_mps", e.speed_mps},
                            {"airspeed_mps", e.airspeed_mps}});
    }
  }
  j["events"] = events;
  j["integrator"] = Json{{"method", std::string(name(options.integrator))},
                         {"mode", std::string(name(scenario.dynamics->mode()))},
                         {"step_s", options.step_s},
                         {"relative_tolerance", options.relative_tolerance},
                         {"absolute_tolerance", options.absolute_tolerance},
                         {"max_step_s", options.max_step_s},
                         {"output_interval_s", options.output_interval_s},
                         {"max_time_s", options.max_time_s},
                         {"event_time_tolerance_s", options.event_time_tolerance_s},
                         {"steps", s.steps},
                         {"rejected_steps", s.rejected_steps},
                         {"derivative_evaluations", s.derivative_evaluations},
                         {"max_quaternion_norm_error", s.max_quaternion_norm_error},
                         {"quaternion", "renormalised after every step"}};
  const auto& env = scenario.dynamics->environment();
  j["environment"] = Json{{"atmosphere", "US Standard Atmosphere 1976"},
                          {"gravity", std::string(name(env.gravity))},
                          {"wind_knots", env.wind.knots().size()}};
  if (env.earth != EarthModel::kFlat || result.geodetic_trajectory) {
    j["environment"]["earth"] = std::string(name(env.earth));
    j["environment"]["drop_point_latitude_deg"] = rad_to_deg(env.latitude_rad);
    j["environment"]["drop_point_longitude_deg"] = rad_to_deg(env.longitude_rad);
    j["drift_measured"] = env.earth == EarthModel::kFlat
                              ? "in the flat Earth's north-east plane"
                              : "on the ellipsoid: north and east on the local radii of "
                                "curvature at the drop point";
  }
  j["scenario"] = scenario_description;
  j["aerodynamics"] = scenario.dynamics->aero().describe();
  Json diags = Json::array();
  for (const auto& d : result.diagnostics) {
    diags.push_back(diagnostic_json(d));
  }
  j["diagnostics"] = diags;
  j["provenance"] = provenance;
  return j;
}

void write_outputs(const std::filesystem::path& dir, const Result& result, const Scenario& scenario,
                   const Options& options, const Json& scenario_description,
                   const Json& provenance) {
  OutputSet out(dir, "simulate");
  out.stage(dir / "trajectory.csv", trajectory_csv(result));
  out.stage(dir / "summary.json",
            dump_json(summary_json(result, scenario, options, scenario_description, provenance)));
  out.commit();
}

}  // namespace sitfly::simulation
