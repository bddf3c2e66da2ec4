// The flight of one Monte Carlo draw: the drawn jumper (jumper_inputs.hpp) flown from
// rest in the longitudinal 6-DOF, as validate's agreement table flies it (validate.hpp,
// step 3), no trajectory kept.
//
// Per draw: the body (body::make_jumper with the drawn exit mass and stature, the drawn
// pose; mass properties of docs/body.md), the identified aerodynamics at the drawn
// stature (simulation::IdentifiedAero: S (L/h)^2, L), every load multiplied by the
// drawn model-to-full-scale factor f (the same as multiplying all six coefficients by
// f: M_Ro = M_Mrc + r x F scales with F), the US 1976 air with the drawn temperature
// offset (OffsetAtmosphere), the Monte Carlo's wind profile scaled and turned, and the
// drag rise with Mach of validate's flights (`--compressibility`).
//
// Numerics (MonteCarloNumerics): by default Dormand-Prince 5(4) at relative and
// absolute tolerance 1e-6, events to 1e-7 s, not validate's RK4 at 2 ms: the per-draw
// outputs then differ from RK4's by under 1e-6 relative (docs/validation.md, "Speed"),
// three orders of magnitude below the spread of the fit-only interval, at about a
// twelfth of the cost.
#pragma once

#include <vector>

#include "atmosphere/wind.hpp"
#include "simulation/compressibility.hpp"
#include "simulation/identified_aero.hpp"
#include "simulation/simulate.hpp"
#include "validation/jumper_inputs.hpp"
#include "validation/montecarlo.hpp"

namespace sitfly::validation {

struct FlightSetup;

struct MonteCarloNumerics {
  simulation::Integrator integrator = simulation::Integrator::kDormandPrince;
  double tolerance = 1e-6;  ///< Dormand-Prince relative and absolute tolerance
  double step_s = 2e-3;     ///< RK4 step (and Dormand-Prince's first trial step)
};
std::string describe(const MonteCarloNumerics& numerics);

/// What every Monte Carlo flight shares: drop, ground, numerics, the wind profile.
struct MonteCarloFlight {
  double drop_altitude_m = 2000.0;
  double ground_altitude_m = 0.0;
  MonteCarloNumerics numerics;
  atmosphere::WindProfile wind;  ///< empty: calm (the wind inputs are then not drawn)
  /// Drag rise with Mach (simulation/compressibility.hpp), as validate's own flights
  simulation::Compressibility compressibility = simulation::Compressibility::kNone;
  /// The rate loads of validate's flights: the drawn body's own segments, or the estimates
  simulation::RateModel rate_model = simulation::RateModel::kBody;
  std::vector<double> altitudes_m = {1500.0, 1000.0, 500.0, 250.0};
};

/// Airspeed of a flight where Ro passed `altitude_m` (Summary::speed_at), NaN if absent.
double airspeed_at_altitude_mps(const simulation::Summary& summary, double altitude_m);

/// The numerics and wind of the Monte Carlo as JSON (joined to the provenance of its
/// outputs, so shards flown differently do not merge); the compressibility only when it
/// is not `none`.
Json montecarlo_flight_json(const MonteCarloFlight& flight);

/// Fly one drawn jumper. Throws sitfly::Error for an impossible jumper (a drawn mass or
/// stature that is not positive: the run is then a failed draw).
DrawMetrics fly_jumper(const JumperDraw& draw, const MonteCarloFlight& flight);

/// The nominal jumper of `setup` flying `model` (pose resolved from the model or setup).
JumperDraw nominal_jumper(const aero::Model& model, const FlightSetup& setup);

/// `inputs` without the wind inputs when `wind` is calm (empty): they would change
/// nothing and cost two Sobol samples each.
InputSet drawable_inputs(const InputSet& inputs, const atmosphere::WindProfile& wind);

/// Monte Carlo of `model` flown as `setup` (jumper, drop) with the numerics and wind
/// of `flight` (its drop and ground altitudes and compressibility are taken from
/// `setup`, its altitudes from `options`): the runs of the shard in `options`.
std::vector<DrawResult> run_montecarlo(const aero::Model& model, const FlightSetup& setup,
                                       const MonteCarloOptions& options,
                                       const MonteCarloFlight& flight = {});

}  // namespace sitfly::validation
