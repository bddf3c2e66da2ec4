#include "synth/tunnel.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "common/units.hpp"

namespace sitfly::synth {

WallCorrections wall_corrections(const FacilitySpec& facility, const ModelSpec& model) {
  const double C = facility.section_area_m2();
  const double S = model.reference_area_m2;
  WallCorrections w;
  if (facility.closed) {
    // Spec step 8: eps_sb = K V / C^1.5 (solid blockage), eps_wb = (theta/2) Cx_u S / C
    // (Maskell bluff-body wake blockage).
    w.eps_sb = facility.solid_blockage_factor * model.volume_m3 / std::pow(C, 1.5);
    w.wake_per_Cx = 0.5 * facility.maskell_theta * S / C;
  }
  // Spec step 8: k = delta S / C, for closed and open sections alike.
  w.k_lift = facility.lift_interference_delta * S / C;
  return w;
}

double corrected_alpha(const TruthModel& truth, double alpha_flow_rad, double k_lift, double dCz) {
  const auto& cz = truth.series[Coefficient::Cz];
  double alpha = alpha_flow_rad;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double f = alpha - alpha_flow_rad - k_lift * (cz.value(alpha) + dCz);
    const double df = 1.0 - k_lift * cz.derivative(alpha);
    const double step = f / df;
    alpha -= step;
    if (std::abs(step) < 1e-15) {
      break;
    }
  }
  return alpha;
}

PerCoefficient<double> uncorrect(const PerCoefficient<double>& corrected,
                                 const WallCorrections& wall) {
  PerCoefficient<double> qc = corrected;
  // Undo Cx = Cx_qc + k Cz^2 (spec step 8; Cz itself is not changed by that step).
  qc[Coefficient::Cx] = corrected[Coefficient::Cx] -
                        wall.k_lift * corrected[Coefficient::Cz] * corrected[Coefficient::Cz];
  // Solve x = c (1 + e + w x)^2 for x = Cx_u by Newton from x = c (1 + e)^2.
  const double c = qc[Coefficient::Cx];
  const double e = wall.eps_sb;
  const double w = wall.wake_per_Cx;
  double x = c * (1.0 + e) * (1.0 + e);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double g = 1.0 + e + w * x;
    const double f = x - c * g * g;
    const double df = 1.0 - 2.0 * c * w * g;
    const double step = f / df;
    x -= step;
    if (std::abs(step) <= 1e-16 * (1.0 + std::abs(x))) {
      break;
    }
  }
  const double g = 1.0 + e + w * x;
  PerCoefficient<double> u = qc * (g * g);  // C_u = C_qc q_c / q
  u[Coefficient::Cx] = x;
  return u;
}

Vector6d aero_loads_body(const PerCoefficient<double>& uncorrected, double q_Pa,
                         double alpha_flow_rad, double beta_rad, const ModelSpec& model) {
  const double qS = q_Pa * model.reference_area_m2;
  const double qSh = qS * model.reference_length_m;
  // The spec's D = -c1.F, Side = c2.F, Lift = -c3.F with c_i the columns of R_BT, so
  // F_B = R_BT (-D, Side, -Lift).
  const Eigen::Vector3d wind(-uncorrected[Coefficient::Cx] * qS, uncorrected[Coefficient::Cy] * qS,
                             -uncorrected[Coefficient::Cz] * qS);
  const Eigen::Vector3d force_B = body_from_tunnel(alpha_flow_rad, beta_rad) * wind;
  const Eigen::Vector3d moment_mrc_B(uncorrected[Coefficient::Cl] * qSh,
                                     uncorrected[Coefficient::Cm] * qSh,
                                     uncorrected[Coefficient::Cn] * qSh);
  // Inverse of spec step 5: M_mrc = M_bmc - d x F.
  const Eigen::Vector3d moment_bmc_B = moment_mrc_B + model.mrc_from_bmc_m.cross(force_B);
  Vector6d loads;
  loads << force_B, moment_bmc_B;
  return loads;
}

Vector6d to_balance_axes(const Vector6d& loads_body, BalanceAxes axes, double alpha_set_rad,
                         double beta_set_rad) {
  if (axes == BalanceAxes::kBody) {
    return loads_body;
  }
  // Spec step 5: a tunnel balance's loads are rotated into body axes with the attitude;
  // here the other way round, R_TB = R_BT^T.
  const Eigen::Matrix3d tunnel_from_body =
      body_from_tunnel(alpha_set_rad, beta_set_rad).transpose();
  Vector6d out;
  out << tunnel_from_body * loads_body.head<3>(), tunnel_from_body * loads_body.tail<3>();
  return out;
}

namespace {
Vector6d absolute_gravity_loads(double mass_kg, const Eigen::Vector3d& cg_from_bmc_m,
                                BalanceAxes axes, double alpha_rad, double beta_rad) {
  const Eigen::Vector3d weight_T(0.0, 0.0, mass_kg * kStandardGravity_mps2);
  const Eigen::Matrix3d R_BT = body_from_tunnel(alpha_rad, beta_rad);
  Vector6d loads;
  if (axes == BalanceAxes::kBody) {
    const Eigen::Vector3d weight_B = R_BT * weight_T;
    loads << weight_B, cg_from_bmc_m.cross(weight_B);
  } else {
    const Eigen::Vector3d cg_T = R_BT.transpose() * cg_from_bmc_m;
    loads << weight_T, cg_T.cross(weight_T);
  }
  return loads;
}
}  // namespace

Vector6d gravity_loads(double mass_kg, const Eigen::Vector3d& cg_from_bmc_m, BalanceAxes axes,
                       double alpha_set_rad, double beta_set_rad) {
  return absolute_gravity_loads(mass_kg, cg_from_bmc_m, axes, alpha_set_rad, beta_set_rad) -
         absolute_gravity_loads(mass_kg, cg_from_bmc_m, axes, 0.0, 0.0);
}

}  // namespace sitfly::synth
