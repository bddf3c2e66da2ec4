// Tests of the SVG plotting module and the HTML report.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "../validation/scoped_temp_dir.hpp"
#include "common/error.hpp"
#include "common/units.hpp"
#include "report/report.hpp"
#include "report/svg_plot.hpp"

namespace sitfly::report {
namespace {

/// Every element opened is closed in order (XHTML-style well-formedness), no stray '<'.
/// Returns an empty string when well formed, else what went wrong.
std::string check_well_formed(const std::string& text) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    const std::size_t end = text.find('>', i);
    if (end == std::string::npos) {
      return "unterminated tag at " + std::to_string(i);
    }
    const std::string tag = text.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty()) {
      return "empty tag";
    }
    if (tag[0] == '!') {
      continue;  // <!DOCTYPE ...>
    }
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) {
        return "closing </" + tag.substr(1) + "> does not match <" +
               (stack.empty() ? std::string("(none)") : stack.back()) + ">";
      }
      stack.pop_back();
      continue;
    }
    if (tag.back() == '/') {
      continue;  // self-closing
    }
    const std::size_t name_end = tag.find_first_of(" \n\t");
    stack.push_back(tag.substr(0, name_end));
  }
  if (!stack.empty()) {
    return "unclosed <" + stack.back() + ">";
  }
  return "";
}

std::vector<double> attribute_values(const std::string& text, const std::string& attribute) {
  std::vector<double> out;
  const std::regex re(attribute + "=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it) {
    out.push_back(std::stod((*it)[1].str()));
  }
  return out;
}

TEST(NiceTicks, CoversTheRangeOnARoundStep) {
  EXPECT_EQ(nice_ticks(0.0, 9.3), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const auto t = nice_ticks(-0.013, 0.042);
  ASSERT_EQ(t.size(), 8U);
  EXPECT_NEAR(t.front(), -0.02, 1e-15);
  EXPECT_NEAR(t.back(), 0.05, 1e-15);
  // 70 / 6 = 11.7 -> the next step on the 1-2-2.5-5 sequence is 20.
  EXPECT_EQ(nice_ticks(-30.0, 40.0), (std::vector<double>{-40, -20, 0, 20, 40}));
  // A degenerate range is widened, not a division by zero.
  EXPECT_GE(nice_ticks(5.0, 5.0).size(), 2U);
}

TEST(XmlEscape, EscapesMarkup) {
  EXPECT_EQ(xml_escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
}

TEST(Histogram, CountsEveryValueOnce) {
  const Histogram h = make_histogram({0, 1, 2, 3, 4}, 2);
  EXPECT_EQ(h.edges, (std::vector<double>{0, 2, 4}));
  EXPECT_EQ(h.counts, (std::vector<double>{2, 3}));  // 2 opens bin 1; the maximum is in the last
}

TEST(Plot, CarriesTheDataItDraws) {
  Plot p({.title = "Cx <test>", .x_label = "alpha (deg)", .y_label = "Cx (-)", .id = "fig-t"});
  p.band("band", {0, 10, 20}, {0.9, 1.0, 1.1}, {1.1, 1.2, 1.3}, color(0));
  p.line("fit", {0, 10, 20}, {1.0, 1.1, 1.2}, color(0));
  p.points("tunnel", {0.5, 10.25, 19.75}, {1.01, 1.125, 1.1875}, {0.01, 0.02, 0.03}, color(1));
  const std::string svg = p.svg();
  EXPECT_EQ(check_well_formed(svg), "");
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"fig-t\""), std::string::npos);
  EXPECT_NE(svg.find("Cx &lt;test&gt;"), std::string::npos);
  EXPECT_NE(svg.find(">alpha (deg)<"), std::string::npos);
  EXPECT_NE(svg.find(">Cx (-)<"), std::string::npos);
  EXPECT_EQ(attribute_values(svg, "data-x"), (std::vector<double>{0.5, 10.25, 19.75}));
  EXPECT_EQ(attribute_values(svg, "data-y"), (std::vector<double>{1.01, 1.125, 1.1875}));
  // Same inputs, same bytes.
  EXPECT_EQ(svg, p.svg());
}

