// The bad-input matrix of README.md ("## Bad input"), through the real binary: command-line
// errors of every subcommand, and the fatal input errors of body, simulate, validate,
// report, pipeline and synth. Each case checks the exit status, that stderr is one line
// "sitfly CMD: ..." holding the message, and what was (not) written.
// (reduce's matrix is tests/reduction and docs/reduction.md; identify/export's is
// identify_export_test.cpp.)
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "common/json.hpp"

namespace sitfly {
namespace {

using cli_test::file_count;
using cli_test::read_all;
using cli_test::run_sitfly;
using cli_test::TempDir;
using cli_test::write_all;
namespace fs = std::filesystem;

const std::string kModel =
    (cli_test::source_dir() / "identification" / "sitfly-2010" / "A.json").string();
const std::vector<std::string> kCommands = {"synth",  "reduce",   "identify", "export",
                                            "body",   "simulate", "validate", "log",
                                            "report", "pipeline"};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override { cli_test::require_binary(); }
};
using CliOptions = Cli;
using BodyCli = Cli;
using SimulateCli = Cli;
using ValidateCli = Cli;
using ReportCli = Cli;
using PipelineCli = Cli;
using SynthCli = Cli;
using ReduceInputCli = Cli;
using OutputCli = Cli;

// ---- command line ----------------------------------------------------------------

TEST_F(CliOptions, NoCommandPrintsUsageAndExits2) {
  const auto r = run_sitfly({});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;  // nothing produced: the usage goes to stderr
  EXPECT_NE(r.err.find("usage: sitfly <command> [options]"), std::string::npos) << r.err;
  for (const auto& c : kCommands) {
    EXPECT_NE(r.err.find("  " + c + " "), std::string::npos) << c;
  }
}

TEST_F(CliOptions, UnknownCommandExits2) {
  TempDir dir("opt-unknown-command");
  const auto r = run_sitfly({"fly", "-o", (dir / "out").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "sitfly: unknown command 'fly' (see sitfly --help)\n");
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(file_count(dir.path()), 0);
}

TEST_F(CliOptions, HelpAndVersionExit0) {
  EXPECT_EQ(run_sitfly({"--help"}).status, 0);
  const auto v = run_sitfly({"--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("sitfly ", 0), 0U) << v.out;
  TempDir dir("opt-help");
  for (const auto& c : kCommands) {
    SCOPED_TRACE(c);
    const auto r = run_sitfly({c, "--help", "-o", (dir / "out").string()});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("usage: sitfly " + c, 0), 0U) << r.out;
    EXPECT_TRUE(r.err.empty()) << r.err;
  }
  EXPECT_EQ(file_count(dir.path()), 0);  // --help runs nothing
}

TEST_F(CliOptions, UnknownOptionOfEveryCommand) {
  TempDir dir("opt-unknown");
  for (const auto& c : kCommands) {
    SCOPED_TRACE(c);
    const auto r = run_sitfly({c, "--no-such-option", "1", "-o", (dir / "out").string()});
    SITFLY_EXPECT_FATAL(r, c, "unrecognised option '--no-such-option' (usage: sitfly " + c);
  }
  EXPECT_EQ(file_count(dir.path()), 0);
}

TEST_F(CliOptions, MissingRequiredOptionOfEveryCommand) {
  // Every command but body (all options have defaults) has a required option.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"synth", "the option '--output' is required but missing"},
      {"reduce", "the option '--campaign' is required but missing"},
      {"identify", "the option '--coefficients' is required but missing"},
      {"export", "the option '--format' is required but missing"},
      {"simulate", "the option '--model' is required but missing"},
      {"validate", "the option '--output' is required but missing"},
      {"log", "the option '--log' is required but missing"},
      {"report", "the option '--identification' is required but missing"},
      {"pipeline", "the option '--campaign' is required but missing"},
  };
  TempDir dir("opt-required");
  for (const auto& [c, message] : cases) {
    SCOPED_TRACE(c);
    SITFLY_EXPECT_FATAL(run_sitfly({c}), c, message);
  }
  // The commands with an output option other than the missing one write nothing.
  SITFLY_EXPECT_FATAL(run_sitfly({"identify", "-o", (dir / "out").string()}), "identify",
                      "the option '--coefficients' is required but missing");
  SITFLY_EXPECT_FATAL(run_sitfly({"simulate", "-o", (dir / "out").string()}), "simulate",
                      "the option '--model' is required but missing");
  EXPECT_EQ(file_count(dir.path()), 0);
  SITFLY_EXPECT_FATAL(run_sitfly({"validate", "-o", "x"}), "validate",
                      "--model is required (unless --merge)");
}

TEST_F(CliOptions, OptionWithoutItsArgument) {
  TempDir dir("opt-noarg");
  const auto r = run_sitfly({"reduce", dir.path().string(), "-o"});
  SITFLY_EXPECT_FATAL(r, "reduce", "the required argument for option '--output' is missing");
  SITFLY_EXPECT_FATAL(run_sitfly({"simulate", "-o", (dir / "out").string(), "--model"}), "simulate",
                      "the required argument for option '--model' is missing");
  EXPECT_EQ(file_count(dir.path()), 0);
}

TEST_F(CliOptions, OptionValueOfTheWrongType) {
  TempDir dir("opt-type");
  const std::string out = (dir / "out").string();
  SITFLY_EXPECT_FATAL(run_sitfly({"simulate", "-m", kModel, "--mass", "heavy", "-o", out}),
                      "simulate", "--mass: 'heavy' is not a finite number > 0");
  SITFLY_EXPECT_FATAL(run_sitfly({"validate", "--model", kModel, "--montecarlo", "1.5", "-o", out}),
                      "validate", "--montecarlo: '1.5' is not an integer >= 0");
  SITFLY_EXPECT_FATAL(run_sitfly({"synth", "spec.toml", "--seed", "abc", "-o", out}), "synth",
                      "--seed: 'abc' is not an integer >= 0");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliOptions, NegativeValueOfAnUnsignedOptionIsRefused) {
  // Boost's lexical_cast would wrap "-1" to 2^64 - 1 and the command would run.
  TempDir dir("opt-negative");
  const std::string out = (dir / "out").string();
  SITFLY_EXPECT_FATAL(run_sitfly({"synth", "spec.toml", "--seed", "-1", "-o", out}), "synth",
                      "--seed: '-1' is not an integer >= 0");
  SITFLY_EXPECT_FATAL(run_sitfly({"validate", "--model", kModel, "--seed=-7", "-o", out}),
                      "validate", "--seed: '-7' is not an integer >= 0");
  EXPECT_FALSE(fs::exists(out));
}

// ---- body ----------------------------------------------------------------------------

TEST_F(BodyCli, BadTablePoseOrJumperIsFatal) {
  TempDir dir("body-bad");
  const std::string json = (dir / "body.json").string();
  SITFLY_EXPECT_FATAL(run_sitfly({"body", "--table", "nasa", "--output", json}), "body",
                      "--table 'nasa' must be 'paper' or 'de-leva'");
  SITFLY_EXPECT_FATAL(run_sitfly({"body", "--pose", "handstand", "--output", json}), "body",
                      ": no pose 'handstand' (available: ");
  SITFLY_EXPECT_FATAL(run_sitfly({"body", "--pose", (dir / "x.toml").string(), "--output", json}),
                      "body", (dir / "x.toml").string() + ": cannot open file");
  SITFLY_EXPECT_FATAL(run_sitfly({"body", "--mass", "-3", "--output", json}), "body",
                      "--mass: '-3' is not a finite number > 0");
  SITFLY_EXPECT_FATAL(run_sitfly({"body", "--mass", "70", "--rig-mass", "80", "--output", json}),
                      "body", "jumper: rig mass 80 kg must be >= 0 and below the total mass 70 kg");
  write_all(dir / "pose" / "odd.toml", "name = \"odd\"\n[joints_deg]\nelbow = 400\n");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"body", "--pose", (dir / "pose" / "odd.toml").string(), "--output", json}),
      "body", "400 deg is outside [-180, 180]");
  EXPECT_FALSE(fs::exists(json));
}

