// The unit's attitude from FlySight 2's IMU and magnetometer, and the lift reference
// direction the flight fit takes from it (jumplog.hpp, "Lift from the attitude").
//
// TRIAD (Black 1964; Shuster & Oh, J. Guidance Control 4(1), 1981; Markley & Crassidis,
// "Fundamentals of Spacecraft Attitude Determination and Control", 2014, sec. 5.2.1):
// two directions known in both frames fix the rotation. The primary pair is the specific
// force, the accelerometer's f_D against f_W = a_W - g e_D with a_W the smoothed GNSS
// acceleration (so the attitude holds in the exit transient too, not only in a steady
// fall); the secondary the magnetic field, the magnetometer's B_D against B_W = (cos I, 0,
// sin I) in a magnetic NED frame of dip I. Both sensors are averaged over the GNSS
// smoother's window (the same time scale as a_W).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "atmosphere/atmosphere.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "jumplog/jumplog.hpp"
#include "jumplog/median.hpp"

namespace sitfly::jumplog {
namespace {

/// Mean of `value(row)` over the rows with |t - t_s| <= half_window_s; nullopt for none.
template <class Row, class Value>
std::optional<Eigen::Vector3d> window_mean(const std::vector<Row>& rows, double t_s,
                                           double half_window_s, Value value) {
  const auto lo = std::lower_bound(rows.begin(), rows.end(), t_s - half_window_s,
                                   [](const Row& r, double t) { return r.t_s < t; });
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (auto it = lo; it != rows.end() && it->t_s <= t_s + half_window_s; ++it) {
    sum += value(*it);
    ++count;
  }
  if (count == 0) {
    return std::nullopt;
  }
  return Eigen::Vector3d(sum / count);
}

/// The TRIAD triad of a primary and a secondary direction: columns t1 = p, t2 = p x s
/// normalised, t3 = t1 x t2.
Eigen::Matrix3d triad(const Eigen::Vector3d& primary, const Eigen::Vector3d& secondary) {
  Eigen::Matrix3d t;
  t.col(0) = primary.normalized();
  t.col(1) = t.col(0).cross(secondary).normalized();
  t.col(2) = t.col(0).cross(t.col(1));
  return t;
}

}  // namespace

LiftReference lift_reference(const Track& track, double t_start_s, double t_end_s,
                             const AttitudeOptions& options) {
  LiftReference out;
  out.r_W.assign(track.samples.size(), Eigen::Vector3d::Zero());
  if (track.imu.empty() || track.mag.empty()) {
    out.statement = "no $IMU and $MAG rows: no attitude";
    return out;
  }
  const std::vector<Eigen::Vector3d> a_W =
      smoothed_acceleration(track.samples, options.smoothing_half_window_s);
  struct Pair {
    std::size_t index;
    Eigen::Vector3d f_W, f_D, B_D;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < track.samples.size(); ++i) {
    const GnssSample& s = track.samples[i];
    if (!s.usable() || s.t_s < t_start_s || s.t_s > t_end_s || !a_W[i].allFinite()) {
      continue;
    }
    const double h = options.smoothing_half_window_s;
    const auto f_D =
        window_mean(track.imu, s.t_s, h, [](const ImuSample& r) { return r.f_D_mps2; });
    const auto B_D =
        window_mean(track.mag, s.t_s, h, [](const MagSample& r) { return r.B_D_gauss; });
    if (!f_D || !B_D) {
      continue;
    }
    // f = a - g (the accelerometer's quantity), NED.
    const Eigen::Vector3d f_W =
        a_W[i] - atmosphere::gravity_mps2(s.hmsl_m) * Eigen::Vector3d::UnitZ();
    pairs.push_back({i, f_W, *f_D, *B_D});
  }
  if (pairs.size() < 10) {
    out.statement = fmt::format(
        "IMU and magnetometer cover {} of the window's samples (fewer than 10): no attitude",
        pairs.size());
    return out;
  }
  // The magnetometer is not calibrated on the unit: a hard-iron offset makes |B_D| change
  // as the unit turns. The field's magnitude must hold within max_field_spread (its 5-95 %
  // range relative to the median) for its direction to be trusted.
  std::vector<double> sorted;
  sorted.reserve(pairs.size());
  for (const Pair& p : pairs) {
    sorted.push_back(p.B_D.norm());
  }
  std::sort(sorted.begin(), sorted.end());
  const auto pct = [&](double q) {
    return sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1))];
  };
  const double B_median = sorted[sorted.size() / 2];  // detail::median's, of a sorted sample
  out.field_spread =
      B_median > 0.0 ? (pct(0.95) - pct(0.05)) / B_median : std::numeric_limits<double>::infinity();
  if (!(out.field_spread <= options.max_field_spread)) {
    out.statement = fmt::format(
        "the magnetometer's field magnitude spans {} of its median {} gauss over the window "
        "(above {}: an uncalibrated hard-iron offset?): no attitude",
        format_double(out.field_spread, 3), format_double(B_median, 4),
        format_double(options.max_field_spread, 3));
    return out;
  }
  // The dip: where f_W is up (within the tolerances, a steady fall or the unit at rest),
  // f_D . B_D / (|f_D| |B_D|) = f_W . B_W / (|f_W| |B_W|) = -sin I.
  std::vector<double> sin_dip;
  for (const Pair& p : pairs) {
    const double g = p.f_W.norm();
    const double tilt = std::acos(std::clamp(-p.f_W.z() / g, -1.0, 1.0));
    if (tilt <= options.vertical_tolerance_rad &&
        std::abs(g / kStandardGravity_mps2 - 1.0) <= options.gravity_tolerance) {
      sin_dip.push_back(-p.f_D.normalized().dot(p.B_D.normalized()));
    }
  }
  if (sin_dip.size() < 10) {
    out.statement = fmt::format(
        "{} sample(s) with the specific force within {} deg of vertical (fewer than 10): the "
        "magnetic dip is not measured, no attitude",
        sin_dip.size(), format_double(options.vertical_tolerance_rad * 180.0 / kPi, 3));
    return out;
  }
  out.dip_rad = std::asin(std::clamp(detail::median(sin_dip), -1.0, 1.0));
  const Eigen::Vector3d B_W(std::cos(out.dip_rad), 0.0, std::sin(out.dip_rad));
  // The reference: the unit's axis least aligned with the mean specific force, made
  // perpendicular to it (in a steady fall a horizontal direction fixed in the unit).
  Eigen::Vector3d f_mean = Eigen::Vector3d::Zero();
  for (const Pair& p : pairs) {
    f_mean += p.f_D.normalized();
  }
  f_mean.normalize();
  int axis = 0;
  for (int k = 1; k < 3; ++k) {
    axis = std::abs(f_mean[k]) < std::abs(f_mean[axis]) ? k : axis;
  }
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
  out.r_D = (e - e.dot(f_mean) * f_mean).normalized();
  for (const Pair& p : pairs) {
    // C_WD = T_W T_D^T (TRIAD).
    const Eigen::Matrix3d C_WD = triad(p.f_W, B_W) * triad(p.f_D, p.B_D).transpose();
    out.r_W[p.index] = C_WD * out.r_D;
  }
  out.samples = static_cast<int>(pairs.size());
  out.available = true;
  out.statement = fmt::format(
      "attitude by TRIAD at {} samples (specific force from the IMU and the GNSS "
      "accelerations, then the magnetic field of dip {} deg; |B| spread {}); reference: the "
      "unit's {} axis made perpendicular to the mean specific force",
      pairs.size(), format_double(out.dip_rad * 180.0 / kPi, 4), format_double(out.field_spread, 3),
      "xyz"[axis]);
  return out;
}

}  // namespace sitfly::jumplog