TEST(Plot, PointsLandWhereTheAxesSay) {
  // x in [0, 10], y in [0, 10]: the data area is 72..624 px wide, 34..350 px high.
  Plot p({.title = "t",
          .x_label = "x",
          .y_label = "y",
          .x_min = 0.0,
          .x_max = 10.0,
          .y_min = 0.0,
          .y_max = 10.0,
          .id = "f"});
  p.points("", {5.0}, {10.0}, {}, color(0));
  const std::string svg = p.svg();
  EXPECT_NE(svg.find("<circle cx=\"348.00\" cy=\"34.00\""), std::string::npos) << svg;
}

TEST(Plot, HistogramBarsHoldTheirCounts) {
  Plot p({.title = "h", .x_label = "v (m/s)", .y_label = "draws (-)", .id = "h"});
  const Histogram h = make_histogram({60, 61, 61.5, 62, 70}, 5);
  p.histogram("draws", h.edges, h.counts, color(2));
  const std::string svg = p.svg();
  EXPECT_EQ(check_well_formed(svg), "");
  const auto counts = attribute_values(svg, "data-count");
  ASSERT_EQ(counts.size(), 5U);
  double total = 0;
  for (const double c : counts) {
    total += c;
  }
  EXPECT_EQ(total, 5.0);
  EXPECT_EQ(counts.front(), 3.0);  // 60, 61, 61.5 in [60, 62)
}

aero::CoefficientModel polynomial(std::vector<double> p, double sigma) {
  aero::CoefficientModel c;
  c.structure = {aero::StructureKind::kPolynomial, static_cast<int>(p.size()) - 1};
  for (std::size_t i = 0; i < p.size(); ++i) {
    c.parameter_names.push_back("p" + std::to_string(i));
  }
  c.parameters = Eigen::Map<Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
  c.covariance =
      Eigen::MatrixXd::Identity(c.parameters.size(), c.parameters.size()) * sigma * sigma;
  c.alpha_min_rad = deg_to_rad(-20.0);
  c.alpha_max_rad = deg_to_rad(30.0);
  return c;
}

// Whole files as the stages write them (every key the report reads).
const Json kValidationJson = Json::parse(R"({"verdict": "fail",
    "quasi_steady": {"trim_alpha_deg": 2.29, "dCm_dalpha_per_rad": -0.4, "Cx": 0.08, "Cz": 0.01,
      "C_R": 0.081, "lift_to_drag": 0.12, "glide_angle_deg": 6.8, "fall_time_s": 31.0,
      "drift_m": 320.0, "point_mass_fall_time_s": 33.0, "point_mass_drift_m": 330.0, "table": [
      {"altitude_m": 1000, "v_t_mps": 71.5}, {"altitude_m": 500, "v_t_mps": 69.8}]},
    "simulation": {"fall_time_s": 31.2, "drift_m": 420.0, "lateral_divergence": "none"},
    "checks": [{"name": "speed at 1000 m", "unit": "m/s", "identified": 71.5, "simulated": 71.6,
                "deviation": 0.0014, "tolerance": 0.02, "tolerance_kind": "relative", "pass": true},
               {"name": "drift", "unit": "m", "identified": 320, "simulated": 420,
                "deviation": 0.31, "tolerance": 0.1, "tolerance_kind": "relative", "pass": false}],
    "stability": {"statement": "stable", "modes": [{"re_per_s": -0.5, "im_rad_per_s": 2.0,
                  "period_s": 3.14, "time_to_half_s": 1.39, "time_to_double_s": null,
                  "kind": "longitudinal damped oscillation"}]}})");

const Json kMonteCarloJson = Json::parse(R"({"draws": 4, "seed": 20100101, "inputs": "fit",
    "metrics": [{"name": "fall time", "column": "fall_time_s", "unit": "s", "count": 4,
                 "mean": 31.5, "std": 1.2, "p2_5": 30.1, "p97_5": 32.9}]})");

const Json kReductionJson = Json::parse(R"({"campaign": {"name": "t", "description": "d",
    "configurations": [{"id": "A", "description": "sit", "pose": "sitfly-a"}]}})");

