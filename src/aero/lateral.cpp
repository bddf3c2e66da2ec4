#include "aero/lateral.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/number_format.hpp"

namespace sitfly::aero {
namespace {

// Body z-force coefficient of the wind-axis drag and lift at beta = 0: Z = -D sin a - L cos a.
double body_z_coefficient(const Model& m, double a) {
  return -m.value(Coefficient::Cx, a) * std::sin(a) - m.value(Coefficient::Cz, a) * std::cos(a);
}

}  // namespace

Derivatives default_derivatives(const Model& model, double alpha_rad, double pitch_extent_over_L,
                                double span_over_L) {
  const auto [lo, hi] = model.alpha_range_rad();
  const double da = 1e-4;
  const double a1 = std::max(lo, alpha_rad - da);
  const double a2 = std::min(hi, alpha_rad + da);
  Derivatives d;
  if (!(a2 > a1)) {
    return d;
  }
  const double dCZb = (body_z_coefficient(model, a2) - body_z_coefficient(model, a1)) / (a2 - a1);
  const double dCm =
      (model.value(Coefficient::Cm, a2) - model.value(Coefficient::Cm, a1)) / (a2 - a1);
  // Axisymmetric analogy (header): sideslip ~ incidence after a 90 deg roll about x.
  d.Cy_beta = dCZb + model.value(Coefficient::Cx, alpha_rad);
  d.Cn_beta = -dCm;
  d.Cl_beta = 0.0;
  // Strip estimate (header): Cmq = Cnr = -CN_a (l/L)^2 / 6, Clp = -CN_a (b/L)^2 / 6.
  const double cn_a = std::abs(dCZb);
  d.Cmq = -cn_a * pitch_extent_over_L * pitch_extent_over_L / 6.0;
  d.Cnr = d.Cmq;
  d.Clp = -cn_a * span_over_L * span_over_L / 6.0;
  d.Clr = 0.0;
  d.Cnp = 0.0;
  return d;
}

double default_derivative_alpha_rad(const Model& model) {
  const auto [lo, hi] = model.alpha_range_rad();
  return model.trim.found ? model.trim.alpha_rad : 0.5 * (lo + hi);
}

bool lateral_significant(double value, double u, double k) {
  return std::abs(value) > k * u;
}

LateralDecision lateral_decision(const Model& model, Coefficient c, double alpha_rad,
                                 LateralAtZeroBeta rule, double k) {
  if (!model.has(c)) {
    return {false, "not identified: 0"};
  }
  switch (rule) {
    case LateralAtZeroBeta::kIdentified:
      return {true, "identified"};
    case LateralAtZeroBeta::kZero:
      return {false, "zero (symmetric jumper)"};
    case LateralAtZeroBeta::kAuto:
      break;
  }
  const double v = model.value(c, alpha_rad);
  const double u = model.standard_uncertainty(c, alpha_rad);
  const bool use = lateral_significant(v, u, k);
  return {use, fmt::format("{}: |{}| {} {} u = {} at the trim alpha", use ? "identified" : "zero",
                           format_double(v, 4), use ? ">" : "<=", format_double(k),
                           format_double(k * u, 4))};
}

std::string_view name(LateralAtZeroBeta rule) {
  switch (rule) {
    case LateralAtZeroBeta::kAuto:
      return "auto";
    case LateralAtZeroBeta::kIdentified:
      return "identified";
    case LateralAtZeroBeta::kZero:
      return "zero";
  }
  return "auto";
}

std::optional<LateralAtZeroBeta> lateral_at_zero_beta_from_name(std::string_view name) {
  for (const auto rule :
       {LateralAtZeroBeta::kAuto, LateralAtZeroBeta::kIdentified, LateralAtZeroBeta::kZero}) {
    if (aero::name(rule) == name) {
      return rule;
    }
  }
  return std::nullopt;
}

}  // namespace sitfly::aero
