// Real jump logs: FlySight GNSS tracks read, cut into events, turned into air data, and
// the jumper's drag and lift areas and the wind identified from them (docs/jumplog.md).
//
// Input (reader.cpp): a FlySight 1 CSV or a FlySight 2 TRACK.CSV (+ its SENSOR.CSV for
// the barometer). Formats: FlySight 1 firmware docs (flysight.ca, "FlySight user's
// manual", CSV columns time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,heading,cAcc,
// gpsFix,numSV) and the FlySight 2 firmware's $FLYS/$COL/$UNIT/$DATA record layout.
// Every row is kept; rows that are unfit for a fit (no 3-D fix, few satellites, poor
// accuracy, duplicate or backward time) carry flags and are left out of events and
// fits, and each stretch of them is a Diagnostic naming file:line and the rule.
//
// Physics (air_data.cpp, fit.cpp): a point mass m falling through air of density rho
// moving with wind w(h), velocity v (NED) relative to the ground, airspeed
// v_a = v - w(h), V = |v_a|:
//
//   m dv/dt = m g e_D - 1/2 rho V CdS v_a + 1/2 rho V^2 ClS e_L
//
// e_L the unit vector perpendicular to v_a in the vertical plane that holds v_a, on the
// upper side (lift of a glider; zero when v_a is vertical). Per sample, from the
// smoothed acceleration a (smoother.cpp), a_aero = a - g e_D and
//
//   CdS = 2 m a_D / (rho V^2),  a_D = -a_aero . v_a / V      (drag area)
//   ClS = 2 m a_L / (rho V^2),  a_L = |a_aero + a_D v_a / V| (lift area)
//
// Lift from the attitude: a jumper who glides and turns (a sit-flyer yawing in the
// fall) turns its horizontal airspeed, which the vertical-plane e_L can turn only through
// the wind, so the fit would invent a wind shear. With the unit's attitude (FlySight 2's
// $IMU and $MAG, attitude.cpp) the lift is taken toward a direction fixed in the unit,
// r_D, turned into NED by the attitude C_WD(t) (the field paired with the specific force
// in geographic NED with the declination given, attitude.cpp) and about the vertical by a
// constant heading offset delta (the unit's mounting and the declination when not given,
// fitted):
// e_L = unit component of R_z(delta) C_WD r_D perpendicular to v_a. A trimmed jumper's
// lift is fixed in its body, so the turn of the glide is measured, not a wind.
//
// and the sea-level-equivalent vertical speed v_D sqrt(rho / rho0), rho0 = 1.225 kg/m^3
// (US 1976 at 0 m): at terminal speed v_D^2 rho is constant, so this is the speed the
// same jumper would fall at in sea-level air. Without a mass only CdS/m and ClS/m are
// known (the mass-free quantities).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "atmosphere/atmosphere.hpp"
#include "common/error.hpp"
#include "common/json.hpp"
#include "common/units.hpp"
#include "jumplog/phases.hpp"
#include "jumplog/wind_circling.hpp"

