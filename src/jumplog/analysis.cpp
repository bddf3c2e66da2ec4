// The whole analysis of a log: density, events, the output-error fit over the freefall,
// and the air data with the identified wind (analysis.hpp).
#include <fmt/format.h>

#include "common/number_format.hpp"
#include "jumplog/air_data.hpp"
#include "jumplog/analysis.hpp"
#include "jumplog/attitude.hpp"
#include "jumplog/events.hpp"
#include "jumplog/fit.hpp"
#include "jumplog/phases.hpp"
#include "jumplog/wind_circling.hpp"

namespace sitfly::jumplog {

std::vector<Diagnostic> fit_diagnostics(const FitResult& fit, const std::string& source,
                                        int max_iterations) {
  std::vector<Diagnostic> out;
  const double t0 = fit.t_start_s, t1 = fit.t_end_s;
  if (fit.iteration_limit_reached) {
    out.push_back({source, 0, "", "fit_iteration_limit",
                   fmt::format("flight identification over [{}, {}] s: Ceres stopped at the {}-"
                               "iteration limit ({})",
                               format_double(t0, 5), format_double(t1, 5), max_iterations,
                               fit.ok ? "with the lift free: the lift was then held at 0"
                                      : "also with the lift held at 0: no fit")});
  }
  // Once: an iteration limit with the lift free is the fit_iteration_limit above.
  if (fit.ok && !fit.lift_identified && fit.lift_held_reason.rfind("iteration_limit", 0) != 0) {
    out.push_back({source, 0, "", "lift_held",
                   fmt::format("flight identification: the lift area held at 0 ({}); the drag "
                               "area and its u are conditional on no lift",
                               fit.lift_held_reason)});
  }
  if (!fit.ok) {
    out.push_back({source, 0, "", "fit_failed",
                   fmt::format("flight identification over [{}, {}] s: {}", format_double(t0, 5),
                               format_double(t1, 5), fit.message)});
  }
  return out;
}

Analysis analyse(Track track, const AnalysisOptions& options) {
  Analysis a;
  a.mass_kg = options.mass_kg;
  a.density_source = options.use_baro && barometric_pressure_ratio(track) ? DensitySource::kBaro
                                                                          : DensitySource::kUs1976;
  a.rho_kgm3 = densities(track, a.density_source, &a.pressure_ratio);
  a.diagnostics = track.diagnostics;
  long outside = 0;
  long first_outside = 0;
  for (std::size_t i = 0; i < a.rho_kgm3.size(); ++i) {
    if (!std::isfinite(a.rho_kgm3[i])) {
      first_outside = outside++ == 0 ? track.samples[i].line : first_outside;
    }
  }
  if (outside > 0) {
    a.diagnostics.push_back(
        {track.source, first_outside, "", "outside_atmosphere",
         fmt::format("{} sample(s) with hMSL outside US 1976's [-5, 86] km (first here): no "
                     "density, left out of events and fits",
                     outside)});
  }
  a.events = find_events(track, a.rho_kgm3, options.events);
  WindKnots wind;
  if (a.events.jump) {
    double t0 = a.events.exit.t_s + options.fit_start_after_exit_s;
    double t1 = a.events.deployment.t_s - options.fit_end_before_deployment_s;
    FitOptions fit_options = options.fit;
    if (options.wind_from_climb_and_canopy) {
      for (const auto flight : {CirclingFlight::kClimb, CirclingFlight::kCanopy}) {
        a.circling.push_back(circling_wind(track, a.rho_kgm3, a.events, flight, options.circling));
      }
      fit_options.known_wind = [profiles = a.circling](double h) {
        return combined_wind(profiles, h);
      };
    }
    // The phases from the per-sample areas with the climb's and canopy's wind (calm air
    // where they give none); the fit over the steady one.
    const WindKnots known =
        circling_knots(a.circling, a.events.deployment.altitude_m, a.events.exit.altitude_m);
    const std::vector<AirSample> first =
        air_data(track, a.rho_kgm3, known, options.events.smoothing_half_window_s);
    a.phases =
        find_phases(track, first, a.events, t0, t1, known.altitude_m.size() > 1, options.phases);
    // The attitude over the whole freefall window (its rules judge the unit's turns there);
    // its reference is per sample, so it serves the steady phase's fit as well.
    const double t0_freefall = t0, t1_freefall = t1;
    std::vector<Eigen::Vector3d> reference;
    if (options.lift_from_attitude && !track.imu.empty() && !track.mag.empty()) {
      a.attitude = lift_reference(track, t0_freefall, t1_freefall, options.attitude);
      if (a.attitude->available) {
        reference = a.attitude->r_W;
      } else {
        a.diagnostics.push_back(
            {track.source, 0, "", "no_attitude",
             "the lift is taken in the vertical plane of the airspeed: " + a.attitude->statement});
      }
    }
    if (const Phase* steady = a.phases.steady(); steady && options.fit_steady_phase_only) {
      t0 = steady->t_start_s;
      t1 = steady->t_end_s;
    }
    a.fit = fit_flight(track, a.rho_kgm3, t0, t1, fit_options, reference);
    for (Diagnostic& d : fit_diagnostics(*a.fit, track.source, options.fit.max_iterations)) {
      a.diagnostics.push_back(std::move(d));
    }
    if (a.fit->ok) {
      wind = a.fit->wind;
    }
  }
  a.air = air_data(track, a.rho_kgm3, wind, options.events.smoothing_half_window_s);
  a.track = std::move(track);
  return a;
}

}  // namespace sitfly::jumplog
