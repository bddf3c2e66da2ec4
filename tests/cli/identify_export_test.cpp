// `sitfly identify` and `sitfly export` through the real binary: the stable
// contract only — file names, columns, exit codes, message shape, options taking effect —
// not the identified numbers (those are tested in tests/identification and tests/export).
//
// Input: the committed identification/sitfly-2010/coefficients.csv with its
// reduction.json, copied into a fresh temporary directory per test.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "aero/model.hpp"
#include "cli_run.hpp"
#include "common/csv_table.hpp"
#include "common/json.hpp"
#include "common/number_format.hpp"

namespace sitfly {
namespace {

using cli_test::file_count;
using cli_test::read_all;
using cli_test::run_sitfly;
using cli_test::TempDir;
using cli_test::write_all;
namespace fs = std::filesystem;

const fs::path kBundled = cli_test::source_dir() / "identification" / "sitfly-2010";
const std::vector<std::string> kConfigurations = {"A", "B", "C"};

/// Copy the committed coefficients.csv (and reduction.json unless told not to) into `dir`.
fs::path copy_inputs(const TempDir& dir, bool with_reduction = true) {
  fs::copy_file(kBundled / "coefficients.csv", dir / "coefficients.csv");
  if (with_reduction) {
    fs::copy_file(kBundled / "reduction.json", dir / "reduction.json");
  }
  return dir / "coefficients.csv";
}

/// Every field of every row of `table` parses as a finite number, but the empty u_
/// columns of the coefficients its `# fixed_zero:` line names (no band: not measured).
void expect_numeric(const CsvTable& table) {
  std::set<std::string> no_band;
  for (const auto& [key, value] : table.metadata) {
    if (key == "fixed_zero") {
      for (const auto& c : {"Cx", "Cy", "Cz", "Cl", "Cm", "Cn"}) {
        if (value.find(std::string(c) + " ") != std::string::npos) {
          no_band.insert(std::string("u_") + c);
        }
      }
    }
  }
  for (const auto& row : table.rows) {
    for (std::size_t i = 0; i < row.fields.size(); ++i) {
      if (no_band.count(table.header[i]) != 0 && row.fields[i].empty()) {
        continue;
      }
      const auto v = parse_double(row.fields[i]);
      EXPECT_TRUE(v.has_value()) << table.source << ":" << row.line << " " << table.header[i];
    }
  }
}

/// The <configuration>.csv contract: alpha_deg first, then Cx, Cz, Cm and their u_ columns.
void expect_model_table(const fs::path& csv) {
  const CsvTable t = read_csv_file(csv);
  ASSERT_FALSE(t.header.empty()) << csv;
  EXPECT_EQ(t.header.front(), "alpha_deg");
  for (const char* col : {"Cx", "Cz", "Cm", "u_Cx", "u_Cz", "u_Cm"}) {
    EXPECT_TRUE(t.column(col).has_value()) << csv << " lacks " << col;
  }
  EXPECT_GT(t.rows.size(), 10U) << csv;
  expect_numeric(t);
}

Json read_json(const fs::path& p) {
  return Json::parse(read_all(p));
}

class IdentifyCli : public ::testing::Test {
 protected:
  void SetUp() override { cli_test::require_binary(); }
};
using ExportCli = IdentifyCli;

TEST_F(IdentifyCli, IdentifiesTheCommittedCoefficients) {
  TempDir dir("identify-ok");
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"identify", copy_inputs(dir).string(), "-o", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& c : kConfigurations) {
    const aero::Model m = aero::read_model_json(out / (c + ".json"));
    EXPECT_EQ(m.configuration, c);
    EXPECT_EQ(m.campaign, "sitfly-2010");  // from reduction.json's campaign block
    EXPECT_EQ(m.pose, "sitfly-" + std::string(1, static_cast<char>(c[0] - 'A' + 'a')));
    EXPECT_EQ(m.reference.area_m2, 0.25);
    EXPECT_EQ(m.reference.length_m, 0.5);
    expect_model_table(out / (c + ".csv"));
    EXPECT_NE(r.out.find(c + ":"), std::string::npos) << r.out;  // one summary line each
  }
  const Json summary = read_json(out / "identification.json");
  EXPECT_EQ(summary.at("campaign"), "sitfly-2010");
  EXPECT_EQ(summary.at("configurations").size(), 3U);
  EXPECT_TRUE(summary.at("diagnostics").is_array());
  // The inputs named relative to the output folder (sitfly report finds them from there).
  EXPECT_TRUE(summary.at("provenance").at("inputs").contains("../coefficients.csv"));
  EXPECT_TRUE(summary.at("provenance").at("inputs").contains("../reduction.json"));
  EXPECT_EQ(file_count(out), 8);  // 3 x (json, csv), the log, the list of them
  EXPECT_NE(r.out.find("wrote 7 files to " + out.string()), std::string::npos) << r.out;
}

TEST_F(IdentifyCli, MissingRequiredColumnNamesFileAndColumnAndWritesNothing) {
  for (const std::string drop : {"Cm", "u_Cx", "alpha_deg", "configuration"}) {
    SCOPED_TRACE(drop);
    TempDir dir("identify-nocol");
    const fs::path csv = copy_inputs(dir);
    // Rewrite the table without column `drop`.
    const CsvTable t = read_csv_file(csv);
    const std::size_t k = t.require_column(drop);
    std::string text;
    auto join_without = [&](const std::vector<std::string>& fields) {
      std::string line;
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i != k) {
          line += (line.empty() ? "" : ",") + fields[i];
        }
      }
      return line + "\n";
    };
    text += join_without(t.header);
    for (const auto& row : t.rows) {
      text += join_without(row.fields);
    }
    write_all(csv, text);
    const fs::path out = dir / "out";
    const auto r = run_sitfly({"identify", csv.string(), "-o", out.string()});
    SITFLY_EXPECT_FATAL(r, "identify", csv.string() + ": missing column '" + drop + "'");
    EXPECT_EQ(file_count(out), 0);
  }
}

