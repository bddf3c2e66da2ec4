// The uncertainty of a data point's coefficients (spec
// ../shared/spec/tunnel-campaign-format.md, "Reduction, in order", step 9): Type A of
// the means from the per-sample series, accounting for their autocorrelation
// (statistics.hpp); Type B by first-order propagation (GUM, JCGM 100:2008, 5.1.3) of the
// load, q and angle uncertainties through the per-sample function (sample.hpp);
// combined u = sqrt(uA^2 + uB^2).
#pragma once

#include <cmath>
#include <vector>

#include "campaign/campaign.hpp"
#include "common/coefficients.hpp"
#include "reduction/sample.hpp"

namespace sitfly::reduction {

using campaign::Vector6d;

/// The means of the six per-sample corrected coefficients and their Type A.
struct TypeA {
  PerCoefficient<double> mean;
  PerCoefficient<double> u;  ///< standard uncertainty of each mean
  /// Integrated autocorrelation time and degrees of freedom.
  PerCoefficient<double> tau = PerCoefficient<double>::filled(1.0);
  PerCoefficient<double> nu = PerCoefficient<double>::filled(1.0);
};

/// Type A of the means of `series` (per coefficient, one value per sample).
TypeA type_a(const PerCoefficient<std::vector<double>>& series);

/// Type B variance of each coefficient of a point: central differences (GUM 5.1.3) of
/// `sample` about the point's mean net loads, set angles and q, with steps of one
/// standard uncertainty per input: each of the six loads (balance.load_uncertainty), q
/// (facility.q_uncertainty_rel) and alpha and beta (facility.alpha_uncertainty_deg).
/// Inputs of zero uncertainty are left out.
PerCoefficient<double> type_b_variance(SampleReduction& sample, const Vector6d& mean_net_loads,
                                       double alpha_set_rad, double beta_set_rad, double q_Pa,
                                       const campaign::BalanceCalibration& balance,
                                       const campaign::Facility& facility);

/// u = sqrt(uA^2 + uB^2) per coefficient, from uA and the Type B variance.
inline PerCoefficient<double> combined_uncertainty(const PerCoefficient<double>& u_A,
                                                   const PerCoefficient<double>& var_B) {
  PerCoefficient<double> u;
  for (const Coefficient c : kAllCoefficients) {
    u[c] = std::sqrt(u_A[c] * u_A[c] + var_B[c]);
  }
  return u;
}

}  // namespace sitfly::reduction
