// The figure of `sitfly sweep` (validation/sweep.hpp): one SVG of panels, terminal speed
// at each standard altitude and the fall time against exit mass, one line per stature
// (and pose), from sweep.json. With a Monte Carlo per point, each line carries its
// 2.5-97.5 % band. Panels are Plot figures (svg_plot.hpp) placed two per row.
#pragma once

#include <filesystem>
#include <string>

#include "common/json.hpp"

namespace sitfly::report {

/// sweep.svg from sweep.json, read by sweep_from_json (inputs.hpp): a missing key throws
/// sitfly::Error "sweep.json: missing key 'points[1].mass_kg'".
std::string sweep_figure(const Json& sweep);

/// Write DIR/sweep.csv (`csv`), DIR/sweep.json (`sweep`) and DIR/sweep.svg (its figure)
/// as one OutputSet: all three or none.
void write_sweep(const std::filesystem::path& dir, const std::string& csv, const Json& sweep);

}  // namespace sitfly::report