// ---- simulate ------------------------------------------------------------------------

TEST_F(SimulateCli, BadSettingsAreFatalAndWriteNothing) {
  TempDir dir("simulate-bad");
  const std::string out = (dir / "out").string();
  struct Case {
    std::vector<std::string> extra;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--integrator", "euler"}, "--integrator: 'euler' is not rk4 or dormand-prince"},
      {{"--mode", "3d"}, "--mode: '3d' is not 6dof or longitudinal"},
      {{"--gravity", "flat"}, "--gravity: 'flat' is not inverse-square, constant or j2"},
      {{"--lateral-zero-beta", "maybe"}, "--lateral-zero-beta: 'maybe' is not auto, identified"},
      {{"--table", "nasa"}, "--table: 'nasa' is not paper or de-leva"},
      {{"--schedule", "0:Z"}, "--schedule: configuration 'Z' is not among the --model files"},
      {{"--schedule", "soon"}, "--schedule: 'soon' is not TIME:CONFIGURATION"},
      {{"--altitude", "0"}, "initial altitude 0 m must be above the ground altitude 0 m"},
      {{"--altitude", "90000"}, "geometric altitude 90000 m is outside [-5000, 86000] m"},
      {{"--step", "0"}, "--step: '0' is not a finite number > 0"},
      {{"--mass", "0"}, "--mass: '0' is not a finite number > 0"},
      {{"--mass", "60", "--rig-mass", "60"}, "jumper: rig mass 60 kg must be >= 0 and below"},
      {{"--pose", "handstand"}, ": no pose 'handstand' (available: "},
      {{"--wind", (dir / "wind.csv").string()}, (dir / "wind.csv").string() + ": cannot open"},
      {{"--schedule", "5:A,1:A"}, "knot times must be finite and increasing (knot 2)"},
      {{"--compressibility", "mach"}, "--compressibility: 'mach' is not none or bluff-body"},
      {{"--rate-model", "wing"}, "--rate-model: 'wing' is not body or strip"},
      {{"--max-mach", "0"}, "--max-mach: '0' is not a finite number > 0"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.message);
    std::vector<std::string> args = {"simulate", "-m", kModel, "-o", out};
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    SITFLY_EXPECT_FATAL(run_sitfly(args), "simulate", c.message);
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST_F(SimulateCli, BadModelOrWindFileIsFatal) {
  TempDir dir("simulate-badfile");
  const std::string out = (dir / "out").string();
  SITFLY_EXPECT_FATAL(run_sitfly({"simulate", "-m", (dir / "nope.json").string(), "-o", out}),
                      "simulate", (dir / "nope.json").string() + ": cannot open file");
  write_all(dir / "m.json", "{\"format\": \"sitfly-aero-model/1\"}");
  SITFLY_EXPECT_FATAL(run_sitfly({"simulate", "-m", (dir / "m.json").string(), "-o", out}),
                      "simulate", (dir / "m.json").string() + ": ");
  write_all(dir / "wind.csv", "altitude_m,north_mps\n0,1\n");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"simulate", "-m", kModel, "--wind", (dir / "wind.csv").string(), "-o", out}),
      "simulate", "give either columns north_mps,east_mps[,down_mps] or speed_mps,from_deg");
  write_all(dir / "wind.csv", "altitude_m,speed_mps,from_deg\n0,-1,90\n");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"simulate", "-m", kModel, "--wind", (dir / "wind.csv").string(), "-o", out}),
      "simulate", (dir / "wind.csv").string() + ":2: speed_mps must be >= 0");
  // A model that names no pose needs --pose (simulate and validate alike).
  std::string model = read_all(kModel);
  const auto at = model.find("\"pose\": \"sitfly-a\"");
  ASSERT_NE(at, std::string::npos);
  model.replace(at, std::string("\"pose\": \"sitfly-a\"").size(), "\"pose\": \"\"");
  write_all(dir / "nopose.json", model);
  SITFLY_EXPECT_FATAL(run_sitfly({"simulate", "-m", (dir / "nopose.json").string(), "-o", out}),
                      "simulate", "the model names no pose; give --pose");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"validate", "--model", (dir / "nopose.json").string(), "-o", out}), "validate",
      (dir / "nopose.json").string() + ": the model names no pose; give --pose");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(SimulateCli, ModelWithoutCxIsFatalAndWritesNothing) {
  TempDir dir("simulate-nocx");
  Json model = Json::parse(read_all(kModel));
  ASSERT_TRUE(model.at("coefficients").contains("Cx"));
  model.at("coefficients").erase("Cx");
  write_all(dir / "A.json", model.dump(2));
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"simulate", "-m", (dir / "A.json").string(), "-o", out.string()});
  SITFLY_EXPECT_FATAL(r, "simulate", "the simulator needs identified Cx and Cz");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(SimulateCli, TimeOutsideTheAlphaRangeIsReportedNotAnError) {
  // Dropped at rest nose-down (pitch 0: the body x axis, head to hips, horizontal): the
  // relative wind starts far outside the identified -30..40 deg, the flight goes on with
  // the ends of the model held and the time outside is reported.
  TempDir dir("simulate-outside");
  const fs::path out = dir / "out";
  const auto r = run_sitfly(
      {"simulate", "-m", kModel, "--pitch", "0", "--max-time", "20", "-o", out.string()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find(" 0 s outside the alpha range"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" s outside the alpha range"), std::string::npos) << r.out;
  const Json summary = Json::parse(read_all(out / "summary.json"));
  EXPECT_NE(summary.dump().find("outside_alpha_range"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
}

TEST_F(SimulateCli, FailedFlightExits1AndStillWritesItsRecord) {
  TempDir dir("simulate-failed");
  const fs::path out = dir / "out";
  // A 100 s RK4 step jumps below the atmosphere model in one step: the flight fails.
  const auto r = run_sitfly({"simulate", "-m", kModel, "--step", "100", "-o", out.string()});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.out.rfind("failed: flight failed: ", 0), 0U) << r.out;
  const Json summary = Json::parse(read_all(out / "summary.json"));
  EXPECT_NE(summary.dump().find("flight_failed"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
}

TEST_F(SimulateCli, MaxTimeIsAStatusNotAnError) {
  TempDir dir("simulate-maxtime");
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"simulate", "-m", kModel, "--max-time", "2", "-o", out.string()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("max_time: ", 0), 0U) << r.out;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
}

// ---- validate ------------------------------------------------------------------------

TEST_F(ValidateCli, BadSettingsAreFatalAndWriteNothing) {
  TempDir dir("validate-bad");
  const std::string out = (dir / "out").string();
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--model", kModel, "--integrator", "euler"},
       "--integrator: 'euler' is not rk4 or dormand-prince"},
      {{"--model", kModel, "--shard", "3/2", "--montecarlo", "4"},
       "--shard '3/2': expected i/n with 1 <= i <= n"},
      {{"--model", kModel, "--shard", "1/2"}, "--shard needs --montecarlo N > 0"},
      {{"--model", (dir / "nope.json").string()}, (dir / "nope.json").string() + ": cannot open"},
      {{"--model", kModel, "--check-table", (dir / "t.csv").string()},
       (dir / "t.csv").string() + ": cannot open file"},
      {{"--model", kModel, "--pose", "handstand"}, ": no pose 'handstand' (available: "},
      {{"--model", kModel, "--compressibility", "sphere"},
       "--compressibility: 'sphere' is not none or bluff-body"},
      {{"--model", kModel, "--max-mach", "-1"}, "--max-mach: '-1' is not a finite number > 0"},
      {{"--model", kModel, "--rate-model", "tube"}, "--rate-model: 'tube' is not body or strip"},
      {{"--merge", (dir / "shard.json").string()}, (dir / "shard.json").string() + ": "},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.message);
    std::vector<std::string> args = {"validate", "-o", out};
    args.insert(args.end(), c.args.begin(), c.args.end());
    SITFLY_EXPECT_FATAL(run_sitfly(args), "validate", c.message);
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST_F(ValidateCli, TableThatIsNotNumericIsFatal) {
  TempDir dir("validate-table");
  std::string table = read_all(cli_test::source_dir() / "identification" / "sitfly-2010" / "A.csv");
  // The first data line follows the '#' reference lines and the header line.
  std::size_t header = 0;
  int header_line = 1;
  while (table[header] == '#') {
    header = table.find('\n', header) + 1;
    ++header_line;
  }
  const auto first_row = table.find('\n', header) + 1;
  table.replace(first_row, table.find(',', first_row) - first_row, "abc");  // its alpha_deg
  write_all(dir / "A.csv", table);
  const fs::path out = dir / "out";
  SITFLY_EXPECT_FATAL(run_sitfly({"validate", "--model", kModel, "--check-table",
                                  (dir / "A.csv").string(), "-o", out.string()}),
                      "validate",
                      (dir / "A.csv").string() + ":" + std::to_string(header_line + 1) +
                          ": alpha_deg or Cx is not a number");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ValidateCli, FailedCheckExits4AndWritesTheVerdict) {
  TempDir dir("validate-fail");
  const fs::path out = dir / "out";
  // A speed tolerance of 1e-12: the 6-DOF speeds cannot equal the point-mass prediction to
  // 12 digits (a tolerance must be > 0: 0 is refused as an option value).
  const auto r =
      run_sitfly({"validate", "--model", kModel, "--tol-speed", "1e-12", "-o", out.string()});
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.out.find("verdict: FAIL"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL"), r.out.find("verdict: FAIL"));  // a check row failed too
  const Json v = Json::parse(read_all(out / "validation.json"));
  EXPECT_EQ(v.at("verdict"), "fail");
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
}

TEST_F(ValidateCli, ModelAlteredAfterFittingExits4AndWritesTheVerdict) {
  // A's Cm shifted after the fit, beside the table identify wrote for the unaltered
  // model: the table check and the recorded-trim check fail, exit 4, all outputs.
  TempDir dir("validate-altered");
  Json model = Json::parse(read_all(kModel));
  auto& p0 = model.at("coefficients").at("Cm").at("parameters").at(0);
  p0 = p0.get<double>() + 0.01;
  write_all(dir / "A.json", model.dump(2));
  fs::copy_file(cli_test::source_dir() / "identification" / "sitfly-2010" / "A.csv", dir / "A.csv");
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"validate", "--model", (dir / "A.json").string(), "-o", out.string()});
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.out.find("verdict: FAIL"), std::string::npos) << r.out;
  const Json v = Json::parse(read_all(out / "validation.json"));
  EXPECT_EQ(v.at("verdict"), "fail");
  bool table_failed = false;
  bool trim_failed = false;
  for (const auto& c : v.at("checks")) {
    const std::string name = c.at("name").get<std::string>();
    table_failed = table_failed || (name == "tabulated Cm equals the model" && !c.at("pass"));
    trim_failed =
        trim_failed || (name == "recorded trim alpha (MRC) is a root of Cm" && !c.at("pass"));
  }
  EXPECT_TRUE(table_failed) << v.dump(1);
  EXPECT_TRUE(trim_failed) << v.dump(1);
}

