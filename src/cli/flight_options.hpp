// Option values shared by `sitfly simulate` and `sitfly export`: the jumper (--mass,
// --height, --table paper|de-leva, --rig-mass; docs/body.md) and --lateral-zero-beta
// auto|identified|zero (what the simulator does with the identified lateral coefficients
// at zero sideslip; docs/simulation.md).
#pragma once

#include <string>

#include <fmt/format.h>

#include "aero/lateral.hpp"
#include "body/body.hpp"
#include "common/error.hpp"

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

}  // namespace sitfly::cli
