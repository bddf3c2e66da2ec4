// The winds of jumps made close in time, side by side (wind_comparison.cpp): each jump's
// wind profile, the climb's and the canopy's circling winds where they determine it
// (wind_circling.hpp) and the freefall fit's knots elsewhere, on a common altitude grid,
// and for each pair of jumps in time order their difference with its standard
// uncertainty u_d = sqrt(u_1^2 + u_2^2) per component (the jumps' errors independent;
// GUM, JCGM 100:2008, eq. 10) and z = |d| / u of its magnitude. Two jumps an hour or two
// apart through the same weather should agree within a few m/s.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/json.hpp"
#include "jumplog/analysis.hpp"
#include "jumplog/wind.hpp"

namespace sitfly::jumplog {

/// A jump's wind at altitude h with its source: the circling winds where they determine
/// it, else the freefall fit's knots (linear between, within their altitude range; each
/// knot's u, the interpolation's of independent knots); nullopt where neither does.
struct JumpWind {
  WindEstimate wind;
  std::string source;  ///< "climb_canopy" or "freefall"
};
std::optional<JumpWind> jump_wind_at(const Analysis& analysis, double altitude_m);

struct WindComparisonRow {
  double altitude_m = 0.0;
  std::vector<std::optional<JumpWind>> winds;  ///< per jump
  /// Per pair (jump k, jump k + 1): the difference k+1 - k and its u (north, east).
  std::vector<std::optional<Eigen::Vector2d>> difference_NE_mps, u_difference_NE_mps;
};

struct WindComparison {
  std::vector<std::string> jumps;          ///< the logs, in time order
  std::vector<std::string> exit_time_utc;  ///< start time of each log + its exit time
  std::vector<double> hours_after_first;   ///< of each exit
  std::vector<WindComparisonRow> rows;     ///< from the lowest altitude up
  /// Per pair: the rms over the rows of |difference| and of z = |d| / u, rows with both.
  std::vector<double> rms_difference_mps, rms_z;
  std::vector<int> rows_compared;
};

/// The jumps' winds every step_m (from the grid's multiple below the lowest wind to the
/// one above the highest). `analyses` are put in time order of their exits.
WindComparison compare_winds(const std::vector<const Analysis*>& analyses, double step_m = 250.0);

/// DIR/winds.csv: altitude_m, then per jump <k>_north_mps, <k>_east_mps, <k>_u_north_mps,
/// <k>_u_east_mps, <k>_source, then per pair <k>-<k+1>_d_north_mps, _d_east_mps,
/// _u_d_north_mps, _u_d_east_mps (empty: not defined).
std::string winds_csv(const WindComparison& comparison);
/// DIR/winds.json (format "sitfly-winds/1"; docs/jumplog.md).
Json winds_json(const WindComparison& comparison, const Json& provenance);

}  // namespace sitfly::jumplog
