// The physics of the virtual tunnel: from true (corrected) coefficients to the loads the
// balance feels, by inverting the reduction of the tunnel spec step by step
// (/work/shared/spec/tunnel-campaign-format.md, "Reduction, in order").
//
// The reduction goes readings -> loads -> tares -> moment transfer -> wind axes at the
// flow angle alpha_g = alpha_set + upflow (steps 5-7) -> wall corrections (step 8):
//
//   eps_sb = K V / C^1.5,  eps_wb = (theta/2) Cx_u S / C,  q_c = q (1 + eps_sb + eps_wb)^2
//   C_qc = C_u q / q_c;    alpha = alpha_g + k Cz_qc;   Cx = Cx_qc + k Cz_qc^2,  k = delta S/C
//
// The virtual tunnel walks the chain backwards (corrected_alpha, uncorrect, then the
// load functions below), so that a reduction that follows the spec recovers the truth
// exactly in the absence of noise. Angles in radians, loads in N and N*m, ordered
// X, Y, Z, L, M, N. R_BT (body_from_tunnel, common/tunnel_axes.hpp) is the wind-to-body
// matrix of flight mechanics: its first column is the spec's v_air_B / V =
// (cos a cos b, sin b, sin a cos b).
#pragma once

#include <Eigen/Core>

#include "common/tunnel_axes.hpp"
#include "synth/spec.hpp"

namespace sitfly::synth {

/// Wall-correction constants of spec step 8 for this facility and model.
struct WallCorrections {
  double eps_sb = 0.0;       ///< solid blockage K V / C^1.5 (0 for open sections)
  double wake_per_Cx = 0.0;  ///< eps_wb / Cx_u = (theta/2) S / C (0 for open sections)
  double k_lift = 0.0;       ///< k = delta S / C, rad per unit Cz
};
WallCorrections wall_corrections(const FacilitySpec& facility, const ModelSpec& model);

/// Solves alpha = alpha_flow + k (Cz(alpha) + dCz) for the corrected alpha (spec step 8,
/// lift interference), by Newton iteration from alpha_flow. dCz is the wake noise on Cz.
double corrected_alpha(const TruthModel& truth, double alpha_flow_rad, double k_lift, double dCz);

/// Inverse of spec step 8 on the coefficients: from the corrected coefficients C (at
/// the corrected alpha) to the uncorrected ones C_u formed with the measured q.
/// Cx_qc = Cx - k Cz^2, then Cx_u solves Cx_u = Cx_qc (1 + eps_sb + w Cx_u)^2 (Newton),
/// and every C_u = C_qc (1 + eps_sb + w Cx_u)^2.
PerCoefficient<double> uncorrect(const PerCoefficient<double>& corrected,
                                 const WallCorrections& wall);

/// Aerodynamic loads about the balance moment centre in body axes from uncorrected
/// coefficients: wind-axis D, Side, Lift at the flow angle (inverse of the spec's
/// formulas, F_B = R_BT (-D, Side, -Lift)), moments about the MRC, then
/// M_bmc = M_mrc + d x F (inverse of step 5).
Vector6d aero_loads_body(const PerCoefficient<double>& uncorrected, double q_Pa,
                         double alpha_flow_rad, double beta_rad, const ModelSpec& model);

/// Loads in body axes about the BMC expressed in the balance's own axes: identity for a
/// body balance, rotation by the set attitude (R_TB = R_BT^T) for a tunnel balance.
Vector6d to_balance_axes(const Vector6d& loads_body, BalanceAxes axes, double alpha_set_rad,
                         double beta_set_rad);

/// Gravity loads (gravity along tunnel +z) of a model of mass m with centre of gravity
/// at p_cg (from the BMC, body axes), in balance axes, minus those at the zero
/// attitude alpha = beta = 0 (the zero point is taken wind off at that attitude).
Vector6d gravity_loads(double mass_kg, const Eigen::Vector3d& cg_from_bmc_m, BalanceAxes axes,
                       double alpha_set_rad, double beta_set_rad);

}  // namespace sitfly::synth
