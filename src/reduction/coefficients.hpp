// Wind-axis forces and the uncorrected coefficients of one sample: drag, side force and
// lift from the body-axis forces at the flow angle, and (Cx, Cy, Cz, Cl, Cm, Cn) with
// the measured q (spec ../shared/spec/tunnel-campaign-format.md, "Axes and signs" and
// "Reduction, in order", steps 6 and 7). The flow angle (step 6) is the set angle plus
// the upflow: the caller passes it (sample.hpp).
//
//   C = (Cx, Cy, Cz, Cl, Cm, Cn) = (D, Side, Lift)/(qS), (L, M, N)/(qSh),
//
// with the loads in body axes about the MRC (transfer.hpp). With R_BT of transfer.hpp at
// the flow angle, the spec's wind-axis formulas are exactly D = -(R_BT^T F)_x,
// Side = (R_BT^T F)_y, Lift = -(R_BT^T F)_z: the rows of W below.
#pragma once

#include <Eigen/Core>

#include "campaign/campaign.hpp"
#include "common/coefficients.hpp"

namespace sitfly::reduction {

using campaign::Vector6d;

/// W(a, b): (D, Side, Lift) = W F_B, rows -(R_BT e_x)^T, (R_BT e_y)^T, -(R_BT e_z)^T at
/// the flow angles (a, b). Worked out once per set angle by the sample loop.
Eigen::Matrix3d wind_axis_rows(double alpha_rad, double beta_rad);

/// Drag, side force and lift from body-axis forces, with W = wind_axis_rows(a, b).
inline Eigen::Vector3d wind_axis_forces(const Vector6d& loads_B, const Eigen::Matrix3d& W) {
  return W * loads_B.head<3>();
}
/// Drag, side force and lift from body-axis forces at the flow angles (a, b).
Eigen::Vector3d wind_axis_forces(const Vector6d& loads_B, double alpha_rad, double beta_rad);

/// (Cx, Cy, Cz, Cl, Cm, Cn) from body-axis loads about the MRC, W = wind_axis_rows() at
/// the flow angle, the measured q, reference area S and length h. Defined here so that
/// the reduction's sample loop inlines it.
inline PerCoefficient<double> coefficients(const Vector6d& loads_B_mrc, const Eigen::Matrix3d& W,
                                           double q_Pa, double S_m2, double h_m) {
  const double per_qS = 1.0 / (q_Pa * S_m2);
  const double per_qSh = per_qS * (1.0 / h_m);
  const Eigen::Vector3d w = wind_axis_forces(loads_B_mrc, W);  // D, Side, Lift
  PerCoefficient<double> C;
  C[Coefficient::Cx] = w[0] * per_qS;
  C[Coefficient::Cy] = w[1] * per_qS;
  C[Coefficient::Cz] = w[2] * per_qS;
  C[Coefficient::Cl] = loads_B_mrc[3] * per_qSh;  // L, M, N
  C[Coefficient::Cm] = loads_B_mrc[4] * per_qSh;
  C[Coefficient::Cn] = loads_B_mrc[5] * per_qSh;
  return C;
}
/// The same at the flow angles (a, b).
PerCoefficient<double> coefficients(const Vector6d& loads_B_mrc, double alpha_rad, double beta_rad,
                                    double q_Pa, double S_m2, double h_m);

}  // namespace sitfly::reduction
