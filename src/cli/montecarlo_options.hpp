// The Monte Carlo options shared by `sitfly validate` and `sitfly sweep`: draws, seed,
// inputs and spreads, the variance shares' base sample, numerics, threads, shards and
// merge, progress (docs/validation.md). What is flown (wind included) is the flight's
// (flight_options.hpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cli/options.hpp"
#include "uncertainty/montecarlo.hpp"
#include "uncertainty/montecarlo_flight.hpp"

namespace sitfly::cli {

struct MonteCarloCli {
  long draws = 0;
  unsigned long long seed = 20100101;
  std::string inputs = "all";
  std::vector<std::string> spreads;
  long sobol = 0;  ///< Sobol base sample M (0: no variance shares)
  std::string integrator = "dormand-prince";
  double tolerance = uncertainty::MonteCarloNumerics{}.tolerance;
  int threads = 2;
  std::string shard;
  std::vector<std::string> merge;
  bool quiet = false;

  /// Add the options; `what` names the runs in the help ("Monte Carlo draws", ...).
  void add_to(po::options_description& od, bool with_sobol);
  /// Check the values and fill `mc` and `numerics` (RK4 step `step_s`); the wind inputs
  /// are drawn only in a wind (`wind` not empty). Throws sitfly::Error naming the option.
  void apply(uncertainty::MonteCarloOptions* mc, uncertainty::MonteCarloNumerics* numerics,
             double step_s, const atmosphere::WindProfile& wind) const;
};

/// Parse "i/n" of --shard.
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace sitfly::cli
