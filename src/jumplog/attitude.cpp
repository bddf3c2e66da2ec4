// The unit's attitude from FlySight 2's IMU and magnetometer, and the lift reference
// direction the flight fit takes from it (fit.hpp, "Lift from the attitude").
//
// TRIAD (Black 1964; Shuster & Oh, J. Guidance Control 4(1), 1981; Markley & Crassidis,
// "Fundamentals of Spacecraft Attitude Determination and Control", 2014, sec. 5.2.1):
// two directions known in both frames fix the rotation. The primary pair is the specific
// force, the accelerometer's f_D against f_W = a_W - g e_D with a_W the smoothed GNSS
// acceleration (so the attitude holds in the exit transient too, not only in a steady
// fall); the secondary the magnetic field, the magnetometer's B_D against B_W = (cos I, 0,
// sin I) in a magnetic NED frame of dip I. Both sensors are averaged over the GNSS
// smoother's window (the same time scale as a_W).
//
// A magnetometer whose field magnitude changes as the unit turns carries a hard-iron
// offset (the unit's own magnetised parts). It is fitted on the window's rows when the
// unit turned about more than one axis there, and removed (fit_hard_iron); the corrected
// field must then hold its magnitude. Soft iron (a scaled, skewed sphere) is not fitted.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "atmosphere/atmosphere.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "jumplog/attitude.hpp"
#include "jumplog/median.hpp"
#include "jumplog/smoother.hpp"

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

