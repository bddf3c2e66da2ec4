// Rigid-body scenarios: a body with constant aerodynamic coefficients flown over the
// flat or the round rotating Earth, from a file in the check-case format
// (`sitfly-check-case/1`, docs/simulation.md; the form in which NASA's 6-DOF check
// cases, NASA TM-2015-218675 (NESC 2015), atmospheric scenarios, are given).
//
// Aerodynamics (ConstantCoefficientAero), with V, alpha, beta, q = rho V^2/2 of the air
// data (aero_loads.hpp) and p, q, r the body rates relative to the air mass (the Earth):
//
//   D = q S CD,  Y = q S CY,  L = q S CL              wind axes -> body (wind_to_body)
//   L_cm = q S b [Cl + b/(2V) (Clp p + Clr r)]
//   M_cm = q S c [Cm + c/(2V)  Cmq q]
//   N_cm = q S b [Cn + b/(2V) (Cnp p + Cnr r)]         about the centre of mass
//
// the damping terms written as rho V S b^2/4 (...) so that they vanish with V (no
// division). The simulator wants moments about the body origin Ro:
// M_Ro = M_cm + p_RoBcm_B x F (NOTATION.md).
//
// The file's keys, units and rules are in docs/simulation.md ("Scenario files"); a bad
// file is a sitfly::Error "<file>: <key>: <rule>".
#pragma once

#include <filesystem>
#include <string>

#include <Eigen/Core>

#include "atmosphere/wind.hpp"
#include "common/json.hpp"
#include "simulation/simulate.hpp"

namespace sitfly::simulation {

struct ConstantCoefficients {
  double reference_area_m2 = 0.0;
  double span_m = 0.0;
  double chord_m = 0.0;
  double CD = 0.0, CY = 0.0, CL = 0.0;
  double Cl = 0.0, Cm = 0.0, Cn = 0.0;
  double Clp = 0.0, Clr = 0.0, Cmq = 0.0, Cnp = 0.0, Cnr = 0.0;  ///< per rad
};

class ConstantCoefficientAero final : public AeroModel {
 public:
  ConstantCoefficientAero(const ConstantCoefficients& c, const Eigen::Vector3d& p_RoBcm_B)
      : c_(c), p_RoBcm_B_(p_RoBcm_B) {}
  AeroLoads loads(const AirData& air) const override;
  Json describe() const override;

 private:
  ConstantCoefficients c_;
  Eigen::Vector3d p_RoBcm_B_;
};

/// A scenario file, read and checked.
struct CheckCase {
  std::string source;  ///< the file it came from (messages)
  std::string name;
  std::string reference;  ///< the file's "source" text
  EarthModel earth = EarthModel::kWgs84Rotating;
  GravityModel gravity = GravityModel::kJ2;
  double duration_s = 0.0;
  double output_interval_s = 0.0;
  double latitude_rad = 0.0;
  double longitude_rad = 0.0;
  double altitude_m = 0.0;
  Eigen::Vector3d v_NED_mps = Eigen::Vector3d::Zero();  ///< relative to the Earth
  double psi_rad = 0.0, theta_rad = 0.0, phi_rad = 0.0;
  Eigen::Vector3d w_EB_B_radps = Eigen::Vector3d::Zero();  ///< relative to the Earth
  double mass_kg = 0.0;
  Eigen::Matrix3d inertia_about_com_kgm2 = Eigen::Matrix3d::Zero();  ///< the tensor
  Eigen::Vector3d p_BcmRo_B_m = Eigen::Vector3d::Zero();             ///< origin_wrt_com: Ro - CoM
  ConstantCoefficients aero;
  atmosphere::WindProfile wind;  ///< NED, empty: calm
  Json wind_description;         ///< the file's wind object (null: calm)
};

/// Read and check a scenario file. Throws sitfly::Error "<file>: <key>: <rule>".
CheckCase read_check_case(const std::filesystem::path& path);
/// The same from JSON already parsed; `source` names it in messages.
CheckCase check_case_from_json(const Json& j, const std::string& source);

/// The scenario and the run settings of a case: `numerics` gives the integrator and
/// its steps; the case sets the duration (Options::max_time_s, ending with status kOk),
/// the output interval and the geodetic trajectory columns. Stops at the ground.
struct CheckCaseFlight {
  Scenario scenario;
  Options options;
};
CheckCaseFlight make_check_case_flight(const CheckCase& c, const Options& numerics);

/// What the case was, for summary.json.
Json describe(const CheckCase& c);

}  // namespace sitfly::simulation
