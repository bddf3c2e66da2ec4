// The whole analysis of one log (analysis.cpp): density, events, the climb's and the
// canopy's circling winds, the freefall's phases, the fit over the steady phase with the
// attitude where there is one, and the air data with the identified wind.
#pragma once

#include <optional>
#include <vector>

#include "common/error.hpp"
#include "jumplog/air_data.hpp"
#include "jumplog/attitude.hpp"
#include "jumplog/events.hpp"
#include "jumplog/fit.hpp"
#include "jumplog/phases.hpp"
#include "jumplog/reader.hpp"
#include "jumplog/wind_circling.hpp"

namespace sitfly::jumplog {

struct AnalysisOptions {
  EventOptions events;
  FitOptions fit;
  bool use_baro = true;           ///< density from BARO when the log has it
  std::optional<double> mass_kg;  ///< areas in m^2 (else per kg only)
  /// The fit window: [exit + this, deployment - fit_end_before_deployment_s].
  double fit_start_after_exit_s = 2.0;
  double fit_end_before_deployment_s = 1.0;
  /// With $IMU and $MAG rows: the lift from the unit's attitude (header).
  bool lift_from_attitude = true;
  AttitudeOptions attitude;
  /// The climb's and the canopy's winds (wind_circling.hpp), held at the freefall fit's
  /// knots where they determine the wind.
  CirclingOptions circling;
  bool wind_from_climb_and_canopy = true;
  /// The freefall's phases (phases.hpp): the fit over the steady one.
  PhaseOptions phases;
  bool fit_steady_phase_only = true;
};

struct Analysis {
  Track track;
  DensitySource density_source = DensitySource::kUs1976;
  double pressure_ratio = 1.0;  ///< p_BARO / p_1976 of the day (densities())
  std::vector<double> rho_kgm3;
  Events events;
  std::optional<FitResult> fit;  ///< when there is a jump (ok or not)
  /// The attitude over the fit window (with $IMU and $MAG rows and lift_from_attitude).
  std::optional<LiftReference> attitude;
  std::vector<AirSample> air;  ///< with the identified wind (none: calm air)
  /// The climb's and the canopy's circling winds (when there is a jump).
  std::vector<CirclingProfile> circling;
  Phases phases;  ///< of the freefall (when there is a jump)
  std::optional<double> mass_kg;
  std::vector<Diagnostic> diagnostics;  ///< the reader's, then the analysis'
};

/// Density, events, the fit over the freefall and the air data with its wind.
Analysis analyse(Track track, const AnalysisOptions& options = {});

/// What a fit's outcome tells the user (analyse adds them to its diagnostics):
/// fit_iteration_limit when an attempt stopped at `max_iterations`, lift_held when the
/// lift was held at 0 for another reason (rank deficient, not converged), fit_failed
/// when no attempt gave a fit. `source` names the log.
std::vector<Diagnostic> fit_diagnostics(const FitResult& fit, const std::string& source,
                                        int max_iterations);

}  // namespace sitfly::jumplog
