// The air state of a data point: density from the point's mean p and T (spec
// ../shared/spec/tunnel-campaign-format.md, "Reduction, in order", step 10); viscosity by
// Sutherland's law for the Reynolds number.
#pragma once

namespace sitfly::reduction {

/// rho = p / (R T), R = 287.05 J/(kg K) (spec step 10).
double air_density_kgm3(double p_Pa, double T_K);
/// Sutherland's law, mu = 1.458e-6 T^1.5 / (T + 110.4) Pa s (US Std Atm 1976, eq. 51).
double sutherland_viscosity_Pas(double T_K);

}  // namespace sitfly::reduction
