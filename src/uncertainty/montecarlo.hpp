// Monte Carlo of a jump: N draws of the jumper (jumper_inputs.hpp: the tunnel fit's
// covariance and, unless `--inputs fit`, exit mass, stature, pose, model-to-full-scale
// factor, temperature and wind), each flown, summarised as mean and 2.5-97.5 % range,
// with each input's share of the variance (sobol.hpp).
//
// Draws. The fit input is aero::draw_parameters (aero/model.hpp): for each coefficient (in
// the model's order Cx, Cy, ... Cn) a structure member is picked with its averaging
// weight (a joint Cx+Cz cross-flow member for both at once), and its parameters are
// drawn as p = p_hat + L z, with L L^T = Cov(p_hat) (L = V sqrt(D) from the symmetric
// eigen-decomposition, so a semi-definite covariance is fine), z standard normal by the
// Box-Muller transform (Box & Muller, Ann. Math. Stat. 29 (1958) 610) of uniforms taken
// from std::mt19937_64's 53 high bits. Coefficients other than a joint Cx+Cz block are
// drawn independently (the model file holds no other cross-coefficient covariance).
// Draw k uses the seed draw_seed(seed, k) (SplitMix64 of seed and k; Steele, Lea & Flood,
// OOPSLA 2014) and each input its own generator derived from it (input_seeds), so a
// draw does not depend on the thread that flies it, on the thread count, or on how the
// run is split into shards. The fit and jumper inputs are drawn jointly: independent of
// each other, all in the same draw.
//
// Execution. The runs of the shard (the N draws, then the Sobol runs, sobol.hpp) are
// shared among `threads` std::threads by an atomic counter; results are stored by run
// index, so the output does not depend on scheduling. A shard i/n (1 <= i <= n) flies
// runs [(i-1) R / n, i R / n) of the R runs; merging the n shard files gives exactly the
// unsharded result (same per-run numbers, then the same statistics in run order).
//
// Statistics (per metric, over the draws whose flight succeeded): mean, sample standard
// deviation, and the 2.5 % and 97.5 % quantiles by linear interpolation between order
// statistics (Hyndman & Fan 1996, definition 7).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "aero/model.hpp"
#include "common/csv_table.hpp"
#include "common/json.hpp"
#include "uncertainty/jumper_inputs.hpp"
#include "uncertainty/sobol.hpp"

namespace sitfly::validation {

/// What one flight reports.
struct DrawMetrics {
  bool ok = true;
  std::string message;                        ///< why not ok
  std::vector<double> speed_at_altitude_mps;  ///< one per MonteCarloOptions::altitudes_m
  double fall_time_s = 0.0;
  double drift_m = 0.0;
};

struct DrawResult {
  long index = 0;          ///< run index (sobol.hpp); draws are runs 0..N-1
  std::uint64_t seed = 0;  ///< seed of the run's fit input (draw k: draw_seed(seed, k))
  DrawMetrics metrics;
  /// Scalar jumper inputs of the draw (mass_kg, stature_m, ...: input_columns), in order.
  std::vector<double> inputs;
};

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

std::uint64_t draw_seed(std::uint64_t seed, long index);
/// The model of draw `seed` (parameters perturbed as in the header).
aero::Model perturbed_model(const aero::Model& model, std::uint64_t seed);
/// Standard normal deviates by Box-Muller from std::mt19937_64 (the engine's output is
/// fixed by the C++ standard; std::normal_distribution's is not).
class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : engine_(seed) {}
  double next();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// The run design of `options` (N draws and the Sobol runs).
SobolDesign design(const MonteCarloOptions& options);
/// Runs [first, last) of the shard in `options`.
std::pair<long, long> shard_range(const MonteCarloOptions& options);

/// Fly the runs of the shard described by `options`, drawing around `nominal`.
std::vector<DrawResult> run_draws(const simulation::FlightRequest& nominal,
                                  const DrawSimulator& simulator, const MonteCarloOptions& options);

/// One output of a flight: name, montecarlo.csv column, unit, and how to read it.
struct MetricDefinition {
  std::string name;    ///< e.g. "speed at 1000 m"
  std::string column;  ///< e.g. "speed_1000m_mps"
  std::string unit;
  std::function<double(const DrawMetrics&)> get;
};
/// Speed at each altitude, fall time, drift.
std::vector<MetricDefinition> metric_definitions(const std::vector<double>& altitudes_m);

struct MetricSummary {
  std::string name;    ///< e.g. "speed at 1000 m"
  std::string column;  ///< montecarlo.csv column, e.g. "speed_1000m_mps"
  std::string unit;
  long count = 0;
  double mean = 0.0, std = 0.0, p2_5 = 0.0, p97_5 = 0.0;
};

/// Quantile by Hyndman & Fan definition 7 of `sorted` values, p in [0, 1].
double quantile(const std::vector<double>& sorted, double p);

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

}  // namespace sitfly::validation
