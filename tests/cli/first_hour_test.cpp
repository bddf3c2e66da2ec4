// A new user's first hour, through the binary: the per-command chain of the README on
// folders of the user's own choosing (the report finds its inputs, says what it did not
// find, refuses inputs of different runs), reruns that leave no file of an earlier run,
// numbers that read back as the decimals they are, one-line messages for a folder given
// where a file is expected, the pipeline's counts, trajectory.csv's columns and the
// exports' reference quantities.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "common/csv_table.hpp"
#include "common/json.hpp"
#include "common/number_format.hpp"

namespace sitfly {
namespace {

using cli_test::read_all;
using cli_test::run_sitfly;
using cli_test::TempDir;
using cli_test::write_all;
namespace fs = std::filesystem;

const fs::path kBundled = cli_test::source_dir() / "identification" / "sitfly-2010";
const fs::path kTrack = cli_test::source_dir() / "tests" / "data" / "flysight" / "fs2" /
                        "24-09-17" / "18-56-32" / "TRACK.CSV";

class FirstHour : public ::testing::Test {
 protected:
  void SetUp() override { cli_test::require_binary(); }
};

/// reduce's outputs (the committed ones) in `dir`/red, as `sitfly reduce -o DIR/red` writes.
fs::path reduction_in(const TempDir& dir) {
  fs::create_directories(dir / "red");
  fs::copy_file(kBundled / "coefficients.csv", dir / "red" / "coefficients.csv");
  fs::copy_file(kBundled / "reduction.json", dir / "red" / "reduction.json");
  return dir / "red";
}

/// `sitfly identify RED/coefficients.csv -o DIR/ident`; returns DIR/ident.
fs::path identified_in(const TempDir& dir, const fs::path& red) {
  const fs::path ident = dir / "ident";
  const auto r =
      run_sitfly({"identify", (red / "coefficients.csv").string(), "-o", ident.string()});
  EXPECT_EQ(r.status, 0) << r.err;
  return ident;
}

/// The <g class="points"> group named `name` of an SVG, or "" when there is none.
std::string points_group(const std::string& svg, const std::string& name) {
  const auto at = svg.find("<g class=\"points\" data-name=\"" + name + "\"");
  return at == std::string::npos ? "" : svg.substr(at, svg.find("</g>", at) - at);
}

TEST_F(FirstHour, ReportFindsTheReductionByTheProvenanceAndListsWhatIsMissing) {
  TempDir dir("fh-report");
  const fs::path red = reduction_in(dir);
  const fs::path ident = identified_in(dir, red);
  const fs::path val = dir / "val";
  const auto v = run_sitfly({"validate", "--model", (ident / "A.json").string(), "--montecarlo",
                             "8", "--quiet", "-o", val.string()});
  ASSERT_EQ(v.status, 0) << v.err;
  const fs::path rep = dir / "rep";
  const auto r =
      run_sitfly({"report", ident.string(), "--validation", val.string(), "-o", rep.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = read_all(rep / "report.html");
  // The tunnel points, found through identification.json's provenance (../red/...).
  const std::string cx = read_all(rep / "figures" / "fig-cx.svg");
  EXPECT_NE(points_group(cx, "A tunnel").find("<circle"), std::string::npos);
  EXPECT_EQ(html.find("No reduced tunnel points"), std::string::npos);
  // The single-configuration validation folder is A's: its section, figures, Monte Carlo.
  EXPECT_NE(html.find("verdict: <span class=\"pass\">pass</span>"), std::string::npos);
  EXPECT_TRUE(fs::exists(rep / "figures" / "fig-A-trajectory.svg"));
  EXPECT_NE(html.find("<h3>Monte Carlo (8 draws"), std::string::npos);
  // What was not found, on stderr and on the page.
  EXPECT_NE(r.err.find("sitfly report: not found: configuration B: no validation.json of it in " +
                       val.string()),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("configuration A"), std::string::npos) << r.err;
  EXPECT_NE(html.find("<ul class=\"missing\">"), std::string::npos);

  // The models alone, elsewhere: no tunnel points, and the captions and stderr say so.
  const fs::path alone = dir / "alone";
  fs::create_directories(alone);
  fs::copy_file(ident / "A.json", alone / "A.json");
  const auto a = run_sitfly({"report", alone.string(), "-o", (dir / "rep2").string()});
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.err.find("sitfly report: not found: reduced tunnel points: no coefficients.csv in"),
            std::string::npos)
      << a.err;
  EXPECT_NE(a.err.find("(give --reduction DIR)"), std::string::npos) << a.err;
  const std::string page = read_all(dir / "rep2" / "report.html");
  EXPECT_NE(page.find("identified curve and its 1-sigma band. No reduced tunnel points: their "
                      "coefficients.csv was not found"),
            std::string::npos);
  EXPECT_EQ(page.find("reduced tunnel points (error bars"), std::string::npos);
  // ... and --reduction gives them back.
  const auto b = run_sitfly(
      {"report", alone.string(), "--reduction", red.string(), "-o", (dir / "rep3").string()});
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(
      points_group(read_all(dir / "rep3" / "figures" / "fig-cx.svg"), "A tunnel").find("<circle"),
      std::string::npos);
}

TEST_F(FirstHour, ReportRefusesInputsWhoseProvenanceDisagrees) {
  TempDir dir("fh-provenance");
  const fs::path red = reduction_in(dir);
  const fs::path ident = identified_in(dir, red);
  // A coefficients.csv that is not the one the models were identified from.
  const fs::path other = dir / "other";
  fs::create_directories(other);
  std::string table = read_all(red / "coefficients.csv");
  table.replace(table.rfind('\n', table.size() - 2) + 1, std::string::npos, "");
  write_all(other / "coefficients.csv", table);
  const fs::path out = dir / "rep";
  const auto r = run_sitfly({"report", ident.string(), "--reduction",
                             (other / "coefficients.csv").string(), "-o", out.string()});
  SITFLY_EXPECT_FATAL(r, "report",
                      (other / "coefficients.csv").string() + ": not the file " +
                          (ident / "A.json").string() + " was identified from (../red/" +
                          "coefficients.csv, SHA-256 ");
  EXPECT_NE(r.err.find("the inputs are of different runs"), std::string::npos);
  // A validation of another model (the committed A.json) held against these models.
  const fs::path val = dir / "val";
  ASSERT_EQ(run_sitfly({"validate", "--model", (kBundled / "A.json").string(), "-o", val.string()})
                .status,
            0);
  const auto w =
      run_sitfly({"report", ident.string(), "--validation", val.string(), "-o", out.string()});
  SITFLY_EXPECT_FATAL(w, "report", (val / "validation.json").string() + ": made from ");
  EXPECT_NE(w.err.find(", not from " + (ident / "A.json").string() + " (SHA-256 "),
            std::string::npos)
      << w.err;
  // A validation of a configuration the identification does not hold.
  const fs::path only_b = dir / "only-b";
  fs::create_directories(only_b);
  fs::copy_file(ident / "B.json", only_b / "B.json");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"report", only_b.string(), "--validation", val.string(), "-o", out.string()}),
      "report",
      (val / "validation.json").string() +
          ": validates configuration A, which the report's identification "
          "does not hold");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(FirstHour, RerunIntoTheSameFolderLeavesNoFileOfTheEarlierRun) {
  TempDir dir("fh-rerun");
  // log: with --model, then without; comparison.csv goes with the first run.
  const fs::path log = dir / "log";
  ASSERT_EQ(run_sitfly({"log", kTrack.string(), "--mass", "85", "--model",
                        (kBundled / "A.json").string(), "-o", log.string()})
                .status,
            0);
  ASSERT_TRUE(fs::exists(log / "comparison.csv"));
  const auto second = run_sitfly({"log", kTrack.string(), "--mass", "85", "-o", log.string()});
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_FALSE(fs::exists(log / "comparison.csv"));
  EXPECT_TRUE(fs::exists(log / "jump.json"));
  const fs::path rep = dir / "rep";
  const auto r =
      run_sitfly({"report", kBundled.string(), "--log", log.string(), "-o", rep.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_all(rep / "report.html").find("tunnel model -"), std::string::npos);
  // A comparison.csv that jump.json does not announce (left by hand) is refused.
  write_all(log / "comparison.csv", "altitude_m\n");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"report", kBundled.string(), "--log", log.string(), "-o", rep.string()}),
      "report", (log / "comparison.csv").string() + ": jump.json beside it holds no comparison");

  // validate: with a Monte Carlo, then without.
  const fs::path val = dir / "val";
  ASSERT_EQ(run_sitfly({"validate", "--model", (kBundled / "A.json").string(), "--montecarlo", "4",
                        "--quiet", "-o", val.string()})
                .status,
            0);
  ASSERT_TRUE(fs::exists(val / "montecarlo.json"));
  ASSERT_EQ(run_sitfly({"validate", "--model", (kBundled / "A.json").string(), "-o", val.string()})
                .status,
            0);
  EXPECT_FALSE(fs::exists(val / "montecarlo.json"));
  EXPECT_FALSE(fs::exists(val / "montecarlo.csv"));
  EXPECT_TRUE(fs::exists(val / "validation.json"));

  // identify: three configurations, then two; C's files go, a file of the user's stays.
  const fs::path red = reduction_in(dir);
  const fs::path ident = dir / "ident";
  write_all(ident / "notes.txt", "mine\n");
  ASSERT_EQ(
      run_sitfly({"identify", (red / "coefficients.csv").string(), "-o", ident.string()}).status,
      0);
  ASSERT_TRUE(fs::exists(ident / "C.json"));
  const CsvTable t = read_csv_file(red / "coefficients.csv");
  const std::size_t conf = t.require_column("configuration");
  std::string text = read_all(red / "coefficients.csv");
  text = text.substr(0, text.find('\n') + 1);
  for (const auto& row : t.rows) {
    if (row.fields[conf] != "C") {
      std::string line;
      for (std::size_t i = 0; i < row.fields.size(); ++i) {
        line += (i == 0 ? "" : ",") + row.fields[i];
      }
      text += line + "\n";
    }
  }
  write_all(red / "coefficients.csv", text);
  ASSERT_EQ(
      run_sitfly({"identify", (red / "coefficients.csv").string(), "-o", ident.string()}).status,
      0);
  EXPECT_FALSE(fs::exists(ident / "C.json"));
  EXPECT_FALSE(fs::exists(ident / "C.csv"));
  EXPECT_TRUE(fs::exists(ident / "A.json"));
  EXPECT_EQ(read_all(ident / "notes.txt"), "mine\n");
  // The folder's list of what was written there, per command.
  const Json list = Json::parse(read_all(ident / ".sitfly-outputs.json"));
  EXPECT_EQ(list.at("sets").at("identify"),
            Json::parse(R"(["A.csv", "A.json", "B.csv", "B.json", "identification.json"])"));
}

