#include "simulation/earth.hpp"

#include <cmath>

namespace sitfly::simulation::wgs84 {

Eigen::Vector3d ecef_from_geodetic(double latitude_rad, double longitude_rad, double height_m) {
  const double sp = std::sin(latitude_rad), cp = std::cos(latitude_rad);
  const double N = kA_m / std::sqrt(1.0 - kE2 * sp * sp);
  return {(N + height_m) * cp * std::cos(longitude_rad),
          (N + height_m) * cp * std::sin(longitude_rad), (N * (1.0 - kE2) + height_m) * sp};
}

Geodetic geodetic_from_ecef(const Eigen::Vector3d& p_E) {
  // Bowring (1976), "Transformation from spatial to geographical coordinates", Survey
  // Review 23(181): the parametric latitude beta gives tan(phi) = (Z + e'^2 b sin^3
  // beta) / (r - e^2 a cos^3 beta); tan(beta) = (1 - f) tan(phi) refines beta. Two
  // passes reach double precision from below sea level to beyond 400 km (round trip
  // to 2e-16 rad; Wgs84.GeodeticRoundTripEverywhere) for half the cost of the closed
  // form of Heikkinen/Zhu (1994), with its cube root and eight square roots, which
  // this replaced. Sines and cosines throughout: no trigonometric call.
  constexpr double ep2 = (kA_m * kA_m - kB_m * kB_m) / (kB_m * kB_m);
  const double X = p_E.x(), Y = p_E.y(), Z = p_E.z();
  const double r = std::sqrt(X * X + Y * Y);
  // tan(beta) = t / u; first guess a Z / (b r), exact on the ellipsoid's surface. The
  // refinement tan(beta) = (1 - f) num / den needs no normalised phi, which keeps the
  // chain of dependent square roots and divisions short (the cost here is latency).
  double t = kA_m * Z, u = kB_m * r;
  double num = 0.0, den = 1.0;
  for (int pass = 0; pass < 2; ++pass) {
    const double inv = 1.0 / std::sqrt(t * t + u * u);
    const double sin_beta = t * inv, cos_beta = u * inv;
    num = Z + ep2 * kB_m * sin_beta * sin_beta * sin_beta;
    den = r - kE2 * kA_m * cos_beta * cos_beta * cos_beta;
    t = (1.0 - kF) * num;
    u = den;
  }
  // sin(phi) = num sqrt(q), cos(phi) = den sqrt(q), q = 1 / (num^2 + den^2); the
  // height h = r cos(phi) + Z sin(phi) - a^2 / N, a^2 / N = a sqrt(1 - e^2 sin^2 phi)
  // (Bowring 1976), takes sin^2 phi = num^2 q, so its square root runs beside sqrt(q).
  const double q = 1.0 / (num * num + den * den);
  const double sqrt_q = std::sqrt(q);
  Geodetic g;
  g.sin_lat = num * sqrt_q;
  g.cos_lat = den * sqrt_q;
  g.height_m = (r * den + Z * num) * sqrt_q - kA_m * std::sqrt(1.0 - kE2 * num * num * q);
  if (r > 0.0) {
    g.cos_lon = X / r;
    g.sin_lon = Y / r;
  }
  return g;
}

double Geodetic::latitude_rad() const {
  return std::atan2(sin_lat, cos_lat);
}
double Geodetic::longitude_rad() const {
  return std::atan2(sin_lon, cos_lon);
}

Eigen::Matrix3d R_EN(const Geodetic& g) {
  const double sp = g.sin_lat, cp = g.cos_lat, sl = g.sin_lon, cl = g.cos_lon;
  Eigen::Matrix3d R;
  R << -sp * cl, -sl, -cp * cl,  //
      -sp * sl, cl, -cp * sl,    //
      cp, 0.0, -sp;
  return R;
}

Eigen::Matrix3d R_EN(double latitude_rad, double longitude_rad) {
  Geodetic g;
  g.sin_lat = std::sin(latitude_rad);
  g.cos_lat = std::cos(latitude_rad);
  g.sin_lon = std::sin(longitude_rad);
  g.cos_lon = std::cos(longitude_rad);
  return R_EN(g);
}

double meridian_radius_m(double latitude_rad) {
  const double sp = std::sin(latitude_rad);
  const double w = 1.0 - kE2 * sp * sp;
  return kA_m * (1.0 - kE2) / (w * std::sqrt(w));
}

double prime_vertical_radius_m(double latitude_rad) {
  const double sp = std::sin(latitude_rad);
  return kA_m / std::sqrt(1.0 - kE2 * sp * sp);
}

Eigen::Vector3d gravitation_j2(const Eigen::Vector3d& r_m) {
  // One division and one square root (this runs in every round-Earth derivative).
  const double inv_r2 = 1.0 / r_m.squaredNorm();
  const double z2_r2 = r_m.z() * r_m.z() * inv_r2;
  const double k = 1.5 * kJ2 * kA_m * kA_m * inv_r2;
  const double gm_r3 = kGM_m3ps2 * inv_r2 * std::sqrt(inv_r2);
  return {-gm_r3 * r_m.x() * (1.0 + k * (1.0 - 5.0 * z2_r2)),
          -gm_r3 * r_m.y() * (1.0 + k * (1.0 - 5.0 * z2_r2)),
          -gm_r3 * r_m.z() * (1.0 + k * (3.0 - 5.0 * z2_r2))};
}

double potential_j2(const Eigen::Vector3d& r_m) {
  const double r2 = r_m.squaredNorm();
  const double r = std::sqrt(r2);
  const double p2 = 0.5 * (3.0 * r_m.z() * r_m.z() / r2 - 1.0);
  return -kGM_m3ps2 / r * (1.0 - kJ2 * kA_m * kA_m / r2 * p2);
}

Eigen::Vector3d gravitation_point_mass(const Eigen::Vector3d& r_m) {
  const double r2 = r_m.squaredNorm();
  return -kGM_m3ps2 / (r2 * std::sqrt(r2)) * r_m;
}

double potential_point_mass(const Eigen::Vector3d& r_m) {
  return -kGM_m3ps2 / r_m.norm();
}

Eigen::Matrix3d R_IE(double t_s) {
  const double c = std::cos(kOmega_radps * t_s), s = std::sin(kOmega_radps * t_s);
  Eigen::Matrix3d R;
  R << c, -s, 0.0,  //
      s, c, 0.0,    //
      0.0, 0.0, 1.0;
  return R;
}

InertialPoint locate_inertial(double t_s, const Eigen::Vector3d& p_I_m) {
  const double c = std::cos(kOmega_radps * t_s), s = std::sin(kOmega_radps * t_s);
  // p_E = R_IE^T p_I, written out (R_IE = Rz(Omega t)).
  const Eigen::Vector3d p_E(c * p_I_m.x() + s * p_I_m.y(), -s * p_I_m.x() + c * p_I_m.y(),
                            p_I_m.z());
  InertialPoint out;
  out.geodetic = geodetic_from_ecef(p_E);
  // The celestial longitude lambda + Omega t by the angle-sum formulas.
  Geodetic celestial = out.geodetic;
  celestial.sin_lon = out.geodetic.sin_lon * c + out.geodetic.cos_lon * s;
  celestial.cos_lon = out.geodetic.cos_lon * c - out.geodetic.sin_lon * s;
  out.R_IN = R_EN(celestial);
  return out;
}

}  // namespace sitfly::simulation::wgs84
