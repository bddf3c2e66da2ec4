// The wind from the log's own flight by the circling method (wind_circling.cpp): the
// aircraft's climb to altitude and the canopy's descent fly at a roughly steady
// equivalent airspeed while their heading turns, so within an altitude band their
// horizontal ground velocities lie on a circle whose centre is the wind:
//
//   v_h,i = w + V_e sqrt(rho0 / rho_i) (cos psi_i, sin psi_i)
//
// (a wing or canopy in steady flight holds its lift at the weight, 1/2 rho V^2 S C_L =
// m g, so at a steady lift coefficient V sqrt(rho) is constant). Per band the circle is
// fitted by least squares: Kasa's algebraic fit (Kasa 1976, IEEE Trans. Instrum. Meas.
// 25(1)) as the start, then Gauss-Newton on the geometric residuals |v_h,i - w| - V_e
// s_i (Gander, Golub & Strebel 1994, BIT 34, "Least-squares fitting of circles and
// ellipses", sec. 3), s_i = sqrt(rho_ref / rho_i); the covariance of (w, V_e) by the
// sandwich estimator on the residuals (colored_residuals.hpp: the airspeed wanders
// slowly, so the residuals are correlated over tens of seconds). A band whose headings
// about the fitted centre do not span min_arc_deg does not determine the wind: the
// centre then slides along the arc's axis with the airspeed, and the band says so.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "common/json.hpp"
#include "jumplog/events.hpp"
#include "jumplog/reader.hpp"
#include "jumplog/wind.hpp"

namespace sitfly::jumplog {

struct CirclingOptions {
  double band_m = 500.0;       ///< altitude bands of this height, from the flight's lowest sample
  double min_arc_deg = 200.0;  ///< the headings about the centre span at least this
  int min_samples = 30;        ///< in a band (3 s at 10 Hz)
  /// The fitted airspeed of a steady flight: a jump aircraft climbs at 25-100 m/s, a
  /// canopy flies at 5-30 m/s; outside, the circle is not that flight's.
  double min_climb_airspeed_mps = 25.0, max_climb_airspeed_mps = 100.0;
  double min_canopy_airspeed_mps = 5.0, max_canopy_airspeed_mps = 30.0;
  /// The rms of the circle's residuals at most this fraction of the airspeed: the
  /// airspeed was steady enough for the circle to describe the band.
  double max_relative_rms = 0.15;
  /// A sample whose residual is more than outlier_sigmas robust sigmas and more than
  /// min_outlier_mps off the circle is not the band's steady flight: left out, and
  /// counted (fit_circle_band).
  double outlier_sigmas = 5.0;
  double min_outlier_mps = 0.5;
  /// The climb: usable samples from the first moving faster than this over the ground to
  /// the exit, climbing faster than min_climb_rate_mps (the level jump run, flown slower,
  /// and the ground roll are left out).
  double min_aircraft_ground_speed_mps = 20.0;
  double min_climb_rate_mps = 1.0;
  /// The canopy: usable samples from deployment + canopy_settle_s (the opening) to
  /// landing - before_landing_s (the flare), descending faster than min_descent_mps.
  double canopy_settle_s = 10.0;
  double before_landing_s = 5.0;
  double min_descent_mps = 1.0;
};

enum class CirclingFlight { kClimb, kCanopy };
std::string_view name(CirclingFlight flight);  ///< "climb", "canopy"

/// One altitude band's circle fit.
struct CirclingBand {
  double altitude_lo_m = 0.0, altitude_hi_m = 0.0;
  double altitude_m = 0.0;  ///< mean altitude of the band's samples
  int samples = 0;          ///< fitted (the outliers left out)
  int outliers = 0;         ///< samples left out, off the circle (CirclingOptions::outlier_sigmas)
  double arc_deg = 0.0;     ///< span of the headings about the fitted centre
  bool determined = false;
  std::string statement;  ///< what determined it, or why not
  Eigen::Vector2d wind_NE_mps = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov_wind_NE_mps2 = Eigen::Matrix2d::Zero();
  double airspeed_mps = 0.0, u_airspeed_mps = 0.0;  ///< V_e at the band's mean density
  double rms_residual_mps = 0.0;
  double autocorrelation_time = 1.0;  ///< of the residuals, samples
  Eigen::Vector2d u_wind_NE_mps() const {
    return {std::sqrt(cov_wind_NE_mps2(0, 0)), std::sqrt(cov_wind_NE_mps2(1, 1))};
  }
};

struct CirclingProfile {
  CirclingFlight flight = CirclingFlight::kClimb;
  bool available = false;  ///< the log holds the flight (samples in at least one band)
  std::string statement;
  double t_start_s = 0.0, t_end_s = 0.0;
  int samples = 0;
  std::vector<CirclingBand> bands;  ///< from the lowest up
  /// The wind at altitude h: linear between the centres of two adjacent determined bands,
  /// the band's own within a determined band beyond the outer centres; nullopt where no
  /// determined band covers h. Its covariance is that of the interpolation of
  /// independent bands.
  std::optional<WindEstimate> at(double altitude_m) const;
};

/// The circle fits over the climb (0 to the exit) or the canopy (deployment to the
/// ground) of an analysed log's events.
CirclingProfile circling_wind(const Track& track, const std::vector<double>& rho_kgm3,
                              const Events& events, CirclingFlight flight,
                              const CirclingOptions& options = {});

/// One band's fit over the given horizontal ground velocities and densities (the core of
/// circling_wind; exposed for the tests).
CirclingBand fit_circle_band(const std::vector<Eigen::Vector2d>& v_NE_mps,
                             const std::vector<double>& rho_kgm3,
                             const std::vector<double>& altitude_m, CirclingFlight flight,
                             const CirclingOptions& options);

/// The inverse-variance combination of the climb's and the canopy's winds at h (either
/// may be missing); nullopt when neither determines it.
std::optional<WindEstimate> combined_wind(const std::vector<CirclingProfile>& profiles,
                                          double altitude_m);

/// combined_wind every 100 m over [h_lo, h_hi] where it is defined, as knots (calm air
/// when it is nowhere).
WindKnots circling_knots(const std::vector<CirclingProfile>& profiles, double h_lo_m,
                         double h_hi_m);

/// jump.json's `circling` entry of one profile (docs/jumplog.md).
Json circling_json(const CirclingProfile& profile);

}  // namespace sitfly::jumplog
