// Weight and support tares: the loads the balance reads with the wind off (the model's
// weight) and from the support alone, as tables interpolated in the set angles, or the
// weight computed from the model's mass and centre of gravity (spec
// ../shared/spec/tunnel-campaign-format.md, "Reduction, in order", steps 3 and 4).
// Which tare a wind run uses, and its lookup per sample: tare_lookup.hpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "campaign/campaign.hpp"

namespace sitfly::reduction {

using campaign::Vector6d;

/// A tare point: loads (balance axes) at set angles. For support tares the loads are
/// divided by the point's q (N/Pa), so that the tare scales with q (spec step 4).
struct TarePoint {
  double alpha_deg = 0.0;
  double beta_deg = 0.0;
  Vector6d loads = Vector6d::Zero();
};

/// Linear interpolation of tare points in alpha, and in beta when the sweep has more
/// than one beta (then bilinear: in alpha along each beta level, then in beta). Points
/// at equal angles (within 1e-6 deg) are averaged. An angle more than `tolerance_deg`
/// outside the sweep is an error, not an extrapolation; within it the end value holds
/// (spec step 3). A sweep at a single beta is used for every beta.
class TareTable {
 public:
  TareTable() = default;
  TareTable(std::vector<TarePoint> points, double tolerance_deg);
  bool empty() const { return levels_.empty(); }
  /// Interpolated loads, or nullopt with `why` set (angle outside the sweep).
  std::optional<Vector6d> at(double alpha_deg, double beta_deg, std::string& why) const;

 private:
  struct Level {
    double beta_deg = 0.0;
    std::vector<double> alpha_deg;
    std::vector<Vector6d> loads;
  };
  std::optional<Vector6d> along_alpha(const Level& level, double alpha_deg, std::string& why) const;
  std::vector<Level> levels_;  // sorted by beta
  double tolerance_deg_ = 0.05;
};

/// Weight loads minus those at the zero attitude (spec step 3, no tare run): gravity
/// m g along tunnel +z acting at the centre of gravity c (body axes, from the BMC).
///   body-axis balance:   F_B = m g R_BT e_z = m g (-sin a, 0, cos a);  M_B = c x F_B
///   tunnel-axis balance: F_T = m g e_z (unchanged);  M_T = (R_BT^T c) x F_T
/// (R_BT: transfer.hpp) and the tare is W(a, b) - W(0, 0), because the zero reading
/// (taken at a = b = 0) already holds the weight at the zero attitude.
Vector6d analytic_weight_tare(double mass_kg, const Eigen::Vector3d& cg_from_bmc_m,
                              double alpha_rad, double beta_rad, campaign::BalanceAxes axes);

}  // namespace sitfly::reduction
