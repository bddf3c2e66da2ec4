// A facility's own files through the binary (`sitfly reduce`, SITFLY_EXE set by ctest):
// the tiny campaign's wind run written as a whitespace-separated facility table (one
// pre-averaged line per point, a units line, clock times, hPa, deg C, a channel by
// position) and read through its [[layout]]; every rule of the spec's layouts section
// that a file or manifest can break is one fatal line naming the file, the layout and
// the column or key, and nothing is written; a line that cannot be read is a rejected
// sample, the rest is reduced.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "../campaign/tiny_campaign.hpp"
#include "common/csv_table.hpp"

namespace sitfly::reduction {
namespace {

using sitfly::testing::replace_all;
using sitfly::testing::TinyCampaign;
namespace fs = std::filesystem;

struct CliRun {
  int status = -1;
  std::string err;
};

CliRun run_sitfly(const TinyCampaign& t) {
  const char* exe = std::getenv("SITFLY_EXE");
  CliRun r;
  const auto err = t.dir / "stderr.txt";
  const std::string cmd = fmt::format("'{}' reduce '{}' -o '{}' 2> '{}'", exe, t.dir.string(),
                                      (t.dir / "out").string(), err.string());
  const int rc = std::system(cmd.c_str());
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.err = read_text_file(err);
  return r;
}

constexpr const char* kLayout = R"(
[[layout]]
id = "ltt"
format = "delimited"
delimiter = "whitespace"
header_line = 1
units_line = 2
comment_prefix = "#"
rows = "point"

[layout.columns]
point = "Run_nr"
phase = "Phase"
time_s = { column = "Time", unit = "clock" }
alpha_deg = { column = "Alpha", unit = "deg", file_unit = "deg" }
beta_deg = { column = "Beta", unit = "deg" }
q_Pa = { column = "Q", unit = "Pa" }
p_Pa = { column = "P_bar", unit = "hPa", file_unit = "hPa" }
T_K = { column = "T", unit = "degC" }
N1 = "B1"
N2 = "B2"
AF = "B3"
S1 = "B4"
S2 = "B5"
RM = { index = 14 }

[layout.phase_values]
zero = ["0"]
data = ["1"]
)";

constexpr const char* kTable =
    "Run_nr Phase Time Alpha Beta Q P_bar T B1 B2 B3 B4 B5 B6\n"
    "- - hh:mm:ss deg deg Pa hPa degC mV/V mV/V mV/V mV/V mV/V mV/V\n"
    "# start zero, then two points\n"
    "0 0 10:00:00.0 0 0 0 1013.25 15.0 0 0 0 0 0 0\n"
    "1 1 10:00:05.0 0 0 980 1013.25 15.0 -49 0 -24.5 0 6.125 0\n"
    "2 1 10:00:10.0 5 0 980 1013.25 15.0 -49 0 -24.5 0 6.125 0\n";

/// The tiny campaign with its wind run A-1 as the facility table above.
struct LayoutCampaign : TinyCampaign {
  explicit LayoutCampaign(const std::string& tag) : TinyCampaign(tag) {
    replace_all(manifest, "file = \"runs/A_1.csv\"", "file = \"runs/A_1.txt\"\nlayout = \"ltt\"");
    manifest += kLayout;
    runs.erase("runs/A_1.csv");
    raw_runs["runs/A_1.txt"] = kTable;
  }
};

class LayoutCli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NE(std::getenv("SITFLY_EXE"), nullptr) << "SITFLY_EXE not set (run under ctest)";
  }
};

void expect_fatal(const TinyCampaign& t, const std::string& message) {
  const CliRun r = run_sitfly(t);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "sitfly reduce: " + message + "\n");
  EXPECT_FALSE(fs::exists(t.dir / "out" / "coefficients.csv"));
  EXPECT_FALSE(fs::exists(t.dir / "out" / "reduction.json"));
}

TEST_F(LayoutCli, PointFormTableReducesAsTheRunFileAndFlagsEachPoint) {
  TinyCampaign plain("layout-plain");
  plain.write();
  ASSERT_EQ(run_sitfly(plain).status, 0);
  LayoutCampaign t("layout-ok");
  t.write();
  const CliRun r = run_sitfly(t);
  EXPECT_EQ(r.status, 0) << r.err;
  const CsvTable got = read_csv_file(t.dir / "out" / "coefficients.csv");
  const CsvTable want = read_csv_file(plain.dir / "out" / "coefficients.csv");
  ASSERT_EQ(got.rows.size(), 2U);
  const std::size_t flags = got.require_column("flags");
  const std::size_t n = got.require_column("n");
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(got.rows[i].fields[n], "1");
    EXPECT_EQ(got.rows[i].fields[flags], "single_sample");  // no Type A from one line
    for (const std::string c : {"Cx", "Cy", "Cz", "Cl", "Cm", "Cn", "alpha_deg", "q_Pa"}) {
      const std::size_t k = got.require_column(c);
      EXPECT_EQ(got.rows[i].fields[k], want.rows[i].fields[want.require_column(c)]) << c;
    }
    EXPECT_EQ(got.rows[i].fields[got.require_column("uA_Cx")], "");
  }
}

