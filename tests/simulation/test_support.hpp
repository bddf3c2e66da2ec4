// Shared fixtures of the simulation tests: simple mass states and scenarios.
#pragma once

#include <memory>

#include "atmosphere/atmosphere.hpp"
#include "body/mass_properties.hpp"
#include "simulation/simulate.hpp"

namespace sitfly::simulation::testing {

/// A rigid body of mass m with inertia J_c about its CoM at p_RoBcm_B.
inline body::MassState rigid_body(double m, const Eigen::Matrix3d& J_c,
                                  const Eigen::Vector3d& com = Eigen::Vector3d::Zero()) {
  body::MassState s;
  s.properties.mass_kg = m;
  s.properties.com_m = com;
  s.properties.static_moments_kgm = m * com;
  s.properties.inertia_about_com_kgm2 = J_c;
  // Parallel axes: J_o = J_c + m (|c|^2 I - c c^T).
  s.properties.inertia_about_ref_kgm2 =
      J_c + m * (com.squaredNorm() * Eigen::Matrix3d::Identity() - com * com.transpose());
  return s;
}

/// A 70 kg jumper-like rigid body with products of inertia and the CoM off Ro.
inline body::MassState jumper_like() {
  Eigen::Matrix3d J;
  J << 6.0, -0.3, -0.8, -0.3, 9.5, -0.2, -0.8, -0.2, 7.0;
  return rigid_body(70.0, J, Eigen::Vector3d(-0.12, 0.01, 0.06));
}

inline Environment constant_air(double rho, double g) {
  Environment env;
  atmosphere::AirState air;
  air.density_kgm3 = rho;
  air.pressure_Pa = 101325.0;
  air.temperature_K = 288.15;
  air.speed_of_sound_mps = 340.294;
  env.atmosphere = std::make_shared<atmosphere::ConstantAtmosphere>(air);
  env.gravity = GravityModel::kConstant;
  env.constant_gravity_mps2 = g;
  return env;
}

}  // namespace sitfly::simulation::testing
