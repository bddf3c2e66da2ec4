// Monte Carlo over the identification uncertainty: N parameter sets drawn from the
// identified covariance, each flown, summarised as mean and 2.5-97.5 % range.
//
// Draws. Each draw is aero::draw_parameters (aero/model.hpp): for each coefficient (in
// the model's order Cx, Cy, ... Cn) a structure member is picked with its averaging
// weight (a joint Cx+Cz cross-flow member for both at once), and its parameters are
// drawn as p = p_hat + L z, with L L^T = Cov(p_hat) (L = V sqrt(D) from the symmetric
// eigen-decomposition, so a semi-definite covariance is fine), z standard normal by the
// Box-Muller transform (Box & Muller, Ann. Math. Stat. 29 (1958) 610) of uniforms taken
// from std::mt19937_64's 53 high bits. Coefficients other than a joint Cx+Cz block are
// drawn independently (the model file holds no other cross-coefficient covariance).
// Draw k uses its own generator seeded with
// draw_seed(seed, k) (SplitMix64 of seed and k; Steele, Lea & Flood, OOPSLA 2014), so a
// draw's parameters do not depend on the thread that flies it, on the thread count, or
// on how the run is split into shards.
//
// Execution. Draws [begin, end) are shared among `threads` std::threads by an atomic
// counter; results are stored by draw index, so the output does not depend on
// scheduling. A shard i/n (1 <= i <= n) flies draws [(i-1) N / n, i N / n); merging the
// n shard files gives exactly the unsharded result (same per-draw numbers, then the same
// statistics computed in draw order).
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
  long index = 0;
  std::uint64_t seed = 0;  ///< draw_seed(seed, index)
  DrawMetrics metrics;
};

struct MonteCarloOptions {
  long draws = 50;                ///< N
  std::uint64_t seed = 20100101;  ///< master seed
  int threads = 2;                ///< worker threads (>= 1)
  int shard_index = 1;            ///< i of i/n, 1-based
  int shard_count = 1;            ///< n
  std::vector<double> altitudes_m = {1500.0, 1000.0, 500.0, 250.0};
  /// Called from the workers after each draw with (done, total) of this shard; must be
  /// thread-safe. Empty: no progress report.
  std::function<void(long, long)> progress;
};

/// Flies one perturbed model and returns its metrics. Must be thread-safe.
using DrawSimulator = std::function<DrawMetrics(const aero::Model& model)>;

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

/// Draws [first, last) of the shard in `options`.
std::pair<long, long> shard_range(const MonteCarloOptions& options);

/// Fly the draws of the shard described by `options`.
std::vector<DrawResult> run_draws(const aero::Model& model, const DrawSimulator& simulator,
                                  const MonteCarloOptions& options);

struct MetricSummary {
  std::string name;    ///< e.g. "speed at 1000 m"
  std::string column;  ///< montecarlo.csv column, e.g. "speed_1000m_mps"
  std::string unit;
  long count = 0;
  double mean = 0.0, std = 0.0, p2_5 = 0.0, p97_5 = 0.0;
};

/// Quantile by Hyndman & Fan definition 7 of `sorted` values, p in [0, 1].
double quantile(const std::vector<double>& sorted, double p);

/// Statistics of a complete set of draws (indices 0..N-1, in order).
std::vector<MetricSummary> summarise(const std::vector<DrawResult>& draws,
                                     const std::vector<double>& altitudes_m);

/// montecarlo.json / montecarlo.csv / shard file texts and the merge (docs/validation.md).
Json montecarlo_json(const std::vector<DrawResult>& draws, const MonteCarloOptions& options,
                     const Json& provenance);
std::string montecarlo_csv(const std::vector<DrawResult>& draws,
                           const std::vector<double>& altitudes_m);
Json shard_json(const std::vector<DrawResult>& draws, const MonteCarloOptions& options,
                const Json& provenance);
/// Read shard files and put their draws together. Throws sitfly::Error naming the file
/// when shards disagree (seed, N, altitudes, model) or do not cover 0..N-1 exactly once.
/// `options` receives the seed, N and altitudes of the shards.
std::vector<DrawResult> merge_shards(const std::vector<std::filesystem::path>& files,
                                     MonteCarloOptions* options, Json* provenance);

}  // namespace sitfly::validation
