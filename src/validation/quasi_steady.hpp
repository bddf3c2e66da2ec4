// Quasi-steady fall predicted from the identified model alone (no 6-DOF).
//
// 1. Moments about the jumper's centre of mass. The tunnel gives Cm about the moment
//    reference centre P (the MRC), whose full-scale position from the mid-hip point Ro
//    is p_RoP_B = p_RoMrc_B_m * L / h (spec, [model] mrc_in_body_m; docs/NOTATION.md,
//    lengths scale by L/h). The body model gives the CoM G, p_RoBcm_B. With the force
//    coefficients in body axes (spec "Axes and signs", inverted at beta = 0)
//        C_X = -Cx cos a + Cz sin a,     C_Z = -Cx sin a - Cz cos a,
//    the transfer M_G = M_P + r_GP x F (Etkin & Reid, Dynamics of Flight, 3rd ed.,
//    sec. 2.3) gives, with r = p_RoP_B - p_RoBcm_B and the reference length L,
//        Cm_G(a) = Cm_P(a) + (r_z C_X(a) - r_x C_Z(a)) / L.
// 2. Trim: Cm_G(a_t) = 0 with dCm_G/da < 0 (static stability in pitch, Etkin & Reid
//    sec. 2.4), searched over the identified range and refined by bisection.
// 3. At trim the aerodynamic resultant balances the weight (steady, unaccelerated fall):
//        C_R = sqrt(Cx^2 + Cy^2 + Cz^2),   v_t(h) = sqrt(2 m g(h) / (rho(h) S C_R)),
//    with S = S_model (L/h)^2 (contract 6), and the path is inclined to the vertical by
//    the glide angle gamma = atan(Cz / Cx) (lift/drag = tan gamma; Hoerner, Fluid-Dynamic
//    Lift, ch. 1). The vertical speed is v_t cos gamma, the horizontal v_t sin gamma.
// 4. Fall and drift: pure quasi-steady (the jumper at v_t(h) from the drop altitude on)
//        T_qs = integral dh / (v_t(h) cos gamma),   D_qs = (h0 - h_ground) tan gamma;
//    and a point-mass fall from rest at the trim coefficients (2-D, drag against the
//    velocity and lift normal to it, RK4), which includes the acceleration phase that
//    the 6-DOF also flies (the jumper lags v_t(h): still accelerating high up, faster
//    than v_t lower down as the air thickens); its speeds, fall time and drift are the
//    ones compared with the 6-DOF.
//
// Units: SI inside (m, s, kg, rad); *_deg only in outputs.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "aero/model.hpp"
#include "atmosphere/atmosphere.hpp"

namespace sitfly::validation {

/// The jumper that falls: mass, size, centre of mass, where it starts.
struct FlightCase {
  double mass_kg = 70.0;                                  ///< exit mass (body + rig)
  double stature_m = 1.7;                                 ///< L, full-scale reference length
  Eigen::Vector3d p_RoBcm_B_m = Eigen::Vector3d::Zero();  ///< CoM from the mid-hip point
  double drop_altitude_m = 2000.0;                        ///< geometric, above sea level
  double ground_altitude_m = 0.0;                         ///< the fall ends here
};

struct QuasiSteadyOptions {
  /// Altitudes of the terminal-velocity table, m (those outside the fall are skipped).
  /// Multiples of the simulator's speed-report interval (250 m) so the 6-DOF reports them.
  std::vector<double> table_altitudes_m = {1500.0, 1000.0, 500.0, 250.0};
  double trim_scan_step_deg = 0.25;  ///< scan step of the trim search over the range
  double integration_step_s = 0.01;  ///< RK4 step of the point-mass fall
  double quadrature_step_m = 1.0;    ///< altitude step of the T_qs integral (midpoint)
};

struct TerminalVelocityRow {
  double altitude_m = 0.0;
  double density_kgm3 = 0.0;
  double v_t_mps = 0.0;               ///< along the path
  double vertical_mps = 0.0;          ///< v_t cos gamma
  double horizontal_mps = 0.0;        ///< v_t sin gamma
  double point_mass_speed_mps = 0.0;  ///< speed of the point-mass fall from rest here
};

struct QuasiSteadyResult {
  bool ok = false;
  std::string message;          ///< why not ok, or a one-line summary
  double trim_alpha_rad = 0.0;  ///< about the CoM
  double dCm_dalpha_per_rad = 0.0;
  std::vector<double> other_trims_rad;  ///< further stable trims in the range, if any
  double Cx = 0, Cy = 0, Cz = 0;        ///< at trim
  double C_R = 0.0;
  double lift_to_drag = 0.0;                              ///< Cz / Cx
  double glide_angle_rad = 0.0;                           ///< atan(Cz / Cx), path from the vertical
  double area_m2 = 0.0;                                   ///< full-scale S
  Eigen::Vector3d p_RoMrc_B_m = Eigen::Vector3d::Zero();  ///< full-scale MRC
  std::vector<TerminalVelocityRow> table;
  double fall_time_s = 0.0;             ///< pure quasi-steady T_qs
  double drift_m = 0.0;                 ///< pure quasi-steady D_qs (signed with Cz)
  double point_mass_fall_time_s = 0.0;  ///< from rest, trim coefficients
  double point_mass_drift_m = 0.0;      ///< magnitude
};

/// Cm about the CoM at alpha (beta = 0), step 1 of the header; p_BcmP_B_m = r, from the
/// CoM to the full-scale MRC.
double pitching_moment_about_com(const aero::Model& model, const Eigen::Vector3d& p_BcmP_B_m,
                                 double stature_m, double alpha_rad);

/// Steps 1-4 of the header.
QuasiSteadyResult predict_quasi_steady(const aero::Model& model, const FlightCase& flight,
                                       const atmosphere::Atmosphere& air,
                                       const QuasiSteadyOptions& options = {});

/// v_t(h) = sqrt(2 m g(h) / (rho(h) S C_R)), m/s.
double terminal_velocity_mps(double mass_kg, double area_m2, double C_R,
                             const atmosphere::Atmosphere& air, double altitude_m);

}  // namespace sitfly::validation