TEST_F(LayoutCli, MappedColumnMissingFromTheNamesLineIsFatal) {
  LayoutCampaign t("layout-column");
  replace_all(t.raw_runs["runs/A_1.txt"], " Q P_bar", " Qc P_bar");
  t.write();
  expect_fatal(t,
               "runs/A_1.txt: layout 'ltt': column 'Q' (q_Pa) is not in the names line (line 1)");
}

TEST_F(LayoutCli, ColumnPositionPastTheNamesLineIsFatal) {
  LayoutCampaign t("layout-index");
  replace_all(t.manifest, "RM = { index = 14 }", "RM = { index = 20 }");
  t.write();
  expect_fatal(t,
               "runs/A_1.txt: layout 'ltt': column #20 (RM): the names line (line 1) has "
               "only 14 columns");
}

TEST_F(LayoutCli, UnknownUnitOrUnitOfTheWrongKindIsFatal) {
  LayoutCampaign t("layout-unit");
  replace_all(t.manifest, "unit = \"hPa\"", "unit = \"bar\"");
  t.write();
  expect_fatal(t,
               "campaign.toml: layout[0].columns.p_Pa.unit: 'bar' is not a known unit (p_Pa: "
               "Pa, hPa, kPa, mbar, psi, psf, inHg, mmHg, inH2O)");
  LayoutCampaign k("layout-unit-kind");
  replace_all(k.manifest, "q_Pa = { column = \"Q\", unit = \"Pa\" }",
              "q_Pa = { column = \"Q\", unit = \"degC\" }");
  k.write();
  expect_fatal(k,
               "campaign.toml: layout[0].columns.q_Pa.unit: 'degC' is not a pressure unit "
               "(q_Pa: Pa, hPa, kPa, mbar, psi, psf, inHg, mmHg, inH2O)");
}

TEST_F(LayoutCli, UnitsLineThatDisagreesWithFileUnitIsFatal) {
  LayoutCampaign t("layout-units-line");
  replace_all(t.raw_runs["runs/A_1.txt"], "deg Pa hPa degC", "deg Pa mbar degC");
  t.write();
  expect_fatal(t,
               "runs/A_1.txt: layout 'ltt': column 'P_bar' (p_Pa): the units line (line 2) "
               "says 'mbar', the layout expects file_unit 'hPa'");
}

TEST_F(LayoutCli, MountRotationThatIsNotARotationIsFatal) {
  TinyCampaign t("layout-mount");
  replace_all(t.manifest, "calibration = \"balance.toml\"",
              "calibration = \"balance.toml\"\nmount_rotation = [[1.0, 0.0, 0.0], [0.0, 1.0, "
              "0.0], [0.0, 0.0, -1.0]]");
  t.write();
  expect_fatal(t,
               "campaign.toml: balance.mount_rotation: must be a proper rotation (orthonormal "
               "rows, det +1); found max |R^T R - I| = 0, det = -1");
}

TEST_F(LayoutCli, ZeroPointThatDoesNotExistIsFatal) {
  LayoutCampaign t("layout-zero");
  replace_all(t.manifest, "layout = \"ltt\"",
              "layout = \"ltt\"\nzero = { run = \"A-tare\", alpha_deg = 30.0 }");
  t.write();
  expect_fatal(t,
               "campaign.toml: run[1].zero: run 'A-tare' has no data point at alpha = 30 deg, "
               "beta = 0 (within tare_angle_tolerance_deg 0.05 deg): no zero for run 'A-1'");
}

TEST_F(LayoutCli, RunWithNeitherZeroPhaseNorZeroIsFatal) {
  LayoutCampaign t("layout-nozero");
  replace_all(t.manifest, "phase = \"Phase\"\n", "");
  replace_all(t.manifest, "[layout.phase_values]\nzero = [\"0\"]\ndata = [\"1\"]\n", "");
  t.write();
  expect_fatal(t,
               "campaign.toml: run[1].zero: run 'A-1': layout 'ltt' maps no phase column, so "
               "the file holds no zero point, and the run has no zero = { run = ... }");
}

TEST_F(LayoutCli, QuantityBothMappedAndSetOrNeitherIsFatal) {
  LayoutCampaign both("layout-both");
  replace_all(both.manifest, "layout = \"ltt\"", "layout = \"ltt\"\nset = { q_Pa = 900.0 }");
  both.write();
  expect_fatal(both,
               "campaign.toml: run[1].set.q_Pa: run 'A-1': q_Pa is both set here and mapped "
               "by layout 'ltt' (column 'Q')");
  LayoutCampaign neither("layout-neither");
  replace_all(neither.manifest, "q_Pa = { column = \"Q\", unit = \"Pa\" }\n", "");
  neither.write();
  expect_fatal(neither,
               "campaign.toml: run[1].set: run 'A-1': q_Pa is neither mapped by layout "
               "'ltt' nor set by the run");
}

