// The per-sample work of a wind run: net balance loads (tares removed, tare_lookup.hpp)
// to the corrected coefficients and flow angle of one sample, by the step functions in
// spec order (spec ../shared/spec/tunnel-campaign-format.md, "Reduction, in order",
// steps 5-8): rotate_loads and transfer_moments (transfer.hpp), the flow angle and
// coefficients (coefficients.hpp), the wall corrections (corrections.hpp). Type B
// (uncertainty.hpp) propagates through this same function.
#pragma once

#include <limits>

#include <Eigen/Core>

#include "campaign/campaign.hpp"
#include "reduction/coefficients.hpp"
#include "reduction/corrections.hpp"
#include "reduction/transfer.hpp"

namespace sitfly::reduction {

using campaign::Vector6d;

/// Steps 5-8 of one sample, with the campaign's geometry fixed and the attitude
/// (R_BT at the set angle, the wind-axis rows at the flow angle) worked out once per set
/// angle: consecutive samples of a point share it.
class SampleReduction {
 public:
  explicit SampleReduction(const campaign::Campaign& c);

  struct Output {
    WallCorrected wc;        ///< corrected coefficients and each correction
    double alpha_rad = 0.0;  ///< corrected flow angle: set + upflow + lift interference
  };

  /// The sample's net loads (balance axes, BMC), set angles and measured q.
  Output evaluate(const Vector6d& net_loads, double alpha_set_rad, double beta_set_rad,
                  double q_Pa);

 private:
  bool tunnel_axes_;
  Eigen::Vector3d d_m_;  ///< MRC - BMC, body axes
  double S_m2_;
  double h_m_;
  double upflow_rad_;
  WallCorrector walls_;
  double cached_alpha_ = std::numeric_limits<double>::quiet_NaN();
  double cached_beta_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix3d R_BT_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d W_ = Eigen::Matrix3d::Identity();  ///< wind-axis rows at the flow angle
};

// Defined here so that the reduction's sample loop inlines it.
inline SampleReduction::Output SampleReduction::evaluate(const Vector6d& net_loads,
                                                         double alpha_set_rad, double beta_set_rad,
                                                         double q_Pa) {
  if (alpha_set_rad != cached_alpha_ || beta_set_rad != cached_beta_) {
    cached_alpha_ = alpha_set_rad;
    cached_beta_ = beta_set_rad;
    R_BT_ = body_from_tunnel(alpha_set_rad, beta_set_rad);           // model attitude
    W_ = wind_axis_rows(alpha_set_rad + upflow_rad_, beta_set_rad);  // step 6: flow angle
  }
  Vector6d F = tunnel_axes_ ? rotate_loads(R_BT_, net_loads) : net_loads;  // step 5
  F = transfer_moments(F, d_m_);
  Output out;
  out.wc = walls_.apply(coefficients(F, W_, q_Pa, S_m2_, h_m_), q_Pa);  // steps 7, 8
  out.alpha_rad = alpha_set_rad + upflow_rad_ + out.wc.dalpha_rad;
  return out;
}

}  // namespace sitfly::reduction
