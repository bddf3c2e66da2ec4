// The two-sided Student-t coverage factor: the k with P(|T_nu| <= k) = p (for p =
// 0.95, the 97.5 % point of t with nu degrees of freedom). The one solve of sitfly: the
// reduction's expanded uncertainties (JCGM 100:2008, the GUM, Annex G) and the
// identification's 95 % parameter intervals use it.
//
// Solved to ~1e-15 by safeguarded Newton steps on the regularized incomplete beta
// function, P(|T| > t) = I_{nu/(nu+t^2)}(nu/2, 1/2) (Abramowitz & Stegun 26.7.1,
// 26.5.27), started from the Cornish-Fisher expansion (A&S 26.7.5); for nu >= 1e3 that
// expansion alone. nu need not be an integer; nu = infinity gives the normal quantile
// (k95 = 1.95996).
#pragma once

#include <limits>

namespace sitfly {

inline constexpr double kInfiniteDegreesOfFreedom = std::numeric_limits<double>::infinity();

/// Two-sided Student-t coverage factor for nu >= 1 or nu = infinity (header).
double student_t_coverage_factor(double nu, double p = 0.95);

}  // namespace sitfly
