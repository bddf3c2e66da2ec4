// `sitfly pipeline CAMPAIGN_DIR`: reduce -> identify -> validate -> report (docs/report.md).
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/flight_options.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "pipeline/pipeline.hpp"

namespace sitfly::cli {

int run_pipeline(const Args& args) {
  pipeline::PipelineOptions o;
  std::string campaign_dir;
  std::string root = ".";
  unsigned long long seed = o.seed;
  bool quiet = false;
  po::options_description od("pipeline options");
  od.add_options()                                                              //
      ("campaign", po::value(&campaign_dir)->required(), "campaign directory")  //
      ("output,o", po::value(&root)->default_value(root),
       "root of identification/<campaign>/ and reports/<campaign>/")  //
      ("montecarlo",
       checked(&o.montecarlo_draws, integer_at_least(0))->default_value(o.montecarlo_draws),
       "jumper-level Monte Carlo draws per configuration (0: none)")  //
      ("sobol", checked(&o.sobol_base, integer_at_least(0))->default_value(o.sobol_base),
       "base sample of its variance shares (0: none)")  //
      ("fit-draws", checked(&o.fit_draws, integer_at_least(0))->default_value(o.fit_draws),
       "fit-only Monte Carlo draws beside it (0: none)")                       //
      ("quiet", po::bool_switch(&quiet), "no Monte Carlo progress on stderr")  //
      ("seed", checked(&seed, integer_at_least(0))->default_value(seed),
       "Monte Carlo master seed")  //
      ("threads", checked(&o.threads, integer_at_least(1))->default_value(o.threads),
       "Monte Carlo threads");
  // The flight of every validation: simulate's options but the models (the pipeline's).
  constexpr unsigned kGroups = kAllFlightOptions & ~kModels;
  add_flight_options(od, kGroups);
  po::variables_map vm;
  if (!parse_options_with_positional(args, "sitfly pipeline CAMPAIGN_DIR [options]", od, "campaign",
                                     vm)) {
    return 0;
  }
  o.flight.request = flight_arguments(vm, kGroups).request;
  apply_integrator_options(vm, &o.flight.numerics);
  o.seed = seed;
  o.output_root = root;
  o.progress = [](const std::string& line) { std::cout << line << "\n" << std::flush; };
  o.montecarlo_progress = progress_reporter("monte carlo", quiet);
  const pipeline::PipelineResult r = pipeline::run_pipeline(campaign_dir, o);
  for (const auto& v : r.verdicts) {
    std::cout << fmt::format("configuration {}: {}\n", v.configuration, v.pass ? "pass" : "FAIL");
  }
  for (const auto& c : r.not_identified) {
    std::cerr << fmt::format("sitfly pipeline: configuration {}: not identified\n", c);
  }
  if (!r.not_identified.empty()) {
    return 5;  // as sitfly identify (README "Bad input")
  }
  return r.pass ? 0 : 4;
}

}  // namespace sitfly::cli
