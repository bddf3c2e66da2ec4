// Mass properties of the jumper, the values the 6-DOF simulator consumes.
//
// Frames and signs follow docs/NOTATION.md: body frame B with origin Ro at the mid-hip
// point (between the hip joints), x_B along the trunk from the head toward the hips,
// y_B to the jumper's right, z_B = x_B x y_B (out of the back). The inertia tensor is
//
//        [  Jx  -Jxy  -Jxz ]
//   J =  [ -Jxy  Jy   -Jyz ]     Jx = sum m (y^2 + z^2) ...,  Jxy = sum m x y ...
//        [ -Jxz -Jyz   Jz  ]
//
// (the paper's eqs. 3-4 define the products Jxy, Jyz, Jxz as positive sums; the
// tensor carries them with a minus sign, Goldstein 3rd ed. eq. 5.7). Static moments
// S = (Sx, Sy, Sz) = sum m_i p_RoPi_B = m p_RoBcm_B.
#pragma once

#include <Eigen/Core>

namespace sitfly::body {

struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();  ///< p_RoBcm_B
  Eigen::Matrix3d inertia_about_com_kgm2 = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d inertia_about_ref_kgm2 = Eigen::Matrix3d::Zero();  ///< about Ro
  Eigen::Vector3d static_moments_kgm = Eigen::Vector3d::Zero();      ///< S = m com_m
};

/// Mass properties of a jumper whose limbs move relative to the trunk, with the rates
/// the momentum form of the equations of motion needs (paper eqs. 11-13). All rates
/// are derivatives as seen in the body frame B (relative to the trunk).
struct MassState {
  MassProperties properties;
  Eigen::Matrix3d inertia_about_ref_rate_kgm2ps = Eigen::Matrix3d::Zero();  ///< dJ_Ro/dt in B
  Eigen::Vector3d static_moments_rate_kgmps = Eigen::Vector3d::Zero();      ///< dS/dt in B
  /// Angular momentum about Ro of the limbs' motion relative to B:
  /// sum_i [ m_i p_RoPi x v_Pi_rel + I_i w_i_rel ], expressed in B.
  Eigen::Vector3d relative_angular_momentum_kgm2ps = Eigen::Vector3d::Zero();
};

}  // namespace sitfly::body