const Json kJumpJson = Json::parse(R"({"format": "sitfly-jump/1", "log": {"file": "TRACK.CSV"},
    "jump": true, "statement": "a jump", "mass_kg": 80,
    "exit": {"t_s": 10, "altitude_m": 4000}, "deployment": {"t_s": 60, "altitude_m": 1000},
    "landing": null,
    "identified": {"t_start_s": 20, "t_end_s": 50, "drag_area_m2": 0.3, "u_drag_area_m2": 0.01,
      "sea_level_terminal_speed_mps": 60, "chi2_per_dof": 1.1, "residual_check": "white",
      "wind": [{"altitude_m": 3000, "north_mps": 1, "east_mps": 2, "u_north_mps": 0.5,
                "u_east_mps": 0.6, "source": "circling"},
               {"altitude_m": 3500, "north_mps": 4, "east_mps": -3, "u_north_mps": 8,
                "u_east_mps": 9, "source": "freefall_glide_ambiguous"}]},
    "circling_wind": [
      {"flight": "climb", "available": true, "statement": "climb", "bands": [
        {"altitude_lo_m": 500, "altitude_hi_m": 1000, "altitude_m": 760, "determined": true,
         "north_mps": 3, "east_mps": -1, "u_north_mps": 0.4, "u_east_mps": 0.5},
        {"altitude_lo_m": 1000, "altitude_hi_m": 1500, "altitude_m": 1240, "determined": false,
         "north_mps": null, "east_mps": null, "u_north_mps": null, "u_east_mps": null},
        {"altitude_lo_m": 1500, "altitude_hi_m": 2000, "altitude_m": 1760, "determined": true,
         "north_mps": 4, "east_mps": -2, "u_north_mps": 0.3, "u_east_mps": 0.25}]},
      {"flight": "canopy", "available": true, "statement": "canopy", "bands": [
        {"altitude_lo_m": 200, "altitude_hi_m": 700, "altitude_m": 450, "determined": true,
         "north_mps": 2, "east_mps": -1.5, "u_north_mps": 0.2, "u_east_mps": 0.2}]}],
    "phases": {"found": true, "statement": "3 phases", "phases": [
      {"kind": "exit", "t_start_s": 10, "t_end_s": 12},
      {"kind": "steady", "t_start_s": 12, "t_end_s": 50},
      {"kind": "track_off", "t_start_s": 50, "t_end_s": 59}]}})");

/// winds.json of two jumps over three altitudes, the second's wind not determined at the
/// middle one.
const Json kWindsJson = Json::parse(R"({"format": "sitfly-winds/1",
    "jumps": [{"log": "a/TRACK.CSV", "exit_time_utc": "2024-09-17T18:56:32Z"},
              {"log": "b/TRACK.CSV", "exit_time_utc": "2024-09-17T20:01:10Z"}],
    "pairs": [{"first": 1, "second": 2, "hours_apart": 1.08, "altitudes_compared": 2,
               "rms_difference_mps": 1.5, "rms_z": 0.9}],
    "rows": [
      {"altitude_m": 1000, "winds": [
         {"north_mps": 1, "east_mps": 2, "u_north_mps": 0.5, "u_east_mps": 0.5, "source": "climb_canopy"},
         {"north_mps": 2, "east_mps": 3, "u_north_mps": 0.5, "u_east_mps": 0.5, "source": "climb_canopy"}],
       "differences": [{"north_mps": 1, "east_mps": 1, "u_north_mps": 0.7, "u_east_mps": 0.7}]},
      {"altitude_m": 1250, "winds": [
         {"north_mps": 1.5, "east_mps": 2, "u_north_mps": 0.5, "u_east_mps": 0.5, "source": "freefall"},
         null],
       "differences": [null]},
      {"altitude_m": 1500, "winds": [
         {"north_mps": 2, "east_mps": 2.5, "u_north_mps": 0.5, "u_east_mps": 0.5, "source": "freefall"},
         {"north_mps": 3, "east_mps": 4, "u_north_mps": 1, "u_east_mps": 1, "source": "freefall"}],
       "differences": [{"north_mps": 1, "east_mps": 1.5, "u_north_mps": 1.1, "u_east_mps": 1.1}]}],
    "provenance": {}})");

