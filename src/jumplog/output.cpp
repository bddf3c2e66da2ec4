// jump.csv and jump.json (output.hpp; the columns and keys are in docs/jumplog.md).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "atmosphere/atmosphere.hpp"
#include "common/json.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "common/version.hpp"
#include "jumplog/output.hpp"
#include "jumplog/round_trip.hpp"

namespace sitfly::jumplog {
namespace {

/// A number, or an empty field where it is not defined.
std::string field(double x) {
  return std::isfinite(x) ? format_double(x) : std::string();
}

Json number_or_null(double x) {
  return std::isfinite(x) ? Json(x) : Json(nullptr);
}

Json point(const EventPoint& p) {
  return Json{{"t_s", p.t_s}, {"altitude_m", p.altitude_m}};
}

}  // namespace

std::string jump_csv(const Analysis& a) {
  std::string out =
      "t_s,altitude_m,v_north_mps,v_east_mps,v_down_mps,rho_kgm3,q_Pa,"
      "sea_level_vertical_speed_mps,drag_area_m2,lift_area_m2,airspeed_mps,"
      "drag_area_per_kg_m2pkg,lift_area_per_kg_m2pkg,north_m,east_m,line,flags\n";
  const double m = a.mass_kg.value_or(std::nan(""));
  // The ground track's origin: the first usable sample (else the first row).
  const auto& samples = a.track.samples;
  const auto origin =
      std::find_if(samples.begin(), samples.end(), [](const GnssSample& s) { return s.usable(); });
  const GnssSample o = origin != samples.end() ? *origin : samples.front();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const GnssSample& s = samples[i];
    const AirSample& x = a.air[i];
    const Eigen::Vector2d ne = north_east_m(s.lat_deg, s.lon_deg, o.lat_deg, o.lon_deg);
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                   field(s.t_s), field(s.hmsl_m), field(s.v_W_mps.x()), field(s.v_W_mps.y()),
                   field(s.v_W_mps.z()), field(x.rho_kgm3), field(x.q_Pa),
                   field(x.sea_level_vertical_speed_mps), field(m * x.drag_area_per_kg_m2pkg),
                   field(m * x.lift_area_per_kg_m2pkg), field(x.airspeed_W_mps.norm()),
                   field(x.drag_area_per_kg_m2pkg), field(x.lift_area_per_kg_m2pkg), field(ne.x()),
                   field(ne.y()), s.line, flag_names(s.flags));
  }
  return out;
}

