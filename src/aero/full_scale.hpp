// The tunnel model's reference values at the jumper's full scale.
//
// Model to full scale (docs/NOTATION.md, "Loads and coefficients"): with the tunnel
// model's reference area S and length h and the jumper's stature L, lengths scale by
// L/h, S_full = S (L/h)^2, the reference length becomes L and the moment reference
// centre sits at Reference::p_RoMrc_B_m L/h on the jumper. Dimensionless coefficients
// carry over unchanged (same Reynolds-number regime assumed: bluff body, separated flow).
// The one place this is computed: the simulator, the quasi-steady prediction and the
// exporters all call full_scale().
#pragma once

#include <Eigen/Core>

#include "aero/model.hpp"

namespace sitfly::aero {

struct FullScale {
  double L_over_h = 0.0;                                  ///< length scale L/h
  double area_m2 = 0.0;                                   ///< S_full = S (L/h)^2
  double length_m = 0.0;                                  ///< L, the full-scale reference length
  Eigen::Vector3d p_RoMrc_B_m = Eigen::Vector3d::Zero();  ///< Reference::p_RoMrc_B_m L/h
};

/// `reference` (model scale) on a jumper of stature `stature_m`. No check: callers
/// validate positive reference values and stature with their own message.
FullScale full_scale(const Reference& reference, double stature_m);

}  // namespace sitfly::aero
