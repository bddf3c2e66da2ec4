// The flight of an identified jumper: one request, one builder. Every command that flies
// a jumper (simulate, validate and its Monte Carlo draws, sweep, the log comparison,
// export's JSBSim aircraft) fills a FlightRequest and calls build_flight(); nothing else
// constructs the Dynamics of an identified jumper.
//
// A FlightRequest says what is flown, as values:
//  - the jumper (JumperRequest): exit mass, stature, segment table and rig, a pose (by
//    name, by file, or as joint angles) or a pose schedule (limbs moving in flight);
//  - the aerodynamics (AeroRequest): the identified models (several: a configuration
//    schedule blends them), the rate model, the lateral-at-zero-beta rule and explicit
//    derivatives (IdentifiedAero::Options), the drag rise with Mach, a factor f on all
//    six coefficients;
//  - the environment (EnvironmentRequest): the Earth model and gravity, the drop point,
//    the atmosphere (US 1976, ISA + dT, or any), the wind profile (scaled and turned);
//  - the initial conditions, the stop altitudes and the mode.
// A Monte Carlo draw is a request with perturbed fields (validation/jumper_inputs.hpp).
//
// The default jumper (JumperRequest{}) is the paper's test case: 70 kg exit mass (body +
// rig), the paper's segment table, an 8 kg rig, the model's pose, and the stature of the
// full-scale body the tunnel model stands for, the model's full_scale_length_m (the
// length the identified coefficients are scaled with, S (L/h)^2: a jumper of another
// stature is a different body, given explicitly).
//
// Reading the pose (or pose-schedule) file is the builder's only I/O; the models and the
// wind come in as values.
#pragma once

#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aero/model.hpp"
#include "atmosphere/atmosphere.hpp"
#include "atmosphere/wind.hpp"
#include "body/body.hpp"
#include "common/error.hpp"
#include "common/json.hpp"
#include "simulation/compressibility.hpp"
#include "simulation/identified_aero.hpp"
#include "simulation/simulate.hpp"

