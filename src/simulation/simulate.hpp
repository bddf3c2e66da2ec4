// Fly the jumper: integrate the equations of motion (dynamics.hpp) from a drop to the
// opening altitude or the ground, with events found by root finding.
//
// A Scenario is the physical case (mass geometry, aerodynamics, air, initial state, the
// stop altitudes); Options are the numerics (integrator, steps, tolerances, outputs).
// simulate() returns a Result: status, the trajectory sampled every output interval,
// the events, and a Summary (fall time, drift, speeds, time outside the identified alpha
// range, lateral divergence). Writers for trajectory.csv and summary.json are in
// output.hpp, separate from the physics.
//
// Integrators:
//  - kRk4: classical fixed-step Runge-Kutta 4 (Hairer, Norsett & Wanner, "Solving ODEs I",
//    sec. II.1), step Options::step_s.
//  - kDormandPrince: adaptive Dormand-Prince 5(4) with FSAL (Dormand & Prince 1980;
//    Hairer I, sec. II.4 and II.5: error norm with atol + rtol |x|, step factor
//    0.9 err^(-1/5) limited to [0.2, 5]).
// After every accepted step the quaternion is renormalised (projection onto |q| = 1;
// the drift per step is O(h^5), the projection keeps it at round-off).
//
// Events (ground, opening altitude, the speed-report altitudes) are zero crossings of
// altitude(t) - level. Inside the step where the sign changes, the crossing time is
// found by a safeguarded secant (Illinois) iteration on tau -> altitude after ONE step
// of the same method of length tau from the step start (so the event state is as
// accurate as a step, not interpolated), to Options::event_time_tolerance_s. Output
// samples inside a step are made the same way.
//
// simulate() is reentrant (no global state): Monte Carlo may call it from several
// threads, each with its own Scenario (AeroModel and Atmosphere may be shared).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "simulation/dynamics.hpp"

