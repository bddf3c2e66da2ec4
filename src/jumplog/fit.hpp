// The output-error fit of a freefall (fit.cpp): the jumper's drag and lift areas per kg,
// the initial velocity and the horizontal wind at altitude knots, from the GNSS velocities
// (the point-mass model of air_data.hpp).
//
// Lift from the attitude: a jumper who glides and turns (a sit-flyer yawing in the
// fall) turns its horizontal airspeed, which the vertical-plane e_L can turn only through
// the wind, so the fit would invent a wind shear. With the unit's attitude (FlySight 2's
// $IMU and $MAG, attitude.hpp) the lift is taken toward a direction fixed in the unit,
// r_D, turned into NED by the attitude C_WD(t) and about the vertical by a constant
// heading offset delta (the magnetic declination and the unit's mounting, fitted):
// e_L = unit component of R_z(delta) C_WD r_D perpendicular to v_a. A trimmed jumper's
// lift is fixed in its body, so the turn of the glide is measured, not a wind.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jumplog/reader.hpp"
#include "jumplog/wind.hpp"

namespace sitfly::jumplog {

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
  /// The largest lag of the residuals' autocorrelation summed by the sandwich covariance.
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

}  // namespace sitfly::jumplog
