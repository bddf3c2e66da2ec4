#include "uncertainty/montecarlo_flight.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/number_format.hpp"

namespace sitfly::uncertainty {

Json montecarlo_flight_json(const simulation::FlightRequest& request,
                            const MonteCarloNumerics& numerics) {
  Json wind = Json::array();
  for (const auto& k : request.environment.wind.knots()) {
    wind.push_back({k.altitude_m, k.wind_W_mps.x(), k.wind_W_mps.y(), k.wind_W_mps.z()});
  }
  Json j = {{"numerics", describe(numerics)}, {"wind_knots_m_mps", wind}};
  if (request.aero.compressibility != simulation::Compressibility::kNone) {
    j["compressibility"] = std::string(simulation::name(request.aero.compressibility));
  }
  j["rate_model"] = std::string(simulation::name(request.aero.rate_model));
  return j;
}

std::string describe(const MonteCarloNumerics& n) {
  return n.integrator == simulation::Integrator::kRk4
             ? fmt::format("rk4, step {} s", format_double(n.step_s))
             : fmt::format("dormand-prince, tolerance {}", format_double(n.tolerance));
}

DrawMetrics fly_draw(const simulation::FlightRequest& draw, const MonteCarloNumerics& numerics,
                     const std::vector<double>& altitudes_m) {
  const simulation::JumperFlight flight =
      simulation::build_flight(validation::vertical_plane(draw));
  simulation::Options options;
  options.integrator = numerics.integrator;
  options.step_s = numerics.step_s;
  options.relative_tolerance = numerics.tolerance;
  options.absolute_tolerance = numerics.tolerance;
  options.record_trajectory = false;
  // Events (the speed-report altitudes, the ground) to 1e-7 s: at 80 m/s the crossing
  // altitude is then exact to 1e-5 m, the speed to 1e-6 m/s.
  options.event_time_tolerance_s = 1e-7;

  const simulation::Result res = simulation::simulate(flight.scenario, options);
  DrawMetrics m;
  m.ok = res.status == simulation::Status::kOk;
  m.message = m.ok ? "" : std::string(simulation::name(res.status)) + ": " + res.message;
  for (const double h : altitudes_m) {
    m.speed_at_altitude_mps.push_back(validation::airspeed_at_altitude_mps(res.summary, h));
  }
  m.fall_time_s = res.summary.fall_time_s;
  m.drift_m = res.summary.drift_m;
  return m;
}

simulation::FlightRequest nominal_request(const aero::Model& model,
                                          const validation::FlightSetup& setup) {
  return simulation::with_resolved_jumper(validation::flying(model, setup.request));
}

InputSet drawable_inputs(const InputSet& inputs, const atmosphere::WindProfile& wind) {
  InputSet out = inputs;
  if (wind.empty()) {
    out.set(Input::kWindScale, false);
    out.set(Input::kWindDirection, false);
  }
  return out;
}

std::vector<DrawResult> run_montecarlo(const aero::Model& model,
                                       const validation::FlightSetup& setup,
                                       const MonteCarloOptions& options,
                                       const MonteCarloNumerics& numerics) {
  simulation::FlightRequest nominal = nominal_request(model, setup);
  // Every draw copies the models; a flight reads neither their fit statistics nor their
  // provenance (JSON), so the draws carry none.
  for (aero::Model& m : nominal.aero.models) {
    m.provenance = Json();
    for (auto& [c, cm] : m.coefficients) {
      cm.fit = Json();
    }
  }
  const std::vector<double> altitudes_m = options.altitudes_m;
  const DrawSimulator simulator = [&numerics, &altitudes_m](const simulation::FlightRequest& d) {
    return fly_draw(d, numerics, altitudes_m);
  };
  return run_draws(nominal, simulator, options);
}

}  // namespace sitfly::uncertainty