TEST_F(LayoutCli, MistypedManifestOrCalibrationKeyIsRefused) {
  TinyCampaign t("layout-typo");
  replace_all(t.manifest, "upflow_deg = 0.0", "upflow_degs = 0.3");
  t.write();
  expect_fatal(t, "campaign.toml:10: facility.upflow_degs: unknown key (did you mean upflow_deg?)");
  TinyCampaign b("layout-typo-balance");
  replace_all(b.balance, "capacity =", "capacty =");
  b.write();
  expect_fatal(b, "balance.toml:7: capacty: unknown key (did you mean capacity?)");
  LayoutCampaign c("layout-typo-column");
  replace_all(c.manifest, "beta_deg = { column = \"Beta\", unit = \"deg\" }",
              "beta_deg = { column = \"Beta\", units = \"deg\" }");
  c.write();
  expect_fatal(c,
               "campaign.toml:66: layout[0].columns.beta_deg.units: unknown key (did you mean "
               "unit?)");
}

TEST_F(LayoutCli, LayoutKeyRulesAreFatal) {
  const std::pair<std::pair<std::string, std::string>, std::string> cases[] = {
      {{"delimiter = \"whitespace\"", "delimiter = \"comma\"\ndecimal = \",\""},
       "campaign.toml: layout[0].decimal: a decimal comma needs a delimiter other than \"comma\""},
      {{"N1 = \"B1\"", "N1 = { column = \"B1\", unit = \"Pa\" }"},
       "campaign.toml: layout[0].columns.N1.unit: a channel is read in the calibration's own "
       "units: give scale, not a unit"},
      {{"units_line = 2\n", ""},
       "campaign.toml: layout[0].columns.alpha_deg: file_unit needs the layout's units_line"},
      {{"layout = \"ltt\"", "layout = \"lt\""},
       "campaign.toml: run[1].layout: run 'A-1' references unknown layout 'lt'"},
      {{"RM = { index = 14 }", "RM = { index = 14, column = \"B6\" }"},
       "campaign.toml: layout[0].columns.RM.column: give the column by name (column = \"...\") or "
       "by position (index = N), one of the two"},
  };
  int k = 0;
  for (const auto& [edit, message] : cases) {
    LayoutCampaign t(fmt::format("layout-key-{}", k++));
    replace_all(t.manifest, edit.first, edit.second);
    t.write();
    expect_fatal(t, message);
  }
}

TEST_F(LayoutCli, FileThatIsNotALabviewMeasurementIsFatal) {
  LayoutCampaign t("layout-lvm");
  replace_all(t.manifest,
              "format = \"delimited\"\ndelimiter = \"whitespace\"\nheader_line = "
              "1\nunits_line = 2\ncomment_prefix = \"#\"\n",
              "format = \"labview-lvm\"\n");
  replace_all(t.manifest, ", file_unit = \"deg\"", "");
  replace_all(t.manifest, ", file_unit = \"hPa\"", "");
  t.write();
  expect_fatal(t,
               "runs/A_1.txt: layout 'ltt': line 1 is 'Run_nr Phase Time Alpha Beta Q P_bar "
               "T B', not 'LabVIEW Measurement': not a LabVIEW measurement file");
}

TEST_F(LayoutCli, LinesThatCannotBeReadAreRejectedSamplesTheRestReduced) {
  LayoutCampaign t("layout-lines");
  t.raw_runs["runs/A_1.txt"] +=
      "3 7 10:00:15.0 5 0 980 1013.25 15.0 -49 0 -24.5 0 6.125 0\n"
      "4 1 25:00:20.0 5 0 980 1013.25 15.0 -49 0 -24.5 0 6.125 0\n"
      "5 1 10:00:25.0 5 0 980 1013.25 15.0 -49 x -24.5 0 6.125 0\n"
      "6 1 10:00:30.0 5 0 980\n";
  t.write();
  const CliRun r = run_sitfly(t);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("runs/A_1.txt:7: column 'Phase' (phase): '7' is neither a zero value ('0') "
                       "nor a data value ('1') (bad_phase)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("runs/A_1.txt:8: column 'Time' (time_s): '25:00:20.0' is not a time of day "
                       "H:M:S[.f] (non_numeric)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("runs/A_1.txt:9: column 'B2' (N2): 'x' is not a number (non_numeric)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("runs/A_1.txt:10: line has 6 fields, the layout's columns need 14 "
                       "(field_count)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read_csv_file(t.dir / "out" / "coefficients.csv").rows.size(), 2U);
}

}  // namespace
}  // namespace sitfly::reduction
