// What one flight of a Monte Carlo or a sweep reports (the speed at each report
// altitude, the fall time, the drift), and the list of those outputs by name, column and
// unit that every table and statistic of the uncertainty stage walks.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/json.hpp"

namespace sitfly::uncertainty {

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

/// Appends the metrics to the object `j` as a shard file holds them: "ok", "message",
/// "speeds_mps", "fall_time_s", "drift_m" (non-finite numbers as null).
void add_metrics_json(const DrawMetrics& metrics, Json* j);
/// The inverse of add_metrics_json (null reads back as NaN); throws Json::exception for a
/// missing key or a value of the wrong type.
DrawMetrics metrics_from_json(const Json& j);

/// The montecarlo.csv column of the speed at `altitude_m`, e.g. "speed_1000m_mps".
std::string speed_column(double altitude_m);

/// One output of a flight: name, montecarlo.csv column, unit, and how to read it.
struct MetricDefinition {
  std::string name;    ///< e.g. "speed at 1000 m"
  std::string column;  ///< e.g. "speed_1000m_mps"
  std::string unit;
  std::function<double(const DrawMetrics&)> get;
};
/// Speed at each altitude, fall time, drift.
std::vector<MetricDefinition> metric_definitions(const std::vector<double>& altitudes_m);

}  // namespace sitfly::uncertainty
