// The air state of a data point: density from the point's mean p and T (spec
// ../shared/spec/tunnel-campaign-format.md, "Reduction, in order", step 10). The
// viscosity of its Reynolds number is Sutherland's law, common/sutherland.hpp (the one
// definition, shared with the atmosphere).
#pragma once

#include "common/sutherland.hpp"

namespace sitfly::reduction {

/// rho = p / (R T), R = 287.05 J/(kg K) (spec step 10).
double air_density_kgm3(double p_Pa, double T_K);

}  // namespace sitfly::reduction
