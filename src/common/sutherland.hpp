// Sutherland's law for the dynamic viscosity of air: the one definition, used by the
// reduction (the Reynolds number of a data point, spec step 10: reduction/air.hpp) and by
// the US Standard Atmosphere 1976 (atmosphere/atmosphere.hpp). Header-only.
//
//   mu = beta T^1.5 / (T + S),  beta = 1.458e-6 kg/(s m K^0.5),  S = 110.4 K
//
// (US Standard Atmosphere 1976, NOAA-S/T 76-1562, eq. 51 and Table 3.)
#pragma once

#include <cmath>

namespace sitfly {

inline constexpr double kSutherlandBeta_kgpsmK05 = 1.458e-6;
inline constexpr double kSutherlandS_K = 110.4;

/// Dynamic viscosity of air at temperature T, Pa s.
inline double sutherland_viscosity_Pas(double T_K) {
  return kSutherlandBeta_kgpsmK05 * std::pow(T_K, 1.5) / (T_K + kSutherlandS_K);
}

}  // namespace sitfly
