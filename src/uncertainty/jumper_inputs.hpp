// Jumper-level Monte Carlo inputs: what changes from one jump to the next besides the
// tunnel fit, each drawn with a documented default spread (docs/validation.md,
// "Jumper-level inputs"), every spread overridable.
//
//   input           what is drawn                                       default spread (1 sigma)
//   fit             aero::draw_parameters (the identification covariance)   the model's own
//   mass            exit mass (body + rig), normal                           1.5 kg
//   stature         stature L, normal (also scales S and the reference)      0.01 m
//   pose            each of the 19 joint angles, normal, independent         5 deg per joint
//   scale           model-to-full-scale factor f on all six coefficients,    ln f ~ N(0, 0.08^2)
//                   lognormal with median 1 (Reynolds number and suit)
//   temperature     offset dT from the US 1976 temperature, normal           8 K
//   wind-scale      factor on the wind profile, lognormal, median 1          ln k ~ N(0, 0.25^2)
//   wind-direction  rotation of the wind profile about the vertical, normal  20 deg
//
// Why these defaults (docs/validation.md gives the sources): a jumper weighs themself
// in street clothes and guesses the rig, so the exit mass is known to about 1-2 kg;
// stature to a centimetre; a sit held by a person wanders by several degrees per joint
// (the tunnel model is rigid). The scale factor: the tunnel model (h = 0.5 m, 40 m/s)
// flies at about 1/5 of the full-scale Reynolds number (L = 1.7 m, 55-75 m/s), with
// limb cylinders near the drag crisis (Re_d ~ 1e5-4e5; Hoerner, Fluid-Dynamic Drag,
// 1965, ch. 3) and a fabric suit the model does not have; the best full-scale
// determination of a human body's drag from flight data, with the body and the air
// measured, is CD = 0.60 +- 0.05 (Guerster & Walter, PLoS ONE 12 (2017) e0187798), i.e.
// 8 %: we take 8 % (1 sigma, lognormal) as the full-scale uncertainty of coefficients
// carried over from a model. The day's air: temperature deviations from the standard
// of +-10 K are common at drop-zone altitudes (seasons, latitude). The wind profile is
// an input (--wind); its forecast is uncertain by about 25 % in speed and 20 deg in
// direction. In calm air (no profile) the wind inputs do nothing and are not drawn.
//
// Temperature offset: the "ISA + dT" day at pressure altitude (atmosphere::
// OffsetAtmosphere). Wind scale and direction: atmosphere::transformed_wind.
//
// Seeds: each input has its own generator, so a draw can take some inputs from one
// sample and the rest from another (the Sobol design, sobol.hpp). The fit input of a
// draw with seed s is seeded with s itself: a fit-only run (`--inputs fit`) draws the
// same model parameters as the fit input of a jumper-level run of the same seed.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aero/model.hpp"
#include "atmosphere/atmosphere.hpp"
#include "atmosphere/wind.hpp"
#include "body/body.hpp"
#include "common/json.hpp"
#include "simulation/flight_request.hpp"

namespace sitfly::uncertainty {

enum class Input : int {
  kFit,
  kMass,
  kStature,
  kPose,
  kScale,
  kTemperature,
  kWindScale,
  kWindDirection,
};
inline constexpr int kInputCount = 8;
/// "fit", "mass", "stature", "pose", "scale", "temperature", "wind-scale", "wind-direction".
std::string_view name(Input input);
std::optional<Input> input_from_name(std::string_view name);

/// Which inputs are drawn; the others stay at their nominal value.
struct InputSet {
  std::array<bool, kInputCount> drawn{};
  bool has(Input i) const { return drawn[static_cast<std::size_t>(i)]; }
  void set(Input i, bool on = true) { drawn[static_cast<std::size_t>(i)] = on; }
  /// The drawn inputs in enum order.
  std::vector<Input> list() const;
  static InputSet fit_only();
  static InputSet all();
};
/// "all", "fit" or a comma-separated list of input names. Throws sitfly::Error.
InputSet parse_input_set(const std::string& text);
/// "fit,mass,..." (the inverse of parse_input_set).
std::string to_string(const InputSet& set);

/// One-sigma spreads (header table). A spread of 0 holds that input at its nominal value.
struct InputSpreads {
  double mass_kg = 1.5;
  double stature_m = 0.01;
  std::array<double, body::kJointCount> joint_deg = filled(5.0);
  double scale_log = 0.08;  ///< sigma of ln f
  double temperature_K = 8.0;
  double wind_scale_log = 0.25;  ///< sigma of ln k
  double wind_direction_deg = 20.0;

  static std::array<double, body::kJointCount> filled(double deg) {
    std::array<double, body::kJointCount> a{};
    a.fill(deg);
    return a;
  }
};
/// Apply one override "NAME=VALUE": mass (kg), stature (m), scale (sigma of ln f),
/// temperature (K), wind-scale (sigma of ln k), wind-direction (deg), joints (deg, every
/// joint), a joint name ("right_knee_flexion", deg) or a two-sided joint name
/// ("knee_flexion": both sides). Throws sitfly::Error naming the rule (unknown name,
/// not a number, negative or not finite).
void apply_spread_override(InputSpreads* spreads, const std::string& text);
Json spreads_json(const InputSpreads& spreads);

/// One seed per input.
using InputSeeds = std::array<std::uint64_t, kInputCount>;
/// The per-input seeds of the draw whose seed is `draw_seed` (fit: draw_seed itself).
InputSeeds input_seeds(std::uint64_t draw_seed);

/// Draw the inputs in `drawn` around `nominal` (the others are copied from it): a draw is
/// the nominal request with these fields perturbed:
///   fit          aero.models (each configuration; the first with the fit seed itself,
///                configuration i > 0 with draw_seed(fit seed, i))
///   mass         jumper.mass_kg            stature      jumper.stature_m
///   pose         jumper.pose_angles        scale        aero.coefficient_scale
///   temperature  environment.temperature_offset_K
///   wind-scale   environment.wind_scale    wind-direction  environment.wind_direction_rad
/// `nominal` has its stature and pose resolved (simulation::with_resolved_jumper); throws
/// std::logic_error when the pose is drawn and it has no pose_angles.
simulation::FlightRequest draw_jumper(const simulation::FlightRequest& nominal,
                                      const InputSpreads& spreads, const InputSet& drawn,
                                      const InputSeeds& seeds);

}  // namespace sitfly::uncertainty
