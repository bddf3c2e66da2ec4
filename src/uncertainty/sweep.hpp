// `sitfly sweep`: a grid of jumpers (exit mass x stature x pose), each flown as a Monte
// Carlo draw is (montecarlo_flight.hpp: the request in the vertical plane), and
// optionally Monte Carlo'd: the table an instructor reads to tell a student which fall
// rate their body gives in this sit.
//
// Grid order: pose (outermost), stature, mass (innermost); point k of P poses, S
// statures and M masses is pose k / (S M), stature (k / M) % S, mass k % M. A list of
// values is "v1,v2,..." and each item a value or a range "a:b:step", which gives a,
// a + step, ... up to b (inclusive, within 1e-9 step: each value is computed as
// a + i step, not accumulated). Shards: point k of K belongs to shard i/n
// when (i-1) K / n <= k < i K / n; merging the n shard files gives exactly the unsharded
// outputs. Points are shared among threads by an atomic counter and stored by index.
//
// Outputs (docs/validation.md, "Sweeps"): sweep.csv (one row per point), sweep.json
// (format "sitfly-sweep/1": grid, numerics, points with the nominal metrics and, with
// --montecarlo, each metric's mean and 2.5/97.5 % quantiles), sweep.svg (report stage:
// report/sweep_figure.hpp).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "uncertainty/montecarlo.hpp"
#include "uncertainty/montecarlo_flight.hpp"

namespace sitfly::uncertainty {

/// "v1,v2,...", each item a value or "a:b:step" (header), in the order given. Throws
/// sitfly::Error naming `option` (an empty item, not a number, step <= 0, b < a, more
/// than 100000 values).
std::vector<double> parse_range(const std::string& text, const std::string& option);

struct SweepOptions {
  std::vector<double> masses_kg;
  std::vector<double> statures_m;
  std::vector<std::string> poses;  ///< pose arguments (names or files), at least one
  MonteCarloNumerics numerics;     ///< of every flight of the sweep
  /// Per point: draws > 0 runs a Monte Carlo of `montecarlo` (inputs, spreads, seed; no
  /// Sobol) around the point's jumper.
  MonteCarloOptions montecarlo;
  int threads = 2;
  int shard_index = 1;
  int shard_count = 1;
  std::function<void(long, long)> progress;
};

struct SweepPoint {
  long index = 0;
  double mass_kg = 0.0;
  double stature_m = 0.0;
  std::string pose;
  DrawMetrics nominal;
  std::vector<MetricSummary> montecarlo;  ///< empty without --montecarlo
};

long sweep_size(const SweepOptions& options);
/// The points of the shard (shards.hpp).
ShardRange sweep_shard_range(const SweepOptions& options);

/// Fly the points of the shard: `setup`'s request flying `model` (validate's request:
/// the jumper's table and rig, the aerodynamic choices, the environment, the drop) with
/// the grid's mass, stature and pose.
std::vector<SweepPoint> run_sweep(const aero::Model& model, const validation::FlightSetup& setup,
                                  const SweepOptions& options);

/// What every shard of one sweep must agree on.
Json sweep_key(const SweepOptions& options, const Json& provenance);
/// sweep.csv and sweep.json of a complete set of points of the sweep `key` describes.
std::string sweep_csv(const std::vector<SweepPoint>& points, const Json& key);
Json sweep_json(const std::vector<SweepPoint>& points, const Json& key);
Json sweep_shard_json(const std::vector<SweepPoint>& points, const SweepOptions& options,
                      const Json& provenance);
/// Write DIR/sweep-shard-<i>-of-<n>.json; returns its path.
std::filesystem::path write_sweep_shard(const std::filesystem::path& dir,
                                        const std::vector<SweepPoint>& points,
                                        const SweepOptions& options, const Json& provenance);
/// Read sweep shard files (any order); throws sitfly::Error naming the file when they
/// disagree or do not cover every point exactly once. `key` receives the sweep_key.
std::vector<SweepPoint> merge_sweep_shards(const std::vector<std::filesystem::path>& files,
                                           Json* key);
}  // namespace sitfly::uncertainty