/// A tunnel point: alpha, (Cx, Cz, Cm) and their u.
ReducedPoint tunnel_point(double alpha_deg, double Cx, double Cz, double Cm, double u_Cx,
                          double u_Cz, double u_Cm) {
  ReducedPoint p;
  p.alpha_deg = alpha_deg;
  p.C[aero::Coefficient::Cx] = Cx;
  p.C[aero::Coefficient::Cz] = Cz;
  p.C[aero::Coefficient::Cm] = Cm;
  p.u[aero::Coefficient::Cx] = u_Cx;
  p.u[aero::Coefficient::Cz] = u_Cz;
  p.u[aero::Coefficient::Cm] = u_Cm;
  return p;
}

ReportData sample_data() {
  ReportData d;
  d.campaign = "test-campaign";
  d.description = "two configurations <synthetic>";
  for (const std::string id : {"A", "B"}) {
    ConfigurationReport c;
    c.id = id;
    c.description = "configuration " + id;
    aero::Model m;
    m.campaign = d.campaign;
    m.configuration = id;
    m.reference.area_m2 = 0.25;
    m.reference.length_m = 0.5;
    m.coefficients[aero::Coefficient::Cx] = polynomial({0.08, 0.0, 0.1}, 1e-3);
    m.coefficients[aero::Coefficient::Cz] = polynomial({0.01, 0.2}, 1e-3);
    m.coefficients[aero::Coefficient::Cm] = polynomial({0.002, -0.05}, 1e-4);
    c.model = m;
    c.points = {tunnel_point(-10.0, 0.083, -0.025, 0.0107, 0.001, 0.002, 0.0003),
                tunnel_point(5.0, 0.081, 0.027, -0.002, 0.001, 0.002, 0.0003),
                tunnel_point(20.0, 0.092, 0.08, -0.015, 0.001, 0.002, 0.0003)};
    d.configurations.push_back(std::move(c));
  }
  auto& a = d.configurations[0];
  a.validation = validation_from_json(JsonField(kValidationJson, "validation.json"));
  Trajectory t;
  for (int i = 0; i <= 30; ++i) {
    t.t_s.push_back(i);
    t.north_m.push_back(10.0 * i);
    t.east_m.push_back(0.0);
    t.altitude_m.push_back(2000.0 - 60.0 * i);
    t.U_mps.push_back(60.0);
    t.W_mps.push_back(3.0);
    t.theta_deg.push_back(-88.0);
    t.alpha_deg.push_back(2.3);
    t.airspeed_mps.push_back(std::min(60.0, 9.8 * i));
  }
  a.trajectory = t;
  a.montecarlo = montecarlo_from_json(JsonField(kMonteCarloJson, "montecarlo.json"));
  a.montecarlo_draws = parse_csv("draw,fall_time_s\n0,30\n1,31\n2,32\n3,33\n", "montecarlo.csv");
  return d;
}

TEST(Report, HtmlIsWellFormedAndHoldsEveryFigure) {
  const ReportData data = sample_data();
  const RenderedReport r = render_report(data);
  EXPECT_EQ(check_well_formed(r.html), "");
  const std::vector<std::string> expected = {
      "fig-cx",         "fig-cz",           "fig-cm",
      "fig-polar",      "fig-A-body-angle", "fig-A-trajectory",
      "fig-A-velocity", "fig-A-speed",      "fig-A-mc-fall_time_s"};
  EXPECT_EQ(data.figure_ids(), expected);
  for (const auto& id : expected) {
    EXPECT_NE(r.html.find("<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"" + id + "\""),
              std::string::npos)
        << id;
  }
  ASSERT_EQ(r.figures.size(), expected.size());
  for (const auto& [id, svg] : r.figures) {
    EXPECT_EQ(check_well_formed(svg), "") << id;
    EXPECT_NE(r.html.find(svg), std::string::npos) << id << " is not inlined";
  }
  // Self-contained: no scripts, no external references.
  EXPECT_EQ(r.html.find("<script"), std::string::npos);
  const auto count = [&](const std::string& needle) {
    std::size_t n = 0;
    for (std::size_t i = r.html.find(needle); i != std::string::npos;
         i = r.html.find(needle, i + 1)) {
      ++n;
    }
    return n;
  };
  EXPECT_EQ(count("http"), count("xmlns=\"http://www.w3.org/"));  // namespaces only
  EXPECT_NE(r.html.find("two configurations &lt;synthetic&gt;"), std::string::npos);
}

