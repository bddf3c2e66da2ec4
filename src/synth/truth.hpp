// The truth model of the virtual tunnel: the aerodynamic coefficients a synthetic
// campaign is made from, as smooth functions of the (corrected, free-air) flow angle.
//
// Each of the six coefficients of the tunnel spec ("Axes and signs"):
//
//   Cx = D/(q S), Cy = Side/(q S), Cz = Lift/(q S)       wind-axis forces
//   Cl = L/(q S h), Cm = M/(q S h), Cn = N/(q S h)       body-axis moments about the MRC
//
// is a short Fourier series in alpha (radians):
//
//   C(alpha) = a_0 + sum_{k>=1} ( a_k cos(k alpha) + b_k sin(k alpha) )
//
// with `cos = [a_0, a_1, ...]` and `sin = [b_1, b_2, ...]` (either may be empty, an empty
// series is identically zero). A symmetric body at beta = 0 has Cy = Cl = Cn = 0. The
// truth does not depend on beta (the tunnel sweeps alpha at beta = 0).
//
// Usage:
//   const TruthModel& t = spec.configuration("A").truth;
//   const PerCoefficient<double> c = t.evaluate(deg_to_rad(8.0));   // c[Coefficient::Cm] ~ 0 at
//   trim
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "common/coefficients.hpp"

namespace sitfly::synth {

/// a_0 + sum_k (a_k cos k alpha + b_k sin k alpha), alpha in radians.
struct FourierSeries {
  std::vector<double> cos;  ///< a_0, a_1, ..., a_K
  std::vector<double> sin;  ///< b_1, ..., b_K

  double value(double alpha_rad) const;
  /// d value / d alpha, per radian.
  double derivative(double alpha_rad) const;
};

/// One configuration's truth: a FourierSeries per coefficient.
struct TruthModel {
  PerCoefficient<FourierSeries> series;

  /// The six coefficients at the corrected flow angle alpha (radians).
  PerCoefficient<double> evaluate(double alpha_rad) const;
  /// Their derivatives with respect to alpha, per radian.
  PerCoefficient<double> derivative(double alpha_rad) const;
};

/// The truth of a configuration at alpha (radians): same as model.evaluate(alpha_rad).
inline PerCoefficient<double> truth(const TruthModel& model, double alpha_rad) {
  return model.evaluate(alpha_rad);
}

}  // namespace sitfly::synth