TEST_F(FirstHour, NumbersReadBackAsTheDecimalsTheyAre) {
  TempDir dir("fh-numbers");
  const auto s = run_sitfly({"sweep", "--model", (kBundled / "A.json").string(), "--mass", "70",
                             "--height", "1.1:1.7:0.1", "-o", (dir / "sweep").string()});
  ASSERT_EQ(s.status, 0) << s.err;
  const CsvTable t = read_csv_file(dir / "sweep" / "sweep.csv");
  const std::size_t stature = t.require_column("stature_m");
  std::vector<std::string> statures;
  for (const auto& row : t.rows) {
    statures.push_back(row.fields[stature]);
  }
  // 1.1 + 6 x 0.1 is 1.7000000000000002 in binary; the grid holds the decimals.
  EXPECT_EQ(statures, (std::vector<std::string>{"1.1", "1.2", "1.3", "1.4", "1.5", "1.6", "1.7"}));
  // The figure's legend names the statures as given.
  const std::string svg = read_all(dir / "sweep" / "sweep.svg");
  EXPECT_NE(svg.find("data-name=\"1.7 m\""), std::string::npos);
  EXPECT_EQ(svg.find("1.7000000000000002"), std::string::npos);
  // jump.csv's times: FlySight's decimal seconds (0.2 s steps), not 0.19999999999999998.
  ASSERT_EQ(run_sitfly({"log", kTrack.string(), "-o", (dir / "log").string()}).status, 0);
  const CsvTable j = read_csv_file(dir / "log" / "jump.csv");
  const std::size_t ct = j.require_column("t_s");
  ASSERT_GT(j.rows.size(), 100U);
  for (const auto& row : j.rows) {
    const std::string& f = row.fields[ct];
    ASSERT_LE(f.size() - f.find('.'), 5U) << "line " << row.line << ": t_s " << f;
  }
}