namespace sitfly::jumplog {

/// Why a sample is left out of events and fits (bits of GnssSample::flags).
enum Flag : std::uint32_t {
  kNoFix = 1U << 0,          ///< gpsFix < 3 (no 3-D fix)
  kFewSatellites = 1U << 1,  ///< numSV below ReadOptions::min_satellites
  kPoorPosition = 1U << 2,   ///< hAcc above ReadOptions::max_hacc_m
  kPoorSpeed = 1U << 3,      ///< sAcc above ReadOptions::max_sacc_mps
  kDuplicateTime = 1U << 4,  ///< same time as the row before
  kTimeBackwards = 1U << 5,  ///< earlier than the row before
  kAfterGap = 1U << 6,       ///< first sample after a time gap (kept; smoother restarts)
};
/// Flags that leave a sample out of events and fits (all but kAfterGap).
inline constexpr std::uint32_t kUnusable =
    kNoFix | kFewSatellites | kPoorPosition | kPoorSpeed | kDuplicateTime | kTimeBackwards;
/// "no_fix|few_satellites|..." ("" for none), the form of jump.csv's flags column.
std::string flag_names(std::uint32_t flags);

/// One GNSS solution, SI, NED.
struct GnssSample {
  long line = 0;     ///< 1-based line in the log
  double t_s = 0.0;  ///< since the log's first row
  double lat_deg = 0.0, lon_deg = 0.0;
  double hmsl_m = 0.0;                                ///< height above mean sea level
  Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();  ///< velN, velE, velD
  double hacc_m = 0.0, vacc_m = 0.0, sacc_mps = 0.0;  ///< NaN when the log has none
  int gps_fix = 3;                                    ///< FlySight 2 logs only 3-D fixes: 3
  int satellites = 0;                                 ///< numSV, -1 when the log has none
  std::uint32_t flags = 0;
  bool usable() const { return (flags & kUnusable) == 0; }
};

/// One barometer reading of FlySight 2's SENSOR.CSV, on the track's time axis.
struct BaroSample {
  long line = 0;
  double t_s = 0.0;
  double pressure_Pa = 0.0;
  double sensor_temperature_K = 0.0;  ///< inside the unit: reads warm (not used for rho)
};

/// One $IMU row of FlySight 2's SENSOR.CSV on the track's time axis, in the unit's axes D:
/// the angular rate and the specific force (what the accelerometer reads: the
/// acceleration minus gravity, so +1 g up at rest).
struct ImuSample {
  long line = 0;
  double t_s = 0.0;
  Eigen::Vector3d w_D_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_D_mps2 = Eigen::Vector3d::Zero();
};

/// One $MAG row of FlySight 2's SENSOR.CSV on the track's time axis: the magnetic field
/// in the unit's axes D, gauss (as written: not calibrated).
struct MagSample {
  long line = 0;
  double t_s = 0.0;
  Eigen::Vector3d B_D_gauss = Eigen::Vector3d::Zero();
};

enum class Format { kFlySight1, kFlySight2 };
std::string_view name(Format format);  ///< "flysight1", "flysight2"

struct InputFile {
  std::string path;
  std::string sha256;
};

struct Track {
  std::string source;  ///< the log's path as given
  Format format = Format::kFlySight1;
  std::string start_time_utc;  ///< time of the first row, as written
  std::vector<GnssSample> samples;
  std::vector<BaroSample> baro;   ///< empty without a synchronised SENSOR.CSV
  std::vector<ImuSample> imu;     ///< the same
  std::vector<MagSample> mag;     ///< the same
  std::vector<InputFile> inputs;  ///< every file read, with its SHA-256
  std::vector<Diagnostic> diagnostics;
};

struct ReadOptions {
  int min_satellites = 4;  ///< a 3-D fix needs 4; poor geometry shows in hAcc and sAcc
  double max_hacc_m = 50.0;
  double max_sacc_mps = 3.0;
  /// A step longer than this many times the median step is a gap.
  double gap_factor = 3.0;
  /// Seconds to subtract from the $TIME rows' GPS week time to reach the $GNSS rows' UTC.
  /// GPS - UTC is 18 s (IERS Bulletin C), but the FlySight 2 log (firmware 2024.08) is
  /// consistent without it: under canopy the barometric altitude follows hMSL with an sd
  /// of 9 m at a shift of 0 s and 19 m at 18 s (docs/jumplog.md), so the default is 0.
  double gps_minus_utc_s = 0.0;
  bool read_sensor = true;  ///< use SENSOR.CSV beside a FlySight 2 TRACK.CSV
};

/// Read a FlySight 1 or 2 log. Throws sitfly::Error "<file>[:line]: <rule>" when the
/// file is not a track (no FlySight header, a header without the needed columns, no
/// data row); every problem confined to rows is a Diagnostic in Track::diagnostics.
Track read_track(const std::filesystem::path& path, const ReadOptions& options = {});
/// The same from text already in memory (`source` names it in messages); `sensor`
/// (may be empty) is the text of SENSOR.CSV.
Track parse_track(std::string_view text, const std::string& source, const ReadOptions& options,
                  std::string_view sensor = {}, const std::string& sensor_source = {});

// ---- smoothing -----------------------------------------------------------------------

/// Local quadratic least squares (Savitzky & Golay 1964, for unevenly spaced times:
/// Press et al., Numerical Recipes 3rd ed., sec. 14.9): at each usable sample, v(t) =
/// c0 + c1 (t - t_i) + c2 (t - t_i)^2 fitted to the usable samples with |t - t_i| <=
/// half_window_s and no gap between, and dv/dt = c1. Exact for quadratics; for white
/// noise sigma on an even grid h with n points each side, sd(c1) = sigma / sqrt(h^2
/// n(n+1)(2n+1)/3). NaN where fewer than 5 points are in the window.
std::vector<Eigen::Vector3d> smoothed_acceleration(const std::vector<GnssSample>& samples,
                                                   double half_window_s);

/// The smoother at one sample as weights of the window's velocities: dv/dt = sum_j
/// weight[j] v(samples[index[j]]) (empty where smoothed_acceleration is NaN). The same
/// linear filter acts on the acceleration itself as dv/dt = int a(t) K(t) dt, K(t) = the
/// sum of the weights of the window's samples later than t on [t_first, t_last), 0
/// outside (piecewise constant, integral 1; for a symmetric even window the discrete form
/// of the parabola 3 (h^2 - tau^2) / (4 h^3)), so a sensor that measures the acceleration
/// (the IMU) can be given exactly the filter the GNSS acceleration has.
struct SmootherWindow {
  std::vector<std::size_t> index;  ///< track samples of the window, in time order
  std::vector<double> weight;
  /// int_a^b K(t) dt, exactly.
  double kernel_integral(const std::vector<GnssSample>& samples, double a_s, double b_s) const;
};
std::vector<SmootherWindow> acceleration_windows(const std::vector<GnssSample>& samples,
                                                 double half_window_s);

// ---- events --------------------------------------------------------------------------

struct EventOptions {
  double min_freefall_speed_mps = 20.0;  ///< peak v_D below this: no jump in the log
  double exit_speed_mps = 10.0;          ///< v_D crossed on the way out of the aircraft
  double canopy_speed_mps = 25.0;        ///< v_D below this after the peak: under canopy
  double deceleration_mps2 = 2.5;        ///< a_D below -this: the canopy decelerates
  double steady_rate_mps2 = 1.0;         ///< |d v_sl / dt| below this: steady fall
  double min_steady_s = 5.0;
  double landed_speed_mps = 3.0;  ///< |v| below this for landed_hold_s: landed
  double landed_hold_s = 5.0;
  double hop_and_pop_freefall_s = 15.0;  ///< no steady stretch and freefall below this
  double smoothing_half_window_s = 1.0;
};

struct EventPoint {
  double t_s = 0.0;
  double altitude_m = 0.0;  ///< hMSL
};

struct SteadyStretch {
  double t_start_s = 0.0, t_end_s = 0.0;
  double vertical_speed_mps = 0.0;                       ///< mean v_D
  double sea_level_equivalent_vertical_speed_mps = 0.0;  ///< mean v_D sqrt(rho/rho0)
};

struct Events {
  bool jump = false;  ///< false: no freefall in the log (the unit on the ground only)
  std::string statement;
  EventPoint exit, deployment;
  /// false: the log starts in freefall or the exit falls in a gap of usable solutions;
  /// the exit is then the first usable freefall sample (freefall time a lower bound).
  bool exit_observed = true;
  /// The jumper's velocity over the ground at the exit (NED): the aircraft's, the
  /// component medians of the usable samples 3-10 s before the v_D crossing, when the
  /// exit is observed and such samples exist; else the first freefall sample's.
  Eigen::Vector3d exit_velocity_W_mps = Eigen::Vector3d::Zero();
  std::optional<EventPoint> landing;  ///< none when the log ends in the air
  double freefall_time_s = 0.0;
  std::optional<SteadyStretch> steady;
  bool hop_and_pop = false;
  std::size_t exit_index = 0, deployment_index = 0;  ///< first/last sample of the freefall
};

// ---- air data ------------------------------------------------------------------------

enum class DensitySource { kUs1976, kBaro };

struct AirSample {
  double rho_kgm3 = 0.0;
  Eigen::Vector3d airspeed_W_mps = Eigen::Vector3d::Zero();
  double q_Pa = 0.0;
  double sea_level_vertical_speed_mps = 0.0;
  Eigen::Vector3d a_W_mps2 = Eigen::Vector3d::Constant(0.0);  ///< smoothed, NaN if none
  double drag_area_per_kg_m2pkg = 0.0;                        ///< CdS/m, NaN where not defined
  double lift_area_per_kg_m2pkg = 0.0;
};

/// Piecewise-linear horizontal wind in altitude (knots ascending; ends hold).
struct WindKnots {
  std::vector<double> altitude_m;
  std::vector<Eigen::Vector2d> wind_NE_mps;
  Eigen::Vector2d at(double altitude_m) const;
};

/// Density per sample: US 1976 at hMSL; or, from FlySight 2's barometer, US 1976 scaled by
/// the day's pressure ratio r = median of p_BARO / p_1976(hMSL) over the usable samples
/// slower than 15 m/s (on the ground and under canopy): rho = r rho_1976(hMSL), i.e.
/// rho = p / (R T) with p = r p_1976 and T of US 1976. The barometer is not used sample
/// by sample: in freefall it reads the airflow around the unit (on the FlySight 2 log, at
/// 130 m/s, a pressure altitude 1.3 km below hMSL), and its own temperature sensor reads
/// the inside of the unit, warmed by the jumper and the electronics. `pressure_ratio`
/// receives r (1 without a usable barometer). Samples outside US 1976's range: NaN.
std::vector<double> densities(const Track& track, DensitySource source,
                              double* pressure_ratio = nullptr);
/// The pressure ratio r above; nullopt without 10 slow samples covered by the barometer.
std::optional<double> barometric_pressure_ratio(const Track& track);

/// Per sample air data given the wind and the densities (air_data.cpp, formulas above).
std::vector<AirSample> air_data(const Track& track, const std::vector<double>& rho_kgm3,
                                const WindKnots& wind, double smoothing_half_window_s);

/// Exit, deployment, landing, the steady stretch (events.cpp; rules in docs/jumplog.md).
Events find_events(const Track& track, const std::vector<double>& rho_kgm3,
                   const EventOptions& options = {});

// ---- attitude (attitude.cpp) ----------------------------------------------------------

struct AttitudeOptions {
  /// Of the GNSS accelerations and the sensors' means. TRIAD's heading error is the tilt
  /// error of the GNSS specific force times ~tan(dip): a long window (docs/jumplog.md
  /// gives the trade-off measured against the exit transient).
  double smoothing_half_window_s = 5.0;
  /// Largest 5-95 % range of |B| over the window relative to its median (an uncalibrated
  /// magnetometer's hard-iron offset makes |B| change as the unit turns).
  double max_field_spread = 0.15;
  /// A field that spans more is given a hard-iron offset fitted on the window's raw
  /// magnetometer rows (attitude.cpp, fit_hard_iron) when the unit turned about more than
  /// one axis: the samples' smallest principal standard deviation is at least this
  /// fraction of the fitted field, and each component's standard uncertainty of the
  /// offset at most max_hard_iron_u of it. Otherwise the attitude is refused.
  double min_calibration_turn = 0.1;
  double max_hard_iron_u = 0.01;
  /// Samples whose specific force is within this of vertical and gravity_tolerance of g
  /// measure the magnetic dip.
  double vertical_tolerance_rad = 5.0 * kPi / 180.0;
  double gravity_tolerance = 0.05;
  /// The magnetic declination of the place and date (a field model's, e.g. the WMM),
  /// east of true north positive: the field is paired with the specific force in
  /// geographic NED, B_W = R_z(D) (cos I, 0, sin I). 0 (unknown): the fit's heading
  /// offset takes it up, exact where the specific force is vertical (attitude.cpp).
  double declination_rad = 0.0;
};

/// A magnetometer's hard-iron offset: |B_D - b| = r for every row. Started by the linear
/// fit |m|^2 = 2 m.b + (r^2 - |b|^2) (the four-element calibration of Ozyagcilar, NXP
/// application note AN4246, 2015, without soft iron), refined by Gauss-Newton on the
/// geometric residuals |m - b| - r (attitude.cpp).
struct HardIronFit {
  bool observable = false;  ///< the turns determine b (AttitudeOptions' two rules)
  bool usable = false;      ///< observable, and the rows lie on the sphere
  std::string statement;    ///< the first rule broken, or the fit
  Eigen::Vector3d offset_D_gauss = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_offset_D_gauss = Eigen::Vector3d::Zero();  ///< standard uncertainty of b
  double radius_gauss = 0.0;                                   ///< the field's magnitude
  double turn = 0.0;             ///< smallest principal std of the rows / radius
  double residual_spread = 0.0;  ///< 5-95 % range of |B_D - b| over the rows / its median
  int rows = 0;
};

/// The hard-iron fit over the $MAG rows with t in [t_start_s, t_end_s]. `observable`
/// says that the turns determine b; `usable` adds that a sphere describes the rows (no
/// soft iron, a steady field: residual_spread within AttitudeOptions::max_field_spread).
HardIronFit fit_hard_iron(const std::vector<MagSample>& mag, double t_start_s, double t_end_s,
                          const AttitudeOptions& options = {});

/// The unit's lift reference direction in NED at each track sample (jumplog.hpp, "Lift
/// from the attitude"; attitude.cpp for the TRIAD and its checks).
struct LiftReference {
  bool available = false;
  std::string statement;                          ///< what was done, or why there is no attitude
  std::vector<Eigen::Vector3d> r_W;               ///< per track sample; zero where there is none
  Eigen::Vector3d r_D = Eigen::Vector3d::Zero();  ///< the reference in the unit's axes
  double dip_rad = 0.0;                           ///< the magnetic dip measured on the log
  double declination_rad = 0.0;  ///< the one used (AttitudeOptions::declination_rad)
  double field_spread = 0.0;     ///< of |B| (AttitudeOptions::max_field_spread)
  int samples = 0;               ///< with an attitude
  /// The magnetometer as written spans more than max_field_spread: the hard-iron fit.
  std::optional<HardIronFit> hard_iron;
  std::string hard_iron_on;  ///< "recording" (the whole log) or "window", with hard_iron
  double field_spread_as_written = 0.0;  ///< of |B| before any offset is removed
};

/// The attitude C_WD by TRIAD at the usable samples of [t_start_s, t_end_s] covered by
/// $IMU and $MAG rows, and r_W = C_WD r_D; `available` false (with the reason) without
/// the rows, with an uncalibrated-looking field or without a steady stretch to measure the
/// dip on.
LiftReference lift_reference(const Track& track, double t_start_s, double t_end_s,
                             const AttitudeOptions& options = {});

// ---- identification ------------------------------------------------------------------

struct FitOptions {
  double wind_knot_spacing_m = 500.0;
  double min_speed_sigma_mps = 0.05;  ///< floor of a sample's velocity sigma
  /// CdS/m piecewise linear in altitude on the wind's knots (a jumper changing position
  /// with altitude) instead of one constant.
  bool drag_per_band = true;
  int max_iterations = 100;
  /// The wind known at an altitude from outside the freefall (the climb's and the canopy's
  /// circling winds, wind_circling.hpp), or nullopt: a knot where it is known is held at
  /// it and its covariance propagated into the jumper's (fit.cpp); the others are fitted.
  std::function<std::optional<WindEstimate>(double altitude_m)> known_wind;
  /// A fitted knot with the lift in the vertical plane carries the glide ambiguity in its
  /// u (fit.cpp): from GNSS velocities alone a turning glide and a wind are the same data.
  bool glide_ambiguity = true;
};

struct FitResult {
  bool ok = false;
  std::string message;
  double t_start_s = 0.0, t_end_s = 0.0;
  int samples = 0;
  /// CdS/m: the constant, or with drag_per_band the mean of the band model over the
  /// window's samples; u from the covariance.
  double drag_area_per_kg_m2pkg = 0.0, u_drag_area_per_kg_m2pkg = 0.0;
  std::vector<double> drag_band_per_kg_m2pkg, u_drag_band_per_kg_m2pkg;  ///< at the knots
  double lift_area_per_kg_m2pkg = 0.0, u_lift_area_per_kg_m2pkg = 0.0;
  /// Covariance of the (mean) drag area and the lift area, (m^2/kg)^2: the fit trades one
  /// for the other at the same vertical speed, so the two are strongly anti-correlated.
  double cov_drag_lift_per_kg2 = 0.0;
  /// false: held at 0, and the drag area (and its u) is then conditional on l = 0: it
  /// carries the lift's share of the force. Why is lift_held_reason.
  bool lift_identified = false;
  /// Why the lift was held at 0 ("" when identified): Ceres stopped at the iteration
  /// limit with it free (iteration_limit), did not converge otherwise, or the Jacobian
  /// with it free was rank deficient (the lift not identifiable on the window).
  std::string lift_held_reason;
  /// An attempt stopped at FitOptions::max_iterations (with the lift free, or held: then
  /// the fit failed); reported as the diagnostic fit_iteration_limit.
  bool iteration_limit_reached = false;
  Eigen::Vector3d v0_W_mps = Eigen::Vector3d::Zero();
  WindKnots wind;
  std::vector<Eigen::Vector2d> u_wind_NE_mps;  ///< 1-sigma per knot
  double chi2_per_dof = 0.0;                   ///< of the weighted residuals
  double lag1_autocorrelation = 0.0;
  /// Integrated autocorrelation time of the residuals, samples (fit.cpp; 1 for white).
  double autocorrelation_time = 1.0;
  /// The mean drag area's variance by the sandwich covariance (fit.cpp) over its white-
  /// residual (J^T J)^-1 value: what the colored residuals do to it (deflates below 1).
  double covariance_scale = 1.0;
  std::string residual_statement;
  int iterations = 0;
  /// "vertical_plane" (e_L in the vertical plane of v_a) or "attitude" (toward the unit's
  /// reference direction, header); why in lift_direction_statement.
  std::string lift_direction = "vertical_plane";
  std::string lift_direction_statement;
  /// With the lift from the attitude: the fitted heading offset delta, rad, and its u.
  double heading_offset_rad = 0.0, u_heading_offset_rad = 0.0;
  /// Per wind knot: "circling" (held at the climb's or canopy's wind, its covariance
  /// propagated), "freefall" (fitted), "freefall_glide_ambiguous" (fitted, its u holding
  /// the glide ambiguity: the lift in the vertical plane).
  std::vector<std::string> wind_source;
  /// Geyer's cutoff lag of the residuals' autocorrelation (reported; the covariance models R(k)).
  int covariance_max_lag = 0;
};

/// Output-error fit (Klein & Morelli, "Aircraft System Identification", AIAA 2006,
/// ch. 6) of the point-mass model to the GNSS velocities of the usable samples in
/// [t_start_s, t_end_s], weighted by 1/sAcc: CdS/m (constant or per band), ClS/m, the
/// initial velocity and the horizontal wind at knots every wind_knot_spacing_m.
/// Covariance (J^T J)^-1 by SVD of the Jacobian, scaled by the residual check (fit.cpp).
/// `lift_reference_W` (empty, or one per track sample; zero where unknown): the unit's
/// reference direction in NED per sample, C_WD r_D; when every window sample has one and
/// the vertical-plane fit identifies the lift, the lift is taken from the attitude
/// (header) with the heading offset fitted.
FitResult fit_flight(const Track& track, const std::vector<double>& rho_kgm3, double t_start_s,
                     double t_end_s, const FitOptions& options = {},
                     const std::vector<Eigen::Vector3d>& lift_reference_W = {});

// ---- the whole analysis and its outputs (analysis.cpp, output.cpp) -------------------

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

/// DIR/jump.csv: one row per sample (docs/jumplog.md lists the columns).
std::string jump_csv(const Analysis& analysis);
/// DIR/jump.json (format "sitfly-jump/1"); `provenance` is stored as given.
Json jump_json(const Analysis& analysis, const Json& provenance);

// ---- point-mass flight and FlySight 2 output (round trip) ----------------------------

/// A point-mass flight (the model above), RK4 at step_s, sampled every output_s.
struct PointMassFlight {
  double drag_area_per_kg_m2pkg = 0.01;
  double lift_area_per_kg_m2pkg = 0.0;
  double exit_altitude_m = 4000.0;
  Eigen::Vector3d v0_W_mps = Eigen::Vector3d::Zero();
  double deploy_altitude_m = 1000.0;
  double canopy_drag_area_per_kg_m2pkg = 0.4;  ///< after deployment (opens over open_s)
  double open_s = 3.0;
  double ground_altitude_m = 0.0;
  double before_exit_s = 10.0;  ///< in the aircraft at v0 before the exit
  double after_landing_s = 10.0;
  WindKnots wind;
  double output_s = 0.1;
  double step_s = 0.01;
};

/// One solution as a FlySight 2 $GNSS row would carry it.
struct TrackPoint {
  double t_s = 0.0;
  double lat_deg = 0.0, lon_deg = 0.0, hmsl_m = 0.0;
  Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();
  double hacc_m = 0.0, vacc_m = 0.0, sacc_mps = 0.0;
  int satellites = 0;
};

/// A solution at (north, east) metres from (lat0, lon0) on a sphere of the mean earth
/// radius (IUGG, 6371008.8 m; the flat-earth offsets of a few km are exact to ~1e-6),
/// every accuracy 0 and 20 satellites (a perfect track until add_gnss_noise).
TrackPoint track_point(double t_s, double north_m, double east_m, double altitude_m,
                       const Eigen::Vector3d& v_W_mps, double lat0_deg, double lon0_deg);

/// The inverse of track_point's mapping: (north, east) metres of (lat, lon) from
/// (lat0, lon0) on the same sphere.
Eigen::Vector2d north_east_m(double lat_deg, double lon_deg, double lat0_deg, double lon0_deg);

std::vector<TrackPoint> fly_point_mass(const PointMassFlight& flight, double lat0_deg = 41.4,
                                       double lon0_deg = -88.79);

/// GNSS noise after a u-blox M8/M9 receiver's stated accuracies (FlySight 2 uses a u-blox
/// M9N; data sheet: velocity 0.05 m/s, horizontal position 1.5 m CEP): white Gaussian
/// velocity noise of sd sacc_mps per component and position noise of sd hacc_m / vacc_m
/// (horizontal / vertical), with the rows' accuracy fields set to those values. Seeded:
/// the same seed gives the same track (synth::Rng: std::mt19937_64 and sitfly's own
/// Box-Muller, identical on every platform).
struct NoiseModel {
  double sacc_mps = 0.3;
  double hacc_m = 2.5;
  double vacc_m = 4.0;
  int satellites = 14;
  /// Correlation time of the velocity errors, s: 0 white; else AR(1) (round_trip.cpp). A
  /// FlySight's receiver standing still (test-data-00, its first 3 minutes) has a lag-1
  /// (0.1 s) autocorrelation of 0.46-0.69 and 0.26-0.41 at 1 s: tau ~1 s.
  double velocity_correlation_s = 0.0;
};
std::vector<TrackPoint> add_gnss_noise(std::vector<TrackPoint> track, const NoiseModel& noise,
                                       std::uint64_t seed);
/// One instant of the unit's sensors as FlySight 2's SENSOR.CSV carries them ($IMU, $MAG),
/// in the unit's axes D: what a simulator writes beside its TRACK.CSV.
struct SensorPoint {
  double t_s = 0.0;
  Eigen::Vector3d w_D_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_D_mps2 = Eigen::Vector3d::Zero();  ///< specific force (ImuSample)
  Eigen::Vector3d B_D_gauss = Eigen::Vector3d::Zero();
};

/// White Gaussian noise per component after FlySight 2's sensors' data sheets (ST
/// LSM6DSO IMU: gyro 3.8 mdps/sqrt(Hz), accelerometer 70 ug/sqrt(Hz), so ~0.04 deg/s and
/// ~0.7 mg over a ~100 Hz band; ST LIS3MDL magnetometer: 3.2-4.1 mgauss RMS), rounded up.
/// Seeded as add_gnss_noise.
struct SensorNoise {
  double gyro_radps = 0.05 * kPi / 180.0;
  double accel_mps2 = 0.001 * kStandardGravity_mps2;
  double mag_gauss = 0.004;
};
std::vector<SensorPoint> add_sensor_noise(std::vector<SensorPoint> sensor, const SensorNoise& noise,
                                          std::uint64_t seed);
/// FlySight 2 SENSOR.CSV text ($IMU and $MAG rows, $TIME rows once a second tying the
/// uptime to GPS time), times from `start_utc` as flysight2_track_csv.
std::string flysight2_sensor_csv(const std::vector<SensorPoint>& sensor,
                                 const std::string& start_utc = "2026-01-01T12:00:00.000Z");
/// FlySight 2 TRACK.CSV text ($FLYS header, $GNSS rows, CRLF as the unit writes it),
/// times from `start_utc` (ISO 8601, e.g. "2026-01-01T12:00:00.000Z").
std::string flysight2_track_csv(const std::vector<TrackPoint>& track,
                                const std::string& start_utc = "2026-01-01T12:00:00.000Z");

}  // namespace sitfly::jumplog
