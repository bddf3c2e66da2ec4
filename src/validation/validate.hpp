// `sitfly validate`: does the identified model fly the way it says it should?
//
// For one identified configuration (aero::Model) flown as a simulation::FlightRequest
// (flight_request.hpp: the jumper, the aerodynamic choices, the environment, the drop):
//
//  1. Identification consistency: the products the identification recorded must be what
//     the model's own curves give. (a) The stored trim (model.trim, about the MRC) must
//     be a root of the model's Cm(alpha) (within `trim_record_deg`, and the stored slope
//     must match the curve's); (b) when the tabulated model
//     (`<configuration>.csv` from identify/export: alpha_deg and coefficient columns) is
//     given, every tabulated value must equal the model at that alpha within
//     `table_abs`. A model or table altered after fitting fails here.
//  2. Quasi-steady prediction from the model alone (quasi_steady.hpp): trim about the
//     jumper's CoM, C_R, v_t(h), glide angle, fall time and drift.
//  3. The 6-DOF flight of the request (by default from rest, identified aerodynamics at
//     full scale, US 1976 atmosphere, calm air, flat Earth), twice: in the request's
//     mode (full 6-DOF by default: trajectory.csv, summary.json, the report's figures)
//     and in the vertical plane (the simulator's longitudinal mode; over the rotating
//     Earth, where no vertical plane holds the motion, the 6-DOF: vertical_plane()). The tunnel
//     swept alpha at beta = 0 only, so the lateral derivatives the full 6-DOF flies are estimates
//     (simulation/identified_aero.hpp) and its heading wanders (the lift turns with it, which
//     shortens the straight-line drift); the agreement table therefore checks the identified
//     (longitudinal) model on the longitudinal run.
//  4. The agreement table, identified vs simulated, each line with its stated tolerance
//     and a verdict: speed at each table altitude and fall time and drift (longitudinal
//     6-DOF vs the point-mass fall from rest at trim, relative), mean angle of attack
//     over the last 5 s vs the trim alpha (absolute). The point-mass fall is in calm
//     air from rest in the request's atmosphere: a request with a wind or an initial
//     speed moves the 6-DOF's drift away from it, and the drift check says so.
//  5. Stability of the steady fall (stability.hpp).
//
// The verdict is "pass" only when every check passes; the CLI exits non-zero otherwise.
// The Monte Carlo over the identification covariance and the jumper is the uncertainty
// stage's (uncertainty/montecarlo.hpp; uncertainty/montecarlo_flight.hpp flies each draw
// as step 3's longitudinal run, vertical_plane()).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aero/model.hpp"
#include "body/body.hpp"
#include "common/csv_table.hpp"
#include "common/error.hpp"
#include "common/json.hpp"
#include "simulation/flight_request.hpp"
#include "simulation/simulate.hpp"
#include "validation/quasi_steady.hpp"
#include "validation/stability.hpp"

