#include "export/jsbsim_flight.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "common/data_directory.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "simulation/identified_aero.hpp"
#include "simulation/simulate.hpp"
#include "simulation/trim.hpp"

namespace sitfly::exporting {
namespace {

/// Where the derivatives written come from (the fileheader's note).
std::string derivatives_source(const simulation::FlightRequest& request,
                               const simulation::IdentifiedAero& flown) {
  std::string overridden;
  for (const auto& [key, v] : aero::named(request.aero.identified.derivatives)) {
    if (!std::isnan(v)) {
      overridden += (overridden.empty() ? "" : ", ") + std::string(key);
    }
  }
  return fmt::format("{} alpha = {} deg",
                     request.aero.rate_model == simulation::RateModel::kBody
                         ? "the body's segment cross-flow model (sitfly --rate-model body) "
                           "linearised at the static trim about the CoM,"
                         : "the strip and axisymmetric estimates (sitfly --rate-model strip) at",
                     format_double(rad_to_deg(flown.derivative_alpha_rad()), 6)) +
         (overridden.empty() ? "" : "; given explicitly: " + overridden);
}

}  // namespace

JsbsimAircraft jsbsim_aircraft_of_flight(const simulation::FlightRequest& request,
                                         JsbsimAircraftOptions o) {
  if (request.aero.models.empty()) {
    throw Error("a JSBSim aircraft needs an identified model");
  }
  if (!request.jumper.pose_schedule.empty()) {
    throw Error(
        fmt::format("{}: a JSBSim aircraft flies one pose (its mass balance is frozen), "
                    "not a pose schedule",
                    request.jumper.pose_schedule.string()));
  }
  const aero::Model& model = request.aero.models.front();
  const simulation::JumperFlight flight = simulation::build_flight(request);
  const std::string& pose_arg = request.jumper.pose.empty() ? model.pose : request.jumper.pose;
  o.pose_source = names_a_file(pose_arg, ".toml") ? pose_arg : "data/poses/" + pose_arg + ".toml";
  o.drop_altitude_m = request.initial.altitude_m;
  o.ground_altitude_m = request.ground_altitude_m;
  o.heading_deg = rad_to_deg(request.initial.psi_rad);
  o.aero = simulator_aero_options(model, request.aero.identified.lateral_at_zero_beta);
  const simulation::IdentifiedAero& flown = *flight.identified;
  o.aero.derivatives = flown.derivatives();
  o.derivatives_source = derivatives_source(request, flown);
  if (std::isnan(request.initial.theta_rad)) {
    body::MassState ms;
    ms.properties = flight.mass;
    const double trim = simulation::static_trim_alpha_rad(flown, ms);
    o.theta_rad = (std::isnan(trim) ? 0.0 : trim) - 0.5 * kPi;  // simulate.hpp's default
  } else {
    o.theta_rad = request.initial.theta_rad;
  }
  return jsbsim_aircraft(model, *flight.jumper, *flight.pose, o);
}

}  // namespace sitfly::exporting
