// The Earth the jumper falls over: WGS-84 ellipsoid, rotation, gravity, geodetic
// coordinates and the local NED frame.
//
// Frames: E (ECEF, Earth-centred Earth-fixed: x through latitude 0 and longitude 0,
// z through the north pole), I (ECI, inertial: equal to E at t = 0, so that
// R_IE(t) = Rz(Omega t)), N (local NED at a point: north, east, down along the
// ellipsoid normal). Constants: WGS-84 (NIMA TR8350.2, 3rd ed., 2000, ch. 3) with the
// values of the check-case spec (a, f, Omega, GM, J2).
//
//  - geodetic -> ECEF: X = (N + h) cos(phi) cos(lambda), Y = (N + h) cos(phi)
//    sin(lambda), Z = (N (1 - e^2) + h) sin(phi), with the prime-vertical radius
//    N = a / sqrt(1 - e^2 sin^2 phi); meridian radius M = a (1 - e^2) / (1 - e^2
//    sin^2 phi)^(3/2) (TR8350.2 ch. 4; Zipfel, "Modeling and Simulation of Aerospace
//    Vehicle Dynamics", 2nd ed., sec. 3.2).
//  - ECEF -> geodetic: Bowring, "Transformation from spatial to geographical
//    coordinates", Survey Review 23(181), 1976, two passes of the parametric-latitude
//    formula (double precision at every latitude up to 400 km and beyond).
//  - R_EN (NED -> ECEF): columns north (-sp cl, -sp sl, cp), east (-sl, cl, 0), down
//    (-cp cl, -cp sl, -sp) (Stevens, Lewis & Johnson, "Aircraft Control and
//    Simulation", 3rd ed., ch. 1, geodetic coordinates and the tangent-plane frame).
//  - Gravitation of the J2 field: the gradient of U = -GM/r [1 - J2 (a/r)^2 P2(z/r)],
//    P2(s) = (3 s^2 - 1)/2 (the degree-2 zonal term of the WGS-84 potential,
//    TR8350.2 ch. 5):
//      g_x,y = -GM x,y / r^3 [1 + 3/2 J2 (a/r)^2 (1 - 5 z^2/r^2)]
//      g_z   = -GM z   / r^3 [1 + 3/2 J2 (a/r)^2 (3 - 5 z^2/r^2)]
//    J2 is symmetric about the rotation axis, so the same formula holds in ECI.
//  - Inverse square: g = -GM r / r^3 (a point mass).
//
// All functions are pure; the simulator's round-Earth dynamics (dynamics.hpp) uses them.
#pragma once

#include <Eigen/Core>

namespace sitfly::simulation::wgs84 {

inline constexpr double kA_m = 6378137.0;            ///< semi-major axis
inline constexpr double kF = 1.0 / 298.257223563;    ///< flattening
inline constexpr double kB_m = kA_m * (1.0 - kF);    ///< semi-minor axis
inline constexpr double kE2 = kF * (2.0 - kF);       ///< first eccentricity squared
inline constexpr double kOmega_radps = 7.292115e-5;  ///< rotation rate, rad/s
inline constexpr double kGM_m3ps2 = 3.986004418e14;  ///< GM with the atmosphere
inline constexpr double kJ2 = 1.08262982e-3;         ///< second zonal harmonic

/// A geodetic point as the sines and cosines of its latitude and longitude (what the
/// NED frame and the dynamics need, with no inverse trigonometric call) and its height;
/// the angles themselves on demand.
struct Geodetic {
  double height_m = 0.0;  ///< above the ellipsoid, along its normal
  double sin_lat = 0.0, cos_lat = 1.0, sin_lon = 0.0, cos_lon = 1.0;
  [[nodiscard]] double latitude_rad() const;
  [[nodiscard]] double longitude_rad() const;
};

/// ECEF position of a geodetic point.
Eigen::Vector3d ecef_from_geodetic(double latitude_rad, double longitude_rad, double height_m);
/// Geodetic coordinates of an ECEF position (Bowring, two passes, header).
Geodetic geodetic_from_ecef(const Eigen::Vector3d& p_E_m);
/// R_EN: NED components -> ECEF components at a point.
Eigen::Matrix3d R_EN(const Geodetic& g);
Eigen::Matrix3d R_EN(double latitude_rad, double longitude_rad);
/// Meridian and prime-vertical radii of curvature at a latitude, m.
double meridian_radius_m(double latitude_rad);
double prime_vertical_radius_m(double latitude_rad);

/// Gravitational acceleration (J2 field) at a position, ECI or ECEF components, m/s^2.
Eigen::Vector3d gravitation_j2(const Eigen::Vector3d& r_m);
/// Its potential, m^2/s^2 (energy checks).
double potential_j2(const Eigen::Vector3d& r_m);
/// Point-mass gravitation -GM r / |r|^3 and its potential -GM / |r|.
Eigen::Vector3d gravitation_point_mass(const Eigen::Vector3d& r_m);
double potential_point_mass(const Eigen::Vector3d& r_m);

/// R_IE(t) = Rz(Omega t): ECEF components -> ECI components (I = E at t = 0).
Eigen::Matrix3d R_IE(double t_s);

/// A point given in ECI at time t: its geodetic coordinates and R_IN (local NED ->
/// ECI components). R_IN = R_IE R_EN(phi, lambda) = R_EN(phi, lambda + Omega t), since
/// R_EN(phi, lambda) = Rz(lambda) times a rotation that depends on phi alone.
struct InertialPoint {
  Geodetic geodetic;
  Eigen::Matrix3d R_IN = Eigen::Matrix3d::Identity();
};
InertialPoint locate_inertial(double t_s, const Eigen::Vector3d& p_I_m);

}  // namespace sitfly::simulation::wgs84
