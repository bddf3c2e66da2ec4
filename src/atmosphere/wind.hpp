// A wind profile: the velocity of the air relative to the ground as a function of
// altitude, for the drift of a falling jumper.
//
// The profile is a table of knots (geometric altitude, wind north, wind east, wind down)
// in m and m/s, the wind being the velocity TOWARD which the air moves, in the world
// frame W (NED). Between knots the components are interpolated linearly in altitude;
// above the highest and below the lowest knot the end value holds (documented, no
// extrapolation). An empty profile is calm air.
//
// File form (read_wind_csv), a CSV table with a header and one row per knot, in any
// altitude order (sorted on reading, duplicates refused):
//
//   altitude_m,north_mps,east_mps[,down_mps]        components of the air velocity, or
//   altitude_m,speed_mps,from_deg                   meteorological: speed and the direction
//                                                   the wind blows FROM, degrees clockwise
//                                                   from north (270 = a west wind, which
//                                                   moves the air east)
//
// Lines starting with '#' before the header are comments. Examples: data/winds/, which
// wind_file() finds by name.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace sitfly::atmosphere {

struct WindKnot {
  double altitude_m = 0.0;
  Eigen::Vector3d wind_W_mps = Eigen::Vector3d::Zero();  ///< air velocity, NED
};

class WindProfile {
 public:
  WindProfile() = default;
  /// Knots in any order; throws sitfly::Error (naming `source`) on duplicate altitudes
  /// or non-finite values.
  explicit WindProfile(std::vector<WindKnot> knots, const std::string& source = "wind profile");

  /// Air velocity (NED, m/s) at geometric altitude z (m).
  Eigen::Vector3d at(double altitude_m) const;
  const std::vector<WindKnot>& knots() const { return knots_; }
  bool empty() const { return knots_.empty(); }

 private:
  std::vector<WindKnot> knots_;  // sorted by altitude, ascending
};

/// Read a wind table (format above). Throws sitfly::Error "<file>:<line>: <rule>".
WindProfile read_wind_csv(const std::filesystem::path& path);

/// The bundled wind profiles, data/winds (common/data_directory.hpp).
std::filesystem::path default_wind_directory();
/// The file a wind argument names: a file when it holds a '/' or ends in .csv, else the
/// profile of that name in `directory` (`westerly-10mps`: <directory>/westerly-10mps.csv).
/// Throws sitfly::Error listing the profiles of `directory` when a name is not among them.
std::filesystem::path wind_file(std::string_view name_or_file,
                                const std::filesystem::path& directory);

/// `profile` with every knot's wind multiplied by `scale` and its horizontal part turned
/// by `direction_rad` about the vertical (clockwise seen from above, as a heading).
WindProfile transformed_wind(const WindProfile& profile, double scale, double direction_rad);

}  // namespace sitfly::atmosphere