TEST_F(IdentifyCli, ValueColumnWithoutItsUncertaintyIsFatal) {
  TempDir dir("identify-nou");
  const fs::path csv = dir / "coefficients.csv";
  write_all(csv,
            "configuration,run,alpha_deg,Cx,u_Cx,Cz,u_Cz,Cm,u_Cm,Cy\n"
            "A,1,0,0.1,0.01,0.1,0.01,0.1,0.01,0\n");
  const auto r = run_sitfly({"identify", csv.string(), "-o", (dir / "out").string()});
  SITFLY_EXPECT_FATAL(r, "identify", "column 'Cy' needs its uncertainty column 'u_Cy'");
  EXPECT_EQ(file_count(dir / "out"), 0);
}

TEST_F(IdentifyCli, EmptyConfigurationFieldIsFatal) {
  TempDir dir("identify-noconf");
  const fs::path csv = dir / "coefficients.csv";
  write_all(csv,
            "configuration,run,alpha_deg,Cx,u_Cx,Cz,u_Cz,Cm,u_Cm\n"
            "A,1,0,0.1,0.01,0.1,0.01,0.1,0.01\n"
            ",1,2,0.1,0.01,0.1,0.01,0.1,0.01\n");
  const auto r = run_sitfly({"identify", csv.string(), "-o", (dir / "out").string()});
  SITFLY_EXPECT_FATAL(r, "identify", csv.string() + ":3: empty configuration field");
  EXPECT_EQ(file_count(dir / "out"), 0);
}