TEST(Report, FiguresContainTheDataTheyClaim) {
  const RenderedReport r = render_report(sample_data());
  const auto figure = [&](const std::string& id) {
    for (const auto& [fid, svg] : r.figures) {
      if (fid == id) {
        return svg;
      }
    }
    ADD_FAILURE() << "no figure " << id;
    return std::string();
  };
  // Cm figure: the tunnel points of A then B at their alpha and Cm.
  const std::string cm = figure("fig-cm");
  EXPECT_EQ(attribute_values(cm, "data-x"), (std::vector<double>{-10, 5, 20, -10, 5, 20}));
  EXPECT_EQ(attribute_values(cm, "data-y"),
            (std::vector<double>{0.0107, -0.002, -0.015, 0.0107, -0.002, -0.015}));
  EXPECT_NE(cm.find(">approach angle alpha (deg)<"), std::string::npos);
  // Polar: Cx on x, Cz on y.
  const std::string polar = figure("fig-polar");
  EXPECT_EQ(attribute_values(polar, "data-x")[0], 0.083);
  EXPECT_EQ(attribute_values(polar, "data-y")[0], -0.025);
  // Speed figure: the quasi-steady v_t(h) points.
  const std::string speed = figure("fig-A-speed");
  EXPECT_EQ(attribute_values(speed, "data-x"), (std::vector<double>{1000, 500}));
  EXPECT_EQ(attribute_values(speed, "data-y"), (std::vector<double>{71.5, 69.8}));
  // Monte Carlo histogram: 4 draws in total, mean line at 31.5.
  const std::string mc = figure("fig-A-mc-fall_time_s");
  double total = 0;
  for (const double c : attribute_values(mc, "data-count")) {
    total += c;
  }
  EXPECT_EQ(total, 4.0);
  EXPECT_NE(mc.find("data-name=\"mean\" data-x=\"31.5\""), std::string::npos);
  // The verdict table marks the failed line.
  EXPECT_NE(r.html.find("<tr class=\"fail\"><td>drift</td>"), std::string::npos);
  EXPECT_NE(r.html.find("verdict: <span class=\"fail\">fail</span>"), std::string::npos);
}

TEST(Report, MissingModelDirectoryGivesAnEmptyButValidPage) {
  ReportInputs in;
  in.models_dir = "/nonexistent-sitfly-dir";
  const ReportData d = load_report_data(in);
  EXPECT_TRUE(d.configurations.empty());
  EXPECT_EQ(check_well_formed(render_report(d).html), "");
}

TEST(Report, BadReductionJsonNamesTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "sitfly-report-test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "reduction.json";
  { std::ofstream(file) << "{\"provenance\": {}}"; }
  ReportInputs in;
  in.reduction_json = file;
  try {
    (void)load_report_data(in);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("reduction.json: missing key 'campaign'"),
              std::string::npos)
        << e.what();
  }
}

// The report's inputs written to a temporary tree: reduction.json, validation/A/ with
// validation.json and montecarlo.json, and a `sitfly log` directory with jump.json.
// A directory of this process only: the cases run at once under ctest -j never share it.
struct InputTree {
  test_support::ScopedTempDir dir{"report-typed"};
  std::filesystem::path root = dir.path();
  Json reduction = kReductionJson, validation = kValidationJson, montecarlo = kMonteCarloJson,
       jump = kJumpJson;

  ReportInputs write() const {
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(root / "validation" / "A");
    std::filesystem::create_directories(root / "log");
    std::ofstream(root / "reduction.json") << reduction.dump();
    std::ofstream(root / "validation" / "A" / "validation.json") << validation.dump();
    std::ofstream(root / "validation" / "A" / "montecarlo.json") << montecarlo.dump();
    std::ofstream(root / "log" / "jump.json") << jump.dump();
    std::ofstream(root / "log" / "jump.csv")
        << "t_s,altitude_m,v_down_mps,drag_area_m2,north_m,east_m,flags\n"
           "10,4000,10,0.3,0,0,\n30,3000,55,0.3,100,50,\n60,1000,56,0.3,200,90,\n";
    ReportInputs in;
    in.reduction_json = root / "reduction.json";
    in.validation_dirs = {root / "validation"};
    in.log_dirs = {root / "log"};
    return in;
  }
};

