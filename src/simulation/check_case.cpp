#include "simulation/check_case.hpp"

#include "common/units.hpp"

namespace sitfly::simulation {

AeroLoads ConstantCoefficientAero::loads(const AirData& air) const {
  const double qS = air.dynamic_pressure_Pa * c_.reference_area_m2;
  AeroLoads out;
  out.F_B = wind_to_body(qS * c_.CD, qS * c_.CY, qS * c_.CL, air.alpha_rad, air.beta_rad);
  // Damping: q S b * b/(2V) * C p = rho V S b^2 / 4 * C p (header), no division by V.
  const double d = 0.25 * air.density_kgm3 * air.airspeed_mps * c_.reference_area_m2;
  const double b = c_.span_m, cbar = c_.chord_m;
  const Eigen::Vector3d& w = air.w_WB_B;  // relative to the air mass
  const Eigen::Vector3d M_cm(qS * b * c_.Cl + d * b * b * (c_.Clp * w.x() + c_.Clr * w.z()),
                             qS * cbar * c_.Cm + d * cbar * cbar * c_.Cmq * w.y(),
                             qS * b * c_.Cn + d * b * b * (c_.Cnp * w.x() + c_.Cnr * w.z()));
  out.M_Ro_B = M_cm + p_RoBcm_B_.cross(out.F_B);
  return out;
}

Json ConstantCoefficientAero::describe() const {
  return Json{{"kind", "constant-coefficients"},
              {"reference_area_m2", c_.reference_area_m2},
              {"span_m", c_.span_m},
              {"chord_m", c_.chord_m},
              {"CD", c_.CD},
              {"CY", c_.CY},
              {"CL", c_.CL},
              {"Cl", c_.Cl},
              {"Cm", c_.Cm},
              {"Cn", c_.Cn},
              {"Clp", c_.Clp},
              {"Clr", c_.Clr},
              {"Cmq", c_.Cmq},
              {"Cnp", c_.Cnp},
              {"Cnr", c_.Cnr},
              {"moment_reference", "centre of mass"}};
}

CheckCaseFlight make_check_case_flight(const CheckCase& c, const Options& numerics) {
  // Mass: J_o = J_c + m (|r|^2 I - r r^T) with r = p_RoBcm_B (parallel axes; Goldstein
  // 3rd ed. eq. 5.12), S = m r.
  const Eigen::Vector3d r = -c.p_BcmRo_B_m;
  body::MassState mass;
  mass.properties.mass_kg = c.mass_kg;
  mass.properties.com_m = r;
  mass.properties.static_moments_kgm = c.mass_kg * r;
  mass.properties.inertia_about_com_kgm2 = c.inertia_about_com_kgm2;
  mass.properties.inertia_about_ref_kgm2 =
      c.inertia_about_com_kgm2 +
      c.mass_kg * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());

  Environment env;  // US 1976
  env.earth = c.earth;
  env.gravity = c.gravity;
  env.wind = c.wind;
  env.latitude_rad = c.latitude_rad;
  env.longitude_rad = c.longitude_rad;

  CheckCaseFlight f;
  f.scenario.dynamics = std::make_shared<const Dynamics>(
      MassModel(mass), std::make_shared<const ConstantCoefficientAero>(c.aero, r), env);
  InitialConditions& ic = f.scenario.initial;
  ic.altitude_m = c.altitude_m;
  ic.v_WRo_W_mps = c.v_NED_mps;
  ic.phi_rad = c.phi_rad;
  ic.theta_rad = c.theta_rad;
  ic.psi_rad = c.psi_rad;
  ic.w_WB_B_radps = c.w_EB_B_radps;
  f.scenario.ground_altitude_m = 0.0;
  f.options = numerics;
  f.options.max_time_s = c.duration_s;
  f.options.end_at_max_time = true;
  f.options.output_interval_s = c.output_interval_s;
  f.options.geodetic_trajectory = true;
  return f;
}

Json describe(const CheckCase& c) {
  return Json{{"file", c.source},
              {"name", c.name},
              {"source", c.reference},
              {"earth", std::string(name(c.earth))},
              {"gravity", std::string(name(c.gravity))},
              {"duration_s", c.duration_s},
              {"latitude_deg", rad_to_deg(c.latitude_rad)},
              {"longitude_deg", rad_to_deg(c.longitude_rad)},
              {"altitude_m", c.altitude_m},
              {"mass_kg", c.mass_kg},
              {"inertia_about_com_kgm2", to_json_array(c.inertia_about_com_kgm2)},
              {"origin_wrt_com_m", to_json_array(c.p_BcmRo_B_m)},
              {"wind", c.wind_description}};
}

}  // namespace sitfly::simulation