TEST_F(FirstHour, ReferenceAreaThatDisagreesWithTheReductionIsRefused) {
  TempDir dir("fh-reference");
  const fs::path red = reduction_in(dir);
  const fs::path out = dir / "ident";
  const auto r = run_sitfly({"identify", (red / "coefficients.csv").string(), "--reference-area",
                             "0.5", "-o", out.string()});
  SITFLY_EXPECT_FATAL(r, "identify",
                      "--reference-area 0.5 disagrees with " + (red / "reduction.json").string() +
                          ": campaign.model.reference_area_m2 = 0.25, the value the "
                          "coefficients were reduced with");
  EXPECT_FALSE(fs::exists(out));
  // The same value as the reduction's is no conflict.
  EXPECT_EQ(run_sitfly({"identify", (red / "coefficients.csv").string(), "--reference-area", "0.25",
                        "--reference-length", "0.5", "-o", out.string()})
                .status,
            0);
}

TEST_F(FirstHour, AFolderWhereAFileIsExpectedSaysWhatWasExpected) {
  TempDir dir("fh-folder");
  const fs::path red = reduction_in(dir);
  // identify given reduce's folder takes its coefficients.csv.
  const auto r = run_sitfly({"identify", red.string(), "-o", (dir / "ident").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "ident" / "A.json"));
  fs::create_directories(dir / "empty");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"identify", (dir / "empty").string(), "-o", (dir / "x").string()}), "identify",
      (dir / "empty").string() +
          ": a directory without coefficients.csv: identify reads the "
          "coefficients.csv that sitfly reduce writes");
  // simulate given identify's folder names the models in it.
  SITFLY_EXPECT_FATAL(
      run_sitfly({"simulate", "--model", (dir / "ident").string(), "-o", (dir / "sim").string()}),
      "simulate",
      (dir / "ident").string() +
          ": a directory, not a model: give one <configuration>.json of it (A.json, B.json, "
          "C.json)");
  // A model that is not JSON: file, line, column and the rule, without the parser's name.
  write_all(dir / "broken.json", "{\n  \"format\": ,\n}\n");
  const auto b = run_sitfly(
      {"simulate", "--model", (dir / "broken.json").string(), "-o", (dir / "sim").string()});
  SITFLY_EXPECT_FATAL(b, "simulate",
                      (dir / "broken.json").string() + ": not valid JSON at line 2, column 13: ");
  EXPECT_EQ(b.err.find("json.exception"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(dir / "sim"));
}

