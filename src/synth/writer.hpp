// Text of the files the virtual tunnel writes (internal to sitfly_synth): campaign.toml
// and balance.toml in the spec format, synth.json provenance, and the fixed-decimal
// number text of the run files. Numbers in TOML/JSON are shortest round-trip
// (format_double), always with a decimal point or exponent in TOML so that every value
// reads back as a float.
#pragma once

#include <string>

#include "synth/calibration.hpp"
#include "synth/spec.hpp"
#include "synth/synth.hpp"
#include "synth/tunnel.hpp"

namespace sitfly::synth {

/// x with exactly `decimals` decimals ("%.*f"); never "-0.000".
std::string fixed(double x, int decimals);
/// A TOML float literal of x (shortest round-trip, ".0" appended to integers).
std::string toml_float(double x);
/// A TOML basic string literal.
std::string toml_string(const std::string& s);

/// campaign.toml, with the [[layout]] of `form` and the runs' files in that form.
std::string campaign_toml(const Spec& spec, FileForm form = FileForm::kRunFile);
std::string balance_toml(const Spec& spec, const Calibration& declared);
std::string synth_json(const Spec& spec, std::uint64_t seed, const Calibration& truth,
                       const Calibration& declared, const WallCorrections& wall);

}  // namespace sitfly::synth
