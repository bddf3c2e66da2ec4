// Spec steps 6 and 7: coefficients.hpp.
#include "reduction/coefficients.hpp"

#include "reduction/transfer.hpp"

namespace sitfly::reduction {

Eigen::Matrix3d wind_axis_rows(double alpha_rad, double beta_rad) {
  const Eigen::Matrix3d R = body_from_tunnel(alpha_rad, beta_rad);
  Eigen::Matrix3d W;
  W.row(0) = -R.col(0).transpose();  // D = -(R_BT^T F)_x
  W.row(1) = R.col(1).transpose();   // Side = (R_BT^T F)_y
  W.row(2) = -R.col(2).transpose();  // Lift = -(R_BT^T F)_z
  return W;
}

Eigen::Vector3d wind_axis_forces(const Vector6d& loads_B, double alpha_rad, double beta_rad) {
  return wind_axis_forces(loads_B, wind_axis_rows(alpha_rad, beta_rad));
}

PerCoefficient<double> coefficients(const Vector6d& loads_B_mrc, double alpha_rad, double beta_rad,
                                    double q_Pa, double S_m2, double h_m) {
  return coefficients(loads_B_mrc, wind_axis_rows(alpha_rad, beta_rad), q_Pa, S_m2, h_m);
}

}  // namespace sitfly::reduction
