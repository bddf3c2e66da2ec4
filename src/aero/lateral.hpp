// What an identified model says about sideslip and rotation, which the tunnel did not
// sweep: default lateral and damping derivatives, and the rule that keeps or drops the
// identified lateral coefficients at beta = 0. The simulator (simulation/identified_aero.hpp)
// flies them and the JSBSim export writes them; both call these functions.
//
// Default static derivatives ("axisymmetric analogy", docs/simulation.md). The tunnel
// sweeps alpha at beta = 0, so the lateral static derivatives are parameters. Rolling
// the body 90 deg about its long axis x turns sideslip into incidence, body y into z and
// the z-moment into minus the y-moment, so at alpha_t
//
//   Cy_beta = dCZb/dalpha + Cx,   CZb = -Cx sin a - Cz cos a  (body z force coefficient;
//                                 "+ Cx" turns the body y force into the wind-axis
//                                 side force: Side = Y + D beta to first order)
//   Cn_beta = -dCm/dalpha         (about the MRC; > 0 when pitch is statically stable)
//   Cl_beta = 0                   (no dihedral analogue for a body rolled about x)
//
// Default damping derivatives ("strip" estimate): a rate q about the MRC changes the
// incidence of a strip at x by q x / V; with the body normal-force slope CN_a =
// |dCZb/dalpha| spread evenly over an extent l along x (l = 0.6 L for the folded
// sit-fly body), M = -qbar S CN_a (q/V) l^2/12, i.e.
//
//   Cmq = Cnr = -CN_a (l/L)^2 / 6,   Clp = -CN_a (b/L)^2 / 6 (span b = 0.5 L),
//   Clr = Cnp = 0
//
// (Etkin & Reid, "Dynamics of Flight", 3rd ed., sec. 5.7 for the strip argument). The
// slopes are central differences of Model::value over +-1e-4 rad, cut to the identified
// range.
//
// Lateral coefficients at beta = 0: the identified Cy(alpha), Cl(alpha), Cn(alpha) of a
// nominally symmetric jumper are asymmetry plus noise. LateralAtZeroBeta: kIdentified
// flies them as identified; kZero sets them to 0 (symmetric jumper); kAuto (default)
// keeps a coefficient only if it is significant at the trim alpha, |C(alpha_t)| > k
// u(alpha_t) with u the 1-sigma band of the fitted mean (Model::standard_uncertainty) and
// k = kLateralSignificanceSigma = 3, else sets it to 0: one decision per coefficient for
// the whole flight. k = 3, not 2: three configurations x three coefficients are nine
// tests, and at 2 sigma a symmetric jumper would get at least one spurious asymmetry in
// ~37 % of campaigns (at 3 sigma in ~2.4 %). (A roll moment of Cl = 5e-5 spins the jumper
// about the vertical at ~0.6 rad/s against the weak estimated roll damping, which
// averages the lift out and kills the drift: such a value must be measured, not noise.)
#pragma once

#include <string_view>

#include <optional>

#include <array>
#include <string>
#include <utility>

#include "aero/model.hpp"

namespace sitfly::aero {

/// Lateral static and damping derivatives, per radian (rates dimensionless by L/(2V)).
struct Derivatives {
  double Cy_beta = 0, Cl_beta = 0, Cn_beta = 0;
  double Clp = 0, Clr = 0, Cmq = 0, Cnp = 0, Cnr = 0;
};

/// The eight derivatives by their names (the keys of summary.json's derivatives), in
/// the order of the struct.
inline std::array<std::pair<const char*, double>, 8> named(const Derivatives& d) {
  return {{{"Cy_beta", d.Cy_beta},
           {"Cl_beta", d.Cl_beta},
           {"Cn_beta", d.Cn_beta},
           {"Clp", d.Clp},
           {"Clr", d.Clr},
           {"Cmq", d.Cmq},
           {"Cnp", d.Cnp},
           {"Cnr", d.Cnr}}};
}

/// Strip-estimate extents of the sit-fly body (header): l/L and b/L.
inline constexpr double kStripPitchExtentOverL = 0.6;
inline constexpr double kStripSpanOverL = 0.5;

/// The default estimate (header) of the derivatives of `model` at alpha_rad; all zero
/// when the identified range has no width there.
Derivatives default_derivatives(const Model& model, double alpha_rad,
                                double pitch_extent_over_L = kStripPitchExtentOverL,
                                double span_over_L = kStripSpanOverL);

/// Where the derivatives of a model are taken when no centre of mass is given: the
/// model's recorded trim (about the MRC), else the middle of its identified range.
double default_derivative_alpha_rad(const Model& model);

enum class LateralAtZeroBeta { kAuto, kIdentified, kZero };
std::string_view name(LateralAtZeroBeta rule);  ///< "auto", "identified", "zero"
/// The inverse of name(); nullopt for any other text.
std::optional<LateralAtZeroBeta> lateral_at_zero_beta_from_name(std::string_view name);
/// k of the kAuto rule (header).
inline constexpr double kLateralSignificanceSigma = 3.0;

/// The lateral coefficients the rule decides on, in this order.
inline constexpr std::array<Coefficient, 3> kLateralCoefficients = {
    Coefficient::Cy, Coefficient::Cl, Coefficient::Cn};

/// One coefficient's decision: flown as identified (`use`) or as 0, and why (a sentence
/// for the logs, e.g. "zero: |1e-05| <= 3 u = 3e-05 at the trim alpha").
struct LateralDecision {
  bool use = false;
  std::string reason;
};

/// The kAuto test: |value| > k u.
bool lateral_significant(double value, double u, double k);

/// The rule (header) for coefficient `c` of `model` at `alpha_rad` (the trim). A
/// coefficient the model does not hold is never used.
LateralDecision lateral_decision(const Model& model, Coefficient c, double alpha_rad,
                                 LateralAtZeroBeta rule, double k = kLateralSignificanceSigma);

}  // namespace sitfly::aero
