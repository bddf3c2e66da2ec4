// Spec step 9: uncertainty.hpp.
#include "reduction/uncertainty.hpp"

#include "common/units.hpp"
#include "reduction/statistics.hpp"

namespace sitfly::reduction {

TypeA type_a(const PerCoefficient<std::vector<double>>& series) {
  TypeA out;
  for (const Coefficient c : kAllCoefficients) {
    const SeriesStatistics st = autocorrelated_mean(series[c]);
    out.mean[c] = st.mean;
    out.u[c] = st.standard_uncertainty;
    out.tau[c] = st.autocorrelation_time;
    out.nu[c] = st.degrees_of_freedom;
  }
  return out;
}

PerCoefficient<double> type_b_variance(SampleReduction& sample, const Vector6d& mean_net, double a0,
                                       double b0, double q_Pa,
                                       const campaign::BalanceCalibration& balance,
                                       const campaign::Facility& facility) {
  const double u_angle_rad = deg_to_rad(facility.alpha_uncertainty_deg);
  PerCoefficient<double> var_b;
  auto contribute = [&](const Vector6d& dF, double dq, double da, double db) {
    const PerCoefficient<double> plus =
        sample.evaluate(mean_net + dF, a0 + da, b0 + db, q_Pa + dq).wc.C;
    const PerCoefficient<double> minus =
        sample.evaluate(mean_net - dF, a0 - da, b0 - db, q_Pa - dq).wc.C;
    for (const Coefficient c : kAllCoefficients) {
      const double half_difference = 0.5 * (plus[c] - minus[c]);
      var_b[c] += half_difference * half_difference;
    }
  };
  for (int k = 0; k < 6; ++k) {
    if (balance.load_uncertainty[k] > 0.0) {
      contribute(Vector6d::Unit(k) * balance.load_uncertainty[k], 0.0, 0.0, 0.0);
    }
  }
  if (facility.q_uncertainty_rel > 0.0) {
    contribute(Vector6d::Zero(), facility.q_uncertainty_rel * q_Pa, 0.0, 0.0);
  }
  if (u_angle_rad > 0.0) {
    contribute(Vector6d::Zero(), 0.0, u_angle_rad, 0.0);
    contribute(Vector6d::Zero(), 0.0, 0.0, u_angle_rad);
  }
  return var_b;
}

}  // namespace sitfly::reduction