TEST_F(IdentifyCli, BadReductionJsonBesideTheTableIsFatal) {
  TempDir dir("identify-badreduction");
  const fs::path csv = copy_inputs(dir, false);
  const fs::path out = dir / "out";
  write_all(dir / "reduction.json", "{\"campaign\": ");
  SITFLY_EXPECT_FATAL(run_sitfly({"identify", csv.string(), "-o", out.string()}), "identify",
                      (dir / "reduction.json").string() + ": not valid JSON");
  write_all(dir / "reduction.json", "{\"provenance\": {}}");
  SITFLY_EXPECT_FATAL(run_sitfly({"identify", csv.string(), "-o", out.string()}), "identify",
                      (dir / "reduction.json").string() + ": key 'campaign': missing");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(IdentifyCli, HeaderOnlyTableHasNoReducedPoint) {
  TempDir dir("identify-empty");
  const fs::path csv = dir / "coefficients.csv";
  write_all(csv, "configuration,run,alpha_deg,Cx,u_Cx,Cz,u_Cz,Cm,u_Cm\n");
  const auto r = run_sitfly({"identify", csv.string(), "-o", (dir / "out").string()});
  SITFLY_EXPECT_FATAL(r, "identify", csv.string() + ": no reduced point");
  EXPECT_EQ(file_count(dir / "out"), 0);
}

TEST_F(IdentifyCli, MissingInputFileIsFatal) {
  TempDir dir("identify-nofile");
  const auto r =
      run_sitfly({"identify", (dir / "nope.csv").string(), "-o", (dir / "out").string()});
  SITFLY_EXPECT_FATAL(r, "identify", (dir / "nope.csv").string() + ": cannot open file");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(IdentifyCli, BadNumberBecomesADiagnosticAndTheRestIsIdentified) {
  TempDir dir("identify-nan");
  const fs::path csv = copy_inputs(dir);
  CsvTable t = read_csv_file(csv);
  const std::size_t a = t.require_column("alpha_deg");
  std::string text = read_all(csv);
  // Replace the alpha of the first data row by text.
  const std::string first_alpha = t.rows.front().fields[a];
  const auto line_end = text.find('\n');
  const auto pos = text.find("," + first_alpha + ",", line_end);
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos + 1, first_alpha.size(), "abc");
  write_all(csv, text);
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"identify", csv.string(), "-o", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("alpha_deg 'abc' is not a number; point left out"), std::string::npos)
      << r.err;
  const Json summary = read_json(out / "identification.json");
  bool listed = false;
  for (const auto& d : summary.at("diagnostics")) {
    listed = listed || d.at("rule") == "not_a_number";
  }
  EXPECT_TRUE(listed) << summary.at("diagnostics").dump();
  EXPECT_EQ(file_count(out), 8);  // 3 x (json, csv), the log, the list of them
}

TEST_F(IdentifyCli, CampaignOptionNamesTheModels) {
  TempDir dir("identify-campaign");
  const fs::path out = dir / "out";
  const auto r = run_sitfly(
      {"identify", copy_inputs(dir).string(), "-o", out.string(), "--campaign", "my-campaign"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& c : kConfigurations) {
    EXPECT_EQ(aero::read_model_json(out / (c + ".json")).campaign, "my-campaign");
  }
  EXPECT_EQ(read_json(out / "identification.json").at("campaign"), "my-campaign");
}

TEST_F(IdentifyCli, WithoutReductionJsonTheReferenceComesFromTheOptions) {
  TempDir dir("identify-noreduction");
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"identify", copy_inputs(dir, false).string(), "-o", out.string(),
                             "--reference-area", "0.5", "--reference-length", "0.75"});
  ASSERT_EQ(r.status, 0) << r.err;
  const aero::Model m = aero::read_model_json(out / "A.json");
  EXPECT_EQ(m.reference.area_m2, 0.5);
  EXPECT_EQ(m.reference.length_m, 0.75);
  EXPECT_EQ(m.campaign, dir.path().filename().string());  // the CSV's directory name
  const auto bad = run_sitfly({"identify", (dir / "coefficients.csv").string(), "-o",
                               (dir / "out2").string(), "--reference-area", "0"});
  SITFLY_EXPECT_FATAL(bad, "identify", "--reference-area: '0' is not a finite number > 0");
  EXPECT_FALSE(fs::exists(dir / "out2"));
}

