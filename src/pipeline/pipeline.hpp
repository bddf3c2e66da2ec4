// `sitfly pipeline CAMPAIGN_DIR`: the whole chain in one go, from tunnel to report.
//
//   reduce    CAMPAIGN_DIR            -> ROOT/identification/<campaign>/coefficients.csv,
//                                        reduction.json
//   identify  coefficients.csv        -> ROOT/identification/<campaign>/<configuration>.json,
//                                        <configuration>.csv, identification.json
//   validate  each <configuration>    -> ROOT/reports/<campaign>/validation/<configuration>/
//                                        validation.json, trajectory.csv, summary.json,
//                                        montecarlo.json/.csv (jumper-level inputs and
//                                        variance shares), montecarlo-fit.json/.csv
//                                        (the tunnel fit alone)
//   report                            -> ROOT/reports/<campaign>/report.html, figures/*.svg
//
// <campaign> is the manifest's name. Every stage is the library the single-stage command
// uses, with its default options, so `sitfly pipeline` and the four commands run by hand
// give the same files. The outputs hold no timestamps and no absolute paths (inputs are
// named relative to the output tree), so the same campaign and options give the same
// bytes wherever ROOT is: the bundled campaign's outputs are committed and a test
// regenerates them byte for byte.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "validation/validate.hpp"

namespace sitfly::pipeline {

struct PipelineOptions {
  std::filesystem::path output_root = ".";  ///< ROOT of identification/ and reports/
  /// What every validation flies (the default request: the paper case, its stature the
  /// model's full_scale_length_m) and its numerics.
  validation::FlightSetup flight;
  /// Jumper-level Monte Carlo (every input of jumper_inputs.hpp but the calm-air wind)
  /// per configuration; 0: none.
  /// (400 + 200 x 7 + 200 = 2000 flights per configuration: about 3 s of CPU.)
  long montecarlo_draws = 400;
  long sobol_base = 200;          ///< base sample of its variance shares (<= montecarlo_draws)
  long fit_draws = 200;           ///< fit-only Monte Carlo beside it; 0: none
  std::uint64_t seed = 20100101;  ///< Monte Carlo master seed
  int threads = 2;                ///< Monte Carlo threads (results do not depend on it)
  /// Receives one line per step ("reduce: 120 points ..."); empty: silent.
  std::function<void(const std::string&)> progress;
  /// Monte Carlo progress (done, total) per configuration; empty: none.
  std::function<void(long, long)> montecarlo_progress;
};

struct ConfigurationVerdict {
  std::string configuration;
  bool pass = false;
  std::string stability;  ///< the stability statement
};

struct PipelineResult {
  std::string campaign;
  std::filesystem::path identification_dir;
  std::filesystem::path report_dir;
  std::filesystem::path report_html;
  std::vector<ConfigurationVerdict> verdicts;
  /// Configurations identify could not fit (identification.json "not_identified"): not
  /// validated, absent from the report's models.
  std::vector<std::string> not_identified;
  bool pass = false;  ///< every identified configuration validated
};

/// Run the four stages. Throws sitfly::Error from the stage that failed.
PipelineResult run_pipeline(const std::filesystem::path& campaign_dir,
                            const PipelineOptions& options);

}  // namespace sitfly::pipeline
