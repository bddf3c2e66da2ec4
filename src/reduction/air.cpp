// Spec step 10: air.hpp.
#include "reduction/air.hpp"

#include "common/units.hpp"

namespace sitfly::reduction {

double air_density_kgm3(double p_Pa, double T_K) {
  return p_Pa / (kAirGasConstant_JpkgK * T_K);
}

}  // namespace sitfly::reduction
