// Spec reading: the bundled spec as the issue asks for it, and one-line errors naming
// the file, line and key.
#include <string>

#include <gtest/gtest.h>

#include "common/csv_table.hpp"
#include "common/error.hpp"
#include "synth/spec.hpp"

namespace sitfly::synth {
namespace {

const char* const kBundled = SITFLY_SOURCE_DIR "/tunnel_data/sitfly-2010.synth.toml";
const char* const kRoundTrip = SITFLY_SOURCE_DIR "/tests/synth/roundtrip.synth.toml";

TEST(Spec, BundledSpecIsThePapersTest) {
  const Spec s = read_spec(kBundled);
  EXPECT_EQ(s.name, "sitfly-2010");
  EXPECT_TRUE(s.facility.closed);
  EXPECT_DOUBLE_EQ(s.model.reference_area_m2, 0.25);
  EXPECT_DOUBLE_EQ(s.model.reference_length_m, 0.5);
  EXPECT_DOUBLE_EQ(s.facility.q_Pa, 980.0);
  ASSERT_EQ(s.configurations.size(), 3U);
  const char* const ids[] = {"A", "B", "C"};
  const char* const poses[] = {"sitfly-a", "sitfly-b", "sitfly-c"};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(s.configurations[i].id, ids[i]);
    EXPECT_EQ(s.configurations[i].pose, poses[i]);
  }
  int tares = 0;
  int wind_runs_of_a = 0;
  for (const auto& r : s.runs) {
    ASSERT_FALSE(r.alpha_deg.empty());
    EXPECT_LE(r.alpha_deg.front(), -30.0) << r.id;
    EXPECT_GE(r.alpha_deg.back(), 40.0) << r.id;
    EXPECT_EQ(r.alpha_deg.size(), 15U) << r.id;  // 5 deg steps
    EXPECT_EQ(r.alpha_deg[13], 35.0);
    tares += r.kind == RunKind::kTare ? 1 : 0;
    wind_runs_of_a += (r.kind == RunKind::kWind && r.configuration == "A") ? 1 : 0;
  }
  EXPECT_EQ(tares, 3);
  EXPECT_EQ(wind_runs_of_a, 2);  // a repeat run
  EXPECT_EQ(s.runs[0].file, "runs/A_tare.csv");
  EXPECT_FALSE(s.model.p_RoMrc_B_m.isZero());
}

/// The error message of parsing `text`, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    (void)parse_spec(text, "bad.synth.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(Spec, RoundTripSpecParses) {
  EXPECT_EQ(error_of(read_text_file(kRoundTrip)), "");
}

TEST(Spec, UnknownKeyNamesFileLineAndKey) {
  const std::string base = read_text_file(kRoundTrip);
  const std::string msg = error_of(replaced(base, "width_m = 1.2", "widht_m = 1.2"));
  EXPECT_NE(msg.find("bad.synth.toml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("facility.widht_m: unknown key"), std::string::npos) << msg;
}

TEST(Spec, RulesBrokenAreNamed) {
  const std::string base = read_text_file(kRoundTrip);
  EXPECT_NE(error_of(replaced(base, "format = \"sitfly-synth/1\"", "format = \"x\""))
                .find("format: must be \"sitfly-synth/1\""),
            std::string::npos);
  EXPECT_NE(error_of(replaced(base, "height_m = 1.2", "diameter_m = 1.2"))
                .find("give either width_m and height_m or diameter_m"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(base, "tare = \"R-tare\"", "tare = \"R-1\""))
                .find("run 'R-1': tare 'R-1' must be a tare run"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(base, "axes = \"body\"", "axes = \"sting\""))
                .find("balance.axes: must be \"body\" or \"tunnel\""),
            std::string::npos);
  EXPECT_NE(error_of(replaced(base, "[0.60, -0.45, 83.30, 0.25, -0.15, 0.40]",
                              "[0.30, 0.20, -0.35, 100.0, 99.2, 0.55]"))
                .find("balance.linear: must be an invertible"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(base, "calibration_error_rel = [", "calibration_error_rel = [1, "))
                .find("balance.calibration_error_rel: must have 6 numbers"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(base, "step = 5.0", "step = -5.0"))
                .find("run[2].alpha_deg.step: must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(base, "Cx = { cos", "Cq = { cos"))
                .find("configuration[0].truth.Cq: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("format = ").find("bad.synth.toml:1:"), std::string::npos);
}

}  // namespace
}  // namespace sitfly::synth