TEST_F(IdentifyCli, CriterionAndCandidatesTakeEffect) {
  TempDir dir("identify-criterion");
  const fs::path csv = copy_inputs(dir);
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"identify", csv.string(), "-o", out.string(), "--criterion", "aicc",
                             "--candidates", "polynomial"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& c : kConfigurations) {
    const Json j = read_json(out / (c + ".json"));
    EXPECT_EQ(j.at("provenance").at("options").at("criterion"), "aicc");
    EXPECT_EQ(j.at("provenance").at("options").at("families"), Json::array({"polynomial"}));
    const aero::Model m = aero::read_model_json(out / (c + ".json"));
    for (const auto& [coef, cm] : m.coefficients) {
      EXPECT_NE(cm.structure.kind, aero::StructureKind::kFourier) << c << " " << aero::name(coef);
      EXPECT_NE(cm.structure.kind, aero::StructureKind::kCrossFlow) << c << " " << aero::name(coef);
    }
  }
}

TEST_F(IdentifyCli, StructureOptionFixesTheStructure) {
  TempDir dir("identify-structure");
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"identify", copy_inputs(dir).string(), "-o", out.string(),
                             "--structure", "Cm=fourier-2", "--structure", "Cx=polynomial-2"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& c : kConfigurations) {
    const aero::Model m = aero::read_model_json(out / (c + ".json"));
    EXPECT_EQ(m.coefficients.at(aero::Coefficient::Cm).structure.label(), "fourier-2");
    EXPECT_EQ(m.coefficients.at(aero::Coefficient::Cx).structure.label(), "polynomial-2");
  }
}

TEST_F(IdentifyCli, BadOptionValuesAreFatalAndWriteNothing) {
  TempDir dir("identify-badopt");
  const std::string csv = copy_inputs(dir).string();
  const std::string out = (dir / "out").string();
  struct Case {
    std::vector<std::string> extra;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--criterion", "xyz"}, "--criterion: unknown 'xyz'"},
      {{"--candidates", "spline"}, "--candidates: unknown family 'spline'"},
      {{"--candidates", ""}, "--candidates: give at least one family"},
      {{"--loss", "l1"}, "--loss: unknown 'l1'"},
      {{"--loss-scale", "0"}, "--loss-scale: '0' is not a finite number > 0"},
      {{"--structure", "Cq=fourier-1"}, "--structure 'Cq=fourier-1': expected COEFFICIENT="},
      {{"--structure", "Cm=wavelet-3"}, "--structure 'Cm=wavelet-3': expected COEFFICIENT="},
      {{"--grid-step", "0"}, "--grid-step: '0' is not a finite number > 0"},
      {{"--max-fourier-order", "two"}, "--max-fourier-order: 'two' is not an integer >= 0"},
      {{"--min-weight", "1"}, "--min-weight: '1' is not a number in [0, 1)"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.message);
    std::vector<std::string> args = {"identify", csv, "-o", out};
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    SITFLY_EXPECT_FATAL(run_sitfly(args), "identify", c.message);
    EXPECT_FALSE(fs::exists(out));
  }
}

/// Tags open and close in order (a small well-formedness check of the JSBSim file:
/// comments, the declaration and self-closing tags are skipped).
bool xml_balanced(const std::string& xml, std::string* root) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 4, "<!--") == 0) {
      i = xml.find("-->", i);
      if (i == std::string::npos) {
        return false;
      }
      continue;
    }
    const std::size_t end = xml.find('>', i);
    if (end == std::string::npos) {
      return false;
    }
    const std::string tag = xml.substr(i + 1, end - i - 1);
    i = end;
    if (tag.empty() || tag.front() == '?' || tag.back() == '/') {
      continue;
    }
    const std::string name = tag.substr(tag.front() == '/' ? 1 : 0,
                                        tag.find_first_of(" \t\n/", 1) - (tag.front() == '/'));
    if (tag.front() == '/') {
      if (stack.empty() || stack.back() != name) {
        return false;
      }
      stack.pop_back();
    } else {
      if (stack.empty() && root->empty()) {
        *root = name;
      }
      stack.push_back(name);
    }
  }
  return stack.empty();
}

