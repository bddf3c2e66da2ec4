// The report's Monte Carlo section (jumper-level interval, variance shares, the fit-only
// interval beside it) and the sweep figure, rendered from the files' JSON.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "report/report.hpp"
#include "report/sweep_figure.hpp"

namespace sitfly::report {
namespace {

TEST(MonteCarloReport, ShowsTheJumperIntervalTheSharesAndTheFitBeside) {
  ReportData d;
  d.campaign = "t";
  ConfigurationReport c;
  c.id = "A";
  c.montecarlo = montecarlo_from_json(
      JsonField(Json::parse(R"({"draws": 400, "seed": 7, "inputs": "fit,mass,scale",
    "spreads": {"mass_kg": 1.5, "stature_m": 0.01, "joints_deg": {"neck_flexion": 5},
                "scale_log": 0.08, "temperature_K": 8, "wind_scale_log": 0.25,
                "wind_direction_deg": 20},
    "metrics": [{"name": "speed at 1000 m", "column": "speed_1000m_mps", "unit": "m/s",
                 "count": 400, "mean": 72.24, "std": 3.1, "p2_5": 66.63, "p97_5": 78.54}],
    "variance_shares": {"base_draws": 200, "runs": 800, "metrics": [
      {"name": "speed at 1000 m", "column": "speed_1000m_mps", "rows": 200, "variance": 9.6,
       "shares": [{"input": "fit", "first_order": 0.001, "first_order_se": 0.002, "total": 0.0},
                  {"input": "scale", "first_order": 0.87, "first_order_se": 0.11,
                   "total": 0.96}]}]}})"),
                "montecarlo.json"));
  c.montecarlo_fit = montecarlo_from_json(JsonField(
      Json::parse(
          R"({"draws": 200, "seed": 7, "inputs": "fit", "metrics": [{"name": "speed at 1000 m",
    "column": "speed_1000m_mps", "unit": "m/s", "count": 200, "mean": 72.16, "std": 0.09,
    "p2_5": 71.98, "p97_5": 72.34}]})"),
      "montecarlo-fit.json"));
  d.configurations.push_back(c);
  const std::string html = render_report(d).html;
  EXPECT_NE(html.find("Monte Carlo (400 draws of fit,mass,scale, seed 7)"), std::string::npos);
  EXPECT_NE(html.find("<td>66.63</td><td>78.54</td><td>72.16</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>71.98</td><td>72.34</td><td>400</td>"), std::string::npos);
  EXPECT_NE(html.find("scale: S (ST)"), std::string::npos);
  EXPECT_NE(html.find("<td>0.87 ± 0.1 (0.96)</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("no wind inputs (calm air)"), std::string::npos);
  // Without the fit-only file the table has no fit columns.
  d.configurations[0].montecarlo_fit.reset();
  EXPECT_EQ(render_report(d).html.find("fit only: mean"), std::string::npos);
}

TEST(SweepFigure, OnePanelPerAltitudeAndTheFallTimeOneLinePerStature) {
  const Json sweep = Json::parse(R"({"altitudes_m": [1000, 250], "poses": ["sitfly-a"],
    "points": [
      {"pose": "sitfly-a", "mass_kg": 60, "stature_m": 1.6, "speeds_mps": [60, 58], "fall_time_s": 36},
      {"pose": "sitfly-a", "mass_kg": 80, "stature_m": 1.6, "speeds_mps": [69, 67], "fall_time_s": 32},
      {"pose": "sitfly-a", "mass_kg": 60, "stature_m": 1.8, "speeds_mps": [55, 53], "fall_time_s": 38},
      {"pose": "sitfly-a", "mass_kg": 80, "stature_m": 1.8, "speeds_mps": [63, 61], "fall_time_s": 34}]})");
  const std::string svg = sweep_figure(sweep);
  for (const char* title : {"Speed at 1000 m against exit mass", "Speed at 250 m against exit mass",
                            "Fall time against exit mass", "1.6 m", "1.8 m"}) {
    EXPECT_NE(svg.find(title), std::string::npos) << title;
  }
  EXPECT_NE(svg.find("data-y=\"67\""), std::string::npos);
  EXPECT_NE(svg.find("data-y=\"34\""), std::string::npos);
  EXPECT_THROW((void)sweep_figure(Json::parse(R"({"points": []})")), Error);
  // A key the format always writes, removed: refused, naming the file and the key.
  Json without_mass = sweep;
  without_mass["points"][1].erase("mass_kg");
  try {
    (void)sweep_figure(without_mass);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "sweep.json: missing key 'points[1].mass_kg'");
  }
}

}  // namespace
}  // namespace sitfly::report
