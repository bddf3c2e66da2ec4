// A minimal, independent reduction of a campaign written by the virtual tunnel, written
// from the spec's "Reduction, in order" (steps 1-9, point means only) for the tests, so
// the tunnel can be checked end to end without the reduction stage. It takes the
// manifest values from the Spec that made the campaign and the declared calibration
// from declared_calibration() (campaign_test checks balance.toml holds exactly that).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "synth/spec.hpp"
#include "synth/truth.hpp"

namespace sitfly::synth::testing {

struct OraclePoint {
  std::string run;
  long point = 0;
  double alpha_set_deg = 0.0;
  double alpha_deg = 0.0;  ///< corrected flow angle (mean over samples)
  PerCoefficient<double> C{};
  int n = 0;
};

/// Reduce every wind run of the campaign in `dir` (made from `spec`).
std::vector<OraclePoint> oracle_reduce(const Spec& spec, const std::filesystem::path& dir);

}  // namespace sitfly::synth::testing