/// The message of the Error that loading `in` throws ("" when none).
std::string load_error(const ReportInputs& in) {
  try {
    (void)load_report_data(in);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(TypedReads, TheWholeFilesAreRead) {
  const InputTree tree;
  const ReportData d = load_report_data(tree.write());
  ASSERT_EQ(d.configurations.size(), 1u);
  const ConfigurationReport& a = d.configurations[0];
  EXPECT_EQ(a.pose, "sitfly-a");
  ASSERT_TRUE(a.validation && a.montecarlo);
  EXPECT_EQ(a.validation->quasi_steady.C_R, 0.081);
  EXPECT_TRUE(std::isnan(a.validation->stability.modes[0].time_to_double_s));  // null
  EXPECT_EQ(a.montecarlo->seed, 20100101u);
  ASSERT_EQ(d.logs.size(), 1u);
  EXPECT_EQ(d.logs[0].jump.identified->wind[0].east_mps, 2.0);
  EXPECT_FALSE(d.logs[0].jump.landing);
  EXPECT_FALSE(d.logs[0].per_kg);
}

TEST(TypedReads, AFileWithARequiredKeyRemovedIsRefusedNamingFileAndKey) {
  struct Case {
    Json InputTree::*file;
    const char* pointer;  // the key removed
    const char* file_name;
    const char* key;  // as the message names it
  };
  const Case cases[] = {
      {&InputTree::validation, "/verdict", "validation.json", "verdict"},
      {&InputTree::validation, "/quasi_steady/C_R", "validation.json", "quasi_steady.C_R"},
      {&InputTree::validation, "/quasi_steady/table/1/altitude_m", "validation.json",
       "quasi_steady.table[1].altitude_m"},
      {&InputTree::validation, "/checks/0/pass", "validation.json", "checks[0].pass"},
      {&InputTree::validation, "/stability", "validation.json", "stability"},
      {&InputTree::montecarlo, "/seed", "montecarlo.json", "seed"},
      {&InputTree::montecarlo, "/metrics/0/p97_5", "montecarlo.json", "metrics[0].p97_5"},
      {&InputTree::reduction, "/campaign/configurations/0/pose", "reduction.json",
       "campaign.configurations[0].pose"},
      {&InputTree::jump, "/identified/t_start_s", "jump.json", "identified.t_start_s"},
      {&InputTree::jump, "/landing", "jump.json", "landing"},
      {&InputTree::jump, "/mass_kg", "jump.json", "mass_kg"},
  };
  for (const Case& c : cases) {
    InputTree tree;
    (tree.*c.file)
        .at(Json::json_pointer(c.pointer).parent_pointer())
        .erase(Json::json_pointer(c.pointer).back());
    const std::string message = load_error(tree.write());
    EXPECT_NE(message.find(std::string(c.file_name) + ": missing key '" + c.key + "'"),
              std::string::npos)
        << c.pointer << ": " << message;
  }
}

TEST(TypedReads, AValueOfTheWrongTypeIsRefusedNamingTheKey) {
  InputTree tree;
  tree.validation["quasi_steady"]["table"][0]["v_t_mps"] = "fast";
  const std::string message = load_error(tree.write());
  EXPECT_NE(message.find("validation.json: key 'quasi_steady.table[0].v_t_mps' is not a number"),
            std::string::npos)
      << message;
}

TEST(Report, TheMonteCarloSeedIsPrintedExactly) {
  const std::string html = render_report(sample_data()).html;
  EXPECT_NE(html.find("Monte Carlo (4 draws of fit, seed 20100101)"), std::string::npos);
}

/// The figure `id` of a rendered page ("" and a failure when there is none).
std::string figure_of(const RenderedReport& r, const std::string& id) {
  for (const auto& [fid, svg] : r.figures) {
    if (fid == id) {
      return svg;
    }
  }
  ADD_FAILURE() << "no figure " << id;
  return "";
}

/// The text of the <g ...> group whose opening tag holds `opening` up to its </g>.
std::string group(const std::string& svg, const std::string& opening) {
  const std::size_t a = svg.find(opening);
  if (a == std::string::npos) {
    return "";
  }
  return svg.substr(a, svg.find("</g>", a) - a);
}

std::size_t occurrences(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t i = text.find(needle); i != std::string::npos; i = text.find(needle, i + 1)) {
    ++n;
  }
  return n;
}

/// The page of one log with kJumpJson and a three-row jump.csv.
RenderedReport log_page(const Json& jump) {
  ReportData d;
  LogReport log;
  log.dir = "log";
  log.jump = jump_from_json(JsonField(jump, "jump.json"));
  log.t_s = {10, 30, 60};
  log.altitude_m = {4000, 3000, 1000};
  log.v_down_mps = {10, 55, 56};
  log.drag_area_m2 = {0.3, 0.3, 0.3};
  log.north_m = {0, 100, 200};
  log.east_m = {0, 50, 90};
  log.usable = {true, true, true};
  d.logs.push_back(log);
  return render_report(d);
}

TEST(ReportLog, TheWindFigureHoldsTheCirclingBandsAndTheFreefallKnotsWithTheirSigmas) {
  const RenderedReport r = log_page(kJumpJson);
  EXPECT_EQ(check_well_formed(r.html), "");
  const std::string w = figure_of(r, "fig-log-1-wind");
  EXPECT_NE(w.find("<title>Wind vs altitude</title>"), std::string::npos);
  // The climb's two determined bands at their mean altitudes, each with its 1-sigma bar.
  const std::string climb_n = group(w, "data-name=\"climb north (1-sigma)\"");
  EXPECT_EQ(attribute_values(climb_n, "data-x"), (std::vector<double>{760, 1760}));
  EXPECT_EQ(attribute_values(climb_n, "data-y"), (std::vector<double>{3, 4}));
  EXPECT_EQ(occurrences(climb_n, "<line "), 2U);
  EXPECT_EQ(attribute_values(group(w, "data-name=\"climb east (1-sigma)\""), "data-y"),
            (std::vector<double>{-1, -2}));
  EXPECT_EQ(attribute_values(group(w, "data-name=\"canopy north (1-sigma)\""), "data-y"),
            (std::vector<double>{2}));
  EXPECT_EQ(attribute_values(group(w, "data-name=\"canopy east (1-sigma)\""), "data-y"),
            (std::vector<double>{-1.5}));
  // The band the climb did not determine: a named span over it, and nothing else.
  EXPECT_EQ(occurrences(w, "class=\"span\""), 1U);
  EXPECT_NE(w.find("data-name=\"climb: not determined\" data-x0=\"1000\" data-x1=\"1500\""),
            std::string::npos);
  // The freefall fit's two knots, north and east, each a line with its 1-sigma band.
  EXPECT_NE(w.find("data-name=\"freefall fit north (1-sigma band)\""), std::string::npos);
  EXPECT_NE(w.find("data-name=\"freefall fit east (1-sigma band)\""), std::string::npos);
  EXPECT_EQ(occurrences(w, "class=\"band\""), 2U);
  // The table lists every band, the undetermined one too.
  EXPECT_NE(r.html.find("<td>climb</td><td>1000-1500</td><td>no</td>"), std::string::npos);
  EXPECT_EQ(occurrences(r.html, "<td>climb</td>"), 3U);
  EXPECT_EQ(occurrences(r.html, "<td>canopy</td>"), 1U);
}

TEST(ReportLog, TheDragAreaFigureShadesAndNamesEveryPhase) {
  const RenderedReport r = log_page(kJumpJson);
  const std::string d = figure_of(r, "fig-log-1-drag-area");
  EXPECT_EQ(occurrences(d, "class=\"span\""), 3U);
  EXPECT_NE(d.find("data-name=\"exit\" data-x0=\"10\" data-x1=\"12\""), std::string::npos);
  EXPECT_NE(d.find("data-name=\"steady\" data-x0=\"12\" data-x1=\"50\""), std::string::npos);
  EXPECT_NE(d.find("data-name=\"track_off\" data-x0=\"50\" data-x1=\"59\""), std::string::npos);
  EXPECT_NE(d.find(">track_off</text>"), std::string::npos);  // named inside the span
  // Spans are not legend entries: the legend holds the two series only.
  EXPECT_EQ(occurrences(group(d, "class=\"legend\""), "<text "), 2U);
  // No phases: no spans, and the caption says why.
  Json none = kJumpJson;
  none["phases"] =
      Json{{"found", false}, {"statement", "no steady phase"}, {"phases", Json::array()}};
  const RenderedReport q = log_page(none);
  EXPECT_EQ(occurrences(figure_of(q, "fig-log-1-drag-area"), "class=\"span\""), 0U);
  EXPECT_NE(q.html.find("no flight phases (no steady phase)"), std::string::npos);
}

TEST(ReportWinds, SeveralJumpsWindsAndTheirDifferenceAreOnOneFigureWithBands) {
  ReportData d;
  d.winds.push_back({"day", winds_from_json(JsonField(kWindsJson, "winds.json"))});
  const RenderedReport r = render_report(d);
  EXPECT_EQ(check_well_formed(r.html), "");
  const std::vector<std::string> ids = d.figure_ids();  // the coefficients' four, then these
  ASSERT_EQ(ids.size(), 6U);
  EXPECT_EQ(std::vector<std::string>(ids.begin() + 4, ids.end()),
            (std::vector<std::string>{"fig-winds-1-winds", "fig-winds-1-differences"}));
  const std::string w = figure_of(r, "fig-winds-1-winds");
  EXPECT_NE(w.find("<title>Winds of 2 jumps vs altitude</title>"), std::string::npos);
  for (const char* name : {"jump 1 north", "jump 1 east", "jump 2 north", "jump 2 east"}) {
    EXPECT_NE(w.find("class=\"line\" data-name=\"" + std::string(name) + "\""), std::string::npos)
        << name;
  }
  // Jump 1's bands whole (one polygon per component), jump 2's broken where its wind is not
  // determined (two each): 2 + 4.
  EXPECT_EQ(occurrences(w, "class=\"band\""), 6U);
  EXPECT_EQ(w.find("nan"), std::string::npos);
  const std::string diff = figure_of(r, "fig-winds-1-differences");
  EXPECT_NE(diff.find("data-name=\"jump 2 - jump 1 north\""), std::string::npos);
  EXPECT_NE(diff.find("data-name=\"jump 2 - jump 1 east\""), std::string::npos);
  EXPECT_EQ(occurrences(diff, "class=\"band\""), 4U);
  EXPECT_EQ(occurrences(diff, "class=\"line\""), 4U);  // a line each side of the gap
  EXPECT_NE(r.html.find("<td>2 - 1</td><td>1.08</td><td>2</td><td>1.5</td><td>0.9</td>"),
            std::string::npos);
}

TEST(ReportWinds, ARowThatDoesNotHoldOneWindPerJumpIsRefusedNamingTheFile) {
  Json bad = kWindsJson;
  bad["rows"][1]["winds"].erase(1);
  try {
    (void)winds_from_json(JsonField(bad, "day/winds.json"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "day/winds.json: the row at 1250 m holds 1 winds and 1 differences for 2 jumps"),
              std::string::npos)
        << e.what();
  }
}

TEST(TypedReads, ALogFolderOfSeveralJumpsGivesEachJumpItsPageAndTheWinds) {
  const InputTree tree;
  ReportInputs in = tree.write();
  const auto day = tree.root / "day";
  for (const char* k : {"jump-1", "jump-2"}) {
    std::filesystem::create_directories(day / k);
    std::filesystem::copy_file(tree.root / "log" / "jump.json", day / k / "jump.json");
    std::filesystem::copy_file(tree.root / "log" / "jump.csv", day / k / "jump.csv");
  }
  std::ofstream(day / "winds.json") << kWindsJson.dump();
  in.log_dirs = {day};
  const ReportData d = load_report_data(in);
  ASSERT_EQ(d.logs.size(), 2U);
  EXPECT_EQ(d.logs[1].dir, (day / "jump-2").string());
  ASSERT_EQ(d.winds.size(), 1U);
  EXPECT_EQ(d.winds[0].winds.rows.size(), 3U);
  EXPECT_FALSE(d.winds[0].winds.rows[1].winds[1]);
  EXPECT_EQ(d.winds[0].winds.rows[2].differences[0]->u_north_mps, 1.1);
  EXPECT_EQ(d.logs[0].jump.circling.size(), 2U);
  EXPECT_EQ(d.logs[0].jump.phases.size(), 3U);
}

}  // namespace
}  // namespace sitfly::report