HardIronFit fit_hard_iron(const std::vector<MagSample>& mag, double t_start_s, double t_end_s,
                          const AttitudeOptions& options) {
  HardIronFit out;
  std::vector<Eigen::Vector3d> m;
  for (const MagSample& r : mag) {
    if (r.t_s >= t_start_s && r.t_s <= t_end_s && r.B_D_gauss.allFinite()) {
      m.push_back(r.B_D_gauss);
    }
  }
  out.rows = static_cast<int>(m.size());
  if (m.size() < 10) {
    out.statement = fmt::format("{} magnetometer row(s) in the window (fewer than 10)", m.size());
    return out;
  }
  // Linear least squares (AN4246's four-element model): [2 m^T 1] (b, c) = |m|^2, with
  // c = r^2 - |b|^2. Normal equations, solved by LDLT (4x4).
  Eigen::Matrix4d N = Eigen::Matrix4d::Zero();
  Eigen::Vector4d v = Eigen::Vector4d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& x : m) {
    const Eigen::Vector4d a(2.0 * x.x(), 2.0 * x.y(), 2.0 * x.z(), 1.0);
    N += a * a.transpose();
    v += a * x.squaredNorm();
    mean += x;
  }
  mean /= static_cast<double>(m.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& x : m) {
    scatter += (x - mean) * (x - mean).transpose();
  }
  scatter /= static_cast<double>(m.size());
  const Eigen::Vector4d p = Eigen::LDLT<Eigen::Matrix4d>(N).solve(v);
  out.offset_D_gauss = p.head<3>();
  const double r2 = p(3) + out.offset_D_gauss.squaredNorm();
  out.radius_gauss = r2 > 0.0 ? std::sqrt(r2) : 0.0;
  // The algebraic fit has noise in its regressors (2 m), which biases b by ~sigma^2 over
  // the rows' spread (Kasa's bias). It starts Gauss-Newton on the geometric residuals
  // e_i = |m_i - b| - r (Chernov, "Circular and Linear Regression", 2010, ch. 4), whose
  // covariance s^2 (J^T J)^-1 is b's standard uncertainty (GUM, least squares; the
  // rows' noise independent).
  Eigen::Matrix4d JtJ = Eigen::Matrix4d::Zero();
  double ssr = 0.0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    JtJ.setZero();
    Eigen::Vector4d Jte = Eigen::Vector4d::Zero();
    ssr = 0.0;
    for (const Eigen::Vector3d& x : m) {
      const Eigen::Vector3d d = x - out.offset_D_gauss;
      const double dn = d.norm();
      if (!(dn > 0.0)) {
        continue;  // a row at the centre has no direction (and no bearing on b)
      }
      const double e = dn - out.radius_gauss;
      Eigen::Vector4d J;
      J << -d / dn, -1.0;
      JtJ += J * J.transpose();
      Jte += J * e;
      ssr += e * e;
    }
    const Eigen::Vector4d step = JtJ.ldlt().solve(-Jte);
    if (!step.allFinite()) {
      break;
    }
    out.offset_D_gauss += step.head<3>();
    out.radius_gauss += step(3);
    if (step.norm() < 1e-12) {
      break;
    }
  }
  // The turns: the rows' smallest principal standard deviation. A unit turned about one
  // axis puts its rows on a circle, whose offset along that axis the sphere cannot give.
  const double smallest_var =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues().minCoeff();
  out.turn =
      out.radius_gauss > 0.0 ? std::sqrt(std::max(smallest_var, 0.0)) / out.radius_gauss : 0.0;
  const double s2 = ssr / static_cast<double>(m.size() - 4);
  const Eigen::Matrix4d cov = s2 * JtJ.ldlt().solve(Eigen::Matrix4d::Identity());
  out.u_offset_D_gauss = cov.diagonal().head<3>().cwiseMax(0.0).cwiseSqrt();
  const double u_max = out.u_offset_D_gauss.maxCoeff();
  const bool turned = out.radius_gauss > 0.0 && out.turn >= options.min_calibration_turn;
  const bool determined =
      turned && std::isfinite(u_max) && u_max <= options.max_hard_iron_u * out.radius_gauss;
  out.observable = determined;
  std::vector<double> radii;
  radii.reserve(m.size());
  for (const Eigen::Vector3d& x : m) {
    radii.push_back((x - out.offset_D_gauss).norm());
  }
  out.residual_spread = detail::relative_spread(radii);
  // The statement names the first rule broken (AttitudeOptions), or the fit.
  if (!turned) {
    out.statement = fmt::format(
        "the unit did not turn enough to fit a hard-iron offset on its {} rows (smallest "
        "principal spread {} of the field, below {})",
        m.size(), format_double(out.turn, 3), format_double(options.min_calibration_turn, 3));
  } else if (!(out.residual_spread <= options.max_field_spread)) {
    out.statement = fmt::format(
        "no sphere holds the rows: about the closest (offset ({}, {}, {}) gauss, field {} "
        "gauss) |B| spans {}, above {} (a soft-iron distortion, or a field that changed?)",
        format_double(out.offset_D_gauss.x(), 4), format_double(out.offset_D_gauss.y(), 4),
        format_double(out.offset_D_gauss.z(), 4), format_double(out.radius_gauss, 4),
        format_double(out.residual_spread, 3), format_double(options.max_field_spread, 3));
  } else if (!determined) {
    out.statement = fmt::format(
        "the hard-iron offset fitted on {} rows is not determined (u {} gauss, above {} of "
        "the field {} gauss)",
        m.size(), format_double(u_max, 3), format_double(options.max_hard_iron_u, 3),
        format_double(out.radius_gauss, 4));
  } else {
    out.usable = true;
    out.statement = fmt::format(
        "hard-iron offset ({}, {}, {}) gauss (u {}) fitted on {} rows, field {} gauss, "
        "|B| spread of the rows {}",
        format_double(out.offset_D_gauss.x(), 4), format_double(out.offset_D_gauss.y(), 4),
        format_double(out.offset_D_gauss.z(), 4), format_double(u_max, 2), m.size(),
        format_double(out.radius_gauss, 4), format_double(out.residual_spread, 3));
  }
  return out;
}