TEST_F(FirstHour, PipelineSaysEachThingOnceWithCountsThatAddUp) {
  TempDir dir("fh-pipeline");
  const auto r =
      run_sitfly({"pipeline", (cli_test::source_dir() / "tunnel_data" / "sitfly-2010").string(),
                  "--montecarlo", "20", "--sobol", "4", "--fit-draws", "6", "--quiet", "-o",
                  dir.path().string()});
  ASSERT_EQ(r.status, 0) << r.err;
  // 20 draws asked, 20 + 4 x 7 = 48 flown with the variance-share design, as the line says.
  EXPECT_NE(r.out.find("configuration A: 20 draws (with the variance-share design of base 4: 48 "
                       "flights in all)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("configuration A: 6 draws -> "), std::string::npos) << r.out;
  std::size_t reports = 0;
  for (std::size_t at = r.out.find("report: "); at != std::string::npos;
       at = r.out.find("report: ", at + 1)) {
    ++reports;
  }
  EXPECT_EQ(reports, 1U) << r.out;
  EXPECT_EQ(r.err, "");  // no diagnostics: nothing on stderr
}

TEST_F(FirstHour, TrajectoryAndExportsCarryUnitsReferencesAndWhatIsNotMeasured) {
  TempDir dir("fh-columns");
  ASSERT_EQ(run_sitfly({"simulate", "--model", (kBundled / "A.json").string(), "-o",
                        (dir / "sim").string()})
                .status,
            0);
  const CsvTable t = read_csv_file(dir / "sim" / "trajectory.csv");
  for (const auto& column : t.header) {
    EXPECT_TRUE(column == "mach" || column.find('_') != std::string::npos)
        << column << " has no unit suffix";
  }
  const std::size_t vd = t.require_column("v_down_mps");
  const std::size_t vn = t.require_column("v_north_mps");
  const std::size_t ve = t.require_column("v_east_mps");
  const std::size_t vs = t.require_column("vertical_speed_mps");
  const std::size_t h = t.require_column("altitude_m");
  const std::size_t n = t.require_column("north_m");
  const std::size_t e = t.require_column("east_m");
  const std::size_t ts = t.require_column("t_s");
  const auto at = [&](std::size_t row, std::size_t col) {
    return *parse_double(t.rows[row].fields[col]);
  };
  // NED velocity = the rate of the NED position (central differences, mid-flight).
  const std::size_t k = t.rows.size() / 2;
  const double dt = at(k + 1, ts) - at(k - 1, ts);
  EXPECT_NEAR(at(k, vd), -(at(k + 1, h) - at(k - 1, h)) / dt, 0.05);
  EXPECT_NEAR(at(k, vn), (at(k + 1, n) - at(k - 1, n)) / dt, 0.05);
  EXPECT_NEAR(at(k, ve), (at(k + 1, e) - at(k - 1, e)) / dt, 0.05);
  EXPECT_GT(at(k, vs), 50.0);  // falling: downward speed of the CoM
  EXPECT_NEAR(at(k, vs), at(k, vd), 1.0);

  // The CSV export: reference quantities, no near-duplicate breakpoint, Cy fixed at zero.
  const fs::path csv = dir / "A-table.csv";
  ASSERT_EQ(run_sitfly({"export", (kBundled / "A.json").string(), "--format", "csv", "--alpha-step",
                        "1", "-o", csv.string()})
                .status,
            0);
  const CsvTable x = read_csv_file(csv);
  std::set<std::string> keys;
  for (const auto& [key, value] : x.metadata) {
    keys.insert(key);
  }
  EXPECT_EQ(keys, (std::set<std::string>{"reference_area_m2", "reference_length_m", "mrc_in_body_m",
                                         "full_scale_length_m", "fixed_zero"}));
  const std::size_t ca = x.require_column("alpha_deg");
  for (std::size_t i = 1; i < x.rows.size(); ++i) {
    const double step =
        *parse_double(x.rows[i].fields[ca]) - *parse_double(x.rows[i - 1].fields[ca]);
    EXPECT_GE(step, 0.5) << "line " << x.rows[i].line;
    EXPECT_LT(step, 1.5) << "line " << x.rows[i].line;
  }
  const std::size_t u_cy = x.require_column("u_Cy");
  for (const auto& row : x.rows) {
    EXPECT_EQ(row.fields[u_cy], "") << "line " << row.line;
  }
  // The JSON export: the reference, and null bands for the fixed-zero Cy.
  const fs::path json = dir / "A-table.json";
  ASSERT_EQ(run_sitfly(
                {"export", (kBundled / "A.json").string(), "--format", "json", "-o", json.string()})
                .status,
            0);
  const Json j = Json::parse(read_all(json));
  EXPECT_EQ(j.at("reference").at("area_m2"), 0.25);
  EXPECT_EQ(j.at("fixed_zero"), Json::parse(R"(["Cy", "Cl", "Cn"])"));
  EXPECT_TRUE(j.at("u").at("Cy").at(0).is_null());
  EXPECT_TRUE(j.at("u").at("Cx").at(0).is_number());
}

}  // namespace
}  // namespace sitfly
