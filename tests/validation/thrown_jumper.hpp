// The tunnel jumper of the log tests: model A of identification/sitfly-2010
// at 70 kg, thrown at 40 m/s east from 4000 m in trim (pitched at its static trim alpha
// about the CoM relative to the horizontal throw), flown by RK4 at 2 ms to the opening
// at 1000 m, through `wind` (calm when none). Thrown in trim because with the default
// pitch, the vertical fall's trim attitude, the flow starts at alpha = -80 deg and the
// body model damps that pitch transient over ~30 s, most of a log fit's window.
#pragma once

#include <cmath>
#include <filesystem>
#include <optional>

#include "aero/model.hpp"
#include "atmosphere/wind.hpp"
#include "simulation/flight_request.hpp"
#include "simulation/simulate.hpp"

namespace sitfly::validation::test_support {

inline const std::filesystem::path kThrownModel =
    std::filesystem::path(SITFLY_SOURCE_DIR) / "identification" / "sitfly-2010" / "A.json";

inline simulation::Result fly_thrown_in_trim(
    const aero::Model& model, const std::optional<atmosphere::WindProfile>& wind = std::nullopt,
    double mass_kg = 70.0) {
  simulation::FlightRequest js;
  js.aero.models = {model};
  js.aero.model_source = kThrownModel.string();
  js.jumper.mass_kg = mass_kg;
  if (wind) {
    js.environment.wind = *wind;
  }
  js.initial.altitude_m = 4000.0;
  js.initial.v_WRo_W_mps = {0.0, 40.0, 0.0};
  js.initial.psi_rad = M_PI / 2.0;
  js.open_altitude_m = 1000.0;
  simulation::JumperFlight f = simulation::build_flight(js);
  const auto& dyn = *f.scenario.dynamics;
  f.scenario.initial.theta_rad = simulation::static_trim_alpha_rad(dyn.aero(), dyn.mass().at(0.0));
  simulation::Options o;
  o.step_s = 2e-3;
  return simulation::simulate(f.scenario, o);
}

}  // namespace sitfly::validation::test_support