TEST_F(ValidateCli, MergeRefusesIncompleteOrForeignShards) {
  TempDir dir("validate-merge");
  const std::string shards = (dir / "shards").string();
  const auto s = run_sitfly(
      {"validate", "--model", kModel, "--montecarlo", "2", "--shard", "1/2", "-o", shards});
  ASSERT_EQ(s.status, 0) << s.err;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(shards)) {
    files.push_back(e.path());
  }
  ASSERT_EQ(files.size(), 1U);
  const std::string out = (dir / "out").string();
  SITFLY_EXPECT_FATAL(run_sitfly({"validate", "--merge", files[0].string(), "-o", out}), "validate",
                      "merge: the shards hold 1 of the 2 draws (missing shard?)");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"validate", "--merge", files[0].string(), files[0].string(), "-o", out}),
      "validate", "is also in another shard");
  write_all(dir / "other.json", "{\"format\": \"something-else\"}");
  SITFLY_EXPECT_FATAL(run_sitfly({"validate", "--merge", (dir / "other.json").string(), "-o", out}),
                      "validate", (dir / "other.json").string() + ": key 'format' must be");
  EXPECT_FALSE(fs::exists(out));
}

// ---- report, pipeline, synth ---------------------------------------------------------

TEST_F(ReportCli, BadReductionJsonIsFatal) {
  TempDir dir("report-bad");
  write_all(dir / "id" / "reduction.json", "{");
  const fs::path out = dir / "out";
  SITFLY_EXPECT_FATAL(run_sitfly({"report", (dir / "id").string(), "-o", out.string()}), "report",
                      (dir / "id" / "reduction.json").string() + ": not valid JSON");
  write_all(dir / "id" / "reduction.json", "{\"provenance\": {}}");
  SITFLY_EXPECT_FATAL(run_sitfly({"report", (dir / "id").string(), "-o", out.string()}), "report",
                      (dir / "id" / "reduction.json").string() + ": missing key 'campaign'");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ReportCli, NonNumericTrajectoryFieldIsFatal) {
  TempDir dir("report-nan");
  const fs::path id = cli_test::source_dir() / "identification" / "sitfly-2010";
  const fs::path trajectory = dir / "validation" / "A" / "trajectory.csv";
  write_all(trajectory,
            "t_s,north_m,east_m,altitude_m,U_mps,W_mps,theta_deg,alpha_deg,airspeed_mps\n"
            "0,0,0,2000,0,0,-90,0,0\n"
            "0.1,0,0,abc,0,1,-90,0,1\n");
  const fs::path out = dir / "out";
  SITFLY_EXPECT_FATAL(run_sitfly({"report", id.string(), "--validation",
                                  (dir / "validation").string(), "-o", out.string()}),
                      "report",
                      trajectory.string() + ":3: column 'altitude_m' is not a number: 'abc'");
  EXPECT_FALSE(fs::exists(out / "report.html"));
}

