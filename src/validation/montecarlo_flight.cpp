#include "validation/montecarlo_flight.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include "common/number_format.hpp"
#include "simulation/identified_aero.hpp"
#include "simulation/jumper_flight.hpp"
#include "validation/validate.hpp"

namespace sitfly::validation {
namespace {

/// Every load of `inner` times f: all six coefficients multiplied by f.
class ScaledAero final : public simulation::AeroModel {
 public:
  ScaledAero(std::shared_ptr<const simulation::AeroModel> inner, double factor)
      : inner_(std::move(inner)), factor_(factor) {}
  simulation::AeroLoads loads(const simulation::AirData& air) const override {
    simulation::AeroLoads l = inner_->loads(air);
    l.F_B *= factor_;
    l.M_Ro_B *= factor_;
    return l;
  }
  std::pair<double, double> alpha_range_rad() const override { return inner_->alpha_range_rad(); }
  std::pair<double, double> beta_range_rad() const override { return inner_->beta_range_rad(); }
  Json describe() const override {
    return {{"kind", "scaled"}, {"factor", factor_}, {"model", inner_->describe()}};
  }

 private:
  std::shared_ptr<const simulation::AeroModel> inner_;
  double factor_;
};

}  // namespace

double airspeed_at_altitude_mps(const simulation::Summary& s, double altitude_m) {
  for (const auto& row : s.speed_at) {
    if (std::abs(row.altitude_m - altitude_m) < 1e-6) {
      return row.airspeed_mps;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

Json montecarlo_flight_json(const MonteCarloFlight& f) {
  Json wind = Json::array();
  for (const auto& k : f.wind.knots()) {
    wind.push_back({k.altitude_m, k.wind_W_mps.x(), k.wind_W_mps.y(), k.wind_W_mps.z()});
  }
  Json j = {{"numerics", describe(f.numerics)}, {"wind_knots_m_mps", wind}};
  if (f.compressibility != simulation::Compressibility::kNone) {
    j["compressibility"] = std::string(simulation::name(f.compressibility));
  }
  j["rate_model"] = std::string(simulation::name(f.rate_model));
  return j;
}

std::string describe(const MonteCarloNumerics& n) {
  return n.integrator == simulation::Integrator::kRk4
             ? fmt::format("rk4, step {} s", format_double(n.step_s))
             : fmt::format("dormand-prince, tolerance {}", format_double(n.tolerance));
}

DrawMetrics fly_jumper(const JumperDraw& draw, const MonteCarloFlight& flight) {
  const body::Jumper jumper = body::make_jumper(draw.mass_kg, draw.stature_m);
  body::MassState mass;
  mass.properties = body::mass_properties(jumper, draw.pose);

  // The identified aerodynamics at the drawn stature, with the drag rise of
  // `simulate --compressibility` (the builder validate's own flights use).
  // The rate loads of the drawn body in the drawn pose, derivatives at its CoM's trim.
  simulation::IdentifiedAero::Options aero_options;
  if (flight.rate_model == simulation::RateModel::kBody) {
    aero_options.body = std::make_shared<const simulation::BodyCrossflow>(
        simulation::BodyCrossflow::of_jumper(jumper, draw.pose.angles_rad));
    aero_options.p_RoCm_B_m = mass.properties.com_m;
  }
  std::shared_ptr<const simulation::AeroModel> aero = simulation::make_identified_aero(
      draw.model, aero_options, draw.stature_m, flight.compressibility);
  if (draw.coefficient_scale != 1.0) {
    aero = std::make_shared<const ScaledAero>(aero, draw.coefficient_scale);
  }
  simulation::Environment environment;  // US 1976, calm, inverse-square gravity
  if (draw.temperature_offset_K != 0.0) {
    environment.atmosphere = std::make_shared<const OffsetAtmosphere>(draw.temperature_offset_K);
  }
  if (!flight.wind.empty()) {
    environment.wind = transformed_wind(flight.wind, draw.wind_scale, draw.wind_direction_rad);
  }
  simulation::Scenario scenario;
  scenario.dynamics = std::make_shared<const simulation::Dynamics>(
      simulation::MassModel(mass), aero, environment, simulation::Mode::kLongitudinal);
  scenario.initial.altitude_m = flight.drop_altitude_m;
  scenario.ground_altitude_m = flight.ground_altitude_m;
  simulation::Options options;
  options.integrator = flight.numerics.integrator;
  options.step_s = flight.numerics.step_s;
  options.relative_tolerance = flight.numerics.tolerance;
  options.absolute_tolerance = flight.numerics.tolerance;
  options.record_trajectory = false;
  // Events (the speed-report altitudes, the ground) to 1e-7 s: at 80 m/s the crossing
  // altitude is then exact to 1e-5 m, the speed to 1e-6 m/s.
  options.event_time_tolerance_s = 1e-7;

  const simulation::Result res = simulation::simulate(scenario, options);
  DrawMetrics m;
  m.ok = res.status == simulation::Status::kOk;
  m.message = m.ok ? "" : std::string(simulation::name(res.status)) + ": " + res.message;
  for (const double h : flight.altitudes_m) {
    m.speed_at_altitude_mps.push_back(airspeed_at_altitude_mps(res.summary, h));
  }
  m.fall_time_s = res.summary.fall_time_s;
  m.drift_m = res.summary.drift_m;
  return m;
}

JumperDraw nominal_jumper(const aero::Model& model, const FlightSetup& setup) {
  // make_flight resolves the pose and refuses an impossible jumper or model (fatal
  // input errors, not 100 % failed draws).
  JumperDraw d;
  d.pose = make_flight(model, setup).pose;
  d.model = model;
  d.mass_kg = setup.mass_kg;
  d.stature_m = setup.stature_m;
  return d;
}

InputSet drawable_inputs(const InputSet& inputs, const atmosphere::WindProfile& wind) {
  InputSet out = inputs;
  if (wind.empty()) {
    out.set(Input::kWindScale, false);
    out.set(Input::kWindDirection, false);
  }
  return out;
}

std::vector<DrawResult> run_montecarlo(const aero::Model& model, const FlightSetup& setup,
                                       const MonteCarloOptions& options,
                                       const MonteCarloFlight& flight) {
  MonteCarloFlight f = flight;
  f.drop_altitude_m = setup.drop_altitude_m;
  f.ground_altitude_m = setup.ground_altitude_m;
  f.compressibility = setup.compressibility;
  f.rate_model = setup.rate_model;
  f.altitudes_m = options.altitudes_m;
  const JumperDraw nominal = nominal_jumper(model, setup);
  const DrawSimulator simulator = [&f](const JumperDraw& draw) { return fly_jumper(draw, f); };
  return run_draws(nominal, simulator, options);
}

}  // namespace sitfly::validation
