// The JSBSim aircraft of the flight `sitfly simulate` would fly (`sitfly export MODEL_JSON
// --format jsbsim-aircraft -o DIR [flight options]`, docs/jsbsim.md): the request built
// through simulation::build_flight (simulation/flight_request.hpp), and the aircraft
// (export/jsbsim_aircraft.hpp) given what that flight flies: its body and pose (the mass
// balance), the lateral-at-zero-beta decisions (aero/lateral.hpp, simulator_aero_options),
// the derivatives the simulator flies (the body model's linearised at the static trim about
// the CoM by default, or the strip estimates, either overridden by an explicit value:
// simulation::IdentifiedAero::derivatives()), the drop and the initial trim pitch it would
// start from (simulation::static_trim_alpha_rad).
#pragma once

#include "export/jsbsim_aircraft.hpp"
#include "simulation/flight_request.hpp"

namespace sitfly::exporting {

/// The aircraft of `flight` (its first model is the one exported). `options` gives the
/// name, the tables' step and the script's numerics; its pose_source, aero,
/// derivatives_source, drop and ground altitudes, theta_rad and heading_deg are set here
/// from the flight. Throws sitfly::Error as build_flight and jsbsim_aircraft do.
JsbsimAircraft jsbsim_aircraft_of_flight(const simulation::FlightRequest& flight,
                                         JsbsimAircraftOptions options);

}  // namespace sitfly::exporting
