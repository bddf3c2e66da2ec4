// The flight of one Monte Carlo draw: the drawn request (jumper_inputs.hpp: a
// simulation::FlightRequest with perturbed fields) flown by simulation::build_flight in
// the vertical plane from the drop, as validate's agreement table flies it (validate.hpp,
// step 3; vertical_plane()), no trajectory kept.
//
// The drawn fields: the models (the fit), the exit mass and stature (the body of
// docs/body.md; the identified aerodynamics at the drawn stature, S (L/h)^2, L), the
// joint angles, the model-to-full-scale factor f on every load, the temperature offset
// of the ISA + dT day (atmosphere::OffsetAtmosphere) and the wind profile's scale and
// direction; everything else is the request validate flies (segment table, rig, Earth,
// gravity, drag rise with Mach, rate model, lateral rule, derivatives, ...).
//
// Numerics (MonteCarloNumerics): by default Dormand-Prince 5(4) at relative and
// absolute tolerance 1e-6, events to 1e-7 s, not validate's RK4 at 2 ms: the per-draw
// outputs then differ from RK4's by under 1e-6 relative (docs/validation.md, "Speed"),
// three orders of magnitude below the spread of the fit-only interval, at about a
// twelfth of the cost.
#pragma once

#include <vector>

#include "atmosphere/wind.hpp"
#include "simulation/flight_request.hpp"
#include "simulation/simulate.hpp"
#include "uncertainty/jumper_inputs.hpp"
#include "uncertainty/montecarlo.hpp"
#include "validation/validate.hpp"

namespace sitfly::uncertainty {

struct MonteCarloNumerics {
  simulation::Integrator integrator = simulation::Integrator::kDormandPrince;
  double tolerance = 1e-6;  ///< Dormand-Prince relative and absolute tolerance
  double step_s = 2e-3;     ///< RK4 step (and Dormand-Prince's first trial step)
};
std::string describe(const MonteCarloNumerics& numerics);

/// The numerics and the flight of the Monte Carlo as JSON (joined to the provenance of
/// its outputs, so shards flown differently do not merge): numerics, wind knots, the
/// compressibility only when it is not `none`, the rate model.
Json montecarlo_flight_json(const simulation::FlightRequest& request,
                            const MonteCarloNumerics& numerics);

/// Fly one drawn request (vertical_plane of it) and report the airspeeds at
/// `altitudes_m`, the fall time and the drift. Throws sitfly::Error for an impossible
/// jumper (a drawn mass or stature that is not positive: the run is then a failed draw).
DrawMetrics fly_draw(const simulation::FlightRequest& draw, const MonteCarloNumerics& numerics,
                     const std::vector<double>& altitudes_m);

/// `setup`'s request flying `model` as its first configuration (replacing the request's
/// first model, if any), with the stature and pose resolved (with_resolved_jumper): what
/// the Monte Carlo draws around. Throws sitfly::Error as simulation::build_flight.
simulation::FlightRequest nominal_request(const aero::Model& model,
                                          const validation::FlightSetup& setup);

/// `inputs` without the wind inputs when `wind` is calm (empty): they would change
/// nothing and cost two Sobol samples each.
InputSet drawable_inputs(const InputSet& inputs, const atmosphere::WindProfile& wind);

/// Monte Carlo of `model` flown as `setup`'s request with `numerics`, the speeds at
/// `options.altitudes_m`: the runs of the shard in `options`.
std::vector<DrawResult> run_montecarlo(const aero::Model& model,
                                       const validation::FlightSetup& setup,
                                       const MonteCarloOptions& options,
                                       const MonteCarloNumerics& numerics = {});

}  // namespace sitfly::uncertainty
