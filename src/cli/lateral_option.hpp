// `--lateral-zero-beta auto|identified|zero` of `sitfly simulate` and `sitfly export`:
// what the simulator does with the identified lateral coefficients at zero sideslip
// (docs/simulation.md).
#pragma once

#include <string>

#include <fmt/format.h>

#include "common/error.hpp"
#include "simulation/identified_aero.hpp"

namespace sitfly::cli {

inline simulation::IdentifiedAero::Options::LateralAtZeroBeta parse_lateral_at_zero_beta(
    const std::string& name) {
  using Lateral = simulation::IdentifiedAero::Options::LateralAtZeroBeta;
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
