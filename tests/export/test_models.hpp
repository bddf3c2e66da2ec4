// Small identified models for the export tests, built in code (no files).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aero/model.hpp"
#include "common/units.hpp"

namespace sitfly::exporting::test_models {

/// A model of configuration "A" of campaign "synthetic" at model scale (S = 0.25 m^2,
/// h = 0.5 m) with its moment reference centre off the body origin, and no coefficient.
inline aero::Model empty_model() {
  aero::Model m;
  m.campaign = "synthetic";
  m.configuration = "A";
  m.reference.area_m2 = 0.25;
  m.reference.length_m = 0.5;
  m.reference.p_RoMrc_B_m = Eigen::Vector3d(0.01, 0.0, -0.02);
  return m;
}

/// Adds coefficient `c` with structure `s` and parameters `p` (covariance 1e-6 I),
/// identified over [alpha_min_deg, alpha_max_deg].
inline void add(aero::Model& m, aero::Coefficient c, aero::Structure s, std::vector<double> p,
                double alpha_min_deg, double alpha_max_deg) {
  aero::CoefficientModel cm;
  cm.structure = s;
  cm.parameter_names = aero::structure_parameter_names(s, c);
  cm.parameters = Eigen::Map<Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
  cm.covariance = Eigen::MatrixXd::Identity(cm.parameters.size(), cm.parameters.size()) * 1e-6;
  cm.alpha_min_rad = deg_to_rad(alpha_min_deg);
  cm.alpha_max_rad = deg_to_rad(alpha_max_deg);
  m.coefficients[c] = cm;
}

/// Every structure family once (cross-flow Cz, polar Cx, Fourier Cm, polynomial Cn),
/// pose sitfly-a, identified over -30.5..40 deg.
inline aero::Model mixed_model() {
  using aero::Coefficient;
  using aero::StructureKind;
  aero::Model m = empty_model();
  m.pose = "sitfly-a";
  add(m, Coefficient::Cz, {StructureKind::kCrossFlow, 0}, {0.3, 0.4, 0.0, 1.1}, -30.5, 40.0);
  add(m, Coefficient::Cx, {StructureKind::kPolar, 0}, {0.8, 0.3, 0.1}, -30.5, 40.0);
  add(m, Coefficient::Cm, {StructureKind::kFourier, 2}, {0.02, 0.01, -0.1, 0.003, 0.002}, -30.5,
      40.0);
  add(m, Coefficient::Cn, {StructureKind::kPolynomial, 1}, {0.001, 0.004}, -30.5, 40.0);
  return m;
}

}  // namespace sitfly::exporting::test_models