TEST_F(ReportCli, MissingDirectoryIsFatal) {
  TempDir dir("report-missing");
  const fs::path out = dir / "out";
  SITFLY_EXPECT_FATAL(run_sitfly({"report", (dir / "nothing").string(), "-o", out.string()}),
                      "report", (dir / "nothing").string() + ": no such identification directory");
  fs::create_directories(dir / "id");
  SITFLY_EXPECT_FATAL(run_sitfly({"report", (dir / "id").string(), "--validation",
                                  (dir / "nope").string(), "-o", out.string()}),
                      "report", (dir / "nope").string() + ": no such validation directory");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ReportCli, EmptyInputsGiveAnEmptyButValidPage) {
  TempDir dir("report-empty");
  fs::create_directories(dir / "nothing");
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"report", (dir / "nothing").string(), "-o", out.string()});
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string html = read_all(out / "report.html");
  EXPECT_NE(html.find("<html"), std::string::npos);
  EXPECT_NE(html.find("</html>"), std::string::npos);
}

TEST_F(PipelineCli, NotACampaignIsFatalAndWritesNothing) {
  TempDir dir("pipeline-bad");
  const fs::path out = dir / "out";
  SITFLY_EXPECT_FATAL(run_sitfly({"pipeline", (dir / "nope").string(), "-o", out.string()}),
                      "pipeline", (dir / "nope").string() + ": not a campaign directory");
  fs::create_directories(dir / "empty");
  SITFLY_EXPECT_FATAL(run_sitfly({"pipeline", (dir / "empty").string(), "-o", out.string()}),
                      "pipeline", "no manifest (campaign.toml) in the campaign directory");
  EXPECT_EQ(file_count(out), 0);
}