/// Copy the bundled inputs into `dir` with every point of `configurations` moved to
/// alpha 5 deg (one check point's worth of alpha: nothing to fit an alpha sweep to).
fs::path inputs_at_one_alpha(const TempDir& dir, const std::set<std::string>& configurations) {
  const CsvTable t = read_csv_file(copy_inputs(dir));
  const std::size_t conf = t.require_column("configuration");
  const std::size_t alpha = t.require_column("alpha_deg");
  std::string text;
  const auto join = [](const std::vector<std::string>& fields) {
    std::string line;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      line += (i == 0 ? "" : ",") + fields[i];
    }
    return line + "\n";
  };
  text += join(t.header);
  for (auto row : t.rows) {
    if (configurations.count(row.fields[conf]) != 0) {
      row.fields[alpha] = "5";
    }
    text += join(row.fields);
  }
  write_all(dir / "coefficients.csv", text);
  return dir / "coefficients.csv";
}

TEST_F(IdentifyCli, ConfigurationThatCannotBeFittedIsListedAndTheRestIsIdentified) {
  TempDir dir("identify-onealpha");
  const fs::path csv = inputs_at_one_alpha(dir, {"B"});
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"identify", csv.string(), "-o", out.string()});
  EXPECT_EQ(r.status, 5) << r.err;
  EXPECT_NE(r.err.find("configuration B, "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("lie at 1 distinct alpha value ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(configuration_not_identified)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sitfly identify: not identified: B (listed in"), std::string::npos)
      << r.err;
  // A and C are identified and written; B has no model.
  for (const char* f : {"A.json", "A.csv", "C.json", "C.csv", "identification.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  EXPECT_FALSE(fs::exists(out / "B.json"));
  EXPECT_FALSE(fs::exists(out / "B.csv"));
  const Json log = Json::parse(read_all(out / "identification.json"));
  ASSERT_EQ(log.at("not_identified").size(), 1U);
  EXPECT_EQ(log.at("not_identified")[0].at("configuration"), "B");
  EXPECT_NE(log.at("not_identified")[0].at("reason").get<std::string>().find("an alpha sweep"),
            std::string::npos);
  EXPECT_EQ(log.at("configurations").size(), 2U);
}

TEST_F(IdentifyCli, TooFewDistinctAlphaIsFatalAndWritesNothing) {
  // Every configuration at one alpha: nothing can be identified.
  TempDir dir("identify-allonealpha");
  const fs::path csv = inputs_at_one_alpha(dir, {"A", "B", "C"});
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"identify", csv.string(), "-o", out.string()});
  SITFLY_EXPECT_FATAL(r, "identify", "no configuration could be identified: configuration A, ");
  EXPECT_NE(r.err.find("lie at 1 distinct alpha value ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("an alpha sweep needs at least 3"), std::string::npos) << r.err;
  // Nothing is written, not even the output directory.
  EXPECT_EQ(file_count(out), 0);
  EXPECT_FALSE(fs::exists(out)) << out;
}

TEST_F(IdentifyCli, NoStableTrimIsStatedAndTheModelsAreWritten) {
  // Cm and its sign reversed (a pitching moment growing with alpha): no stable trim. Not
  // an error: every output is written and the statement says so.
  TempDir dir("identify-notrim");
  const CsvTable t = read_csv_file(copy_inputs(dir));
  const std::size_t cm = t.require_column("Cm");
  std::string text;
  for (std::size_t i = 0; i < t.header.size(); ++i) {
    text += (i == 0 ? "" : ",") + t.header[i];
  }
  text += "\n";
  for (auto row : t.rows) {
    const auto v = parse_double(row.fields[cm]);
    ASSERT_TRUE(v.has_value());
    row.fields[cm] = format_double(-*v);
    for (std::size_t i = 0; i < row.fields.size(); ++i) {
      text += (i == 0 ? "" : ",") + row.fields[i];
    }
    text += "\n";
  }
  write_all(dir / "coefficients.csv", text);
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"identify", (dir / "coefficients.csv").string(), "-o", out.string()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("A: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no stable trim in ["), std::string::npos) << r.out;
  EXPECT_EQ(file_count(out), 8);  // 3 x (json, csv), the log, the list of them
  const Json a = read_json(out / "A.json");
  EXPECT_FALSE(a.at("trim").at("found").get<bool>());
}

TEST_F(ExportCli, WritesCsvJsonAndJsbsim) {
  TempDir dir("export-ok");
  const std::string model = (kBundled / "A.json").string();
  for (const std::string format : {"csv", "json", "jsbsim"}) {
    SCOPED_TRACE(format);
    const fs::path out = dir / ("A." + format);
    const auto r = run_sitfly({"export", model, "--format", format, "-o", out.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "wrote " + out.string() + "\n");
    const std::string text = read_all(out);
    ASSERT_FALSE(text.empty());
    if (format == "csv") {
      expect_model_table(out);
      // The same table as identify's A.csv at the default 1 deg step, byte for byte.
      EXPECT_TRUE(text == read_all(kBundled / "A.csv")) << "export's A.csv differs from identify's";
    } else if (format == "json") {
      const Json j = Json::parse(text);
      EXPECT_EQ(j.at("format"), "sitfly-aero-table/1");
      EXPECT_EQ(j.at("configuration"), "A");
      const std::size_t n = j.at("alpha_deg").size();
      EXPECT_GT(n, 10U);
      for (const char* c : {"Cx", "Cz", "Cm"}) {
        EXPECT_EQ(j.at("coefficients").at(c).size(), n) << c;
        EXPECT_EQ(j.at("u").at(c).size(), n) << c;
      }
    } else {
      EXPECT_EQ(text.rfind("<?xml", 0), 0U);
      std::string root;
      EXPECT_TRUE(xml_balanced(text, &root));
      EXPECT_EQ(root, "aerodynamics");
      for (const char* axis : {"DRAG", "LIFT", "PITCH"}) {
        EXPECT_NE(text.find(std::string("name=\"") + axis + "\""), std::string::npos) << axis;
      }
      EXPECT_NE(text.find("aero/alpha-rad"), std::string::npos);
    }
  }
}

/// The derivative values of a JSBSim aircraft file: function aero/coefficient/<name> ->
/// its <value> (derivatives that are zero are not written).
std::map<std::string, double> exported_derivatives(const std::string& xml) {
  std::map<std::string, double> out;
  const std::regex fn(
      R"re(<function name="aero/coefficient/(\w+)">(?:(?!</function>)[\s\S])*?<value>([^<]+)</value>)re");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), fn); it != std::sregex_iterator();
       ++it) {
    out[(*it)[1].str()] = *parse_double((*it)[2].str());
  }
  return out;
}

