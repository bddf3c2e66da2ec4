// Outside the tested envelope, said, through the binary: the time above the
// Mach limit and outside the identified sideslip range in summary.json and validate's
// validation.json, the bluff-body drag rise, the causes of a sideslip above the
// divergence threshold, and a configuration schedule flown without a pose schedule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "common/json.hpp"

namespace sitfly {
namespace {

using cli_test::read_all;
using cli_test::run_sitfly;
using cli_test::TempDir;
namespace fs = std::filesystem;

const fs::path kIdent = cli_test::source_dir() / "identification" / "sitfly-2010";
const std::string kModel = (kIdent / "A.json").string();
const std::string kWesterly =
    (cli_test::source_dir() / "data" / "winds" / "westerly-10mps.csv").string();

class EnvelopeCli : public ::testing::Test {
 protected:
  void SetUp() override { cli_test::require_binary(); }
};
using ScheduleCli = EnvelopeCli;

std::vector<std::string> rules(const Json& summary) {
  std::vector<std::string> out;
  for (const auto& d : summary.at("diagnostics")) {
    out.push_back(d.at("rule").get<std::string>());
  }
  return out;
}

bool has_rule(const Json& summary, const std::string& rule) {
  const auto r = rules(summary);
  return std::find(r.begin(), r.end(), rule) != r.end();
}

Json simulate_summary(const TempDir& dir, const std::string& tag,
                      const std::vector<std::string>& extra, std::string* out = nullptr) {
  const fs::path o = dir / tag;
  std::vector<std::string> args = {"simulate", "-m", kModel, "-o", o.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_sitfly(args);
  EXPECT_EQ(r.status, 0) << r.err;
  if (out != nullptr) {
    *out = r.out;
  }
  return Json::parse(read_all(o / "summary.json"));
}

TEST_F(EnvelopeCli, StratosphericDropIsFlaggedAboveTheMachLimitAndBluffBodyDragSlowsIt) {
  // The Red Bull Stratos exit altitude (docs/simulation.md compares the peak Mach).
  TempDir dir("envelope-stratos");
  const std::vector<std::string> drop = {"--altitude",        "38969", "--open-altitude", "1500",
                                         "--output-interval", "1"};
  std::string text;
  const Json none = simulate_summary(dir, "none", drop, &text);
  EXPECT_GT(none.at("max_mach").get<double>(), 1.0);
  EXPECT_GT(none.at("time_above_max_mach_s").get<double>(), 10.0);
  EXPECT_EQ(none.at("max_mach_limit").get<double>(), 0.6);
  EXPECT_TRUE(has_rule(none, "above_max_mach"));
  EXPECT_NE(text.find(" s above Mach 0.6 (max Mach "), std::string::npos) << text;
  // The time above the limit is the trajectory's: its 1 s rows above Mach 0.6, to a row at
  // each crossing (the summary integrates every step; the rows sample it).
  {
    std::istringstream rows(read_all(dir / "none" / "trajectory.csv"));
    std::string line;
    std::getline(rows, line);
    const auto mach_column = static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
    ASSERT_EQ(line.substr(line.rfind(',') + 1), "mach");
    double above_s = 0.0;
    while (std::getline(rows, line)) {
      std::size_t at = 0;
      for (std::size_t c = 0; c < mach_column; ++c) {
        at = line.find(',', at) + 1;
      }
      above_s += std::stod(line.substr(at)) > 0.6 ? 1.0 : 0.0;
    }
    EXPECT_NEAR(none.at("time_above_max_mach_s").get<double>(), above_s, 2.0);
  }
  EXPECT_FALSE(none.at("aerodynamics").contains("compressibility"));

  std::vector<std::string> bluff = drop;
  bluff.insert(bluff.end(), {"--compressibility", "bluff-body"});
  const Json rise = simulate_summary(dir, "bluff", bluff);
  EXPECT_EQ(rise.at("aerodynamics").at("compressibility").at("kind"), "bluff-body");
  EXPECT_TRUE(has_rule(rise, "above_max_mach"));
  // More drag above Mach 0.6: a lower peak, a longer fall, still supersonic (K <= 1.86).
  EXPECT_LT(rise.at("max_mach").get<double>(), none.at("max_mach").get<double>() - 0.05);
  EXPECT_GT(rise.at("fall_time_s").get<double>(), none.at("fall_time_s").get<double>());
  EXPECT_GT(rise.at("max_mach").get<double>(), 1.0);

  // A limit above the peak: nothing to report.
  std::vector<std::string> high = drop;
  high.insert(high.end(), {"--max-mach", "2"});
  const Json quiet = simulate_summary(dir, "high", high);
  EXPECT_EQ(quiet.at("time_above_max_mach_s").get<double>(), 0.0);
  EXPECT_FALSE(has_rule(quiet, "above_max_mach"));
}

TEST_F(EnvelopeCli, PaperDropStaysBelowTheMachLimitWhereBluffBodyChangesNothing) {
  TempDir dir("envelope-paper");
  const Json none = simulate_summary(dir, "none", {});
  EXPECT_EQ(none.at("time_above_max_mach_s").get<double>(), 0.0);
  EXPECT_FALSE(has_rule(none, "above_max_mach"));
  simulate_summary(dir, "bluff", {"--compressibility", "bluff-body"});
  // K = 1 up to Mach 0.6: the same flight, byte for byte.
  EXPECT_EQ(read_all(dir / "none" / "trajectory.csv"), read_all(dir / "bluff" / "trajectory.csv"));
  const Json low = simulate_summary(dir, "low", {"--max-mach", "0.1"});
  EXPECT_GT(low.at("time_above_max_mach_s").get<double>(), 20.0);
  EXPECT_TRUE(has_rule(low, "above_max_mach"));
  // Calm and symmetric: the sideslip stays in the measured range.
  EXPECT_EQ(none.at("time_outside_beta_range_s").get<double>(), 0.0);
  EXPECT_FALSE(has_rule(none, "outside_beta_range"));
  EXPECT_FALSE(none.at("lateral_divergence").at("detected").get<bool>());
}

TEST_F(EnvelopeCli, CrosswindReleaseIsOutsideTheBetaRangeAndItsSideslipIsTheInitialCondition) {
  // At rest into a 10 m/s westerly with heading north: beta = -90 deg at t = 0.
  TempDir dir("envelope-crosswind");
  std::string text;
  const Json s = simulate_summary(dir, "wind", {"--wind", kWesterly}, &text);
  const auto& range = s.at("beta_range_deg");
  EXPECT_NEAR(range.at(0).get<double>(), -0.05, 1e-12);
  EXPECT_NEAR(range.at(1).get<double>(), 0.05, 1e-12);
  EXPECT_GT(s.at("time_outside_beta_range_s").get<double>(), 1.0);
  EXPECT_TRUE(has_rule(s, "outside_beta_range"));
  const Json& lat = s.at("lateral_divergence");
  EXPECT_TRUE(lat.at("detected").get<bool>());
  EXPECT_EQ(lat.at("t_s").get<double>(), 0.0);
  EXPECT_EQ(lat.at("cause"), "initial_condition");
  EXPECT_FALSE(lat.at("growth_detected").get<bool>());
  EXPECT_GT(lat.at("settled_t_s").get<double>(), 0.0);
  const std::string statement = lat.at("statement").get<std::string>();
  EXPECT_NE(statement.find("sideslip from the initial condition: |beta| = 90 deg"),
            std::string::npos)
      << statement;
  EXPECT_EQ(statement.find("grew"), std::string::npos) << statement;
  EXPECT_TRUE(has_rule(s, "initial_sideslip"));
  EXPECT_FALSE(has_rule(s, "lateral_divergence"));
  EXPECT_NE(text.find("sideslip from the initial condition"), std::string::npos) << text;
}

TEST_F(EnvelopeCli, GustAfterAQuietFallIsAWindChangeNotAGrowth) {
  // Calm down to 1500 m, then 30 m/s from the west within 10 m: a quiet fall at ~67 m/s
  // hit by a gust that turns the flow by ~24 deg.
  TempDir dir("envelope-gust");
  cli_test::write_all(dir / "gust.csv",
                      "altitude_m,north_mps,east_mps\n2000,0,0\n1500,0,0\n1490,0,30\n0,0,30\n");
  const Json s = simulate_summary(dir, "gust", {"--wind", (dir / "gust.csv").string()});
  const Json& lat = s.at("lateral_divergence");
  EXPECT_TRUE(lat.at("detected").get<bool>());
  EXPECT_EQ(lat.at("cause"), "wind_change");
  EXPECT_FALSE(lat.at("growth_detected").get<bool>());
  EXPECT_GT(lat.at("t_s").get<double>(), 10.0);  // the gust is met near 11.6 s
  EXPECT_TRUE(has_rule(s, "wind_sideslip"));
  EXPECT_FALSE(has_rule(s, "lateral_divergence"));
  EXPECT_NE(lat.at("statement").get<std::string>().find("change of the wind"), std::string::npos);
}

TEST_F(EnvelopeCli, ValidateReportsTheTimesOutsideTheEnvelope) {
  TempDir dir("envelope-validate");
  const fs::path out = dir / "v";
  const auto r =
      run_sitfly({"validate", "--model", kModel, "--max-mach", "0.1", "-o", out.string()});
  ASSERT_TRUE(r.status == 0 || r.status == 4) << r.err;
  const Json v = Json::parse(read_all(out / "validation.json"));
  EXPECT_GT(v.at("simulation").at("time_above_max_mach_s").get<double>(), 20.0);
  EXPECT_EQ(v.at("simulation").at("time_outside_beta_range_s").get<double>(), 0.0);
  EXPECT_EQ(v.at("numerics").at("max_mach_limit").get<double>(), 0.1);
  EXPECT_EQ(v.at("numerics").at("compressibility"), "none");
  EXPECT_NE(v.dump().find("above_max_mach"), std::string::npos);
}

using RateModelCli = EnvelopeCli;

TEST_F(RateModelCli, BodyIsTheDefaultStripTheEstimatesAndAGivenDerivativeOverrides) {
  TempDir dir("rate-model");
  const Json body = simulate_summary(dir, "body", {"--output-interval", "1"});
  const Json& a = body.at("aerodynamics");
  ASSERT_TRUE(a.contains("body_model")) << a.dump();
  EXPECT_EQ(a.at("derivative_source").at("Cmq"), "body model (linearised at trim)");
  EXPECT_EQ(a.at("derivatives_taken_at"), "static trim about the centre of mass");
  EXPECT_TRUE(a.at("body_model").contains("pitch_potential"));
  EXPECT_LT(std::abs(a.at("body_model").at("pitch_potential").at("closure").get<double>()), 1e-9);
  const Json strip =
      simulate_summary(dir, "strip", {"--output-interval", "1", "--rate-model", "strip"});
  const Json& s = strip.at("aerodynamics");
  EXPECT_FALSE(s.contains("body_model"));
  EXPECT_EQ(s.at("derivative_source").at("Cmq"), "default estimate");
  // Different damping, the same static trim and nearly the same steady fall.
  EXPECT_NE(a.at("derivatives").at("Cmq"), s.at("derivatives").at("Cmq"));
  EXPECT_NEAR(body.at("fall_time_s").get<double>(), strip.at("fall_time_s").get<double>(), 0.5);
  const Json given = simulate_summary(dir, "given", {"--output-interval", "1", "--Cmq", "-0.05"});
  EXPECT_EQ(given.at("aerodynamics").at("derivative_source").at("Cmq"), "given");
  EXPECT_EQ(given.at("aerodynamics").at("derivatives").at("Cmq").get<double>(), -0.05);
  EXPECT_TRUE(given.at("aerodynamics").contains("body_model"));

  // Validate flies the same, and says which.
  const fs::path v = dir / "v";
  const auto r =
      run_sitfly({"validate", "--model", kModel, "--rate-model", "strip", "-o", v.string()});
  ASSERT_TRUE(r.status == 0 || r.status == 4) << r.err;
  const Json vj = Json::parse(read_all(v / "validation.json"));
  EXPECT_NE(vj.dump().find("\"rate_model\":\"strip\""), std::string::npos);
}

TEST_F(RateModelCli, PoseScheduleFliesTheEstimatesAndSaysSo) {
  TempDir dir("rate-model-schedule");
  cli_test::write_all(dir / "still.toml",
                      "[[keyframe]]\ntime_s = 0.0\npose = \"sitfly-a\"\n[[keyframe]]\n"
                      "time_s = 10.0\npose = \"sitfly-a\"\n");
  const Json s = simulate_summary(
      dir, "s", {"--output-interval", "1", "--pose-schedule", (dir / "still.toml").string()});
  EXPECT_TRUE(has_rule(s, "rate_model_strip"));
  EXPECT_FALSE(s.at("aerodynamics").contains("body_model"));
}

TEST_F(ScheduleCli, ConfigurationScheduleWithoutAPoseScheduleIsSaid) {
  TempDir dir("schedule-pose");
  const std::string a = kModel;
  const std::string b = (kIdent / "B.json").string();
  std::string text;
  const fs::path o = dir / "blend";
  auto r =
      run_sitfly({"simulate", "-m", a, "-m", b, "--schedule", "0:A,10:A,12:B", "-o", o.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const Json blend = Json::parse(read_all(o / "summary.json"));
  ASSERT_TRUE(has_rule(blend, "schedule_without_pose_schedule"));
  const std::string said = blend.at("diagnostics").at(0).at("message").get<std::string>();
  EXPECT_NE(said.find("A (sitfly-a), B (sitfly-b)"), std::string::npos) << said;
  EXPECT_NE(said.find("the pose sitfly-a throughout"), std::string::npos) << said;
  EXPECT_NE(r.out.find("(schedule_without_pose_schedule)"), std::string::npos) << r.out;

  // The body moves with a pose schedule: nothing to say.
  cli_test::write_all(
      dir / "a-to-b.toml",
      "[[keyframe]]\ntime_s = 10.0\npose = \"sitfly-a\"\n[[keyframe]]\ntime_s = 12.0\n"
      "pose = \"sitfly-b\"\n");
  const fs::path o2 = dir / "moving";
  r = run_sitfly({"simulate", "-m", a, "-m", b, "--schedule", "0:A,10:A,12:B", "--pose-schedule",
                  (dir / "a-to-b.toml").string(), "-o", o2.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(
      has_rule(Json::parse(read_all(o2 / "summary.json")), "schedule_without_pose_schedule"));
  // Two models without a schedule fly the first alone: nothing disagrees.
  const fs::path o3 = dir / "first";
  r = run_sitfly({"simulate", "-m", a, "-m", b, "-o", o3.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(
      has_rule(Json::parse(read_all(o3 / "summary.json")), "schedule_without_pose_schedule"));
}

}  // namespace
}  // namespace sitfly