TEST_F(ReduceInputCli, NotACampaignDirectoryIsFatal) {
  TempDir dir("reduce-nodir");
  const fs::path out = dir / "out";
  SITFLY_EXPECT_FATAL(run_sitfly({"reduce", (dir / "nope").string(), "-o", out.string()}), "reduce",
                      (dir / "nope").string() + ": not a campaign directory");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ReduceInputCli, NoPointReducedExits1AndStillWritesTheLog) {
  // The bundled campaign with min_q_Pa above the set q: every point is wind-off.
  TempDir dir("reduce-nopoint");
  const fs::path campaign = dir / "campaign";
  fs::copy(cli_test::source_dir() / "tunnel_data" / "sitfly-2010", campaign,
           fs::copy_options::recursive);
  std::string manifest = read_all(campaign / "campaign.toml");
  const auto at = manifest.find("min_q_Pa = 20.0");
  ASSERT_NE(at, std::string::npos);
  manifest.replace(at, std::string("min_q_Pa = 20.0").size(), "min_q_Pa = 5000.0");
  write_all(campaign / "campaign.toml", manifest);
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"reduce", campaign.string(), "-o", out.string()});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("campaign 'sitfly-2010': no data point could be reduced"), std::string::npos)
      << r.err;
  // Both outputs, for the log: the table has its header and no row, reduction.json lists
  // every rejection.
  const std::string table = read_all(out / "coefficients.csv");
  EXPECT_EQ(cli_test::line_count(table), 1) << table;
  const Json log = Json::parse(read_all(out / "reduction.json"));
  EXPECT_FALSE(log.at("diagnostics").empty());
  EXPECT_EQ(file_count(out), 3);  // coefficients.csv, reduction.json, the list of them
}

