// The tunnel model against a real flight: the tunnel-identified jumper flown from a jump
// log's exit through the wind the log's fit identified, and its fall held against the
// logged one (docs/jumplog.md, "The tunnel model against the flight").
//
//  1. The flight: the 6-DOF simulator (the builder of simulate and validate,
//     simulation/jumper_flight.hpp) from the log's exit altitude, at the aircraft's
//     ground velocity (the jumper's heading = the aircraft's track), in trim relative to
//     it (pitched at the static trim alpha about the CoM: a jumper presents to the
//     relative wind; with the vertical fall's trim attitude instead the flow would start
//     at alpha ~ -80 deg, a pitch transient of ~30 s that no jumper flies), or the
//     vertical fall's trim attitude when the aircraft does not move over the ground,
//     through the identified wind (piecewise linear in altitude, ends
//     held), in air of the log's density (US 1976 scaled by the log's pressure ratio),
//     down to the log's deployment altitude. Its vertical speed against altitude beside
//     the log's and the quasi-steady v_t(h) cos gamma (quasi_steady.hpp) at the same mass.
//  2. Drag areas: the flight's is the fit's CdS = m (CdS/m) (its mean over the fit window,
//     u from the fit's covariance, g^T C g, jumplog fit.cpp); the tunnel's is Cx(a_t) S at
//     the trim about the jumper's CoM (drag: the force along the airspeed, as in the fit),
//     u from the model's 1-sigma band of Cx at a_t. The ratio r = CdS_flight / (Cx S) and
//     its uncertainty by first-order propagation of two independent experiments (GUM,
//     JCGM 100:2008, eq. 10; the mass exact):
//         (u_r / r)^2 = (u_CdS / CdS)^2 + (u_Cx / Cx)^2.
//  3. The exit mass that makes them agree: the mass m* at which the tunnel jumper's steady
//     vertical speed in sea-level air, sqrt(2 m g / (rho0 S C_R)) cos gamma (quasi-steady,
//     with the trim about the CoM of the jumper of mass m: the fixed rig moves the CoM),
//     equals the flight's, that of the identified point mass in a steady glide,
//         v_sl = sqrt(2 g / (rho0 sqrt(d^2 + l^2))) d / sqrt(d^2 + l^2),
//     d = CdS/m, l = ClS/m (drag and lift resultant = weight; descent along the path
//     inclined atan(l/d) to the vertical). Found by bisection (common/bisection.hpp) of
//     v_tunnel(m) - v_sl on [rig + 1 kg, 1000 kg]. Since v ~ sqrt(m), to first order
//         (u_m* / m*)^2 = (2 u_vsl / v_sl)^2 + (2 u_vt / v_t)^2,
//     u_vsl from u_d, u_l and the fit's covariance of (d, l) (u_vsl^2 = a^2 u_d^2 +
//     b^2 u_l^2 + 2 a b cov(d, l), a and b the partial derivatives of the v_sl formula;
//     GUM eq. 13), u_vt from the bands of Cx and Cz through the same derivatives.
#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aero/model.hpp"
#include "common/json.hpp"
#include "jumplog/jumplog.hpp"
#include "simulation/flight_request.hpp"
#include "simulation/simulate.hpp"