namespace {

/// One usable track sample of the window with the sensors' means about it: the GNSS
/// specific force in NED and the IMU's and magnetometer's in the unit's axes.
struct SensorPair {
  std::size_t index;
  Eigen::Vector3d f_W, f_D, B_D;
};

/// The usable samples of [t_start_s, t_end_s] with a smoothed acceleration and $IMU and
/// $MAG rows within the smoothing window about them.
std::vector<SensorPair> sensor_pairs(const Track& track, double t_start_s, double t_end_s,
                                     const AttitudeOptions& options) {
  const std::vector<Eigen::Vector3d> a_W =
      smoothed_acceleration(track.samples, options.smoothing_half_window_s);
  std::vector<SensorPair> pairs;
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
  return pairs;
}

/// The dip's sines: where f_W is up (within the tolerances, a steady fall or the unit at
/// rest), f_D . B_D / (|f_D| |B_D|) = f_W . B_W / (|f_W| |B_W|) = -sin I.
std::vector<double> dip_sines(const std::vector<SensorPair>& pairs,
                              const AttitudeOptions& options) {
  std::vector<double> sin_dip;
  for (const SensorPair& p : pairs) {
    const double g = p.f_W.norm();
    const double tilt = std::acos(std::clamp(-p.f_W.z() / g, -1.0, 1.0));
    if (tilt <= options.vertical_tolerance_rad &&
        std::abs(g / kStandardGravity_mps2 - 1.0) <= options.gravity_tolerance) {
      sin_dip.push_back(-p.f_D.normalized().dot(p.B_D.normalized()));
    }
  }
  return sin_dip;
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
  std::vector<SensorPair> pairs = sensor_pairs(track, t_start_s, t_end_s, options);
  if (pairs.size() < 10) {
    out.statement = fmt::format(
        "IMU and magnetometer cover {} of the window's samples (fewer than 10): no attitude",
        pairs.size());
    return out;
  }
  // The magnetometer is not calibrated on the unit: a hard-iron offset makes |B_D| change
  // as the unit turns. The field's magnitude must hold within max_field_spread (its 5-95 %
  // range relative to the median) for its direction to be trusted.
  const auto spread = [&](const Eigen::Vector3d& offset, double* median) {
    std::vector<double> magnitudes;
    magnitudes.reserve(pairs.size());
    for (const SensorPair& p : pairs) {
      magnitudes.push_back((p.B_D - offset).norm());
    }
    return detail::relative_spread(magnitudes, median);
  };
  double B_median = 0.0;
  out.field_spread = spread(Eigen::Vector3d::Zero(), &B_median);
  out.field_spread_as_written = out.field_spread;
  std::string calibration;
  if (!(out.field_spread <= options.max_field_spread)) {
    // A hard-iron offset, fitted on the window's raw rows (the means above are linear in
    // B_D, so removing b from them removes it from every row).
    const std::string as_written = fmt::format(
        "the magnetometer's field magnitude spans {} of its median {} gauss over the window "
        "(above {}: an uncalibrated hard-iron offset?)",
        format_double(out.field_spread, 3), format_double(B_median, 4),
        format_double(options.max_field_spread, 3));
    out.hard_iron = fit_hard_iron(track.mag, t_start_s, t_end_s, options);
    const HardIronFit& h = *out.hard_iron;
    if (!h.usable) {
      out.statement = fmt::format("{}; {}: no attitude", as_written, h.statement);
      return out;
    }
    out.field_spread = spread(h.offset_D_gauss, &B_median);
    if (!(out.field_spread <= options.max_field_spread)) {
      // The rows lie on the sphere, their means over the window do not: the unit turns
      // within the smoothing window, and the means are not one attitude's.
      out.statement = fmt::format(
          "{}; with the {}, the field's means over the +-{} s window still span {}: the unit "
          "turns within the window, no attitude",
          as_written, h.statement, format_double(options.smoothing_half_window_s, 3),
          format_double(out.field_spread, 3));
      return out;
    }
    for (SensorPair& p : pairs) {
      p.B_D -= h.offset_D_gauss;
    }
    calibration = fmt::format(" after the {} (|B| spread as written {})", h.statement,
                              format_double(out.field_spread_as_written, 3));
  }
  // The dip: where f_W is up (within the tolerances, a steady fall or the unit at rest),
  // f_D . B_D / (|f_D| |B_D|) = f_W . B_W / (|f_W| |B_W|) = -sin I.
  std::vector<double> sin_dip = dip_sines(pairs, options);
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
  for (const SensorPair& p : pairs) {
    f_mean += p.f_D.normalized();
  }
  f_mean.normalize();
  int axis = 0;
  for (int k = 1; k < 3; ++k) {
    axis = std::abs(f_mean[k]) < std::abs(f_mean[axis]) ? k : axis;
  }
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
  out.r_D = (e - e.dot(f_mean) * f_mean).normalized();
  for (const SensorPair& p : pairs) {
    // C_WD = T_W T_D^T (TRIAD).
    const Eigen::Matrix3d C_WD = triad(p.f_W, B_W) * triad(p.f_D, p.B_D).transpose();
    out.r_W[p.index] = C_WD * out.r_D;
  }
  out.samples = static_cast<int>(pairs.size());
  out.available = true;
  out.statement = fmt::format(
      "attitude by TRIAD at {} samples (specific force from the IMU and the GNSS "
      "accelerations, then the magnetic field of dip {} deg; |B| spread {}{}); reference: the "
      "unit's {} axis made perpendicular to the mean specific force",
      pairs.size(), format_double(out.dip_rad * 180.0 / kPi, 4), format_double(out.field_spread, 3),
      calibration, "xyz"[axis]);
  return out;
}

}  // namespace sitfly::jumplog