TEST_F(PipelineCli, FailedValidationExits4AndWritesEverything) {
  // A one-configuration campaign whose pitching moment grows with alpha (no stable trim):
  // the pipeline identifies it, the validation fails, the report is written, exit 4.
  TempDir dir("pipeline-fail");
  std::string spec = read_all(cli_test::source_dir() / "tunnel_data" / "sitfly-2010.synth.toml");
  const auto cut = spec.find("[[configuration]]\nid = \"B\"");
  const auto runs = spec.find("[[run]]\nid = \"B-tare\"");
  const auto table = spec.find("[truth_table]");
  ASSERT_NE(cut, std::string::npos);
  ASSERT_NE(runs, std::string::npos);
  ASSERT_NE(table, std::string::npos);
  spec = spec.substr(0, cut) + spec.substr(spec.find("[[run]]"), runs - spec.find("[[run]]")) +
         spec.substr(table);
  const std::string stable = "Cm = { cos = [0.010, 0.0, 0.002], sin = [-0.085] }";
  ASSERT_NE(spec.find(stable), std::string::npos);
  spec.replace(spec.find(stable), stable.size(),
               "Cm = { cos = [0.010, 0.0, 0.002], sin = [0.085] }");
  spec.replace(spec.find("name = \"sitfly-2010\""), std::string("name = \"sitfly-2010\"").size(),
               "name = \"unstable\"");
  write_all(dir / "unstable.synth.toml", spec);
  const fs::path campaign = dir / "unstable";
  const auto s =
      run_sitfly({"synth", (dir / "unstable.synth.toml").string(), "-o", campaign.string()});
  ASSERT_EQ(s.status, 0) << s.err;
  const fs::path out = dir / "out";
  const auto r =
      run_sitfly({"pipeline", campaign.string(), "--montecarlo", "0", "-o", out.string()});
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.out.find("configuration A: FAIL"), std::string::npos) << r.out;
  for (const char* f :
       {"identification/unstable/coefficients.csv", "identification/unstable/A.json",
        "reports/unstable/report.html", "reports/unstable/validation/A/validation.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const Json v = Json::parse(read_all(out / "reports/unstable/validation/A/validation.json"));
  EXPECT_EQ(v.at("verdict"), "fail");
}

TEST_F(OutputCli, UnwritableOutputIsFatalAndPublishesNothing) {
  // Every command that writes, with its output below a regular file (the directory
  // cannot be created): exit 1, one line naming the path, and nothing published (the
  // file is untouched and nothing else appears). The commands run their work first
  // (simulate flies, validate validates, pipeline reduces): the failure is at the write.
  TempDir dir("output-bad");
  write_all(dir / "file", "not a directory\n");
  const std::string below = (dir / "file" / "sub").string();
  const fs::path bundled = cli_test::source_dir() / "identification" / "sitfly-2010";
  const std::string campaign = (cli_test::source_dir() / "tunnel_data" / "sitfly-2010").string();
  const std::string spec =
      (cli_test::source_dir() / "tunnel_data" / "sitfly-2010.synth.toml").string();
  const std::vector<std::vector<std::string>> commands = {
      {"synth", spec, "-o", below},
      {"reduce", campaign, "-o", below},
      {"identify", (bundled / "coefficients.csv").string(), "-o", below},
      {"export", kModel, "--format", "csv", "-o", below + "/A.csv"},
      {"export", kModel, "--format", "jsbsim-aircraft", "-o", below},
      {"body", "--output", below + "/body.json"},
      {"simulate", "-m", kModel, "--max-time", "1", "-o", below},
      {"validate", "--model", kModel, "--altitude", "1000", "-o", below},
      {"log", (cli_test::source_dir() / "tests/data/flysight/fs1/test-data-00.CSV").string(), "-o",
       below},
      {"report", bundled.string(), "-o", below},
      {"pipeline", campaign, "--montecarlo", "0", "-o", below},
  };
  std::set<std::string> covered;
  for (const auto& args : commands) {
    SCOPED_TRACE(args[0]);
    covered.insert(args[0]);
    const auto r = run_sitfly(args);
    SITFLY_EXPECT_FATAL(r, args[0], (dir / "file").string());
    EXPECT_NE(r.err.find(": cannot create directory: "), std::string::npos) << r.err;
    EXPECT_EQ(read_all(dir / "file"), "not a directory\n");
    EXPECT_EQ(file_count(dir.path()), 1);
  }
  EXPECT_EQ(covered, std::set<std::string>(kCommands.begin(), kCommands.end()));
}

TEST_F(SynthCli, MissingOrMalformedSpecIsFatalAndWritesNothing) {
  TempDir dir("synth-bad");
  const fs::path out = dir / "campaign";
  SITFLY_EXPECT_FATAL(run_sitfly({"synth", (dir / "nope.toml").string(), "-o", out.string()}),
                      "synth", (dir / "nope.toml").string() + ": cannot open file");
  write_all(dir / "bad.toml", "seed = \n");
  SITFLY_EXPECT_FATAL(run_sitfly({"synth", (dir / "bad.toml").string(), "-o", out.string()}),
                      "synth", (dir / "bad.toml").string() + ":1:");
  write_all(dir / "bad.toml", "sede = 3\n");
  SITFLY_EXPECT_FATAL(run_sitfly({"synth", (dir / "bad.toml").string(), "-o", out.string()}),
                      "synth", "sede");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace sitfly