namespace sitfly::simulation {

/// The jumper flown (header, "The default jumper").
struct JumperRequest {
  double mass_kg = 70.0;                                        ///< exit mass, body + rig
  double stature_m = std::numeric_limits<double>::quiet_NaN();  ///< L; NaN: the model's length
  body::Jumper::Options body;                                   ///< segment table, rig
  /// Pose name (a pose of pose_directory) or .toml file (a '/' or the extension:
  /// body::resolve_pose); empty: the first model's pose.
  std::string pose;
  /// The joint angles flown, when given (a Monte Carlo draw's pose); `pose` then only
  /// names it.
  std::optional<body::Pose> pose_angles;
  std::filesystem::path pose_schedule;   ///< limbs moving in flight (replaces the pose)
  std::filesystem::path pose_directory;  ///< empty: body::default_pose_directory()
};

/// The aerodynamics flown.
struct AeroRequest {
  /// At least one; the first is the configuration flown without a schedule, and its pose
  /// and full-scale length are the defaults.
  std::vector<aero::Model> models;
  /// What names the first model in messages (its file, or "configuration A").
  std::string model_source;
  /// Weights of the configurations in time (several models or a schedule: BlendedAero).
  std::optional<ConfigurationSchedule> schedule;
  /// Reference area and length, explicit derivatives, the lateral-at-zero-beta rule;
  /// stature_m, body and p_RoCm_B_m are set by the builder.
  IdentifiedAero::Options identified;
  /// The rate and sideslip loads: the body's cross-flow model in the flown pose, or the
  /// linear estimates.
  RateModel rate_model = RateModel::kBody;
  /// Drag rise with Mach over each configuration (compressibility.hpp); kNone: none.
  Compressibility compressibility = Compressibility::kNone;
  /// Factor f on every load (the same as on all six coefficients: M_Ro = M_Mrc + r x F
  /// scales with F): the model-to-full-scale factor of validation/jumper_inputs.hpp.
  double coefficient_scale = 1.0;
};

/// The Earth, the air and the wind.
struct EnvironmentRequest {
  EarthModel earth = EarthModel::kFlat;
  /// nullopt: default_gravity(earth).
  std::optional<GravityModel> gravity;
  double latitude_rad = 0.0;   ///< geodetic, of the drop point (dynamics.hpp, Environment)
  double longitude_rad = 0.0;  ///< of the drop point
  /// Null: the US 1976 standard, offset by temperature_offset_K when that is not 0.
  std::shared_ptr<const atmosphere::Atmosphere> atmosphere;
  /// dT of the ISA + dT day (atmosphere::OffsetAtmosphere); only with the standard.
  double temperature_offset_K = 0.0;
  atmosphere::WindProfile wind;  ///< empty: calm
  /// The profile flown is atmosphere::transformed_wind(wind, wind_scale, wind_direction_rad).
  double wind_scale = 1.0;
  double wind_direction_rad = 0.0;
};

/// Inverse-square over the flat Earth, J2 over the round one (earth.hpp).
GravityModel default_gravity(EarthModel earth);

/// The environment of `request` flown in `mode`. Throws sitfly::Error for a request that
/// cannot be flown: J2 gravity over the flat Earth, the longitudinal mode over the
/// rotating Earth (the motion does not stay in a vertical plane there), a temperature
/// offset with an atmosphere other than the standard.
Environment make_environment(const EnvironmentRequest& request, Mode mode);

/// What is flown: the jumper, the aerodynamics, the environment, the initial state, the
/// stops and the mode.
struct FlightRequest {
  JumperRequest jumper;
  AeroRequest aero;
  EnvironmentRequest environment;
  InitialConditions initial;
  double open_altitude_m = 0.0;    ///< stop ("open") when Ro falls through it, if > ground
  double ground_altitude_m = 0.0;  ///< stop ("ground") when Ro reaches it
  Mode mode = Mode::kFull6Dof;
};

/// The initial velocity of Ro over the ground of a throw (NED, m/s): `speed_mps`
/// horizontal along the heading `heading_rad` (the ZYX psi of the initial attitude).
Eigen::Vector3d throw_velocity_W_mps(double speed_mps, double heading_rad);

/// The stature flown: the request's, or the first model's full_scale_length_m. Throws
/// sitfly::Error when the request has no model.
double stature_m(const FlightRequest& request);

/// `request` with the stature and the pose resolved to values (stature_m set, the
/// pose's joint angles in pose_angles and its name in pose), the form a Monte Carlo
/// draws around. Throws as build_flight; and when the request flies a pose schedule
/// (there is then no one pose to resolve).
FlightRequest with_resolved_jumper(const FlightRequest& request);

/// "TIME:CONF,TIME:CONF,...": knots naming configurations of `models`. Throws
/// sitfly::Error (naming --schedule) for an item that is not TIME:CONFIGURATION or a
/// configuration that is not among the models.
ConfigurationSchedule parse_configuration_schedule(std::string_view text,
                                                   const std::vector<aero::Model>& models);

/// The request as JSON (the provenance of what was flown): always the exit mass, the
/// stature flown, the pose argument, the drop and ground altitudes, the rate model and the
/// mode; every other choice only where it differs from FlightRequest{}'s (so a default
/// request reads the same whatever the struct gains). A given atmosphere other than the
/// standard is written as its kind only ("given").
Json request_json(const FlightRequest& request);

/// The flight built.
struct JumperFlight {
  Scenario scenario;
  double stature_m = 0.0;                      ///< flown
  std::optional<body::Pose> pose;              ///< the fixed pose (none with a pose schedule)
  std::shared_ptr<const body::Jumper> jumper;  ///< the body, unposed
  body::MassProperties mass;                   ///< at t = 0, as built (not symmetrised)
  /// The identified aerodynamics of the first model as flown (before the drag rise and
  /// the factor f): its derivatives and trim are what `sitfly export` writes.
  std::shared_ptr<const IdentifiedAero> identified;
  std::filesystem::path mass_input_file;  ///< the pose or pose-schedule file read (empty:
                                          ///< the pose came as joint angles)
  /// Findings about the request (schedule_without_pose_schedule, rate_model_strip), for
  /// the flight's log.
  std::vector<Diagnostic> diagnostics;
};

/// Build the flight. Throws sitfly::Error: no model, a model without a pose and none
/// given, an unknown or malformed pose, an unphysical jumper, a model without Cx/Cz, an
/// environment make_environment refuses.
///
/// Schedules that disagree: a configuration schedule (several models) changes the
/// aerodynamics only; the mass geometry is the pose (or pose schedule) given. When the
/// blended configurations name different poses and no pose schedule is given, the
/// inertia and the centre of mass stay those of one pose while the loads move to
/// another's: the flight goes on, with the diagnostic schedule_without_pose_schedule
/// naming the configurations, their poses and the one flown.
JumperFlight build_flight(const FlightRequest& request);

}  // namespace sitfly::simulation