namespace sitfly::validation {

/// Numerics of validate's flights: RK4 at 2 ms (docs/validation.md, "Speed": within 1e-6
/// of the converged outputs), trajectory every 0.1 s, Mach 0.6 reported.
simulation::Options validation_numerics();

/// What validate flies: the request of `sitfly simulate` (jumper, aerodynamic choices,
/// environment, drop, stops, mode; its first model is replaced by the model validated,
/// `flying`) and the numerics.
struct FlightSetup {
  simulation::FlightRequest request;
  simulation::Options numerics = validation_numerics();
};

/// Airspeed of a flight where Ro passed `altitude_m` (Summary::speed_at), NaN if absent.
double airspeed_at_altitude_mps(const simulation::Summary& summary, double altitude_m);

/// `request` as the agreement table (and each Monte Carlo draw) flies it: in the vertical plane
/// (Mode::kLongitudinal) over the flat Earth; over the rotating Earth, where no vertical
/// plane holds the motion, in the full 6-DOF.
simulation::FlightRequest vertical_plane(simulation::FlightRequest request);

/// `request` flying `model` as its first configuration (replacing the first model, or
/// the only one when the request has none).
simulation::FlightRequest flying(const aero::Model& model, simulation::FlightRequest request);

/// Tolerances of the agreement table (defaults and why: docs/validation.md).
struct Tolerances {
  double speed_rel = 0.02;        ///< 6-DOF airspeed vs v_t(h)
  double fall_time_rel = 0.02;    ///< 6-DOF vs point-mass fall time
  double drift_rel = 0.10;        ///< 6-DOF vs point-mass drift
  double trim_alpha_deg = 1.0;    ///< mean alpha (last 5 s) vs quasi-steady trim
  double trim_record_deg = 0.01;  ///< stored trim alpha vs the root of the model's Cm
  double trim_slope_rel = 0.02;   ///< stored dCm/dalpha vs the curve's
  double table_abs = 1e-9;        ///< tabulated coefficient vs model
};

struct ValidateOptions {
  FlightSetup flight;
  Tolerances tolerances;
  QuasiSteadyOptions quasi_steady;
  StabilityOptions stability;
  std::filesystem::path table_csv;  ///< tabulated model to check (empty: none)
};

/// One line of the agreement table.
struct Check {
  std::string name;
  std::string unit;
  double identified = 0.0;
  double simulated = 0.0;
  double deviation = 0.0;  ///< relative (simulated/identified - 1) or absolute
  double tolerance = 0.0;
  std::string tolerance_kind;  ///< "relative" or "absolute"
  bool pass = false;
  std::string note;
};

/// A jumper ready to fly: mass properties, dynamics, scenario and integrator options.
struct Flight {
  std::string pose;  ///< the pose flown, or the pose-schedule file
  double stature_m = 0.0;
  body::MassProperties mass;
  FlightCase flight_case;
  simulation::Scenario scenario;
  simulation::Options options;
};

/// Build the flight of `model` for `setup`. Throws sitfly::Error (unknown pose, bad
/// mass, model without Cx/Cz).
Flight make_flight(const aero::Model& model, const FlightSetup& setup);

struct ValidationResult {
  Flight flight;
  QuasiSteadyResult quasi_steady;
  simulation::Result simulation;               ///< in the request's mode (trajectory.csv)
  simulation::Result longitudinal_simulation;  ///< vertical plane: the checks fly this
  StabilityResult stability;
  std::vector<Check> checks;
  bool pass = false;
  std::vector<Diagnostic> diagnostics;
};

/// Steps 1-5 of the header.
ValidationResult validate(const aero::Model& model, const ValidateOptions& options);

/// The checks of step 1 alone (exposed for tests).
std::vector<Check> consistency_checks(const aero::Model& model, const Tolerances& tolerances,
                                      const CsvTable* table);

/// The settings of a FlightSetup flying `model` as JSON (provenance of every validation
/// output): the jumper, the drop and the numerics, and every other choice of the request
/// that is not its default.
Json flight_setup_json(const aero::Model& model, const FlightSetup& setup);

/// Provenance of validate's outputs: tool, version, the model (and table) with their
/// SHA-256 named relative to `out_dir` (so outputs do not depend on where the tree is),
/// and the flight settings. Nothing that depends on threads or shards.
Json validation_provenance(const aero::Model& model, const std::filesystem::path& model_file,
                           const std::filesystem::path& table_file,
                           const std::filesystem::path& out_dir, const FlightSetup& setup);

/// validation.json (keys in docs/validation.md).
Json validation_json(const aero::Model& model, const ValidationResult& result,
                     const ValidateOptions& options, const Json& provenance);

/// Write DIR/validation.json, DIR/trajectory.csv and DIR/summary.json (one OutputSet).
void write_validation(const std::filesystem::path& dir, const aero::Model& model,
                      const ValidationResult& result, const ValidateOptions& options,
                      const Json& provenance);

}  // namespace sitfly::validation
