// The FlySight reader on the real logs and on every robustness case of the format.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "atmosphere/atmosphere.hpp"
#include "jumplog/reader.hpp"
#include "jumplog_data.hpp"

namespace sitfly::jumplog {
namespace {

using jumplog_test::fs1;
using jumplog_test::fs2_dir;

const std::string kFs1Header =
    "time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,heading,cAcc,gpsFix,numSV\n"
    ",(deg),(deg),(m),(m/s),(m/s),(m/s),(m),(m),(m/s),(deg),(deg),,\n";

std::string fs1_row(const std::string& time, double hmsl, double vd, int fix = 3, int sv = 9,
                    double hacc = 5.0, double sacc = 0.5) {
  return time + ",41.4,-88.79," + std::to_string(hmsl) + ",1.0,2.0," + std::to_string(vd) + "," +
         std::to_string(hacc) + ",6.0," + std::to_string(sacc) + ",0,1," + std::to_string(fix) +
         "," + std::to_string(sv) + "\n";
}

bool has_rule(const Track& t, const std::string& rule, long line = -1) {
  for (const auto& d : t.diagnostics) {
    if (d.rule == rule && (line < 0 || d.line == line)) {
      return true;
    }
  }
  return false;
}

TEST(FlySightReader, ReadsTheFullFlySight1Jump) {
  const Track t = read_track(fs1("test-data-00.CSV"));
  EXPECT_EQ(t.format, Format::kFlySight1);
  EXPECT_EQ(t.samples.size(), 20352U);  // 20354 lines - header - units
  EXPECT_EQ(t.start_time_utc, "2023-08-20T18:09:05.80Z");
  EXPECT_EQ(t.samples.front().line, 3);
  EXPECT_DOUBLE_EQ(t.samples.front().t_s, 0.0);
  EXPECT_NEAR(t.samples[1].t_s, 0.2, 1e-9);
  EXPECT_DOUBLE_EQ(t.samples[1].hmsl_m, 16.766);
  EXPECT_DOUBLE_EQ(t.samples[1].v_W_mps.z(), -0.08);
  EXPECT_EQ(t.samples[1].satellites, 7);
  double peak = 0.0;
  for (const auto& s : t.samples) {
    peak = std::max(peak, s.v_W_mps.z());
  }
  EXPECT_NEAR(peak, 124.6, 0.05);  // the README's peak velD
  ASSERT_EQ(t.inputs.size(), 1U);
  EXPECT_EQ(t.inputs[0].sha256.size(), 64U);
  EXPECT_TRUE(t.baro.empty());
  // The first row (5 satellites, hAcc 149 m, sAcc 12.75 m/s) is flagged, not dropped.
  EXPECT_FALSE(t.samples.front().usable());
  EXPECT_TRUE((t.samples.front().flags & kPoorSpeed) != 0);
  EXPECT_TRUE(has_rule(t, "poor_speed_accuracy", 3));
}

TEST(FlySightReader, CrCrLfLineEndsAreRead) {
  const Track t = read_track(fs1("test-data-04-DOS-CRLF.CSV"));
  ASSERT_EQ(t.samples.size(), 8U);
  EXPECT_DOUBLE_EQ(t.samples.back().v_W_mps.z(), 0.03);
  EXPECT_EQ(t.samples.back().satellites, 4);
  // The only remark: a real 0.8 s gap (12:49:38.4 to 39.2) in a 0.2 s log.
  ASSERT_EQ(t.diagnostics.size(), 1U);
  EXPECT_EQ(t.diagnostics[0].rule, "time_gap");
  EXPECT_EQ(t.diagnostics[0].line, 5);
}

TEST(FlySightReader, BrokenHeaderIsRefusedNamingFileLineAndRule) {
  try {
    read_track(fs1("test-data-03.CSV"));
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test-data-03.CSV:1: not a FlySight track"), std::string::npos) << m;
    EXPECT_NE(m.find("lacks column(s) 'time'"), std::string::npos) << m;
  }
}

TEST(FlySightReader, FileThatIsNotATrackIsRefused) {
  try {
    read_track(fs2_dir() / "BAD_CSV_FILE.CSV");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("BAD_CSV_FILE.CSV:1: not a FlySight track: the first line is neither"),
              std::string::npos)
        << m;
  }
  EXPECT_THROW(parse_track("", "empty.csv", {}), Error);
  EXPECT_THROW(parse_track("$FLYS,1\n$DATA\n", "nocol.csv", {}), Error);
  EXPECT_THROW(parse_track(kFs1Header, "header-only.csv", {}), Error);
}

TEST(FlySightReader, FlySight2TrackWithItsSensorFile) {
  const Track t = read_track(fs2_dir() / "TRACK.CSV");
  EXPECT_EQ(t.format, Format::kFlySight2);
  EXPECT_EQ(t.samples.size(), 16022U);
  EXPECT_EQ(t.start_time_utc, "2024-09-17T18:56:32.200Z");
  EXPECT_EQ(t.samples.front().line, 8);
  ASSERT_EQ(t.inputs.size(), 2U);
  EXPECT_NE(t.inputs[1].path.find("SENSOR.CSV"), std::string::npos);
  ASSERT_GT(t.baro.size(), 20000U);
  // The barometer on the GNSS time axis through $TIME: under canopy (below 15 m/s,
  // 1775-1870 s, where the airflow hardly disturbs it) the pressure altitude follows
  // hMSL, so log(p_BARO / p_1976(hMSL)) stays near constant: sd 0.0011 (9 m) here, 0.0023
  // with the barometer shifted by the 18 leap seconds.
  const atmosphere::Us1976 air;
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  std::size_t b = 0;
  for (const auto& s : t.samples) {
    if (!s.usable() || s.t_s < 1775.0 || s.t_s > 1870.0 || s.satellites < 6 || s.vacc_m > 10.0) {
      continue;
    }
    while (b + 1 < t.baro.size() && t.baro[b + 1].t_s < s.t_s) {
      ++b;
    }
    const double r = std::log(t.baro[b].pressure_Pa / air.at(s.hmsl_m).pressure_Pa);
    sum += r;
    sum2 += r * r;
    ++n;
  }
  ASSERT_GT(n, 500);
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(std::abs(mean), 0.03) << mean;
  EXPECT_LT(sd, 0.0016) << sd;
}

TEST(FlySightReader, WithoutTheSensorFileThereIsNoBarometer) {
  ReadOptions o;
  o.read_sensor = false;
  const Track t = read_track(fs2_dir() / "TRACK.CSV", o);
  EXPECT_TRUE(t.baro.empty());
  EXPECT_EQ(t.inputs.size(), 1U);
}

TEST(FlySightReader, SpreadsheetResaveQuotesAndTrailingCommas) {
  const std::string text =
      "\"time\",\"lat\",\"lon\",\"hMSL\",\"velN\",\"velE\",\"velD\",\"hAcc\",\"vAcc\","
      "\"sAcc\",\"heading\",\"cAcc\",\"gpsFix\",\"numSV\",,\r\n"
      ",(deg),(deg),(m),(m/s),(m/s),(m/s),(m),(m),(m/s),(deg),(deg),,,,\r\n"
      "\"2024-05-10T17:27:44.30Z\",37.8,-121.6,3.955,-0.01,1.36,0.66,7.1,6.6,0.95,90,35,3,9,,\r\n"
      "2024-05-10 17:27:44.40,37.8,-121.6,3.641,-0.06,0.79,0.38,7.2,7.0,0.43,92,29,3,9,,\r\n";
  const Track t = parse_track(text, "resaved.csv", {});
  ASSERT_EQ(t.samples.size(), 2U);
  EXPECT_NEAR(t.samples[1].t_s, 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(t.samples[1].hmsl_m, 3.641);
  EXPECT_TRUE(t.diagnostics.empty());
}

TEST(FlySightReader, FlySight2HeadersWithoutTheirDollar) {
  const std::string text =
      "FLYS,1\nVAR,FIRMWARE_VER,x\nCOL,GNSS,time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,"
      "numSV\nUNIT,GNSS,,deg,deg,m,m/s,m/s,m/s,m,m,m/s,\nDATA\n"
      "GNSS,2024-09-17T18:56:34.400Z,41.4,-88.79,183.347,-0.075,0.045,0.060,13.56,14.08,0.58,16\n"
      "$GNSS,2024-09-17T18:56:34.500Z,41.4,-88.79,183.3,-0.07,0.04,0.06,13.5,14.0,0.57,16\n";
  const Track t = parse_track(text, "nodollar.csv", {});
  EXPECT_EQ(t.format, Format::kFlySight2);
  ASSERT_EQ(t.samples.size(), 2U);
  EXPECT_EQ(t.samples[0].satellites, 16);
  EXPECT_EQ(t.samples[0].gps_fix, 3);
}

TEST(FlySightReader, RepeatedHeaderBlocksAreReadOn) {
  std::string text = kFs1Header + fs1_row("2024-01-01T10:00:00.00Z", 3000, 1) +
                     fs1_row("2024-01-01T10:00:00.20Z", 3000, 1) + kFs1Header +
                     fs1_row("2024-01-01T10:00:00.40Z", 3000, 1);
  const Track t = parse_track(text, "twice.csv", {});
  EXPECT_EQ(t.samples.size(), 3U);
  EXPECT_TRUE(has_rule(t, "repeated_header", 5));
  const std::string fs2 =
      "$FLYS,1\n$COL,GNSS,time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,numSV\n$DATA\n"
      "$GNSS,2024-09-17T18:56:34.400Z,41.4,-88.79,183,0,0,0,13,14,0.5,16\n"
      "$FLYS,1\n$COL,GNSS,time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,numSV\n$DATA\n"
      "$GNSS,2024-09-17T18:56:34.500Z,41.4,-88.79,183,0,0,0,13,14,0.5,16\n";
  const Track t2 = parse_track(fs2, "twice2.csv", {});
  EXPECT_EQ(t2.samples.size(), 2U);
  EXPECT_TRUE(has_rule(t2, "repeated_header", 5));
}

TEST(FlySightReader, RowsWithoutAGoodFixAreFlaggedNotDropped) {
  std::string text = kFs1Header;
  text += fs1_row("2024-01-01T10:00:00.00Z", 3000, 1, 2);             // line 3: gpsFix 2
  text += fs1_row("2024-01-01T10:00:00.20Z", 3000, 1, 3, 3);          // 4: 3 satellites
  text += fs1_row("2024-01-01T10:00:00.40Z", 3000, 1, 3, 9, 80.0);    // 5: hAcc 80 m
  text += fs1_row("2024-01-01T10:00:00.60Z", 3000, 1, 3, 9, 5, 4.0);  // 6: sAcc 4 m/s
  text += fs1_row("2024-01-01T10:00:00.80Z", 3000, 1);                // 7: good
  const Track t = parse_track(text, "fix.csv", {});
  ASSERT_EQ(t.samples.size(), 5U);
  EXPECT_EQ(t.samples[0].flags, kNoFix);
  EXPECT_EQ(t.samples[1].flags, kFewSatellites);
  EXPECT_EQ(t.samples[2].flags, kPoorPosition);
  EXPECT_EQ(t.samples[3].flags, kPoorSpeed);
  EXPECT_TRUE(t.samples[4].usable());
  EXPECT_TRUE(has_rule(t, "no_fix", 3));
  EXPECT_TRUE(has_rule(t, "few_satellites", 4));
  EXPECT_TRUE(has_rule(t, "poor_position_accuracy", 5));
  EXPECT_TRUE(has_rule(t, "poor_speed_accuracy", 6));
  EXPECT_EQ(flag_names(kNoFix | kPoorSpeed), "no_fix|poor_speed_accuracy");
}

TEST(FlySightReader, GapsAndDuplicateOrBackwardTimes) {
  std::string text = kFs1Header;
  for (int i = 0; i < 10; ++i) {
    text += fs1_row(
        "2024-01-01T10:00:0" + std::to_string(i / 5) + "." + std::to_string(i % 5 * 2) + "0Z", 3000,
        1);
  }
  text += fs1_row("2024-01-01T10:00:01.80Z", 3000, 1);  // line 13: duplicate time
  text += fs1_row("2024-01-01T10:00:01.00Z", 3000, 1);  // 14: backwards
  text += fs1_row("2024-01-01T10:00:05.00Z", 3000, 1);  // 15: after a 3.2 s gap
  const Track t = parse_track(text, "gaps.csv", {});
  ASSERT_EQ(t.samples.size(), 13U);
  EXPECT_EQ(t.samples[10].flags, kDuplicateTime);
  EXPECT_EQ(t.samples[11].flags, kTimeBackwards);
  EXPECT_EQ(t.samples[12].flags, kAfterGap);
  EXPECT_TRUE(t.samples[12].usable());
  EXPECT_TRUE(has_rule(t, "duplicate_time", 13));
  EXPECT_TRUE(has_rule(t, "time_backwards", 14));
  EXPECT_TRUE(has_rule(t, "time_gap", 15));
}

TEST(FlySightReader, LastLineCutMidWriteIsReportedAndNotUsed) {
  std::string text = kFs1Header + fs1_row("2024-01-01T10:00:00.00Z", 3000, 1) +
                     fs1_row("2024-01-01T10:00:00.20Z", 3000, 1);
  text += "2024-01-01T10:00:00.40Z,41.4,-88.7";  // no line end, 3 fields
  const Track t = parse_track(text, "cut.csv", {});
  EXPECT_EQ(t.samples.size(), 2U);
  EXPECT_TRUE(has_rule(t, "truncated_line", 5));
  // A cut inside a number of a complete-looking row.
  std::string text2 = kFs1Header + fs1_row("2024-01-01T10:00:00.00Z", 3000, 1);
  text2 += "2024-01-01T10:00:00.20Z,41.4,-88.79,3000,1,2,3,5,6,0.5,0,1,3,";
  const Track t2 = parse_track(text2, "cut2.csv", {});
  EXPECT_EQ(t2.samples.size(), 1U);
  EXPECT_TRUE(has_rule(t2, "truncated_line", 4));
  // A whole last row without its line end is used.
  std::string text3 = kFs1Header + fs1_row("2024-01-01T10:00:00.00Z", 3000, 1);
  text3.pop_back();
  EXPECT_EQ(parse_track(text3, "noeol.csv", {}).samples.size(), 1U);
}

TEST(FlySightReader, BadRowsInTheMiddleAreDiagnosticsAndTheRestIsRead) {
  std::string text = kFs1Header + fs1_row("2024-01-01T10:00:00.00Z", 3000, 1);
  text += "2024-01-01T10:00:00.20Z,41.4,-88.79,abc,1,2,3,5,6,0.5,0,1,3,9\n";  // line 4
  text += "yesterday,41.4,-88.79,3000,1,2,3,5,6,0.5,0,1,3,9\n";               // line 5
  text += "2024-01-01T10:00:00.60Z,41.4\n";                                   // line 6
  text += fs1_row("2024-01-01T10:00:00.80Z", 3000, 1);
  const Track t = parse_track(text, "bad.csv", {});
  EXPECT_EQ(t.samples.size(), 2U);
  EXPECT_TRUE(has_rule(t, "bad_number", 4));
  EXPECT_TRUE(has_rule(t, "bad_time", 5));
  EXPECT_TRUE(has_rule(t, "short_row", 6));
}

TEST(FlySightReader, SensorWithoutTimeRowsLeavesTheBarometerOut) {
  const std::string track =
      "$FLYS,1\n$COL,GNSS,time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,numSV\n$DATA\n"
      "$GNSS,2024-09-17T18:56:34.400Z,41.4,-88.79,183,0,0,0,13,14,0.5,16\n";
  const std::string sensor =
      "$FLYS,1\n$COL,BARO,time,pressure,temperature\n$DATA\n$BARO,100.0,99000,25\n"
      "$BARO,100.1,99001,25\n";
  const Track t = parse_track(track, "t.csv", {}, sensor, "SENSOR.CSV");
  EXPECT_TRUE(t.baro.empty());
  EXPECT_TRUE(has_rule(t, "no_time_sync"));
}

}  // namespace
}  // namespace sitfly::jumplog
