// Spec step 10: air.hpp.
#include "reduction/air.hpp"

#include <cmath>

#include "common/units.hpp"

namespace sitfly::reduction {

double air_density_kgm3(double p_Pa, double T_K) {
  return p_Pa / (kAirGasConstant_JpkgK * T_K);
}

double sutherland_viscosity_Pas(double T_K) {
  return 1.458e-6 * std::pow(T_K, 1.5) / (T_K + 110.4);
}

}  // namespace sitfly::reduction
