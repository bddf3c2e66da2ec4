// The flight of an identified jumper, built from its parts: the one builder behind
// `sitfly simulate` and `sitfly validate` (and Monte Carlo through validate).
//
// From identified models (aero::Model, one per configuration), a jumper (mass,
// stature, segment table, rig), a pose (or a pose schedule: limbs moving in flight),
// the air and the initial state, build_jumper_flight() makes the simulation Scenario:
// IdentifiedAero adapters at the jumper's scale (blended by a configuration schedule
// when there are several), the mass model of sitfly body, the Dynamics. Reading the
// pose files is the only I/O; the models and the wind come in as values.
#pragma once

#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aero/model.hpp"
#include "body/body.hpp"
#include "common/error.hpp"
#include "simulation/compressibility.hpp"
#include "simulation/identified_aero.hpp"
#include "simulation/simulate.hpp"

namespace sitfly::simulation {

struct JumperFlightSetup {
  /// At least one; the first is the configuration flown without a schedule, and its
  /// pose and full-scale length are the defaults.
  std::vector<aero::Model> models;
  /// What names the first model in messages (its file, or "configuration A").
  std::string model_source;
  /// Weights of the configurations in time (several models or a schedule: BlendedAero).
  std::optional<ConfigurationSchedule> schedule;
  IdentifiedAero::Options aero;  ///< stature_m is set from stature_m below
  /// The rate and sideslip loads: the body's cross-flow model in the flown pose (its
  /// body and CoM fill aero.body and aero.p_RoCm_B_m), or the linear estimates.
  RateModel rate_model = RateModel::kBody;
  /// Drag rise with Mach over each configuration (compressibility.hpp); kNone: none.
  Compressibility compressibility = Compressibility::kNone;
  double mass_kg = 70.0;                                        ///< exit mass, body + rig
  double stature_m = std::numeric_limits<double>::quiet_NaN();  ///< NaN: the model's length
  body::Jumper::Options jumper;                                 ///< segment table, rig
  std::string pose;  ///< pose name or .toml file (a '/' or the extension); empty: the model's
  std::filesystem::path pose_schedule;   ///< limbs moving in flight (replaces pose)
  std::filesystem::path pose_directory;  ///< empty: body::default_pose_directory()
  Environment environment;
  Mode mode = Mode::kFull6Dof;
  InitialConditions initial;
  double open_altitude_m = 0.0;
  double ground_altitude_m = 0.0;
};

struct JumperFlight {
  Scenario scenario;
  double stature_m = 0.0;
  std::optional<body::Pose> pose;         ///< the fixed pose (none with a pose schedule)
  body::MassProperties mass;              ///< at t = 0, as built (not symmetrised)
  std::filesystem::path mass_input_file;  ///< the pose or pose-schedule file read
  /// Findings about the setup (schedule_without_pose_schedule), for the flight's log.
  std::vector<Diagnostic> diagnostics;
};

/// `options` flying the body's cross-flow model of `jumper` in the joint angles
/// `angles_rad`, its derivatives taken at the static trim about the centre of mass
/// p_RoCm_B_m (identified_aero.hpp, "Body model"): what build_jumper_flight flies with
/// RateModel::kBody and a fixed pose, and what `sitfly export` linearises.
IdentifiedAero::Options with_body_rate_model(IdentifiedAero::Options options,
                                             const body::Jumper& jumper,
                                             const body::JointVector& angles_rad,
                                             const Eigen::Vector3d& p_RoCm_B_m);

/// The identified aerodynamics of `model` at the scale of a jumper of stature_m
/// (options.stature_m is replaced), with the drag rise of `compressibility` acting at
/// its MRC: what build_jumper_flight flies.
std::shared_ptr<const AeroModel> make_identified_aero(
    const aero::Model& model, IdentifiedAero::Options options, double stature_m,
    Compressibility compressibility = Compressibility::kNone);

/// Build the flight. Throws sitfly::Error: no model, a model without a pose and none
/// given, an unknown or malformed pose, an unphysical jumper, a model without Cx/Cz.
///
/// Schedules that disagree: a configuration schedule (several models) changes the
/// aerodynamics only; the mass geometry is the pose (or pose schedule) given. When the
/// blended configurations name different poses and no pose schedule is given, the
/// inertia and the centre of mass stay those of one pose while the loads move to
/// another's: the flight goes on, with the diagnostic schedule_without_pose_schedule
/// naming the configurations, their poses and the one flown.
JumperFlight build_jumper_flight(const JumperFlightSetup& setup);

}  // namespace sitfly::simulation
