#include "atmosphere/wind.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "common/csv_table.hpp"
#include "common/data_directory.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"

namespace sitfly::atmosphere {

WindProfile::WindProfile(std::vector<WindKnot> knots, const std::string& source)
    : knots_(std::move(knots)) {
  for (const auto& k : knots_) {
    if (!std::isfinite(k.altitude_m) || !k.wind_W_mps.allFinite()) {
      throw Error(fmt::format("{}: wind knots must be finite numbers", source));
    }
  }
  std::stable_sort(knots_.begin(), knots_.end(), [](const WindKnot& a, const WindKnot& b) {
    return a.altitude_m < b.altitude_m;
  });
  for (std::size_t i = 1; i < knots_.size(); ++i) {
    if (knots_[i].altitude_m == knots_[i - 1].altitude_m) {
      throw Error(fmt::format("{}: two wind knots at altitude {} m", source,
                              format_double(knots_[i].altitude_m)));
    }
  }
}

Eigen::Vector3d WindProfile::at(double altitude_m) const {
  if (knots_.empty()) {
    return Eigen::Vector3d::Zero();
  }
  if (altitude_m <= knots_.front().altitude_m) {
    return knots_.front().wind_W_mps;
  }
  if (altitude_m >= knots_.back().altitude_m) {
    return knots_.back().wind_W_mps;
  }
  const auto hi = std::upper_bound(knots_.begin(), knots_.end(), altitude_m,
                                   [](double z, const WindKnot& k) { return z < k.altitude_m; });
  const auto lo = hi - 1;
  const double f = (altitude_m - lo->altitude_m) / (hi->altitude_m - lo->altitude_m);
  return lo->wind_W_mps + f * (hi->wind_W_mps - lo->wind_W_mps);
}

WindProfile read_wind_csv(const std::filesystem::path& path) {
  const CsvTable table = read_csv_file(path);
  const std::string src = path.string();
  const std::size_t c_alt = table.require_column("altitude_m");
  const auto c_north = table.column("north_mps");
  const auto c_east = table.column("east_mps");
  const auto c_down = table.column("down_mps");
  const auto c_speed = table.column("speed_mps");
  const auto c_from = table.column("from_deg");
  const bool components = c_north && c_east;
  const bool meteo = c_speed && c_from;
  if (components == meteo) {
    throw Error(fmt::format(
        "{}: give either columns north_mps,east_mps[,down_mps] or speed_mps,from_deg", src));
  }
  std::vector<WindKnot> knots;
  for (const auto& row : table.rows) {
    auto number = [&](std::size_t col) {
      const auto v = parse_double(row.fields[col]);
      if (!v) {
        throw Error(fmt::format("{}:{}: column '{}' is not a number: '{}'", src, row.line,
                                table.header[col], row.fields[col]));
      }
      return *v;
    };
    WindKnot k;
    k.altitude_m = number(c_alt);
    if (components) {
      k.wind_W_mps = {number(*c_north), number(*c_east), c_down ? number(*c_down) : 0.0};
    } else {
      const double speed = number(*c_speed);
      if (speed < 0.0) {
        throw Error(fmt::format("{}:{}: speed_mps must be >= 0", src, row.line));
      }
      // Meteorological convention: the wind blows FROM from_deg, so the air moves toward
      // from_deg + 180 deg.
      const double to_rad = deg_to_rad(number(*c_from) + 180.0);
      k.wind_W_mps = {speed * std::cos(to_rad), speed * std::sin(to_rad), 0.0};
    }
    knots.push_back(k);
  }
  if (knots.empty()) {
    throw Error(fmt::format("{}: the wind table has no rows", src));
  }
  return WindProfile(std::move(knots), src);
}

std::filesystem::path default_wind_directory() {
  return data_directory("winds");
}

std::filesystem::path wind_file(std::string_view name_or_file,
                                const std::filesystem::path& directory) {
  std::filesystem::path file = named_file(name_or_file, ".csv", directory);
  if (names_a_file(name_or_file, ".csv") || std::filesystem::is_regular_file(file)) {
    return file;
  }
  const std::vector<std::string> names = names_in(directory, ".csv");
  throw Error(
      fmt::format("{}: no wind profile '{}' (available: {})", directory.string(), name_or_file,
                  names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "))));
}

WindProfile transformed_wind(const WindProfile& profile, double scale, double direction_rad) {
  std::vector<WindKnot> knots = profile.knots();
  const double c = std::cos(direction_rad);
  const double s = std::sin(direction_rad);
  for (auto& k : knots) {
    const double n = k.wind_W_mps.x();
    const double e = k.wind_W_mps.y();
    // A heading turned clockwise by psi: (n, e) -> (n cos psi - e sin psi, n sin psi + e cos psi).
    k.wind_W_mps.x() = scale * (c * n - s * e);
    k.wind_W_mps.y() = scale * (s * n + c * e);
    k.wind_W_mps.z() *= scale;
  }
  return WindProfile(std::move(knots), "transformed wind profile");
}

}  // namespace sitfly::atmosphere