TEST_F(ExportCli, JsbsimAircraftWritesTheDerivativesTheSimulatorFlies) {
  // The aircraft's damping and sideslip derivatives are those `sitfly simulate` flies with
  // the same options (summary.json aerodynamics.derivatives): the body model's linearised
  // at trim by default, the strip estimates with --rate-model strip, and an explicit
  // --Cmq replaces the rate model's.
  TempDir dir("export-rates");
  const std::string model = (kBundled / "A.json").string();
  const char* names[] = {"Cy_beta", "Cl_beta", "Cn_beta", "Clp", "Clr", "Cmq", "Cnp", "Cnr"};
  std::map<std::string, std::map<std::string, double>> exported;
  std::map<std::string, std::string> notes;
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"body", {}}, {"strip", {"--rate-model", "strip"}}, {"cmq", {"--Cmq", "-0.5"}}};
  for (const auto& [name, extra] : cases) {
    SCOPED_TRACE(name);
    std::vector<std::string> ex = {"export",          model, "--format",
                                   "jsbsim-aircraft", "-o",  (dir / ("jsb-" + name)).string()};
    std::vector<std::string> sim = {"simulate", "--model", model, "-o",
                                    (dir / ("sim-" + name)).string()};
    ex.insert(ex.end(), extra.begin(), extra.end());
    sim.insert(sim.end(), extra.begin(), extra.end());
    const auto e = run_sitfly(ex);
    ASSERT_EQ(e.status, 0) << e.err;
    const auto r = run_sitfly(sim);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string xml =
        read_all(dir / ("jsb-" + name) / "aircraft" / "sitfly-2010-A" / "sitfly-2010-A.xml");
    exported[name] = exported_derivatives(xml);
    const std::smatch note = [&] {
      std::smatch m;
      std::regex_search(xml, m,
                        std::regex("<note>Damping and sideslip derivatives: ([^<]+)</note>"));
      return m;
    }();
    ASSERT_FALSE(note.empty());
    notes[name] = note[1].str();
    const Json flown =
        read_json(dir / ("sim-" + name) / "summary.json").at("aerodynamics").at("derivatives");
    for (const char* d : names) {
      const double v = flown.at(d).get<double>();
      if (v == 0.0) {
        EXPECT_EQ(exported[name].count(d), 0U) << d;
      } else {
        ASSERT_EQ(exported[name].count(d), 1U) << d;
        EXPECT_EQ(exported[name][d], v) << d;
      }
    }
  }
  EXPECT_NE(exported["body"]["Cmq"], exported["strip"]["Cmq"]);
  EXPECT_EQ(exported["cmq"]["Cmq"], -0.5);
  EXPECT_EQ(exported["cmq"]["Clp"], exported["body"]["Clp"]);
  EXPECT_NE(notes["body"].find("--rate-model body"), std::string::npos) << notes["body"];
  EXPECT_NE(notes["strip"].find("--rate-model strip"), std::string::npos) << notes["strip"];
  EXPECT_NE(notes["cmq"].find("given explicitly: Cmq"), std::string::npos) << notes["cmq"];
  // An unknown rate model: exit 1, one line naming the option, nothing written.
  const auto bad = run_sitfly({"export", model, "--format", "jsbsim-aircraft", "--rate-model",
                               "panel", "-o", (dir / "jsb-bad").string()});
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("--rate-model: 'panel' is not body or strip"), std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(dir / "jsb-bad"));
}

