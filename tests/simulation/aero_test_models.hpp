// The small identified models shared by the simulation tests: polynomial coefficients
// with zero covariance, and a jumper-like configuration with a trim at 0.1 rad.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "aero/model.hpp"

namespace sitfly::simulation::testing {

inline aero::CoefficientModel poly(std::vector<double> p, double lo = -0.5, double hi = 0.7) {
  aero::CoefficientModel c;
  c.structure = {aero::StructureKind::kPolynomial, static_cast<int>(p.size()) - 1};
  c.parameters = Eigen::Map<Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
  c.covariance = Eigen::MatrixXd::Zero(c.parameters.size(), c.parameters.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    c.parameter_names.push_back("p" + std::to_string(k));
  }
  c.alpha_min_rad = lo;
  c.alpha_max_rad = hi;
  return c;
}

// Cx = 0.9, Cz = 0.5 alpha, Cm = -0.4 (alpha - 0.1): trim at 0.1 rad about the MRC.
inline aero::Model test_model() {
  aero::Model m;
  m.campaign = "test";
  m.configuration = "A";
  m.pose = "sitfly-a";
  m.reference.area_m2 = 0.25;
  m.reference.length_m = 0.5;
  m.reference.p_RoMrc_B_m = {0.02, 0.0, -0.03};
  m.coefficients[aero::Coefficient::Cx] = poly({0.9});
  m.coefficients[aero::Coefficient::Cz] = poly({0.0, 0.5});
  m.coefficients[aero::Coefficient::Cm] = poly({0.04, -0.4});
  m.trim.found = true;
  m.trim.alpha_rad = 0.1;
  m.trim.dCm_dalpha_per_rad = -0.4;
  return m;
}

}  // namespace sitfly::simulation::testing