namespace sitfly::validation {

struct LogComparisonSetup {
  /// The jumper (stature, table, rig, pose) and the aerodynamic choices flown
  /// (simulation/flight_request.hpp; aero.model_source names the model). The model
  /// compared is flown as its first configuration; the log gives the initial state, the
  /// air, the wind and the stops, and mass_kg below the exit mass.
  simulation::FlightRequest flight;
  /// Exit mass, kg; nullopt: the log's --mass, else the default jumper's (stated in the
  /// output).
  std::optional<double> mass_kg;
  double step_s = 2e-3;           ///< RK4 step of the 6-DOF
  bool calm_air = false;          ///< fly in calm air instead of the identified wind
  double altitude_step_m = 10.0;  ///< of the vertical-speed-vs-altitude table
  double min_mass_kg = 0.0;       ///< of the bracket of m*; 0: rig mass + 1 kg
  double max_mass_kg = 1000.0;
};

/// The steady vertical speed of a point mass with drag and lift areas per kg d, l in air
/// of density rho under gravity g (header, step 3), and its partial derivatives.
struct SteadyDescent {
  double v_mps = 0.0;
  double dv_dd = 0.0, dv_dl = 0.0;  ///< (m/s) / (m^2/kg)
};
SteadyDescent steady_descent(double drag_area_per_kg_m2pkg, double lift_area_per_kg_m2pkg,
                             double rho_kgm3, double g_mps2);

struct ComparisonRow {
  double altitude_m = 0.0;
  double log_mps = 0.0;           ///< NaN where the log does not pass this altitude
  double simulated_mps = 0.0;     ///< the 6-DOF at the mass flown
  double quasi_steady_mps = 0.0;  ///< v_t(h) cos gamma at the mass flown
  double matched_mps = 0.0;       ///< the 6-DOF at m* (NaN without m*)
};

struct LogComparison {
  bool ok = false;
  std::string statement;
  std::string model_source, configuration;
  std::filesystem::path pose_file;  ///< the pose file the jumper was built from (read)
  double mass_kg = 0.0;
  bool mass_assumed = false;  ///< no mass given: 70 kg
  double stature_m = 0.0;
  double exit_altitude_m = 0.0, deployment_altitude_m = 0.0;
  Eigen::Vector3d exit_velocity_W_mps = Eigen::Vector3d::Zero();
  double pressure_ratio = 1.0;
  bool calm_air = false;
  /// false: the fit held the flight's lift at 0 (jumplog fit.cpp): its drag area then
  /// carries the lift's part of the force, and its u is conditional on l = 0.
  bool flight_lift_identified = true;
  // Drag areas and their ratio (step 2).
  double flight_drag_area_m2 = 0.0, u_flight_drag_area_m2 = 0.0;
  double trim_alpha_rad = 0.0, Cx = 0.0, u_Cx = 0.0, Cz = 0.0, u_Cz = 0.0, C_R = 0.0;
  double area_m2 = 0.0;
  double tunnel_drag_area_m2 = 0.0, u_tunnel_drag_area_m2 = 0.0;
  double drag_area_ratio = 0.0, u_drag_area_ratio = 0.0;
  // Steady sea-level vertical speeds and the matching mass (step 3).
  double flight_steady_mps = 0.0, u_flight_steady_mps = 0.0;
  double tunnel_steady_mps = 0.0, u_tunnel_steady_mps = 0.0;  ///< at mass_kg
  std::optional<double> matching_mass_kg;
  double u_matching_mass_kg = 0.0;
  std::string matching_statement;
  // The flights (step 1).
  simulation::Result simulated;               ///< at mass_kg
  std::optional<simulation::Result> matched;  ///< at m*
  double log_freefall_time_s = 0.0;
  std::vector<ComparisonRow> rows;                 ///< exit to deployment, every altitude_step_m
  double rms_vertical_speed_difference_mps = 0.0;  ///< simulated - log over the rows
};

/// Steps 1-3 of the header for an analysed log with a jump and a converged fit. Throws
/// sitfly::Error when the log has no jump or no identified flight (nothing to compare),
/// and for a model that cannot be flown (simulation/jumper_flight.hpp).
LogComparison compare_with_log(const aero::Model& model, const jumplog::Analysis& log,
                               const LogComparisonSetup& setup);

/// DIR/comparison.csv: altitude_m, log_vertical_speed_mps, simulated_vertical_speed_mps,
/// quasi_steady_vertical_speed_mps, matched_mass_vertical_speed_mps (empty: not defined).
std::string comparison_csv(const LogComparison& comparison);
/// The `comparison` object of jump.json (keys in docs/jumplog.md).
Json comparison_json(const LogComparison& comparison);

}  // namespace sitfly::validation
