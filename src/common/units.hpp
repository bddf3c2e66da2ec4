// Physical constants and unit conversions. SI inside sitfly; degrees only at the edges.
#pragma once

#include <limits>
#include <numbers>

namespace sitfly {

inline constexpr double kPi = std::numbers::pi;
/// Not a number: a value that is not defined (JSON writes it null, CSV an empty field).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Standard gravity, m/s^2 (US Standard Atmosphere 1976, CGPM 1901).
inline constexpr double kStandardGravity_mps2 = 9.80665;
/// Specific gas constant of dry air used by the tunnel spec, J/(kg K) (spec step 10).
inline constexpr double kAirGasConstant_JpkgK = 287.05;

constexpr double deg_to_rad(double deg) {
  return deg * (kPi / 180.0);
}
constexpr double rad_to_deg(double rad) {
  return rad * (180.0 / kPi);
}

}  // namespace sitfly
