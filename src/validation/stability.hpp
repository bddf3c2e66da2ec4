// Stability of the steady fall: the 6-DOF linearised about its equilibrium.
//
// Equilibrium. At altitude h, with the density frozen there, the steady fall is a
// straight descent at constant velocity with w = 0: the aerodynamic resultant balances
// the weight and the moment about the CoM vanishes. Starting from the quasi-steady trim
// (alpha_t, glide angle gamma, v_t(h); quasi_steady.hpp) and the attitude that puts the
// path at gamma from the vertical in the x-z plane of W, theta = alpha_t - pi/2 +- gamma,
// a Newton iteration on (theta, u, w) zeroes dP_x/dt, dP_z/dt and dH_y/dt of the
// simulator's own equations (simulation/dynamics.hpp), so the linearisation is about
// the 6-DOF's equilibrium, not the quasi-steady estimate.
//
// Linearisation. The perturbation is x = (dtheta_B (3), dv_WRo_B (3), dw_WB_B (3)): a
// small rotation in body axes, q_WB = q0 (x) exp(dtheta/2), and velocity increments.
// Position does not enter (the density is frozen; heading and position are neutral).
// With constant mass geometry the momenta are linear in the velocities, so
//   d(dtheta)/dt = 2 vec(q^-1 (x) dq/dt),   d(v, w)/dt = M^-1 d(P, H_o)/dt,
// where M is the 6x6 mass matrix of dynamics.hpp. A = df/dx by central differences
// (steps `perturbation_rad`, `perturbation_mps`, `perturbation_radps`) and its
// eigenvalues by Eigen::EigenSolver (real Schur / QR algorithm; Golub & Van Loan,
// Matrix Computations, 4th ed., sec. 7.5).
//
// Reading the eigenvalues (Etkin & Reid, Dynamics of Flight, 3rd ed., sec. 6.2):
// lambda = n + i omega; period T = 2 pi / |omega|; a decaying mode (n < 0) halves in
// t_half = ln 2 / |n|, a growing one (n > 0) doubles in t_double = ln 2 / n. A mode is
// "longitudinal" when its eigenvector lies mostly in (dtheta_y, du, dw, dq), else
// "lateral". |lambda| below `neutral_tolerance_per_s` is neutral (heading about the
// vertical). Dynamically stable: every non-neutral eigenvalue has n < 0. Statically
// stable in pitch: dCm/dalpha about the CoM < 0 (from the quasi-steady trim).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "simulation/dynamics.hpp"
#include "validation/quasi_steady.hpp"

namespace sitfly::validation {

struct StabilityOptions {
  double altitude_m = 1000.0;        ///< where the steady fall is linearised
  double perturbation_rad = 1e-6;    ///< central-difference step of the attitude
  double perturbation_mps = 1e-5;    ///< of the velocity
  double perturbation_radps = 1e-6;  ///< of the angular velocity
  double neutral_tolerance_per_s = 1e-4;
  int newton_iterations = 30;
};

struct EigenMode {
  double re_per_s = 0.0;
  double im_radps = 0.0;          ///< >= 0 (each complex pair is listed once)
  double period_s = 0.0;          ///< 0 for a real eigenvalue
  double time_to_half_s = 0.0;    ///< 0 unless decaying
  double time_to_double_s = 0.0;  ///< 0 unless growing
  std::string kind;               ///< "longitudinal oscillation", "lateral subsidence", ...
};

struct StabilityResult {
  bool ok = false;
  std::string message;
  double altitude_m = 0.0;
  double airspeed_mps = 0.0;          ///< of the equilibrium
  double alpha_rad = 0.0;             ///< of the equilibrium
  double theta_rad = 0.0;             ///< pitch angle of the equilibrium attitude
  double equilibrium_residual = 0.0;  ///< |(dP/dt, dH/dt)| left by Newton, SI
  Eigen::Matrix<double, 9, 9> A = Eigen::Matrix<double, 9, 9>::Zero();
  std::vector<EigenMode> modes;  ///< sorted by decreasing real part
  bool static_stable = false;
  bool dynamic_stable = false;
  std::string statement;  ///< one sentence for the report
};

/// Find the equilibrium near the quasi-steady trim and linearise there (header).
/// `dynamics` must have a constant mass model.
StabilityResult analyse_stability(const simulation::Dynamics& dynamics,
                                  const QuasiSteadyResult& quasi_steady,
                                  const StabilityOptions& options = {});

}  // namespace sitfly::validation
