#include "cli/montecarlo_options.hpp"

#include <cmath>

#include <fmt/format.h>

#include "atmosphere/wind.hpp"
#include "cli/flight_options.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"

namespace sitfly::cli {

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto i = slash == std::string::npos ? std::nullopt : parse_integer(text.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : parse_integer(text.substr(slash + 1));
  if (!i || !n || *n < 1 || *i < 1 || *i > *n) {
    throw Error(fmt::format("--shard '{}': expected i/n with 1 <= i <= n", text));
  }
  return {static_cast<int>(*i), static_cast<int>(*n)};
}

void MonteCarloCli::add_to(po::options_description& od, bool with_sobol) {
  od.add_options()  //
      ("montecarlo", checked(&draws, integer_at_least(0))->default_value(draws),
       "Monte Carlo draws N (0: none)")("seed",
                                        checked(&seed, integer_at_least(0))->default_value(seed),
                                        "Monte Carlo master seed")  //
      ("inputs", po::value(&inputs)->default_value(inputs),
       "Monte Carlo inputs: all, fit, or a list of fit,mass,stature,pose,scale,temperature,"
       "wind-scale,wind-direction")  //
      ("spread", po::value(&spreads)->multitoken(),
       "override a default spread (1 sigma): NAME=VALUE, e.g. mass=3 knee_flexion=8 "
       "(docs/validation.md)")  //
      ("mc-integrator", po::value(&integrator)->default_value(integrator),
       "integrator of the Monte Carlo flights: dormand-prince | rk4 (at --step)")  //
      ("mc-tolerance", checked(&tolerance, positive())->default_value(tolerance),
       "Dormand-Prince tolerance of the Monte Carlo flights")  //
      ("threads", checked(&threads, integer_at_least(1))->default_value(threads), "worker threads")(
          "shard", po::value(&shard), "fly only shard i/n (writes a shard file)")(
          "merge", po::value(&merge)->multitoken(), "merge shard files into the outputs")(
          "quiet", po::bool_switch(&quiet), "no progress on stderr");
  if (with_sobol) {
    od.add_options()(
        "sobol", checked(&sobol, integer_at_least(0))->default_value(sobol),
        "base sample M <= N of the variance shares (0: none); costs M (k + 1) more flights "
        "for k inputs");
  }
}

void MonteCarloCli::apply(uncertainty::MonteCarloOptions* mc,
                          uncertainty::MonteCarloNumerics* numerics, double step_s,
                          const atmosphere::WindProfile& wind) const {
  // --montecarlo, --threads, --mc-tolerance, --sobol: checked by their domains.
  mc->draws = draws;
  mc->seed = seed;
  mc->threads = threads;
  numerics->integrator = parse_integrator(integrator, "--mc-integrator");
  numerics->tolerance = tolerance;
  numerics->step_s = step_s;
  for (const auto& text : spreads) {
    uncertainty::apply_spread_override(&mc->spreads, text);
  }
  mc->inputs = uncertainty::drawable_inputs(uncertainty::parse_input_set(inputs), wind);
  mc->sobol_base = sobol;
  if (mc->sobol_base > draws) {
    throw Error(
        fmt::format("--sobol {}: must be <= --montecarlo {} (its A sample is the first draws)",
                    mc->sobol_base, draws));
  }
  if (!shard.empty()) {
    std::tie(mc->shard_index, mc->shard_count) = parse_shard(shard);
  }
}

}  // namespace sitfly::cli
