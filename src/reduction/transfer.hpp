// Axes and moment transfer: balance loads rotated from tunnel into body axes with the
// model attitude, and moments carried from the balance moment centre (BMC) to the moment
// reference centre (MRC) (spec ../shared/spec/tunnel-campaign-format.md, "Axes and
// signs" and "Reduction, in order", step 5).
//
// Conventions (spec "Axes and signs", docs/NOTATION.md):
//   - tunnel axes T: x upstream, y starboard, z down; body axes B coincide with T at
//     alpha = beta = 0;
//   - the model's velocity through the air in B is V (cos a cos b, sin b, sin a cos b);
//   - loads F = (X, Y, Z, L, M, N) in N and N*m, exerted on the model.
//
// Attitude: R_BT(a, b) (tunnel components -> body components) is common/tunnel_axes.hpp's
// body_from_tunnel, the one rotation of the reduction, the virtual tunnel and the
// simulator. Its first column is (cos a cos b, sin b, sin a cos b): the upstream
// direction seen from the body, as the spec requires. Physically: the model is yawed by
// -beta about the (vertical) tunnel z axis and then pitched by alpha about its own y
// axis, so the body y axis stays horizontal and gravity stays in the body x-z plane.
#pragma once

#include <Eigen/Core>

#include "campaign/campaign.hpp"
#include "common/tunnel_axes.hpp"  // body_from_tunnel: R_BT

namespace sitfly::reduction {

using campaign::Vector6d;

/// Rotate forces and moments (about the same point) with R.
inline Vector6d rotate_loads(const Eigen::Matrix3d& R, const Vector6d& loads) {
  Vector6d out;
  out << R * loads.head<3>(), R * loads.tail<3>();
  return out;
}

/// M_mrc = M_bmc - d x F, d = MRC - BMC in the loads' axes (spec step 5). Defined here so
/// that the reduction's sample loop inlines it.
inline Vector6d transfer_moments(const Vector6d& loads, const Eigen::Vector3d& d_m) {
  // M - d x F, written out in scalars (no packet reloads of just-stored lanes).
  Vector6d out;
  out[0] = loads[0];
  out[1] = loads[1];
  out[2] = loads[2];
  out[3] = loads[3] - (d_m[1] * loads[2] - d_m[2] * loads[1]);
  out[4] = loads[4] - (d_m[2] * loads[0] - d_m[0] * loads[2]);
  out[5] = loads[5] - (d_m[0] * loads[1] - d_m[1] * loads[0]);
  return out;
}

}  // namespace sitfly::reduction
