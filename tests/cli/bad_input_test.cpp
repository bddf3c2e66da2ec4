// The bad-input matrix of README.md ("## Bad input"), through the real binary: command-line
// errors of every subcommand, and the fatal input errors of body, simulate, validate,
// report, pipeline and synth. Each case checks the exit status, that stderr is one line
// "sitfly CMD: ..." holding the message, and what was (not) written.
// (reduce's matrix is tests/reduction and docs/reduction.md; identify/export's is
// identify_export_test.cpp.)
#include <gtest/gtest.h>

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
const std::vector<std::string> kCommands = {"synth",    "reduce",   "identify", "export",  "body",
                                            "simulate", "validate", "report",   "pipeline"};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::getenv("SITFLY_EXE") == nullptr) {
      GTEST_SKIP() << "SITFLY_EXE not set (run under ctest)";
    }
  }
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
  EXPECT_NE(r.err.find("usage: sitfly <command> [options]"), std::string::npos) << r.err;
  for (const auto& c : kCommands) {
    EXPECT_NE(r.err.find("  " + c + " "), std::string::npos) << c;
  }
}

TEST_F(CliOptions, UnknownCommandExits2) {
  const auto r = run_sitfly({"fly"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "sitfly: unknown command 'fly' (see sitfly --help)\n");
  EXPECT_TRUE(r.out.empty());
}

TEST_F(CliOptions, HelpAndVersionExit0) {
  EXPECT_EQ(run_sitfly({"--help"}).status, 0);
  const auto v = run_sitfly({"--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("sitfly ", 0), 0U) << v.out;
  for (const auto& c : kCommands) {
    SCOPED_TRACE(c);
    const auto r = run_sitfly({c, "--help"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("usage: sitfly " + c, 0), 0U) << r.out;
    EXPECT_TRUE(r.err.empty()) << r.err;
  }
}

TEST_F(CliOptions, UnknownOptionOfEveryCommand) {
  for (const auto& c : kCommands) {
    SCOPED_TRACE(c);
    const auto r = run_sitfly({c, "--no-such-option", "1"});
    SITFLY_EXPECT_FATAL(r, c, "unrecognised option '--no-such-option' (usage: sitfly " + c);
  }
}

TEST_F(CliOptions, MissingRequiredOptionOfEveryCommand) {
  // Every command but body (all options have defaults) has a required option.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"synth", "the option '--output' is required but missing"},
      {"reduce", "the option '--campaign' is required but missing"},
      {"identify", "the option '--coefficients' is required but missing"},
      {"export", "the option '--format' is required but missing"},
      {"simulate", "the option '--model' is required but missing"},
      {"validate", "the option '--out' is required but missing"},
      {"report", "the option '--identification' is required but missing"},
      {"pipeline", "the option '--campaign' is required but missing"},
  };
  for (const auto& [c, message] : cases) {
    SCOPED_TRACE(c);
    SITFLY_EXPECT_FATAL(run_sitfly({c}), c, message);
  }
  SITFLY_EXPECT_FATAL(run_sitfly({"validate", "-o", "x"}), "validate",
                      "--model is required (unless --merge)");
}

TEST_F(CliOptions, OptionWithoutItsArgument) {
  TempDir dir("opt-noarg");
  const auto r = run_sitfly({"reduce", dir.path().string(), "-o"});
  SITFLY_EXPECT_FATAL(r, "reduce", "the required argument for option '--output' is missing");
  SITFLY_EXPECT_FATAL(run_sitfly({"simulate", "--model"}), "simulate",
                      "the required argument for option '--model' is missing");
}

TEST_F(CliOptions, OptionValueOfTheWrongType) {
  TempDir dir("opt-type");
  const std::string out = (dir / "out").string();
  SITFLY_EXPECT_FATAL(run_sitfly({"simulate", "-m", kModel, "--mass", "heavy", "-o", out}),
                      "simulate", "the argument ('heavy') for option '--mass' is invalid");
  SITFLY_EXPECT_FATAL(run_sitfly({"validate", "--model", kModel, "--montecarlo", "1.5", "-o", out}),
                      "validate", "the argument ('1.5') for option '--montecarlo' is invalid");
  SITFLY_EXPECT_FATAL(run_sitfly({"synth", "spec.toml", "--seed", "abc", "-o", out}), "synth",
                      "the argument ('abc') for option '--seed' is invalid");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliOptions, NegativeValueOfAnUnsignedOptionIsRefused) {
  // Boost's lexical_cast would wrap "-1" to 2^64 - 1 and the command would run.
  TempDir dir("opt-negative");
  const std::string out = (dir / "out").string();
  SITFLY_EXPECT_FATAL(run_sitfly({"synth", "spec.toml", "--seed", "-1", "-o", out}), "synth",
                      "--seed: '-1' is not a non-negative integer");
  SITFLY_EXPECT_FATAL(run_sitfly({"validate", "--model", kModel, "--seed=-7", "-o", out}),
                      "validate", "--seed: '-7' is not a non-negative integer");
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
                      "jumper: mass must be a positive number, got -3");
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
      {{"--gravity", "flat"}, "--gravity: 'flat' is not inverse-square or constant"},
      {{"--lateral-zero-beta", "maybe"}, "--lateral-zero-beta: 'maybe' is not auto, identified"},
      {{"--table", "nasa"}, "--table: 'nasa' is not paper or de-leva"},
      {{"--schedule", "0:Z"}, "--schedule: configuration 'Z' is not among the --model files"},
      {{"--schedule", "soon"}, "--schedule: 'soon' is not TIME:CONFIGURATION"},
      {{"--altitude", "0"}, "initial altitude 0 m must be above the ground altitude 0 m"},
      {{"--altitude", "90000"}, "geometric altitude 90000 m is outside [-5000, 86000] m"},
      {{"--step", "0"}, "simulation options: 'step_s' must be a positive number (got 0)"},
      {{"--mass", "0"}, "jumper: mass must be a positive number, got 0"},
      {{"--pose", "handstand"}, ": no pose 'handstand' (available: "},
      {{"--wind", (dir / "wind.csv").string()}, (dir / "wind.csv").string() + ": cannot open"},
      {{"--schedule", "5:A,1:A"}, "knot times must be finite and increasing (knot 2)"},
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
      "configuration A: the model names no pose (give --pose)");
  EXPECT_FALSE(fs::exists(out));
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
       "--integrator 'euler': expected rk4 or dormand-prince"},
      {{"--model", kModel, "--shard", "3/2", "--montecarlo", "4"},
       "--shard '3/2': expected i/n with 1 <= i <= n"},
      {{"--model", kModel, "--shard", "1/2"}, "--shard needs --montecarlo N > 0"},
      {{"--model", (dir / "nope.json").string()}, (dir / "nope.json").string() + ": cannot open"},
      {{"--model", kModel, "--check-table", (dir / "t.csv").string()},
       (dir / "t.csv").string() + ": cannot open file"},
      {{"--model", kModel, "--pose", "handstand"}, ": no pose 'handstand' (available: "},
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
  const auto second = table.find('\n') + 1;
  table.replace(second, table.find(',', second) - second, "abc");  // alpha_deg of line 2
  write_all(dir / "A.csv", table);
  const fs::path out = dir / "out";
  SITFLY_EXPECT_FATAL(run_sitfly({"validate", "--model", kModel, "--check-table",
                                  (dir / "A.csv").string(), "-o", out.string()}),
                      "validate", (dir / "A.csv").string() + ":2: alpha_deg or Cx is not a number");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ValidateCli, FailedCheckExits4AndWritesTheVerdict) {
  TempDir dir("validate-fail");
  const fs::path out = dir / "out";
  // A zero speed tolerance: the 6-DOF speeds cannot equal the point-mass prediction exactly.
  const auto r =
      run_sitfly({"validate", "--model", kModel, "--tol-speed", "0", "-o", out.string()});
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.out.find("verdict: FAIL"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL"), r.out.find("verdict: FAIL"));  // a check row failed too
  const Json v = Json::parse(read_all(out / "validation.json"));
  EXPECT_FALSE(v.dump().empty());
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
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

TEST_F(OutputCli, UnwritableOutputIsFatalAndPublishesNothing) {
  TempDir dir("output-bad");
  write_all(dir / "file", "not a directory\n");
  const fs::path json = dir / "file" / "sub" / "body.json";
  const auto r = run_sitfly({"body", "--output", json.string()});
  SITFLY_EXPECT_FATAL(r, "body", ": cannot create directory: ");
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(read_all(dir / "file"), "not a directory\n");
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
