// Monte Carlo of a jump: N draws of the jumper (jumper_inputs.hpp: the tunnel fit's
// covariance and, unless `--inputs fit`, exit mass, stature, pose, model-to-full-scale
// factor, temperature and wind), each flown, summarised as mean and 2.5-97.5 % range,
// with each input's share of the variance (sobol.hpp).
//
// Draws: draws.hpp (the seeds, the Gaussian deviates, the perturbed model) and
// jumper_inputs.hpp.
//
// Execution. The runs of the shard (the N draws, then the Sobol runs, sobol.hpp) are
// shared among `threads` std::threads by an atomic counter; results are stored by run
// index, so the output does not depend on scheduling. A shard i/n (1 <= i <= n) flies
// runs [(i-1) R / n, i R / n) of the R runs; merging the n shard files gives exactly the
// unsharded result (same per-run numbers, then the same statistics in run order).
//
// Statistics (per metric, over the draws whose flight succeeded): mean, sample standard
// deviation, and the 2.5 % and 97.5 % quantiles by linear interpolation between order
// statistics (Hyndman & Fan 1996, definition 7: common/quantile.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "aero/model.hpp"
#include "common/csv_table.hpp"
#include "common/json.hpp"
#include "uncertainty/draws.hpp"
#include "uncertainty/jumper_inputs.hpp"
#include "uncertainty/metrics.hpp"
#include "uncertainty/shards.hpp"
#include "uncertainty/sobol.hpp"

namespace sitfly::uncertainty {

/// The scalar inputs written per draw for a set of drawn inputs: (column, input), e.g.
/// ("mass_kg", kMass). Fit and pose are vectors and are not listed.
std::vector<std::pair<std::string, Input>> input_columns(const InputSet& inputs);
/// Their values in a draw.
std::vector<double> input_values(const simulation::FlightRequest& draw, const InputSet& inputs);

struct MonteCarloOptions {
  long draws = 50;                         ///< N
  std::uint64_t seed = 20100101;           ///< master seed
  InputSet inputs = InputSet::fit_only();  ///< what is drawn
  InputSpreads spreads;                    ///< how widely (jumper inputs)
  long sobol_base = 0;                     ///< M <= N of the Sobol design; 0: none
  int threads = 2;                         ///< worker threads (>= 1)
  int shard_index = 1;                     ///< i of i/n, 1-based
  int shard_count = 1;                     ///< n
  std::vector<double> altitudes_m = {1500.0, 1000.0, 500.0, 250.0};
  /// Called from the workers after each draw with (done, total) of this shard; must be
  /// thread-safe. Empty: no progress report.
  std::function<void(long, long)> progress;
};

/// Flies one drawn request and returns its metrics. Must be thread-safe.
using DrawSimulator = std::function<DrawMetrics(const simulation::FlightRequest& draw)>;

/// The run design of `options` (N draws and the Sobol runs).
SobolDesign design(const MonteCarloOptions& options);
/// The runs of the shard in `options` (shards.hpp).
ShardRange shard_range(const MonteCarloOptions& options);

/// Fly the runs of the shard described by `options`, drawing around `nominal`.
std::vector<DrawResult> run_draws(const simulation::FlightRequest& nominal,
                                  const DrawSimulator& simulator, const MonteCarloOptions& options);

struct MetricSummary {
  std::string name;    ///< e.g. "speed at 1000 m"
  std::string column;  ///< montecarlo.csv column, e.g. "speed_1000m_mps"
  std::string unit;
  long count = 0;
  double mean = 0.0, std = 0.0, p2_5 = 0.0, p97_5 = 0.0;
};

/// Statistics of a complete set of draws (indices 0..N-1, in order; runs past N, the
/// Sobol runs, are not used).
std::vector<MetricSummary> summarise(const std::vector<DrawResult>& draws,
                                     const std::vector<double>& altitudes_m, long n_draws = -1);

/// montecarlo.json / montecarlo.csv / shard file texts and the merge (docs/validation.md).
Json montecarlo_json(const std::vector<DrawResult>& draws, const MonteCarloOptions& options,
                     const Json& provenance);
/// montecarlo.csv: the N draws (runs 0..N-1), with a column per scalar input drawn.
std::string montecarlo_csv(const std::vector<DrawResult>& draws,
                           const std::vector<double>& altitudes_m,
                           const InputSet& inputs = InputSet::fit_only(), long n_draws = -1);
Json shard_json(const std::vector<DrawResult>& draws, const MonteCarloOptions& options,
                const Json& provenance);
/// Read shard files and put their runs together. Throws sitfly::Error naming the file
/// when shards disagree (seed, N, inputs, spreads, Sobol base, altitudes, model) or do
/// not cover every run exactly once. `options` receives the seed, N, inputs, spreads,
/// Sobol base and altitudes of the shards.
std::vector<DrawResult> merge_shards(const std::vector<std::filesystem::path>& files,
                                     MonteCarloOptions* options, Json* provenance);

/// Write DIR/<stem>.json and DIR/<stem>.csv (a complete set of runs; stem "montecarlo").
void write_montecarlo(const std::filesystem::path& dir, const std::vector<DrawResult>& draws,
                      const MonteCarloOptions& options, const Json& provenance,
                      const std::string& stem = "montecarlo");
/// Write DIR/montecarlo-shard-<i>-of-<n>.json; returns its path.
std::filesystem::path write_montecarlo_shard(const std::filesystem::path& dir,
                                             const std::vector<DrawResult>& draws,
                                             const MonteCarloOptions& options,
                                             const Json& provenance);

}  // namespace sitfly::uncertainty