namespace sitfly::simulation {

enum class Integrator { kRk4, kDormandPrince };
std::string_view name(Integrator integrator);  ///< "rk4", "dormand-prince"
std::string_view name(Mode mode);              ///< "6dof", "longitudinal"
/// "rk4", "dormand-prince" or its short name "dopri5"; nullopt for any other text.
std::optional<Integrator> integrator_from_name(std::string_view name);
/// "6dof" or "longitudinal"; nullopt for any other text.
std::optional<Mode> mode_from_name(std::string_view name);

/// Initial state of the jumper.
/// Initial state of the jumper. On the round Earth the position is the Environment's
/// latitude and longitude at altitude_m above the ellipsoid, and every quantity is
/// relative to the Earth and its local NED (the state itself is inertial, dynamics.hpp).
struct InitialConditions {
  double altitude_m = 2000.0;  ///< of Ro, geometric (round Earth: geodetic height)
  double north_m = 0.0;        ///< flat Earth only
  double east_m = 0.0;         ///< flat Earth only
  /// Velocity of Ro relative to the ground, NED, m/s (the paper's case: at rest).
  Eigen::Vector3d v_WRo_W_mps = Eigen::Vector3d::Zero();
  double phi_rad = 0.0;
  /// Pitch (ZYX, relative to NED). NaN (default) = trim attitude for a vertical fall:
  /// theta = alpha_trim - 90 deg, alpha_trim the static trim about the CoM
  /// (static_trim_alpha_rad).
  double theta_rad = std::numeric_limits<double>::quiet_NaN();
  double psi_rad = 0.0;
  /// Body rates relative to the ground (the Earth), rad/s.
  Eigen::Vector3d w_WB_B_radps = Eigen::Vector3d::Zero();
};

struct Scenario {
  std::shared_ptr<const Dynamics> dynamics;  ///< mass, aero, air, mode
  InitialConditions initial;
  double open_altitude_m = 0.0;    ///< stop ("open") when Ro falls through it, if > ground
  double ground_altitude_m = 0.0;  ///< stop ("ground") when Ro reaches it
};

struct Options {
  Integrator integrator = Integrator::kRk4;
  double step_s = 1e-3;              ///< RK4 step; first trial step of Dormand-Prince
  double relative_tolerance = 1e-9;  ///< Dormand-Prince
  double absolute_tolerance = 1e-9;  ///< Dormand-Prince
  double max_step_s = 0.5;           ///< Dormand-Prince
  double min_step_s = 1e-10;         ///< Dormand-Prince: below this the run fails
  double output_interval_s = 0.1;    ///< trajectory sampling; <= 0: every step
  double max_time_s = 600.0;         ///< stop with status kMaxTime
  /// The most a step may turn the body, |w| h (rad), at the step's start: beyond it the
  /// flight fails with the rule `rotation_unresolved`. RK4 is stable on a rotation only for
  /// |w| h < 2 sqrt(2) (its stability region on the imaginary axis; Hairer & Wanner,
  /// "Solving ODEs II", sec. IV.2, Fig. 2.1), and loses 0.6 % of the amplitude per step at
  /// 1 rad: a jumper spun up past it (a tumble the rate model feeds) is no longer integrated
  /// but amplified, to speeds of 1e6 m/s and altitudes of -500 km in a few steps.
  double max_rotation_per_step_rad = 1.0;
  double event_time_tolerance_s = 1e-10;
  double speed_report_interval_m = 250.0;  ///< speed_at table every this many metres
  /// Lateral divergence is reported at the first time |beta| exceeds this (airspeed
  /// above divergence_min_airspeed_mps).
  double divergence_beta_deg = 15.0;
  double divergence_min_airspeed_mps = 5.0;
  /// How long |beta| must stay below half the threshold for the motion to count as quiet
  /// (Divergence): longer than half a period of the body's oscillations (pitch 0.5 s;
  /// the sideslip of a jumper tumbled at release crosses zero every ~0.8 s), so that a
  /// sideslip passing through zero is not taken for a settled one.
  double divergence_quiet_s = 2.0;
  /// Time above this Mach number is reported (time_above_max_mach_s): the identified
  /// coefficients are low-speed data; 0.6 is a sphere's critical Mach (compressibility.hpp).
  double max_mach = 0.6;
  bool record_trajectory = true;
  /// The flight is meant to last max_time_s (a scenario's duration): ending there is
  /// Status::kOk with end event "duration", not kMaxTime.
  bool end_at_max_time = false;
  /// trajectory.csv with latitude, longitude and NED velocity columns (output.hpp); on
  /// the round Earth always.
  bool geodetic_trajectory = false;
};

struct Event {
  std::string name;  ///< "open", "ground", "altitude"
  double t_s = 0.0;
  double altitude_m = 0.0;
  double speed_mps = 0.0;  ///< |v_cm| relative to the ground
  double airspeed_mps = 0.0;
};

struct SpeedAtAltitude {
  double altitude_m = 0.0;
  double t_s = 0.0;
  double speed_mps = 0.0;           ///< |v_cm| relative to the ground
  double vertical_speed_mps = 0.0;  ///< downward component of v_cm
  double airspeed_mps = 0.0;
  double alpha_deg = 0.0;
};

/// Sideslip above the threshold (|beta| > Options::divergence_beta_deg at airspeed above
/// Options::divergence_min_airspeed_mps), told apart by cause. The motion is "quiet" once
/// |beta| has stayed below half the threshold for Options::divergence_quiet_s. Each
/// excursion above the threshold is classified when it begins:
///  - kInitialCondition: the flight has not been quiet since the start (released at rest
///    across a wind: beta = -90 deg at t = 0; thrown sideways or spinning): the motion of
///    the initial condition, nothing grew from a small sideslip. A start with |beta|
///    below half the threshold at the first monitored sample and no roll or yaw rate at
///    t = 0 (a release in calm air, in trim or pitched off it) counts as quiet at once:
///    a sideslip that appears later, even within divergence_quiet_s, grew or came with
///    the wind;
///  - kWindChange: after a quiet stretch the wind changed (a gust, a shear), and with the
///    wind of the last instant |beta| was below half the threshold the present motion
///    would have a sideslip below the threshold: the air moved, not the body;
///  - kGrowth: after a quiet stretch, with the wind unchanged: the sideslip grew in flight
///    (round-off, an asymmetry, an unstable lateral mode): the lateral divergence proper.
/// Excursions before the next quiet stretch keep the cause of the one that began them.
struct Divergence {
  enum class Cause { kNone, kInitialCondition, kWindChange, kGrowth };
  bool detected = false;                                  ///< any excursion
  double t_s = std::numeric_limits<double>::quiet_NaN();  ///< of the first excursion
  Cause cause = Cause::kNone;                             ///< of the first excursion
  bool growth_detected = false;                           ///< an excursion of kGrowth
  double growth_t_s = std::numeric_limits<double>::quiet_NaN();
  /// After a first excursion from the initial condition or the wind: the first time
  /// |beta| was back below the threshold (NaN: never).
  double settled_t_s = std::numeric_limits<double>::quiet_NaN();
  double max_abs_beta_deg = 0.0;
  double threshold_deg = 0.0;
  std::string statement;
};
std::string_view name(Divergence::Cause cause);  ///< "none", "initial_condition", ...

struct Summary {
  double fall_time_s = 0.0;
  double drift_m = 0.0;  ///< horizontal distance of Ro from the drop point at the end
  double drift_north_m = 0.0;
  double drift_east_m = 0.0;
  double max_speed_mps = 0.0;  ///< max |v_cm| relative to the ground
  double max_speed_time_s = 0.0;
  double max_speed_altitude_m = 0.0;
  double end_speed_mps = 0.0;
  double end_airspeed_mps = 0.0;
  double max_airspeed_mps = 0.0;
  double max_mach = 0.0;
  std::vector<SpeedAtAltitude> speed_at;
  double trim_alpha_deg = std::numeric_limits<double>::quiet_NaN();  ///< static, about CoM
  double initial_pitch_deg = 0.0;
  double mean_alpha_last_5s_deg = std::numeric_limits<double>::quiet_NaN();
  double time_outside_alpha_range_s = 0.0;
  /// Time with beta outside the model's identified sideslip range (AeroModel::beta_range_rad)
  double time_outside_beta_range_s = 0.0;
  double time_above_max_mach_s = 0.0;  ///< time with Mach > Options::max_mach
  Divergence lateral;
  long steps = 0;
  long rejected_steps = 0;
  long derivative_evaluations = 0;
  double max_quaternion_norm_error = 0.0;  ///< before each renormalisation
};

enum class Status {
  kOk,       ///< reached the opening altitude or the ground
  kMaxTime,  ///< stopped at Options::max_time_s
  kFailed,   ///< step size underflow, non-finite state, left the atmosphere, rotation unresolved
};
std::string_view name(Status status);

struct Result {
  Status status = Status::kOk;
  std::string message;
  std::string end_event;             ///< "open", "ground", "duration", "max_time" or "failed"
  bool geodetic_trajectory = false;  ///< the trajectory's columns (Options, output.hpp)
  std::vector<Sample> trajectory;    ///< every output interval, plus start and end
  std::vector<Event> events;
  Summary summary;
  std::vector<Diagnostic> diagnostics;
  double final_time_s = 0.0;
  State final_state;
};

/// Static trim about the centre of mass: the alpha (beta = 0, no rotation) where the
/// aerodynamic pitching moment about the CoM vanishes with a restoring slope, searched
/// in the model's alpha range (then in [-180, 180] deg). NaN when there is none.
double static_trim_alpha_rad(const AeroModel& aero, const body::MassState& mass);

/// The initial State of a scenario (the pitch resolved to trim when NaN; in longitudinal
/// mode phi = 0 and the velocity is projected onto the vertical plane of psi).
State initial_state(const Scenario& scenario, double* theta_used_rad = nullptr);

/// Integrate. Throws sitfly::Error for an impossible scenario or options (the message
/// names the setting); a failure during flight is Status::kFailed with a message.
Result simulate(const Scenario& scenario, const Options& options);

/// One integrator step of length h from (t, x), without renormalisation: RK4, or the
/// 5th-order Dormand-Prince solution. `error` (if not null) receives the embedded
/// error estimate (Dormand-Prince; zero for RK4).
StateVector integrator_step(const Dynamics& dynamics, Integrator integrator, double t_s,
                            const StateVector& x, double h_s, StateVector* error = nullptr);

}  // namespace sitfly::simulation