TEST_F(ExportCli, StepOptionSetsTheGrid) {
  TempDir dir("export-step");
  const std::string model = (kBundled / "B.json").string();
  const auto fine = run_sitfly({"export", model, "--format", "csv", "-o", (dir / "fine.csv")});
  const auto coarse = run_sitfly(
      {"export", model, "--format", "csv", "--alpha-step", "5", "-o", (dir / "coarse.csv")});
  ASSERT_EQ(fine.status, 0) << fine.err;
  ASSERT_EQ(coarse.status, 0) << coarse.err;
  const auto n_fine = read_csv_file(dir / "fine.csv").rows.size();
  const auto n_coarse = read_csv_file(dir / "coarse.csv").rows.size();
  EXPECT_GT(n_fine, 3 * n_coarse);
  EXPECT_GE(n_coarse, 3U);
}

TEST_F(ExportCli, BadFormatStepOrModelIsFatalAndWritesNothing) {
  TempDir dir("export-bad");
  const std::string model = (kBundled / "A.json").string();
  const fs::path out = dir / "x.out";
  SITFLY_EXPECT_FATAL(run_sitfly({"export", model, "--format", "xlsx", "-o", out.string()}),
                      "export", "--format: unknown 'xlsx'");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"export", model, "--format", "csv", "--alpha-step", "-1", "-o", out.string()}),
      "export", "--alpha-step: '-1' is not a finite number > 0");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"export", (dir / "nope.json").string(), "--format", "csv", "-o", out.string()}),
      "export", (dir / "nope.json").string() + ": cannot open file");
  write_all(dir / "bad.json", "{\"format\": 3");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"export", (dir / "bad.json").string(), "--format", "csv", "-o", out.string()}),
      "export", (dir / "bad.json").string() + ": not valid JSON");
  SITFLY_EXPECT_FATAL(run_sitfly({"export", model, "-o", out.string()}), "export",
                      "the option '--format' is required");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace sitfly
