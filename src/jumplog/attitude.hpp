// The unit's attitude from FlySight 2's IMU and magnetometer (attitude.cpp): TRIAD, with the
// magnetometer's hard-iron offset fitted where the unit turned about two axes, and the
// lift reference direction in NED that the fit takes the lift toward (fit.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/units.hpp"
#include "jumplog/reader.hpp"

namespace sitfly::jumplog {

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

/// The unit's lift reference direction in NED at each track sample (fit.hpp, "Lift
/// from the attitude"; attitude.cpp for the TRIAD and its checks).
struct LiftReference {
  bool available = false;
  std::string statement;                          ///< what was done, or why there is no attitude
  std::vector<Eigen::Vector3d> r_W;               ///< per track sample; zero where there is none
  Eigen::Vector3d r_D = Eigen::Vector3d::Zero();  ///< the reference in the unit's axes
  double dip_rad = 0.0;                           ///< the magnetic dip measured on the log
  double field_spread = 0.0;                      ///< of |B| (AttitudeOptions::max_field_spread)
  int samples = 0;                                ///< with an attitude
  /// The magnetometer as written spans more than max_field_spread: the hard-iron fit.
  std::optional<HardIronFit> hard_iron;
  double field_spread_as_written = 0.0;  ///< of |B| before any offset is removed
};

/// The attitude C_WD by TRIAD at the usable samples of [t_start_s, t_end_s] covered by
/// $IMU and $MAG rows, and r_W = C_WD r_D; `available` false (with the reason) without
/// the rows, with an uncalibrated-looking field or without a steady stretch to measure the
/// dip on.
LiftReference lift_reference(const Track& track, double t_start_s, double t_end_s,
                             const AttitudeOptions& options = {});

}  // namespace sitfly::jumplog
