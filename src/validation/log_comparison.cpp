#include "validation/log_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "atmosphere/atmosphere.hpp"
#include "atmosphere/wind.hpp"
#include "common/bisection.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "simulation/euler_angles.hpp"
#include "simulation/flight_request.hpp"
#include "simulation/trim.hpp"
#include "validation/quasi_steady.hpp"

namespace sitfly::validation {
namespace {

/// US 1976 with the density and pressure scaled by the day's pressure ratio r at the
/// standard's temperature (jumplog densities(): rho = r rho_1976 = r p_1976 / (R T)).
class ScaledAtmosphere final : public atmosphere::Atmosphere {
 public:
  explicit ScaledAtmosphere(double ratio) : ratio_(ratio) {}
  atmosphere::AirState at(double altitude_m) const override {
    atmosphere::AirState s = standard_.at(altitude_m);
    s.pressure_Pa *= ratio_;
    s.density_kgm3 *= ratio_;
    return s;
  }

 private:
  atmosphere::Us1976 standard_;
  double ratio_;
};

/// v at the first downward crossing of `level` by the altitudes h (linear between the
/// two samples around it); NaN when h never passes it.
double at_altitude(const std::vector<double>& h, const std::vector<double>& v, double level) {
  for (std::size_t k = 1; k < h.size(); ++k) {
    if (h[k - 1] >= level && h[k] <= level && h[k - 1] > h[k]) {
      const double f = (h[k - 1] - level) / (h[k - 1] - h[k]);
      return v[k - 1] + f * (v[k] - v[k - 1]);
    }
  }
  return kNaN;
}

struct Flown {
  simulation::JumperFlight flight;
  QuasiSteadyResult quasi_steady;
};

/// The tunnel jumper of mass m at the log's exit (header, step 1), and its quasi-steady
/// prediction in the same air.
Flown fly_setup(const aero::Model& model, const jumplog::Analysis& log,
                const LogComparisonSetup& setup, double mass_kg,
                const std::shared_ptr<const atmosphere::Atmosphere>& air) {
  const jumplog::Events& e = log.events;
  simulation::FlightRequest js = setup.flight;
  js.aero.models.resize(std::max<std::size_t>(js.aero.models.size(), 1));
  js.aero.models.front() = model;
  js.jumper.mass_kg = mass_kg;
  js.environment.atmosphere = air;
  std::vector<atmosphere::WindKnot> knots;
  for (std::size_t k = 0; !setup.calm_air && k < log.fit->wind.altitude_m.size(); ++k) {
    const Eigen::Vector2d& w = log.fit->wind.wind_NE_mps[k];
    knots.push_back({log.fit->wind.altitude_m[k], Eigen::Vector3d(w.x(), w.y(), 0.0)});
  }
  js.environment.wind = atmosphere::WindProfile(std::move(knots), log.track.source + " (wind)");
  js.initial.altitude_m = e.exit.altitude_m;
  const Eigen::Vector3d& v = e.exit_velocity_W_mps;
  js.initial.v_WRo_W_mps = Eigen::Vector3d(v.x(), v.y(), 0.0);
  // Facing along the aircraft's track (its heading, for a jumper leaving it), north
  // when it does not move over the ground.
  js.initial.psi_rad = v.head<2>().norm() > 1.0 ? std::atan2(v.y(), v.x()) : 0.0;
  js.open_altitude_m = e.deployment.altitude_m;
  js.ground_altitude_m = e.deployment.altitude_m - 1.0;
  if (e.landing && e.landing->altitude_m < js.ground_altitude_m) {
    js.ground_altitude_m = e.landing->altitude_m;
  }
  Flown f{simulation::build_flight(js), {}};
  if (v.head<2>().norm() > 1.0) {
    // In trim relative to the horizontal exit velocity: theta = alpha_t (header, step 1).
    // The initial state is not used in building the flight: set it on the one built.
    const simulation::Dynamics& dyn = *f.flight.scenario.dynamics;
    const double trim_rad = simulation::static_trim_alpha_rad(dyn.aero(), dyn.mass().at(0.0));
    if (std::isfinite(trim_rad)) {
      f.flight.scenario.initial.theta_rad = trim_rad;
    }
  }
  FlightCase fc;
  fc.mass_kg = mass_kg;
  fc.stature_m = f.flight.stature_m;
  fc.p_RoBcm_B_m = f.flight.mass.com_m;
  fc.drop_altitude_m = e.exit.altitude_m;
  fc.ground_altitude_m = js.ground_altitude_m;
  f.quasi_steady = predict_quasi_steady(model, fc, *air);
  return f;
}

simulation::Result simulate(const simulation::Scenario& scenario, double step_s) {
  simulation::Options o;
  o.step_s = step_s;
  o.output_interval_s = 0.1;
  return simulation::simulate(scenario, o);
}

/// The tunnel jumper's steady vertical speed in sea-level air (header, step 3).
double tunnel_steady_mps(const QuasiSteadyResult& q, double mass_kg) {
  const atmosphere::Us1976 sea_level;
  return terminal_velocity_mps(mass_kg, q.area_m2, q.C_R, sea_level, 0.0) *
         std::cos(q.glide_angle_rad);
}

/// Step 3 of the header, the mass that matches: bisection of the tunnel jumper's steady
/// sea-level vertical speed against c's flight_steady_mps over the setup's mass range,
/// into c's matching_mass_kg, u_matching_mass_kg and matching_statement.
void match_mass(const aero::Model& model, const jumplog::Analysis& log,
                const LogComparisonSetup& setup,
                const std::shared_ptr<const atmosphere::Atmosphere>& air, LogComparison* out) {
  LogComparison& c = *out;
  const double rig_kg = setup.flight.jumper.body.rig_mass_kg;
  const double lo = setup.min_mass_kg > 0.0 ? setup.min_mass_kg : rig_kg + 1.0;
  const double hi = setup.max_mass_kg;
  const auto excess = [&](double m) {
    return tunnel_steady_mps(fly_setup(model, log, setup, m, air).quasi_steady, m) -
           c.flight_steady_mps;
  };
  const double f_lo = excess(lo);
  const double f_hi = excess(hi);
  if (f_lo > 0.0) {
    c.matching_statement = fmt::format(
        "no matching mass: the tunnel jumper falls faster than the flight ({} m/s at sea level) "
        "even at {} kg",
        format_double(c.flight_steady_mps, 4), format_double(lo, 4));
  } else if (!(f_hi > 0.0)) {
    c.matching_statement = fmt::format(
        "no matching mass: the tunnel jumper falls slower than the flight ({} m/s at sea level) "
        "even at {} kg",
        format_double(c.flight_steady_mps, 4), format_double(hi, 4));
  } else {
    const double m = bisect_sign_change(excess, lo, hi, 1e-4);
    c.matching_mass_kg = m;
    c.u_matching_mass_kg = m * 2.0 *
                           std::hypot(c.u_flight_steady_mps / c.flight_steady_mps,
                                      c.u_tunnel_steady_mps / c.tunnel_steady_mps);
    c.matching_statement = fmt::format(
        "the tunnel jumper falls at the flight's steady sea-level vertical speed {} m/s at an "
        "exit mass of {} +- {} kg",
        format_double(c.flight_steady_mps, 4), format_double(m, 4),
        format_double(c.u_matching_mass_kg, 2));
  }
}

/// Step 1 of the header, the comparison rows: the log's, the simulated flights' and the
/// quasi-steady vertical speed every `step` m from the exit down to the deployment, and
/// the rms of simulated minus logged, into c's rows and rms_vertical_speed_difference_mps.
void compare_vertical_speeds(const jumplog::Analysis& log, const QuasiSteadyResult& q, double step,
                             const atmosphere::Atmosphere& air, LogComparison* out) {
  LogComparison& c = *out;
  std::vector<double> log_h, log_v;
  for (std::size_t i = log.events.exit_index; i <= log.events.deployment_index; ++i) {
    const jumplog::GnssSample& s = log.track.samples[i];
    if (s.usable()) {
      log_h.push_back(s.hmsl_m);
      log_v.push_back(s.v_W_mps.z());
    }
  }
  const auto series = [](const simulation::Result& r, std::vector<double>* h,
                         std::vector<double>* v) {
    for (const auto& x : r.trajectory) {
      h->push_back(x.altitude_m);
      v->push_back(x.v_Bcm_W.z());
    }
  };
  std::vector<double> sim_h, sim_v, mat_h, mat_v;
  series(c.simulated, &sim_h, &sim_v);
  if (c.matched) {
    series(*c.matched, &mat_h, &mat_v);
  }
  double sum2 = 0.0;
  int n = 0;
  for (double h = std::floor(c.exit_altitude_m / step) * step; h >= c.deployment_altitude_m;
       h -= step) {
    ComparisonRow row;
    row.altitude_m = h;
    row.log_mps = at_altitude(log_h, log_v, h);
    row.simulated_mps = at_altitude(sim_h, sim_v, h);
    row.quasi_steady_mps =
        terminal_velocity_mps(c.mass_kg, q.area_m2, q.C_R, air, h) * std::cos(q.glide_angle_rad);
    row.matched_mps = c.matched ? at_altitude(mat_h, mat_v, h) : kNaN;
    if (std::isfinite(row.log_mps) && std::isfinite(row.simulated_mps)) {
      sum2 += (row.simulated_mps - row.log_mps) * (row.simulated_mps - row.log_mps);
      ++n;
    }
    c.rows.push_back(row);
  }
  c.rms_vertical_speed_difference_mps = n > 0 ? std::sqrt(sum2 / n) : kNaN;
}

}  // namespace

SteadyDescent steady_descent(double d, double l, double rho_kgm3, double g_mps2) {
  // 1/2 rho V^2 sqrt(d^2 + l^2) = g, v = V d / sqrt(d^2 + l^2):
  // v = sqrt(2 g / rho) d (d^2 + l^2)^(-3/4).
  const double n2 = d * d + l * l;
  SteadyDescent s;
  s.v_mps = std::sqrt(2.0 * g_mps2 / rho_kgm3) * d * std::pow(n2, -0.75);
  s.dv_dd = s.v_mps * (1.0 / d - 1.5 * d / n2);
  s.dv_dl = s.v_mps * (-1.5 * l / n2);
  return s;
}

LogComparison compare_with_log(const aero::Model& model, const jumplog::Analysis& log,
                               const LogComparisonSetup& setup) {
  if (!log.events.jump) {
    throw Error(fmt::format("{}: --model: no jump in the log to compare with", log.track.source));
  }
  if (!log.fit || !log.fit->ok) {
    throw Error(
        fmt::format("{}: --model: the flight identification failed ({}): nothing to "
                    "compare with",
                    log.track.source, log.fit ? log.fit->message : "no fit"));
  }
  const jumplog::FitResult& fit = *log.fit;
  LogComparison c;
  c.model_source = setup.flight.aero.model_source;
  c.configuration = model.configuration;
  c.mass_assumed = !setup.mass_kg && !log.mass_kg;
  c.mass_kg = setup.mass_kg.value_or(log.mass_kg.value_or(simulation::JumperRequest{}.mass_kg));
  c.exit_altitude_m = log.events.exit.altitude_m;
  c.deployment_altitude_m = log.events.deployment.altitude_m;
  c.exit_velocity_W_mps = log.events.exit_velocity_W_mps;
  c.pressure_ratio = log.pressure_ratio;
  c.calm_air = setup.calm_air;
  c.flight_lift_identified = fit.lift_identified;
  c.log_freefall_time_s = log.events.freefall_time_s;
  const auto air = std::make_shared<const ScaledAtmosphere>(log.pressure_ratio);

  Flown nominal = fly_setup(model, log, setup, c.mass_kg, air);
  const QuasiSteadyResult& q = nominal.quasi_steady;
  if (!q.ok) {
    throw Error(fmt::format("{}: --model: no quasi-steady fall of the tunnel jumper: {}",
                            setup.flight.aero.model_source, q.message));
  }
  c.stature_m = nominal.flight.stature_m;
  c.pose_file = nominal.flight.mass_input_file;

  // Step 2: drag areas and their ratio.
  c.flight_drag_area_m2 = c.mass_kg * fit.drag_area_per_kg_m2pkg;
  c.u_flight_drag_area_m2 = c.mass_kg * fit.u_drag_area_per_kg_m2pkg;
  c.trim_alpha_rad = q.trim_alpha_rad;
  c.Cx = q.Cx;
  c.Cz = q.Cz;
  c.C_R = q.C_R;
  c.u_Cx = model.standard_uncertainty(aero::Coefficient::Cx, q.trim_alpha_rad);
  c.u_Cz = model.standard_uncertainty(aero::Coefficient::Cz, q.trim_alpha_rad);
  c.area_m2 = q.area_m2;
  c.tunnel_drag_area_m2 = q.Cx * q.area_m2;
  c.u_tunnel_drag_area_m2 = c.u_Cx * q.area_m2;
  c.drag_area_ratio = c.flight_drag_area_m2 / c.tunnel_drag_area_m2;
  c.u_drag_area_ratio =
      c.drag_area_ratio * std::hypot(c.u_flight_drag_area_m2 / c.flight_drag_area_m2,
                                     c.u_tunnel_drag_area_m2 / c.tunnel_drag_area_m2);

  // Step 3: steady sea-level vertical speeds and the mass that matches them.
  const double g0 = atmosphere::gravity_mps2(0.0);
  const SteadyDescent f = steady_descent(fit.drag_area_per_kg_m2pkg, fit.lift_area_per_kg_m2pkg,
                                         atmosphere::kSeaLevelDensity_kgm3, g0);
  c.flight_steady_mps = f.v_mps;
  // First order with the fit's covariance of (d, l): u_v^2 = a^2 u_d^2 + b^2 u_l^2 + 2 a b
  // cov(d, l), a = dv/dd, b = dv/dl (GUM 5.2.2). The two are strongly anti-correlated
  // (the fit trades drag for lift at the same descent), so leaving cov out overstates u_v.
  c.u_flight_steady_mps = std::sqrt(std::max(
      0.0, f.dv_dd * f.dv_dd * fit.u_drag_area_per_kg_m2pkg * fit.u_drag_area_per_kg_m2pkg +
               f.dv_dl * f.dv_dl * fit.u_lift_area_per_kg_m2pkg * fit.u_lift_area_per_kg_m2pkg +
               2.0 * f.dv_dd * f.dv_dl * fit.cov_drag_lift_per_kg2));
  c.tunnel_steady_mps = tunnel_steady_mps(q, c.mass_kg);
  {
    // The tunnel's own uncertainty through the same formula at d = Cx S / m, l = Cz S / m.
    const double k = q.area_m2 / c.mass_kg;
    const SteadyDescent t =
        steady_descent(q.Cx * k, q.Cz * k, atmosphere::kSeaLevelDensity_kgm3, g0);
    c.u_tunnel_steady_mps = std::hypot(t.dv_dd * c.u_Cx * k, t.dv_dl * c.u_Cz * k);
  }
  match_mass(model, log, setup, air, &c);

  // Step 1: the flights, and the vertical speed against altitude.
  c.simulated = simulate(nominal.flight.scenario, setup.step_s);
  if (c.matching_mass_kg) {
    c.matched = simulate(fly_setup(model, log, setup, *c.matching_mass_kg, air).flight.scenario,
                         setup.step_s);
  }
  compare_vertical_speeds(log, q, setup.altitude_step_m, *air, &c);
  c.ok = c.simulated.status == simulation::Status::kOk;
  // The verdict on the flight: it agrees when its freefall lasts as long as the log's
  // within kFreefallTimeAgreement (a simulation that finished is not yet one that agrees).
  constexpr double kFreefallTimeAgreement = 0.05;
  const double t_sim = c.simulated.summary.fall_time_s;
  const double dt_rel = (t_sim - c.log_freefall_time_s) / c.log_freefall_time_s;
  const std::string verdict =
      !c.ok ? fmt::format("{} ({})", simulation::name(c.simulated.status), c.simulated.message)
      : std::abs(dt_rel) <= kFreefallTimeAgreement
          ? fmt::format("agrees: freefall {} s against the log's {} s", format_double(t_sim, 3),
                        format_double(c.log_freefall_time_s, 3))
          : fmt::format(
                "disagrees: freefall {} s against the log's {} s ({}{} %: the tunnel "
                "jumper falls {})",
                format_double(t_sim, 3), format_double(c.log_freefall_time_s, 3),
                dt_rel > 0 ? "+" : "", format_double(100.0 * dt_rel, 2),
                dt_rel > 0 ? "slower" : "faster");
  c.statement = fmt::format(
      "flight/tunnel drag area {} +- {} at {} kg{}; {}; the 6-DOF from the exit {}, vertical "
      "speed rms {} m/s from the log's",
      format_double(c.drag_area_ratio, 4), format_double(c.u_drag_area_ratio, 2),
      format_double(c.mass_kg, 4), c.mass_assumed ? " (assumed: no --mass)" : "",
      c.matching_statement, verdict, format_double(c.rms_vertical_speed_difference_mps, 3));
  if (!c.flight_lift_identified) {
    c.statement += "; the flight's lift was held at 0: its drag area and u are conditional on that";
  }
  return c;
}

std::string comparison_csv(const LogComparison& c) {
  const auto field = [](double x) { return std::isfinite(x) ? format_double(x) : std::string(); };
  std::string out =
      "altitude_m,log_vertical_speed_mps,simulated_vertical_speed_mps,"
      "quasi_steady_vertical_speed_mps,matched_mass_vertical_speed_mps\n";
  for (const auto& r : c.rows) {
    out += fmt::format("{},{},{},{},{}\n", field(r.altitude_m), field(r.log_mps),
                       field(r.simulated_mps), field(r.quasi_steady_mps), field(r.matched_mps));
  }
  return out;
}

Json comparison_json(const LogComparison& c) {
  const auto flight = [&](const simulation::Result& r) {
    // A failed flight's message names its step, time and the rule broken (simulate.hpp).
    return Json{{"status", std::string(simulation::name(r.status))},
                {"end_event", r.end_event},
                {"message", r.message},
                {"freefall_time_s", r.summary.fall_time_s},
                {"drift_north_m", r.summary.drift_north_m},
                {"drift_east_m", r.summary.drift_east_m}};
  };
  Json j;
  j["model"] = c.model_source;
  j["configuration"] = c.configuration;
  j["mass_kg"] = c.mass_kg;
  j["mass_assumed"] = c.mass_assumed;
  j["stature_m"] = c.stature_m;
  j["exit"] = Json{{"altitude_m", c.exit_altitude_m},
                   {"ground_velocity_mps", to_json_array(c.exit_velocity_W_mps)}};
  j["deployment_altitude_m"] = c.deployment_altitude_m;
  j["pressure_ratio"] = c.pressure_ratio;
  j["wind"] = c.calm_air ? "calm" : "identified";
  j["flight_lift_identified"] = c.flight_lift_identified;
  j["flight_drag_area_m2"] = c.flight_drag_area_m2;
  j["u_flight_drag_area_m2"] = c.u_flight_drag_area_m2;
  j["tunnel"] = Json{{"trim_alpha_deg", rad_to_deg(c.trim_alpha_rad)},
                     {"Cx", c.Cx},
                     {"u_Cx", c.u_Cx},
                     {"Cz", c.Cz},
                     {"u_Cz", c.u_Cz},
                     {"C_R", c.C_R},
                     {"area_m2", c.area_m2},
                     {"drag_area_m2", c.tunnel_drag_area_m2},
                     {"u_drag_area_m2", c.u_tunnel_drag_area_m2}};
  j["drag_area_ratio"] = c.drag_area_ratio;
  j["u_drag_area_ratio"] = c.u_drag_area_ratio;
  j["u_drag_area_ratio_method"] =
      "first order, independent: (u_r/r)^2 = (u_CdS/CdS)^2 + (u_Cx/Cx)^2, u_CdS from the fit's "
      "covariance (g^T C g), u_Cx the model's band at trim, the mass exact";
  j["steady_sea_level_vertical_speed"] = Json{{"flight_mps", c.flight_steady_mps},
                                              {"u_flight_mps", c.u_flight_steady_mps},
                                              {"tunnel_mps", c.tunnel_steady_mps},
                                              {"u_tunnel_mps", c.u_tunnel_steady_mps}};
  j["matching_mass_kg"] = c.matching_mass_kg ? Json(*c.matching_mass_kg) : Json(nullptr);
  j["u_matching_mass_kg"] = c.matching_mass_kg ? Json(c.u_matching_mass_kg) : Json(nullptr);
  j["matching_statement"] = c.matching_statement;
  j["log_freefall_time_s"] = c.log_freefall_time_s;
  j["simulated"] = flight(c.simulated);
  j["matched"] = c.matched ? flight(*c.matched) : Json(nullptr);
  j["rms_vertical_speed_difference_mps"] = number_or_null(c.rms_vertical_speed_difference_mps);
  j["table"] = "comparison.csv";
  j["statement"] = c.statement;
  return j;
}

}  // namespace sitfly::validation
