#include "validation/validate.hpp"

#include <cmath>

#include <fmt/format.h>

#include "common/bisection.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "simulation/flight_request.hpp"

namespace sitfly::validation {
namespace {

using aero::Coefficient;

Check relative_check(std::string name, std::string unit, double identified, double simulated,
                     double tolerance) {
  Check c{std::move(name), std::move(unit), identified, simulated, 0.0,
          tolerance,       "relative",      false,      ""};
  c.deviation = simulated / identified - 1.0;
  c.pass = std::isfinite(c.deviation) && std::abs(c.deviation) <= tolerance;
  return c;
}

Check absolute_check(std::string name, std::string unit, double identified, double simulated,
                     double tolerance) {
  Check c{std::move(name), std::move(unit), identified, simulated, 0.0,
          tolerance,       "absolute",      false,      ""};
  c.deviation = simulated - identified;
  c.pass = std::isfinite(c.deviation) && std::abs(c.deviation) <= tolerance;
  return c;
}

/// Root of the model's Cm (about the MRC) nearest `alpha0`, scanning +-5 deg.
double cm_root_near(const aero::Model& model, double alpha0) {
  const auto cm = [&](double a) { return model.value(Coefficient::Cm, a); };
  const double step = deg_to_rad(0.05);
  for (int k = 0; k <= 100; ++k) {
    for (const double sense : {1.0, -1.0}) {
      const double lo = alpha0 + sense * k * step;
      const double hi = lo + step;
      if ((cm(lo) > 0.0) == (cm(hi) > 0.0)) {
        continue;
      }
      return bisect_sign_change(cm, lo, hi);
    }
  }
  return kNaN;
}

}  // namespace

simulation::Options validation_numerics() {
  simulation::Options o;
  o.integrator = simulation::Integrator::kRk4;
  o.step_s = 2e-3;
  o.output_interval_s = 0.1;
  o.max_mach = 0.6;
  return o;
}

double airspeed_at_altitude_mps(const simulation::Summary& s, double altitude_m) {
  for (const auto& row : s.speed_at) {
    if (std::abs(row.altitude_m - altitude_m) < 1e-6) {
      return row.airspeed_mps;
    }
  }
  return kNaN;
}

simulation::FlightRequest vertical_plane(simulation::FlightRequest request) {
  if (request.environment.earth == simulation::EarthModel::kFlat) {
    request.mode = simulation::Mode::kLongitudinal;
  }
  return request;
}

simulation::FlightRequest flying(const aero::Model& model, simulation::FlightRequest request) {
  if (request.aero.models.empty()) {
    request.aero.models = {model};
  } else {
    request.aero.models.front() = model;
  }
  return request;
}

Flight make_flight(const aero::Model& model, const FlightSetup& setup) {
  const simulation::FlightRequest request = flying(model, setup.request);
  simulation::JumperFlight built = simulation::build_flight(request);
  Flight f;
  f.pose = built.pose ? built.pose->name : request.jumper.pose_schedule.string();
  f.stature_m = built.stature_m;
  f.mass = built.mass;
  f.scenario = std::move(built.scenario);
  f.options = setup.numerics;

  f.flight_case.mass_kg = request.jumper.mass_kg;
  f.flight_case.stature_m = f.stature_m;
  f.flight_case.p_RoBcm_B_m = f.mass.com_m;
  f.flight_case.drop_altitude_m = request.initial.altitude_m;
  f.flight_case.ground_altitude_m = request.ground_altitude_m;
  return f;
}

std::vector<Check> consistency_checks(const aero::Model& model, const Tolerances& tol,
                                      const CsvTable* table) {
  std::vector<Check> checks;
  if (model.trim.found && model.has(Coefficient::Cm)) {
    const double root = cm_root_near(model, model.trim.alpha_rad);
    Check c =
        absolute_check("recorded trim alpha (MRC) is a root of Cm", "deg",
                       rad_to_deg(model.trim.alpha_rad), rad_to_deg(root), tol.trim_record_deg);
    c.note = "identified: model.trim; simulated: root of the model's Cm(alpha)";
    checks.push_back(c);
    const double da = 1e-5;
    const double slope = (model.value(Coefficient::Cm, model.trim.alpha_rad + da) -
                          model.value(Coefficient::Cm, model.trim.alpha_rad - da)) /
                         (2 * da);
    Check s = relative_check("recorded dCm/dalpha at trim (MRC)", "1/rad",
                             model.trim.dCm_dalpha_per_rad, slope, tol.trim_slope_rel);
    s.note = "identified: model.trim; simulated: slope of the model's Cm(alpha)";
    checks.push_back(s);
  }
  if (table != nullptr) {
    const std::size_t ca = table->require_column("alpha_deg");
    for (const auto c : aero::kAllCoefficients) {
      const auto col = table->column(aero::name(c));
      if (!col || !model.has(c)) {
        continue;
      }
      double worst = -1.0;
      Check chk = absolute_check(fmt::format("tabulated {} equals the model", aero::name(c)), "-",
                                 0.0, 0.0, tol.table_abs);
      for (const auto& row : table->rows) {
        const auto a = parse_double(row.fields[ca]);
        const auto v = parse_double(row.fields[*col]);
        if (!a || !v) {
          throw Error(fmt::format("{}:{}: alpha_deg or {} is not a number", table->source, row.line,
                                  aero::name(c)));
        }
        const double m = model.value(c, deg_to_rad(*a));
        if (std::abs(*v - m) > worst) {
          worst = std::abs(*v - m);
          chk = absolute_check(chk.name, "-", *v, m, tol.table_abs);
          chk.note =
              fmt::format("worst row: line {} of {}, alpha {} deg", row.line,
                          std::filesystem::path(table->source).filename().string(), row.fields[ca]);
        }
      }
      checks.push_back(chk);
    }
  }
  return checks;
}

ValidationResult validate(const aero::Model& model, const ValidateOptions& o) {
  ValidationResult r;
  std::optional<CsvTable> table;
  if (!o.table_csv.empty()) {
    table = read_csv_file(o.table_csv);
  }
  r.checks = consistency_checks(model, o.tolerances, table ? &*table : nullptr);

  r.flight = make_flight(model, o.flight);
  // The point-mass prediction in the air the 6-DOF flies through.
  const atmosphere::Us1976 standard;
  const auto& flown_air = r.flight.scenario.dynamics->environment().atmosphere;
  r.quasi_steady = predict_quasi_steady(model, r.flight.flight_case,
                                        flown_air ? *flown_air : standard, o.quasi_steady);
  r.simulation = simulation::simulate(r.flight.scenario, r.flight.options);
  FlightSetup plane = o.flight;
  plane.request = vertical_plane(o.flight.request);
  if (plane.request.mode == o.flight.request.mode) {
    r.longitudinal_simulation = r.simulation;
  } else {
    const Flight f = make_flight(model, plane);
    r.longitudinal_simulation = simulation::simulate(f.scenario, f.options);
  }
  for (const auto& d : r.simulation.diagnostics) {
    r.diagnostics.push_back(d);
  }
  const auto& qs = r.quasi_steady;
  const auto& sum = r.longitudinal_simulation.summary;
  const bool flew = r.longitudinal_simulation.status == simulation::Status::kOk;
  if (!qs.ok) {
    Check c = absolute_check("stable trim about the CoM exists", "-", 1.0, 0.0, 0.0);
    c.note = qs.message;
    r.checks.push_back(c);
  } else {
    for (const auto& row : qs.table) {
      Check c =
          relative_check(fmt::format("speed at {} m", format_double(row.altitude_m)), "m/s",
                         row.point_mass_speed_mps, airspeed_at_altitude_mps(sum, row.altitude_m),
                         o.tolerances.speed_rel);
      c.note =
          fmt::format("identified: point-mass fall at trim (v_t here {:.4g} m/s)", row.v_t_mps);
      r.checks.push_back(c);
    }
    Check t = relative_check("fall time", "s", qs.point_mass_fall_time_s,
                             flew ? sum.fall_time_s : kNaN, o.tolerances.fall_time_rel);
    t.note = "identified: point-mass fall from rest at the trim coefficients";
    r.checks.push_back(t);
    Check d = relative_check("drift", "m", qs.point_mass_drift_m, flew ? sum.drift_m : kNaN,
                             o.tolerances.drift_rel);
    d.note = "identified: point-mass fall from rest at the trim coefficients";
    r.checks.push_back(d);
    Check a = absolute_check("angle of attack (mean of the last 5 s)", "deg",
                             rad_to_deg(qs.trim_alpha_rad), sum.mean_alpha_last_5s_deg,
                             o.tolerances.trim_alpha_deg);
    a.note = "identified: trim about the CoM";
    r.checks.push_back(a);
  }
  for (const auto* run : {&r.simulation, &r.longitudinal_simulation}) {
    if (run->status != simulation::Status::kOk) {
      r.diagnostics.push_back({"", 0, model.configuration, "simulation_failed",
                               "a 6-DOF flight ended with " +
                                   std::string(simulation::name(run->status)) + ": " +
                                   run->message});
    }
  }
  // The sideslip statement (initial_sideslip / wind_sideslip / lateral_divergence) is
  // among r.simulation.diagnostics, copied above: it is not pushed a second time.
  if (qs.ok && o.flight.request.environment.earth == simulation::EarthModel::kFlat) {
    r.stability = analyse_stability(*r.flight.scenario.dynamics, qs, o.stability);
  } else if (qs.ok) {
    // The steady fall is linearised over the flat Earth (stability.hpp's states are flat
    // Earth states): the Earth's rotation, 7.3e-5 rad/s, is over three orders of
    // magnitude below the decay rate of the slowest mode (0.12 /s, configuration A).
    FlightSetup flat = o.flight;
    flat.request.environment.earth = simulation::EarthModel::kFlat;
    flat.request.environment.gravity.reset();
    r.stability = analyse_stability(*make_flight(model, flat).scenario.dynamics, qs, o.stability);
  } else {
    r.stability.message = r.stability.statement = "not analysed: " + qs.message;
  }
  r.pass = !r.checks.empty();
  for (const auto& c : r.checks) {
    r.pass = r.pass && c.pass;
  }
  return r;
}

Json flight_setup_json(const aero::Model& model, const FlightSetup& s) {
  const simulation::FlightRequest r = flying(model, s.request);
  Json j = {{"mass_kg", r.jumper.mass_kg},
            {"stature_m", simulation::stature_m(r)},
            {"pose", r.jumper.pose},
            {"drop_altitude_m", r.initial.altitude_m},
            {"ground_altitude_m", r.ground_altitude_m},
            {"integrator", std::string(simulation::name(s.numerics.integrator))},
            {"rate_model", std::string(simulation::name(r.aero.rate_model))},
            {"step_s", s.numerics.step_s},
            {"output_interval_s", s.numerics.output_interval_s},
            {"mode", std::string(simulation::name(r.mode))}};
  // The other choices, where they are not the defaults (so that the default request's
  // provenance is that of every earlier run).
  const Json more = simulation::request_json(r);
  for (const auto& [key, value] : more.items()) {
    if (!j.contains(key)) {
      j[key] = value;
    }
  }
  return j;
}

}  // namespace sitfly::validation
