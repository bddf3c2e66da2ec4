// The flight options declared once (cli/flight_options.hpp) through the binary: every
// command that flies takes simulate's options and they reach what it flies (validate's
// Monte Carlo draws included); one vocabulary (-o/--output, --step's default, the
// stature's default, --mode, --wind by name, dopri5, lists in sweep).
#include <gtest/gtest.h>

#include <cmath>

#include "../cli/cli_run.hpp"
#include "common/csv_table.hpp"
#include "common/json.hpp"

namespace sitfly::validation {
namespace {

using cli_test::run_sitfly;
using cli_test::TempDir;
namespace fs = std::filesystem;

const fs::path kModelDir = cli_test::source_dir() / "identification" / "sitfly-2010";
const std::string kModel = (kModelDir / "A.json").string();
const std::string kPoses = (cli_test::source_dir() / "data" / "poses").string();

Json read_json(const fs::path& p) {
  return Json::parse(cli_test::read_all(p));
}

/// The mean of `name` in montecarlo.json.
double montecarlo_mean(const Json& j, const std::string& name) {
  for (const auto& m : j.at("metrics")) {
    if (m.at("name") == name) {
      return m.at("mean").get<double>();
    }
  }
  ADD_FAILURE() << "no metric " << name;
  return NAN;
}

/// validate --montecarlo 8 --inputs fit with `extra`; returns (validation.json,
/// montecarlo.json).
std::pair<Json, Json> validate_with(const TempDir& dir, const std::string& name,
                                    const std::vector<std::string>& extra) {
  const fs::path out = dir / name;
  std::vector<std::string> args = {
      "validate", "--model", kModel,    "--pose-dir",       kPoses,     "--montecarlo", "8",
      "--inputs", "fit",     "--quiet", "--no-check-table", "--output", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_sitfly(args);
  EXPECT_TRUE(r.status == 0 || r.status == 4) << r.err << r.out;  // 4: a check failed
  return {read_json(out / "validation.json"), read_json(out / "montecarlo.json")};
}

// The issue's case: the de Leva segment table moves the paper case's drift from 234 to
// 240 m; the Monte Carlo's mean drift (fit-only draws around the same jumper) moves with
// it by the same amount, so the draws fly the table given.
TEST(FlightOptionsCli, SegmentTableReachesTheMonteCarloDrawsAsTheSingleFlight) {
  const TempDir dir("flight-options-table");
  const auto [paper_v, paper_mc] = validate_with(dir, "paper", {});
  const auto [leva_v, leva_mc] = validate_with(dir, "leva", {"--table", "de-leva"});
  const double single = leva_v.at("longitudinal_simulation").at("drift_m").get<double>() -
                        paper_v.at("longitudinal_simulation").at("drift_m").get<double>();
  const double mean = montecarlo_mean(leva_mc, "drift") - montecarlo_mean(paper_mc, "drift");
  EXPECT_GT(single, 4.0);  // 233.7 -> 240.3 m (measured)
  EXPECT_NEAR(mean, single, 0.1 * single);
  EXPECT_EQ(leva_v.at("provenance").at("flight").at("segment_table"), "de-leva");
  EXPECT_FALSE(paper_v.at("provenance").at("flight").contains("segment_table"));
}

// Other flight options of simulate reach validate's draws too: a 20 kg rig (the same
// exit mass, the centre of mass moved to the back: 234 -> 270 m, measured) and an
// explicit pitch damping (234 -> 200 m) move the draws' mean drift as they move the
// single flight's, and the provenance of both outputs names them.
TEST(FlightOptionsCli, RigMassAndDerivativeOverridesReachTheMonteCarloDraws) {
  const TempDir dir("flight-options-rig");
  const auto [base_v, base_mc] = validate_with(dir, "base", {});
  for (const auto& [extra, key] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--rig-mass", "20"}, "rig_mass_kg"}, {{"--Cmq", "-40"}, "derivatives"}}) {
    SCOPED_TRACE(extra.front());
    const auto [v, mc] = validate_with(dir, extra.front().substr(2), extra);
    const double single = v.at("longitudinal_simulation").at("drift_m").get<double>() -
                          base_v.at("longitudinal_simulation").at("drift_m").get<double>();
    const double mean = montecarlo_mean(mc, "drift") - montecarlo_mean(base_mc, "drift");
    EXPECT_GT(std::abs(single), 10.0);
    EXPECT_NEAR(mean, single, 0.1 * std::abs(single));
    EXPECT_TRUE(v.at("provenance").at("flight").contains(key));
    EXPECT_TRUE(mc.at("provenance").at("flight").contains(key));
  }
}

// Over the round rotating Earth (where no vertical plane holds the motion) validate and
// its draws fly the full 6-DOF with J2 gravity, the default of that Earth.
TEST(FlightOptionsCli, ValidateFliesTheRoundEarth) {
  const TempDir dir("flight-options-earth");
  const auto [v, mc] =
      validate_with(dir, "round", {"--earth", "wgs84-rotating", "--latitude", "47"});
  const Json& flight = v.at("provenance").at("flight");
  EXPECT_EQ(flight.at("earth"), "wgs84-rotating");
  EXPECT_EQ(v.at("numerics").at("mode"), "6dof");
  EXPECT_GT(montecarlo_mean(mc, "drift"), 100.0);
  const auto r = run_sitfly({"validate", "--model", kModel, "--earth", "wgs84-rotating", "--mode",
                             "longitudinal", "-o", (dir / "bad").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--mode longitudinal needs --earth flat"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

// One vocabulary: --mode (not --longitudinal), dopri5 wherever the integrators are,
// --step 0.002 s by default in every command that integrates, -o and --output.
TEST(FlightOptionsCli, OneVocabularyAcrossCommands) {
  const TempDir dir("flight-options-vocabulary");
  const auto [v, mc] =
      validate_with(dir, "plane", {"--mode", "longitudinal", "--integrator", "dopri5"});
  EXPECT_EQ(v.at("numerics").at("mode"), "longitudinal");
  EXPECT_EQ(v.at("numerics").at("integrator"), "dormand-prince");
  for (const std::string command : {"simulate", "validate", "sweep", "pipeline"}) {
    SCOPED_TRACE(command);
    const auto help = run_sitfly({command, "--help"});
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("--step arg (=0.002)"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("-o [ --output ] arg"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--table arg (=paper)"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("--earth arg (=flat)"), std::string::npos) << help.out;
    EXPECT_EQ(help.out.find("--longitudinal "), std::string::npos) << help.out;
  }
  const auto report = run_sitfly({"report", "--help"});
  EXPECT_NE(report.out.find("-o [ --output ] arg"), std::string::npos) << report.out;
  const auto r =
      run_sitfly({"validate", "--model", kModel, "--longitudinal", "-o", (dir / "old").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("unrecognised option '--longitudinal'"), std::string::npos) << r.err;
}

// The default stature is the model's full_scale_length_m in every command that flies: a
// model of a 1.8 m jumper is flown at 1.8 m by simulate, validate and sweep alike.
TEST(FlightOptionsCli, DefaultStatureIsTheModelsFullScaleLengthEverywhere) {
  const TempDir dir("flight-options-stature");
  std::string text = cli_test::read_all(kModel);
  const std::string from = "\"full_scale_length_m\": 1.7";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "\"full_scale_length_m\": 1.8");
  const fs::path model = dir / "A.json";
  cli_test::write_all(model, text);
  const std::string m = model.string();
  ASSERT_EQ(run_sitfly({"simulate", "-m", m, "--pose-dir", kPoses, "--altitude", "600", "-o",
                        (dir / "sim").string()})
                .status,
            0);
  EXPECT_EQ(read_json(dir / "sim" / "summary.json").at("scenario").at("stature_m"), 1.8);
  const auto v = run_sitfly({"validate", "-m", m, "--pose-dir", kPoses, "--altitude", "600",
                             "--no-check-table", "-o", (dir / "val").string()});
  EXPECT_NE(v.status, 1) << v.err;
  EXPECT_EQ(read_json(dir / "val" / "validation.json").at("jumper").at("stature_m"), 1.8);
  ASSERT_EQ(run_sitfly({"sweep", "-m", m, "--pose-dir", kPoses, "--altitude", "600", "--quiet",
                        "-o", (dir / "sweep").string()})
                .status,
            0);
  EXPECT_EQ(read_json(dir / "sweep" / "sweep.json").at("statures_m"), Json::array({1.8}));
}

// --wind NAME is the bundled profile of that name (as --pose NAME is a bundled pose); an
// unknown name is refused with the names there are.
TEST(FlightOptionsCli, WindByNameIsTheBundledProfile) {
  const TempDir dir("flight-options-wind");
  const fs::path file = cli_test::source_dir() / "data" / "winds" / "westerly-10mps.csv";
  for (const auto& [name, wind] : std::vector<std::pair<std::string, std::string>>{
           {"by-name", "westerly-10mps"}, {"by-file", file.string()}}) {
    ASSERT_EQ(run_sitfly({"simulate", "-m", kModel, "--pose-dir", kPoses, "--altitude", "600",
                          "--wind", wind, "-o", (dir / name).string()})
                  .status,
              0);
  }
  EXPECT_EQ(cli_test::read_all(dir / "by-name" / "trajectory.csv"),
            cli_test::read_all(dir / "by-file" / "trajectory.csv"));
  const auto r =
      run_sitfly({"simulate", "-m", kModel, "--wind", "hurricane", "-o", (dir / "bad").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(cli_test::line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("no wind profile 'hurricane' (available: calm, shear-profile, "
                       "westerly-10mps)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

// sweep --mass and --height take lists of values and ranges, in the order given.
TEST(FlightOptionsCli, SweepTakesListsAsWellAsRanges) {
  const TempDir dir("flight-options-sweep-list");
  const fs::path out = dir / "out";
  const auto r =
      run_sitfly({"sweep", "-m", kModel, "--pose-dir", kPoses, "--mass", "60,80:100:20", "--height",
                  "1.6,1.8", "--altitude", "600", "--quiet", "--output", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = read_json(out / "sweep.json");
  EXPECT_EQ(j.at("masses_kg"), Json::array({60.0, 80.0, 100.0}));
  EXPECT_EQ(j.at("statures_m"), Json::array({1.6, 1.8}));
  EXPECT_EQ(j.at("points").size(), 6U);
}

// A Monte Carlo draws a fixed pose: with a pose schedule it is refused before any flight.
TEST(FlightOptionsCli, MonteCarloWithAPoseScheduleIsRefused) {
  const TempDir dir("flight-options-schedule");
  const fs::path schedule = dir / "sit.toml";
  cli_test::write_all(schedule, "name = \"sit\"\n[[keyframe]]\ntime_s = 0\npose = \"sitfly-a\"\n");
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"validate", "-m", kModel, "--pose-dir", kPoses, "--pose-schedule",
                             schedule.string(), "--montecarlo", "4", "-o", out.string()});
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(cli_test::line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("the Monte Carlo draws a fixed pose; a pose schedule is not drawn"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));  // refused before validate's own outputs
}

// The README's table of the flight options follows `sitfly simulate --help`: every option
// it lists is there, with the default the table gives ("—" and "required": none).
TEST(FlightOptionsCli, ReadmeFlightOptionTableFollowsHelp) {
  const std::string readme = cli_test::read_all(cli_test::source_dir() / "README.md");
  const auto start = readme.find("### Flight options");
  ASSERT_NE(start, std::string::npos);
  const auto end = readme.find("\n#", start + 1);
  const std::string section = readme.substr(start, end - start);
  const auto help = run_sitfly({"simulate", "--help"});
  ASSERT_EQ(help.status, 0);
  int checked_options = 0;
  std::size_t line_start = 0;
  while (line_start < section.size()) {
    const std::size_t line_end = section.find('\n', line_start);
    const std::string line = section.substr(line_start, line_end - line_start);
    line_start = line_end == std::string::npos ? section.size() : line_end + 1;
    if (line.rfind("| `--", 0) != 0) {
      continue;
    }
    const std::size_t bar = line.find(" | ", 2);
    const std::size_t bar2 = line.find(" | ", bar + 3);
    const std::string names = line.substr(2, bar - 2);
    const std::string def = line.substr(bar + 3, bar2 - bar - 3);
    for (std::size_t at = names.find("`--"); at != std::string::npos;
         at = names.find("`--", at + 1)) {
      const std::string option = names.substr(at + 1, names.find('`', at + 1) - at - 1);
      SCOPED_TRACE(option);
      // "  --mass arg (=70)" or, with a short name, "  -m [ --model ] arg".
      std::size_t h = help.out.find(option + " arg");
      std::size_t after = h + option.size() + 4;
      if (h == std::string::npos) {
        h = help.out.find(option + " ] arg");
        after = h + option.size() + 6;
      }
      ASSERT_NE(h, std::string::npos) << "not in simulate --help";
      const bool has_default = help.out.compare(after, 3, " (=") == 0;
      if (def == "—" || def == "required") {
        EXPECT_FALSE(has_default) << help.out.substr(h, 60);
      } else {
        EXPECT_EQ(help.out.substr(after, def.size() + 4), " (=" + def + ")");
      }
      ++checked_options;
    }
  }
  EXPECT_GE(checked_options, 30);
}

}  // namespace
}  // namespace sitfly::validation
