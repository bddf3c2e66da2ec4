// Trim and initial state of a flight: the static trim about the centre of mass, and the
// initial State of a scenario (the pitch resolved to trim when not given; flat or round
// Earth).
#pragma once

#include "simulation/simulate.hpp"

namespace sitfly::simulation {

/// Static trim about the centre of mass: the alpha (beta = 0, no rotation) where the
/// aerodynamic pitching moment about the CoM vanishes with a restoring slope, searched
/// in the model's alpha range (then in [-180, 180] deg). NaN when there is none.
double static_trim_alpha_rad(const AeroModel& aero, const body::MassState& mass);

/// The initial State of a scenario (the pitch resolved to trim when NaN; in longitudinal
/// mode phi = 0 and the velocity is projected onto the vertical plane of psi).
State initial_state(const Scenario& scenario, double* theta_used_rad = nullptr);

/// initial_state() given the static trim at t = 0, trim_alpha_rad (simulate() needs it
/// for the summary too: one search, not two).
State initial_state_at_trim(const Scenario& scenario, double trim_alpha_rad,
                            double* theta_used_rad);

}  // namespace sitfly::simulation
