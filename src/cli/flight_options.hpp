// Option values shared by `sitfly simulate` and `sitfly export`: the jumper (--mass,
// --height, --table paper|de-leva, --rig-mass; docs/body.md), --lateral-zero-beta
// auto|identified|zero (what the simulator does with the identified lateral coefficients
// at zero sideslip; docs/simulation.md), --rate-model body|strip (also `sitfly validate`)
// and the explicit derivatives --Cy-beta ... --Cnr that override the rate model's.
#pragma once

#include <string>

#include <fmt/format.h>

#include "aero/lateral.hpp"
#include "body/body.hpp"
#include "cli/option_domain.hpp"
#include "cli/options.hpp"
#include "common/error.hpp"
#include "simulation/identified_aero.hpp"

namespace sitfly::cli {

/// The jumper options of --table and --rig-mass.
inline body::Jumper::Options jumper_options_from_names(const std::string& table_name,
                                                       double rig_kg) {
  const auto table = body::table_source_from_name(table_name);
  if (!table) {
    throw Error(fmt::format("--table: '{}' is not paper or de-leva", table_name));
  }
  body::Jumper::Options jopt;
  jopt.table = *table;
  jopt.rig_mass_kg = rig_kg;
  return jopt;
}

/// The jumper of --mass, --height, --table and --rig-mass.
inline body::Jumper make_jumper_from_options(double mass_kg, double height_m,
                                             const std::string& table_name, double rig_kg) {
  return body::make_jumper(mass_kg, height_m, jumper_options_from_names(table_name, rig_kg));
}

inline aero::LateralAtZeroBeta parse_lateral_at_zero_beta(const std::string& name) {
  using Lateral = aero::LateralAtZeroBeta;
  if (name == "auto") {
    return Lateral::kAuto;
  }
  if (name == "identified") {
    return Lateral::kIdentified;
  }
  if (name == "zero") {
    return Lateral::kZero;
  }
  throw Error(fmt::format("--lateral-zero-beta: '{}' is not auto, identified or zero", name));
}

/// The rate model of --rate-model.
inline simulation::RateModel parse_rate_model(const std::string& name) {
  const auto m = simulation::rate_model_from_name(name);
  if (!m) {
    throw Error(fmt::format("--rate-model: '{}' is not body or strip", name));
  }
  return *m;
}

/// --Cy-beta ... --Cnr into `d` (NaN: not given, the rate model's), each help text
/// after `prefix`.
inline void add_derivative_options(po::options_description& opts, aero::Derivatives& d,
                                   const std::string& prefix = "") {
  const std::string def = " (default: the rate model's)";
  // clang-format off
  opts.add_options()
    ("Cy-beta", checked(&d.Cy_beta, finite()), (prefix + "side-force derivative, 1/rad" + def).c_str())
    ("Cl-beta", checked(&d.Cl_beta, finite()), (prefix + "rolling-moment derivative, 1/rad" + def).c_str())
    ("Cn-beta", checked(&d.Cn_beta, finite()), (prefix + "yawing-moment derivative, 1/rad" + def).c_str())
    ("Clp", checked(&d.Clp, finite()), (prefix + "roll damping" + def).c_str())
    ("Clr", checked(&d.Clr, finite()), (prefix + "roll due to yaw rate" + def).c_str())
    ("Cmq", checked(&d.Cmq, finite()), (prefix + "pitch damping" + def).c_str())
    ("Cnp", checked(&d.Cnp, finite()), (prefix + "yaw due to roll rate" + def).c_str())
    ("Cnr", checked(&d.Cnr, finite()), (prefix + "yaw damping" + def).c_str());
  // clang-format on
}

}  // namespace sitfly::cli
