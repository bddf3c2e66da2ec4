// Spec step 9: uncertainty.hpp.
#include "reduction/uncertainty.hpp"

#include "common/units.hpp"
#include "reduction/statistics.hpp"

namespace sitfly::reduction {

TypeA type_a(const std::array<std::vector<double>, 6>& series) {
  TypeA out;
  for (int k = 0; k < 6; ++k) {
    const SeriesStatistics st = autocorrelated_mean(series[static_cast<std::size_t>(k)]);
    out.mean[k] = st.mean;
    out.u[k] = st.standard_uncertainty;
    out.tau[k] = st.autocorrelation_time;
    out.nu[k] = st.degrees_of_freedom;
  }
  return out;
}

Vector6d type_b_variance(SampleReduction& sample, const Vector6d& mean_net, double a0, double b0,
                         double q_Pa, const campaign::BalanceCalibration& balance,
                         const campaign::Facility& facility) {
  const double u_angle_rad = deg_to_rad(facility.alpha_uncertainty_deg);
  Vector6d var_b = Vector6d::Zero();
  auto contribute = [&](const Vector6d& dF, double dq, double da, double db) {
    const Vector6d plus = sample.evaluate(mean_net + dF, a0 + da, b0 + db, q_Pa + dq).wc.C;
    const Vector6d minus = sample.evaluate(mean_net - dF, a0 - da, b0 - db, q_Pa - dq).wc.C;
    var_b += (0.5 * (plus - minus)).cwiseAbs2();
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