namespace {

/// jump.json's `log`: the files read and the density's source.
Json log_json(const Analysis& a) {
  long usable = 0;
  for (const auto& s : a.track.samples) {
    usable += s.usable() ? 1 : 0;
  }
  return Json{{"file", a.track.source},
              {"format", std::string(name(a.track.format))},
              {"start_time_utc", a.track.start_time_utc},
              {"rows", a.track.samples.size()},
              {"usable_rows", usable},
              {"barometer_rows", a.track.baro.size()},
              {"imu_rows", a.track.imu.size()},
              {"magnetometer_rows", a.track.mag.size()},
              {"density", a.density_source == DensitySource::kBaro
                              ? "US 1976 at hMSL scaled by the BARO pressure ratio"
                              : "US 1976 at hMSL"},
              {"pressure_ratio", a.pressure_ratio}};
}

/// The events' keys of jump.json, from `jump` to `steady`.
void add_events(Json& j, const Events& e) {
  j["jump"] = e.jump;
  j["statement"] = e.statement;
  if (e.jump) {
    j["exit"] = point(e.exit);
    j["exit"]["ground_velocity_mps"] = to_json_array(e.exit_velocity_W_mps);
  } else {
    j["exit"] = nullptr;
  }
  j["exit_observed"] = e.jump ? Json(e.exit_observed) : Json(nullptr);
  j["deployment"] = e.jump ? point(e.deployment) : Json(nullptr);
  j["landing"] = e.landing ? point(*e.landing) : Json(nullptr);
  j["freefall_time_s"] = e.jump ? Json(e.freefall_time_s) : Json(nullptr);
  j["hop_and_pop"] = e.hop_and_pop;
  if (e.steady) {
    j["steady"] = Json{{"t_start_s", e.steady->t_start_s},
                       {"t_end_s", e.steady->t_end_s},
                       {"vertical_speed_mps", e.steady->vertical_speed_mps},
                       {"sea_level_equivalent_vertical_speed_mps",
                        e.steady->sea_level_equivalent_vertical_speed_mps}};
  } else {
    j["steady"] = nullptr;
  }
}

/// jump.json's `attitude` (null without one).
Json attitude_json(const std::optional<LiftReference>& attitude) {
  if (!attitude) {
    return nullptr;
  }
  const LiftReference& at = *attitude;
  Json j = Json{{"available", at.available},
                {"statement", at.statement},
                {"samples", at.samples},
                {"dip_deg", at.available ? Json(rad_to_deg(at.dip_rad)) : Json(nullptr)},
                {"field_spread", at.field_spread},
                {"field_spread_as_written", at.field_spread_as_written},
                {"reference_D", to_json_array(at.r_D)}};
  if (at.hard_iron) {
    const HardIronFit& h = *at.hard_iron;
    j["hard_iron"] = Json{{"observable", h.observable},
                          {"statement", h.statement},
                          {"offset_D_gauss", to_json_array(h.offset_D_gauss)},
                          {"u_offset_D_gauss", to_json_array(h.u_offset_D_gauss)},
                          {"field_gauss", h.radius_gauss},
                          {"turn", h.turn},
                          {"residual_spread", h.residual_spread},
                          {"rows", h.rows}};
  } else {
    j["hard_iron"] = nullptr;
  }
  return j;
}

/// jump.json's `identified.wind`: the fit's knots with their u and source.
Json fit_wind_json(const FitResult& f) {
  Json wind = Json::array();
  for (std::size_t k = 0; k < f.wind.altitude_m.size(); ++k) {
    wind.push_back(Json{{"altitude_m", f.wind.altitude_m[k]},
                        {"north_mps", f.wind.wind_NE_mps[k].x()},
                        {"east_mps", f.wind.wind_NE_mps[k].y()},
                        {"u_north_mps", f.u_wind_NE_mps[k].x()},
                        {"u_east_mps", f.u_wind_NE_mps[k].y()},
                        {"source", f.wind_source[k]}});
  }
  return wind;
}

/// jump.json's `identified`: the freefall fit (an ok one).
Json identified_json(const FitResult& f, const std::optional<double>& mass_kg) {
  Json id;
  id["t_start_s"] = f.t_start_s;
  id["t_end_s"] = f.t_end_s;
  id["samples"] = f.samples;
  id["drag_area_per_kg_m2pkg"] = f.drag_area_per_kg_m2pkg;
  id["u_drag_area_per_kg_m2pkg"] = f.u_drag_area_per_kg_m2pkg;
  id["lift_area_per_kg_m2pkg"] = f.lift_area_per_kg_m2pkg;
  id["u_lift_area_per_kg_m2pkg"] = f.u_lift_area_per_kg_m2pkg;
  id["cov_drag_lift_per_kg2"] = f.cov_drag_lift_per_kg2;
  // Held at 0: the drag area carries the lift's share and its u is conditional on l = 0.
  id["lift_identified"] = f.lift_identified;
  id["lift_held_reason"] = f.lift_identified ? Json(nullptr) : Json(f.lift_held_reason);
  id["drag_conditional_on_zero_lift"] = !f.lift_identified;
  id["iteration_limit_reached"] = f.iteration_limit_reached;
  // The lift's direction: in the vertical plane of the airspeed, or from the attitude
  // with the fitted heading offset (fit.hpp, "Lift from the attitude").
  id["lift_direction"] = f.lift_direction;
  id["lift_direction_statement"] = f.lift_direction_statement;
  id["heading_offset_deg"] =
      f.lift_direction == "attitude" ? Json(rad_to_deg(f.heading_offset_rad)) : Json(nullptr);
  id["u_heading_offset_deg"] =
      f.lift_direction == "attitude" ? Json(rad_to_deg(f.u_heading_offset_rad)) : Json(nullptr);
  // Vertical terminal speed in sea-level air of the identified drag alone:
  // g = 1/2 rho0 v^2 CdS/m.
  id["sea_level_terminal_speed_mps"] =
      number_or_null(std::sqrt(2.0 * kStandardGravity_mps2 /
                               (atmosphere::kSeaLevelDensity_kgm3 * f.drag_area_per_kg_m2pkg)));
  if (mass_kg) {
    const double m = *mass_kg;
    id["drag_area_m2"] = m * f.drag_area_per_kg_m2pkg;
    id["u_drag_area_m2"] = m * f.u_drag_area_per_kg_m2pkg;
    id["lift_area_m2"] = m * f.lift_area_per_kg_m2pkg;
    id["u_lift_area_m2"] = m * f.u_lift_area_per_kg_m2pkg;
  }
  id["v0_mps"] = to_json_array(f.v0_W_mps);
  id["wind"] = fit_wind_json(f);
  id["chi2_per_dof"] = f.chi2_per_dof;
  id["lag1_autocorrelation"] = f.lag1_autocorrelation;
  id["autocorrelation_time"] = f.autocorrelation_time;
  id["covariance_scale"] = f.covariance_scale;
  id["covariance_method"] = "sandwich (Morelli & Klein 1997)";
  id["covariance_max_lag"] = f.covariance_max_lag;
  id["residual_check"] = f.residual_statement;
  id["iterations"] = f.iterations;
  return id;
}

}  // namespace

Json jump_json(const Analysis& a, const Json& provenance) {
  const Events& e = a.events;
  Json j;
  j["format"] = "sitfly-jump/1";
  j["log"] = log_json(a);
  add_events(j, e);
  j["mass_kg"] = a.mass_kg ? Json(*a.mass_kg) : Json(nullptr);
  j["attitude"] = attitude_json(a.attitude);
  j["identified"] = a.fit && a.fit->ok ? identified_json(*a.fit, a.mass_kg) : Json(nullptr);
  // The climb's and the canopy's winds and the freefall's phases (wind_circling.hpp,
  // phases.hpp).
  Json circling = Json::array();
  for (const auto& c : a.circling) {
    circling.push_back(circling_json(c));
  }
  j["circling_wind"] = circling;
  j["phases"] = e.jump ? phases_json(a.phases) : Json(nullptr);
  Json diags = Json::array();
  for (const auto& d : a.diagnostics) {
    diags.push_back(diagnostic_json(d));
  }
  j["diagnostics"] = diags;
  Json inputs = Json::array();
  for (const auto& f : a.track.inputs) {
    inputs.push_back(Json{{"path", f.path}, {"sha256", f.sha256}});
  }
  Json prov = provenance;
  prov["inputs"] = inputs;
  j["provenance"] = prov;
  return j;
}

}  // namespace sitfly::jumplog
