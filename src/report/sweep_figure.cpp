#include "report/sweep_figure.hpp"

#include <map>
#include <vector>

#include <fmt/format.h>

#include "common/atomic_write.hpp"
#include "common/number_format.hpp"
#include "report/inputs.hpp"
#include "report/svg_plot.hpp"

namespace sitfly::report {

std::string sweep_figure(const Json& sweep_json) {
  const Sweep sweep = sweep_from_json(JsonField(sweep_json, "sweep.json"));  // inputs.hpp
  const std::vector<double>& altitudes = sweep.altitudes_m;
  // Panels: speed at each altitude, then fall time. Metric m of a point: speeds_mps[m]
  // or fall_time_s; Monte Carlo summaries in the same order (montecarlo.hpp).
  struct Panel {
    std::string title, y_label;
    std::size_t metric;
  };
  std::vector<Panel> panels;
  for (std::size_t i = 0; i < altitudes.size(); ++i) {
    panels.push_back({"Speed at " + format_double(altitudes[i]) + " m", "airspeed (m/s)", i});
  }
  panels.push_back({"Fall time", "fall time (s)", altitudes.size()});
  // Lines: one per (pose, stature), points in mass order.
  std::map<std::pair<std::string, double>, std::vector<const Sweep::Point*>> lines;
  std::vector<std::pair<std::string, double>> order;
  for (const auto& p : sweep.points) {
    const std::pair<std::string, double> key{p.pose, p.stature_m};
    if (lines.count(key) == 0) {
      order.push_back(key);
    }
    lines[key].push_back(&p);
  }
  const bool several_poses = sweep.poses.size() > 1;
  const double w = 560.0;
  const double h = 360.0;
  const auto rows = static_cast<double>((panels.size() + 1) / 2);
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\">\n",
      format_double(2 * w), format_double(rows * h));
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Panel& panel = panels[k];
    Plot plot({.title = panel.title + " against exit mass",
               .x_label = "exit mass (kg)",
               .y_label = panel.y_label,
               .width_px = w,
               .height_px = h});
    int c = 0;
    for (const auto& key : order) {
      std::vector<double> x, y, lo, hi;
      for (const Sweep::Point* p : lines.at(key)) {
        x.push_back(p->mass_kg);
        y.push_back(panel.metric < altitudes.size() ? p->speeds_mps[panel.metric] : p->fall_time_s);
        if (sweep.montecarlo) {
          const Sweep::Band& s = p->montecarlo[panel.metric];
          lo.push_back(s.p2_5);
          hi.push_back(s.p97_5);
        }
      }
      const std::string name =
          (several_poses ? key.first + ", " : std::string()) + format_double(key.second) + " m";
      if (sweep.montecarlo) {
        plot.band("", x, lo, hi, color(c));
      }
      plot.line(name, x, y, color(c));
      plot.points("", x, y, {}, color(c));  // the grid points, values in data-x/data-y
      ++c;
    }
    out += fmt::format("<g transform=\"translate({},{})\">\n{}</g>\n",
                       format_double(static_cast<double>(k % 2) * w),
                       format_double(static_cast<double>(k / 2) * h), plot.svg());
  }
  out += "</svg>\n";
  return out;
}

void write_sweep(const std::filesystem::path& dir, const std::string& csv, const Json& sweep) {
  OutputSet out(dir, "sweep");
  out.stage(dir / "sweep.csv", csv);
  out.stage(dir / "sweep.json", dump_json(sweep));
  out.stage(dir / "sweep.svg", sweep_figure(sweep));
  out.commit();
}

}  // namespace sitfly::report
