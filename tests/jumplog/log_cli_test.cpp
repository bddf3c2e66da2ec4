// `sitfly log` through the binary on every real log of tests/data/flysight (each read,
// or refused as its README says) and on bad command lines.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.hpp"
#include "common/number_format.hpp"
#include "common/sha256.hpp"
#include "jumplog_data.hpp"

namespace sitfly {
namespace {

using cli_test::run_sitfly;
using cli_test::TempDir;
using jumplog_test::fs1;
using jumplog_test::fs2_dir;
namespace fs = std::filesystem;

class LogCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::getenv("SITFLY_EXE") == nullptr) {
      GTEST_SKIP() << "SITFLY_EXE not set (run under ctest)";
    }
  }
};

nlohmann::json read_json(const fs::path& p) {
  return nlohmann::json::parse(cli_test::read_all(p));
}

long lines_of(const fs::path& p) {
  const std::string text = cli_test::read_all(p);
  return std::count(text.begin(), text.end(), '\n');
}

TEST_F(LogCli, FullJumpsAreReadAndAnalysed) {
  struct Case {
    std::string file;
    long rows;
    bool exit_observed;
  };
  const std::vector<Case> cases = {
      {fs1("test-data-00.CSV"), 20352, true},
      {fs1("test-data-07-BAD-ISC.CSV"), 6731, false},
      {(fs2_dir() / "TRACK.CSV").string(), 16022, true},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    TempDir dir("log-full");
    const auto r = run_sitfly({"log", c.file, "-o", (dir / "out").string(), "--mass", "85"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("wrote "), std::string::npos);
    EXPECT_EQ(lines_of(dir / "out" / "jump.csv"), c.rows + 1);
    const auto j = read_json(dir / "out" / "jump.json");
    EXPECT_EQ(j["format"], "sitfly-jump/1");
    EXPECT_TRUE(j["jump"].get<bool>());
    EXPECT_EQ(j["exit_observed"].get<bool>(), c.exit_observed);
    EXPECT_GT(j["exit"]["altitude_m"].get<double>(), j["deployment"]["altitude_m"].get<double>());
    EXPECT_GT(j["freefall_time_s"].get<double>(), 5.0);
    ASSERT_TRUE(j["identified"].is_object()) << j["diagnostics"].dump();
    EXPECT_NEAR(j["identified"]["drag_area_m2"].get<double>(),
                85.0 * j["identified"]["drag_area_per_kg_m2pkg"].get<double>(), 1e-12);
    EXPECT_GT(j["identified"]["u_drag_area_m2"].get<double>(), 0.0);
    EXPECT_FALSE(j["identified"]["wind"].empty());
    EXPECT_EQ(j["mass_kg"].get<double>(), 85.0);
    EXPECT_EQ(j["provenance"]["inputs"][0]["sha256"], sha256_hex_of_file(c.file));
  }
}

TEST_F(LogCli, RealLogsGiveClimbAndCanopyWindsPhasesAndNoConfidentImpossibleWind) {
  // The shared real logs through the binary: no wind knot above 30 m/s with u below 5 m/s
  // (the freefall's own wind carries the glide ambiguity), the climb's and the canopy's
  // circling winds reported per band, the phases found, and the fit over the steady one.
  // With several logs: each into DIR/jump-<k>, their winds side by side in winds.json.
  TempDir dir("log-winds");
  const std::vector<std::string> logs = {
      fs1("test-data-00.CSV"), (fs2_dir() / "TRACK.CSV").string(), fs1("test-data-07-BAD-ISC.CSV")};
  std::vector<std::string> argv = {"log"};
  argv.insert(argv.end(), logs.begin(), logs.end());
  argv.insert(argv.end(), {"-o", (dir / "out").string(), "--mass", "85"});
  const auto r = run_sitfly(argv);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("m^2 at 85 kg"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("m^2/kg"), std::string::npos) << r.out;
  int determined = 0;
  nlohmann::json determined_band;
  double fs2_climb_start_m = 0.0;
  for (std::size_t k = 0; k < logs.size(); ++k) {
    SCOPED_TRACE(logs[k]);
    const auto j = read_json(dir / "out" / fmt::format("jump-{}", k + 1) / "jump.json");
    ASSERT_TRUE(j["identified"].is_object());
    for (const auto& w : j["identified"]["wind"]) {
      const double speed = std::hypot(w["north_mps"].get<double>(), w["east_mps"].get<double>());
      const double u = std::min(w["u_north_mps"].get<double>(), w["u_east_mps"].get<double>());
      EXPECT_FALSE(speed > 30.0 && u < 5.0) << w.dump();
    }
    ASSERT_EQ(j["circling_wind"].size(), 2U);
    EXPECT_EQ(j["circling_wind"][0]["flight"], "climb");
    EXPECT_EQ(j["circling_wind"][1]["flight"], "canopy");
    if (k == 1 && !j["circling_wind"][0]["bands"].empty()) {
      fs2_climb_start_m = j["circling_wind"][0]["bands"][0]["altitude_lo_m"].get<double>();
    }
    for (const auto& c : j["circling_wind"]) {
      EXPECT_TRUE(c["available"].get<bool>()) << c["statement"];
      for (const auto& b : c["bands"]) {
        EXPECT_LE(b["altitude_lo_m"].get<double>(), b["altitude_hi_m"].get<double>());
        if (b["determined"].get<bool>()) {
          ++determined;
          determined_band = b;
          determined_band["log"] = k;
          determined_band["flight"] = c["flight"];
          EXPECT_GE(b["arc_deg"].get<double>(), 150.0);
          EXPECT_GT(b["u_north_mps"].get<double>(), 0.0);
          EXPECT_LT(std::hypot(b["north_mps"].get<double>(), b["east_mps"].get<double>()), 30.0);
        } else {
          EXPECT_NE(b["statement"].get<std::string>().find("not determined"), std::string::npos)
              << b.dump();
        }
      }
    }
    const auto& phases = j["phases"];
    ASSERT_TRUE(phases.is_object());
    EXPECT_EQ(phases["phases"][0]["kind"], "exit");
    // No climb or canopy wind covers these freefalls: the glide angle is not used and
    // is null, never a 0 that was not measured.
    for (const auto& p : phases["phases"]) {
      EXPECT_TRUE(p["glide_angle_deg"].is_null()) << p.dump();
    }
    // One story: these speed skydives have no steady stretch (the events' constant
    // sea-level speed), and their steady phase, a constant drag area, says it is not a
    // steady fall, the jumper accelerating through it (docs/jumplog.md).
    if (k < 2) {
      EXPECT_TRUE(j["steady"].is_null());
      EXPECT_NE(j["statement"].get<std::string>().find("no steady stretch"), std::string::npos);
      ASSERT_TRUE(phases["found"].get<bool>());
      EXPECT_NE(phases["statement"].get<std::string>().find("not a steady fall"), std::string::npos)
          << phases["statement"];
      for (const auto& p : phases["phases"]) {
        if (p["kind"] == "steady") {
          EXPECT_GT(p["sea_level_vertical_speed_end_mps"].get<double>(),
                    p["sea_level_vertical_speed_start_mps"].get<double>() + 50.0)
              << p.dump();
        }
      }
    }
    if (phases["found"].get<bool>()) {
      for (const auto& p : phases["phases"]) {
        if (p["kind"] == "steady") {
          EXPECT_NEAR(j["identified"]["t_start_s"].get<double>(), p["t_start_s"].get<double>(),
                      1e-9);
          EXPECT_NEAR(j["identified"]["t_end_s"].get<double>(), p["t_end_s"].get<double>(), 1e-9);
        }
        if (p["kind"] == "track_off") {  // not in the steady fit
          EXPECT_GE(p["t_start_s"].get<double>(), j["identified"]["t_end_s"].get<double>());
        }
      }
    }
  }
  // docs/jumplog.md: test-data-00's canopy determines its lowest band (the landing
  // pattern, 337 deg of heading); every other band of the three logs says why not. Its
  // figures as the docs quote them, to their precision: below 521 m, heading through 337
  // deg, airspeed 17.8 m/s, wind (-3.9, 2.5) +- (2.0, 2.1) m/s; the FlySight 2 log's climb
  // starts at 3.76 km.
  EXPECT_EQ(determined, 1);
  ASSERT_TRUE(determined_band.is_object());
  EXPECT_EQ(determined_band["log"], 0);
  EXPECT_EQ(determined_band["flight"], "canopy");
  EXPECT_NEAR(determined_band["altitude_hi_m"].get<double>(), 521.0, 0.5);
  EXPECT_NEAR(determined_band["arc_deg"].get<double>(), 337.0, 0.5);
  EXPECT_NEAR(determined_band["airspeed_mps"].get<double>(), 17.8, 0.05);
  EXPECT_NEAR(determined_band["north_mps"].get<double>(), -3.9, 0.05);
  EXPECT_NEAR(determined_band["east_mps"].get<double>(), 2.5, 0.05);
  EXPECT_NEAR(determined_band["u_north_mps"].get<double>(), 2.0, 0.05);
  EXPECT_NEAR(determined_band["u_east_mps"].get<double>(), 2.1, 0.05);
  EXPECT_NEAR(fs2_climb_start_m, 3760.0, 5.0);
  const auto w = read_json(dir / "out" / "winds.json");
  EXPECT_EQ(w["format"], "sitfly-winds/1");
  EXPECT_EQ(w["jumps"].size(), 3U);
  EXPECT_EQ(w["pairs"].size(), 2U);
  EXPECT_FALSE(w["rows"].empty());
  EXPECT_TRUE(fs::exists(dir / "out" / "winds.csv"));
}

TEST_F(LogCli, FlySight2UsesItsSensorFileAndNamesItInTheProvenance) {
  TempDir dir("log-fs2");
  const auto track = fs2_dir() / "TRACK.CSV";
  const auto run = run_sitfly({"log", track.string(), "-o", (dir / "out").string()});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = read_json(dir / "out" / "jump.json");
  // The unit's magnetometer is not calibrated (|B| spans 0.527 of its median in the
  // freefall). Over the whole recording the unit turns about every axis, so a hard-iron
  // offset is fitted there (docs/jumplog.md's figures: 23682 rows, turn 0.26, field 0.525
  // gauss, |B| spread 0.136); but it turns within the +-5 s window, so the sensors' means
  // still span 0.272 and are not one attitude's: no attitude, the lift in the vertical
  // plane, said in one line on stderr and in jump.json.
  EXPECT_GT(j["log"]["imu_rows"].get<int>(), 20000);
  EXPECT_GT(j["log"]["magnetometer_rows"].get<int>(), 20000);
  EXPECT_FALSE(j["attitude"]["available"].get<bool>());
  EXPECT_GT(j["attitude"]["field_spread_as_written"].get<double>(), 0.5);
  EXPECT_GT(j["attitude"]["field_spread"].get<double>(), 0.15);
  ASSERT_TRUE(j["attitude"]["hard_iron"].is_object());
  EXPECT_TRUE(j["attitude"]["hard_iron"]["observable"].get<bool>());
  EXPECT_LT(j["attitude"]["hard_iron"]["residual_spread"].get<double>(), 0.15);
  EXPECT_EQ(j["attitude"]["hard_iron"]["fitted_on"], "recording");
  EXPECT_EQ(j["attitude"]["hard_iron"]["rows"].get<int>(), 23682);
  EXPECT_NEAR(j["attitude"]["hard_iron"]["turn"].get<double>(), 0.26, 0.005);
  EXPECT_NEAR(j["attitude"]["hard_iron"]["field_gauss"].get<double>(), 0.525, 0.0005);
  EXPECT_NEAR(j["attitude"]["hard_iron"]["residual_spread"].get<double>(), 0.136, 0.0005);
  EXPECT_NEAR(j["attitude"]["field_spread_as_written"].get<double>(), 0.527, 0.0005);
  EXPECT_NEAR(j["attitude"]["field_spread"].get<double>(), 0.272, 0.0005);
  EXPECT_NE(run.err.find("the unit turns within the window, no attitude (no_attitude)"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(j["identified"]["lift_direction"], "vertical_plane");
  ASSERT_EQ(j["provenance"]["inputs"].size(), 2U);
  EXPECT_EQ(j["provenance"]["inputs"][1]["sha256"], sha256_hex_of_file(fs2_dir() / "SENSOR.CSV"));
  EXPECT_GT(j["log"]["barometer_rows"].get<int>(), 20000);
  EXPECT_NE(j["log"]["density"].get<std::string>().find("BARO"), std::string::npos);
  // Without --mass: mass-free quantities only.
  EXPECT_TRUE(j["mass_kg"].is_null());
  EXPECT_FALSE(j["identified"].contains("drag_area_m2"));
  EXPECT_TRUE(j["identified"].contains("drag_area_per_kg_m2pkg"));
  EXPECT_TRUE(j["identified"].contains("sea_level_terminal_speed_mps"));
  // --no-baro: US 1976.
  ASSERT_EQ(run_sitfly({"log", track.string(), "-o", (dir / "std").string(), "--no-baro"}).status,
            0);
  EXPECT_EQ(read_json(dir / "std" / "jump.json")["log"]["density"], "US 1976 at hMSL");
}

TEST_F(LogCli, NoJumpInTheLogExits3AndSaysSo) {
  for (const auto& file : {fs1("test-data-05-warm-up.CSV"), fs1("test-data-04-DOS-CRLF.CSV")}) {
    SCOPED_TRACE(file);
    TempDir dir("log-nojump");
    const auto r = run_sitfly({"log", file, "-o", (dir / "out").string()});
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.out.find("no jump"), std::string::npos) << r.out;
    const auto j = read_json(dir / "out" / "jump.json");
    EXPECT_FALSE(j["jump"].get<bool>());
    EXPECT_TRUE(j["exit"].is_null());
    EXPECT_TRUE(j["identified"].is_null());
    EXPECT_TRUE(fs::exists(dir / "out" / "jump.csv"));
  }
}

TEST_F(LogCli, NotATrackIsFatalInOneLineAndWritesNothing) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {fs1("test-data-03.CSV"),
       "test-data-03.CSV:1: not a FlySight track: the FlySight 1 header "
       "lacks column(s) 'time'"},
      {(fs2_dir() / "BAD_CSV_FILE.CSV").string(),
       "BAD_CSV_FILE.CSV:1: not a FlySight track: the first line is neither"},
      {(fs2_dir() / "EVENT.CSV").string(), "EVENT.CSV: not a FlySight track: no $COL,GNSS line"},
      {(fs2_dir() / "SENSOR.CSV").string(), "SENSOR.CSV: not a FlySight track: no $COL,GNSS line"},
      {(fs2_dir() / "nothing.CSV").string(), "nothing.CSV: cannot open file"},
  };
  for (const auto& [file, message] : cases) {
    SCOPED_TRACE(file);
    TempDir dir("log-bad");
    SITFLY_EXPECT_FATAL(run_sitfly({"log", file, "-o", (dir / "out").string()}), "log", message);
    EXPECT_EQ(cli_test::file_count(dir / "out"), 0);
  }
}

TEST_F(LogCli, BadOptionValuesAreFatalAndWriteNothing) {
  TempDir dir("log-opts");
  const std::string out = (dir / "out").string();
  const std::string log = fs1("test-data-00.CSV");
  SITFLY_EXPECT_FATAL(run_sitfly({"log", log, "-o", out, "--mass", "-3"}), "log",
                      "--mass: '-3' is not a finite number > 0");
  SITFLY_EXPECT_FATAL(run_sitfly({"log", log, "-o", out, "--drag", "bands"}), "log",
                      "--drag: unknown 'bands' (per-band, constant)");
  SITFLY_EXPECT_FATAL(run_sitfly({"log", log, "-o", out, "--smoothing", "0"}), "log",
                      "--smoothing: '0' is not a finite number > 0");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(LogCli, RowProblemsAreDiagnosticsAndTheRestIsAnalysed) {
  // The real speed skydive, re-saved the way a spreadsheet and a cut write would leave
  // it: CRLF, quoted fields and trailing commas, its header block repeated, a row with a
  // bad number, a duplicate time, the last line cut; plus the real logs' own flagged
  // rows (test-data-00: poor accuracy at the start; test-data-07: gaps, the exit in one).
  TempDir dir("log-rows");
  std::string text = cli_test::read_all(fs1("test-data-00.CSV"));
  std::string edited;
  std::istringstream in(text);
  std::string line;
  long n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      line = "\"time\",lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,heading,cAcc,gpsFix,numSV,,";
    }
    if (n == 100) {
      edited += "time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,heading,cAcc,gpsFix,numSV\r\n";
    }
    if (n == 200) {
      line.replace(line.find(',', 30), 1, ",abc");  // line 201 after the header: a bad field
    }
    edited += line + "\r\n";
    if (n == 300) {
      edited += line + "\r\n";  // a duplicate time
    }
  }
  edited += "2023-08-20T19:00:00.00Z,37.8,-121";  // cut mid-write
  cli_test::write_all(dir / "resaved.CSV", edited);
  const auto r = run_sitfly({"log", (dir / "resaved.CSV").string(), "-o", (dir / "out").string()});
  EXPECT_EQ(r.status, 0) << r.err;
  for (const char* rule : {"(repeated_header)", "(bad_number)", "(duplicate_time)",
                           "(truncated_line)", "(poor_speed_accuracy)"}) {
    EXPECT_NE(r.err.find(rule), std::string::npos) << rule << " in " << r.err;
  }
  EXPECT_TRUE(fs::exists(dir / "out" / "jump.csv"));
  const auto j = read_json(dir / "out" / "jump.json");
  EXPECT_TRUE(j["jump"].get<bool>());
  EXPECT_NE(cli_test::read_all(dir / "out" / "jump.csv").find("duplicate_time"), std::string::npos);

  const auto g = run_sitfly({"log", fs1("test-data-07-BAD-ISC.CSV"), "-o", (dir / "g").string()});
  EXPECT_EQ(g.status, 0) << g.err;
  EXPECT_NE(g.err.find("(time_gap)"), std::string::npos);
  EXPECT_NE(g.err.find("(poor_position_accuracy)"), std::string::npos);
  EXPECT_FALSE(read_json(dir / "g" / "jump.json")["exit_observed"].get<bool>());

  // SENSOR.CSV beside the track without $TIME rows: no barometer, US 1976.
  const std::string sensor = cli_test::read_all(fs2_dir() / "SENSOR.CSV");
  std::string baro_only;
  std::istringstream sin(sensor);
  while (std::getline(sin, line)) {
    if (line.rfind("$TIME", 0) != 0) {
      baro_only += line + "\n";
    }
  }
  cli_test::write_all(dir / "fs2" / "SENSOR.CSV", baro_only);
  fs::copy_file(fs2_dir() / "TRACK.CSV", dir / "fs2" / "TRACK.CSV");
  const auto s =
      run_sitfly({"log", (dir / "fs2" / "TRACK.CSV").string(), "-o", (dir / "s").string()});
  EXPECT_EQ(s.status, 0) << s.err;
  EXPECT_NE(s.err.find("(no_time_sync)"), std::string::npos) << s.err;
  EXPECT_EQ(read_json(dir / "s" / "jump.json")["log"]["density"], "US 1976 at hMSL");
}

TEST_F(LogCli, SameLogSameBytes) {
  TempDir dir("log-det");
  const std::string out = (dir / "out").string();
  const std::string log = (fs2_dir() / "TRACK.CSV").string();
  ASSERT_EQ(run_sitfly({"log", log, "-o", out, "--mass", "80"}).status, 0);
  const std::string csv = cli_test::read_all(dir / "out" / "jump.csv");
  const std::string json = cli_test::read_all(dir / "out" / "jump.json");
  ASSERT_EQ(run_sitfly({"log", log, "-o", out, "--mass", "80"}).status, 0);
  EXPECT_EQ(cli_test::read_all(dir / "out" / "jump.csv"), csv);
  EXPECT_EQ(cli_test::read_all(dir / "out" / "jump.json"), json);
}

}  // namespace
}  // namespace sitfly

namespace sitfly {
namespace {

TEST_F(LogCli, SimulatedFlightWrittenAsFlySight2IsReadBack) {
  // `sitfly simulate --flysight DIR` writes the 6-DOF flight as a FlySight 2 TRACK.CSV
  // and SENSOR.CSV ($IMU, $MAG, $TIME); `sitfly log` reads both back (the attitude from
  // the unit's sensors): the drop (at rest, 3000 m) after the aircraft's climb from the
  // ground (0 m) at 5 m/s and a 10 s jump run (exit at 610 s), the canopy down to the
  // ground after the fall, and a drag area that balances the weight at the end of the
  // fall, CdS = 2 m g / (rho V^2) (within 5 %: the 6-DOF jumper glides and still slows
  // there). The seeded noise makes the same bytes for the same seed.
  TempDir dir("log-sim");
  const std::string model =
      (cli_test::source_dir() / "identification" / "sitfly-2010" / "A.json").string();
  const std::string sim = (dir / "sim").string();
  const std::string fsd = (dir / "fs").string();
  ASSERT_EQ(run_sitfly({"simulate", "--model", model, "--altitude", "3000", "-o", sim, "--flysight",
                        fsd, "--gnss-noise-seed", "5"})
                .status,
            0);
  const std::string track = cli_test::read_all(dir / "fs" / "TRACK.CSV");
  ASSERT_EQ(track.rfind("$FLYS,1\r\n", 0), 0U);
  const std::string sensor = cli_test::read_all(dir / "fs" / "SENSOR.CSV");
  ASSERT_EQ(sensor.rfind("$FLYS,1\r\n", 0), 0U);
  EXPECT_NE(sensor.find("\r\n$IMU,"), std::string::npos);
  EXPECT_NE(sensor.find("\r\n$MAG,"), std::string::npos);
  EXPECT_NE(sensor.find("\r\n$TIME,"), std::string::npos);
  const auto r = run_sitfly({"log", (dir / "fs" / "TRACK.CSV").string(), "-o",
                             (dir / "log").string(), "--mass", "70", "--drag", "constant"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = read_json(dir / "log" / "jump.json");
  EXPECT_NEAR(j["exit"]["altitude_m"].get<double>(), 3000.0, 5.0);
  EXPECT_NEAR(j["exit"]["t_s"].get<double>(), 610.0, 0.3);
  EXPECT_EQ(j["statement"].get<std::string>().find("the log ends in freefall"), std::string::npos);
  ASSERT_TRUE(j["landing"].is_object()) << j["statement"];
  EXPECT_NEAR(j["landing"]["altitude_m"].get<double>(), 0.0, 15.0);  // vAcc 4 m noise
  EXPECT_GT(j["log"]["imu_rows"].get<long>(), 100);
  EXPECT_EQ(j["log"]["imu_rows"], j["log"]["magnetometer_rows"]);
  ASSERT_TRUE(j["attitude"].is_object());
  EXPECT_TRUE(j["attitude"]["available"].get<bool>()) << j["attitude"].dump();
  const auto s = read_json(dir / "sim" / "summary.json");
  const auto& last = s["speed_at"].back();
  const double h = last["altitude_m"].get<double>();
  const double V = last["airspeed_mps"].get<double>();
  // US 1976 density at h (< 1 km): rho0 (1 - L h / T0)^(g M / (R L) - 1).
  const double rho = 1.225 * std::pow(1.0 - 0.0065 * h / 288.15, 4.2559);
  const double cds = 2.0 * 70.0 * 9.80665 / (rho * V * V);
  ASSERT_TRUE(j["identified"].is_object()) << j["diagnostics"].dump();
  EXPECT_NEAR(j["identified"]["drag_area_m2"].get<double>(), cds, 0.05 * cds);
  ASSERT_EQ(run_sitfly({"simulate", "--model", model, "--altitude", "3000", "-o", sim, "--flysight",
                        fsd, "--gnss-noise-seed", "5"})
                .status,
            0);
  EXPECT_EQ(cli_test::read_all(dir / "fs" / "TRACK.CSV"), track);
  EXPECT_EQ(cli_test::read_all(dir / "fs" / "SENSOR.CSV"), sensor);
}

TEST_F(LogCli, SimulatedSessionGivesTheClimbsAndTheCanopysWindWithinTheirBands) {
  // The round trip through the binary: `sitfly simulate --wind FILE --flysight D` writes
  // the aircraft's climb in turns, the 6-DOF freefall and the canopy's descent in turns
  // through the flight's wind; `sitfly log D/TRACK.CSV` finds the climb's and the canopy's
  // circling winds per band. Held here (one noise seed: the plumbing; the coverage rate
  // over 50 seeds is LogCirclingRoundTrip's): the climb determines every band from 1 km
  // to the exit, and at least 80 % of the determined bands' components hold the wind the
  // flight flew within 2 u (expected ~95 %).
  TempDir dir("log-sim-circling");
  const fs::path wind = dir / "wind.csv";
  {
    std::ofstream w(wind);
    w << "altitude_m,north_mps,east_mps\n0,3,-2\n5000,12,6\n";
  }
  const auto truth = [](double h) {
    return std::pair<double, double>{3.0 + 9.0 * h / 5000.0, -2.0 + 8.0 * h / 5000.0};
  };
  const std::string model =
      (cli_test::source_dir() / "identification" / "sitfly-2010" / "A.json").string();
  const auto sim = run_sitfly({"simulate", "--model", model, "--altitude", "4000",
                               "--open-altitude", "1000", "--initial-speed", "40", "--heading",
                               "90", "--wind", wind.string(), "-o", (dir / "sim").string(),
                               "--flysight", (dir / "fs").string(), "--gnss-noise-seed", "3"});
  ASSERT_EQ(sim.status, 0) << sim.err;
  const auto r = run_sitfly(
      {"log", (dir / "fs" / "TRACK.CSV").string(), "-o", (dir / "log").string(), "--mass", "70"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = read_json(dir / "log" / "jump.json");
  ASSERT_EQ(j["circling_wind"].size(), 2U);
  int within = 0, components = 0, climb_bands = 0;
  double climb_lo_m = 1e9, climb_hi_m = 0.0;
  for (const auto& c : j["circling_wind"]) {
    SCOPED_TRACE(c["flight"].get<std::string>());
    ASSERT_TRUE(c["available"].get<bool>()) << c["statement"];
    for (const auto& b : c["bands"]) {
      if (!b["determined"].get<bool>()) {
        continue;
      }
      if (c["flight"] == "climb") {
        ++climb_bands;
        climb_lo_m = std::min(climb_lo_m, b["altitude_lo_m"].get<double>());
        climb_hi_m = std::max(climb_hi_m, b["altitude_hi_m"].get<double>());
      }
      const auto [n, e] = truth(b["altitude_m"].get<double>());
      within += std::abs(b["north_mps"].get<double>() - n) <= 2 * b["u_north_mps"].get<double>();
      within += std::abs(b["east_mps"].get<double>() - e) <= 2 * b["u_east_mps"].get<double>();
      components += 2;
    }
  }
  std::cout << "simulated session: " << climb_bands << " climb bands determined over ["
            << climb_lo_m << ", " << climb_hi_m << "] m; " << within << " of " << components
            << " components within 2 u\n";
  EXPECT_GE(climb_bands, 6);
  EXPECT_LT(climb_lo_m, 1000.0);
  EXPECT_GT(climb_hi_m, 3500.0);
  EXPECT_GE(within, 0.8 * components);
}

}  // namespace
}  // namespace sitfly

namespace sitfly {
namespace {

std::string model_a() {
  return (cli_test::source_dir() / "identification" / "sitfly-2010" / "A.json").string();
}

/// The rows of comparison.csv as numbers (NaN for an empty field), header checked.
std::vector<std::vector<double>> comparison_rows(const fs::path& file) {
  std::istringstream in(cli_test::read_all(file));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "altitude_m,log_vertical_speed_mps,simulated_vertical_speed_mps,"
            "quasi_steady_vertical_speed_mps,matched_mass_vertical_speed_mps");
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      const std::string f = line.substr(start, comma - start);
      row.push_back(f.empty() ? std::nan("") : std::stod(f));
      if (comma == std::string::npos) {
        break;
      }
      start = comma + 1;
    }
    EXPECT_EQ(row.size(), 5U) << line;
    rows.push_back(row);
  }
  return rows;
}

TEST_F(LogCli, ModelFlownFromTheExitOfARealLogIsHeldAgainstIt) {
  // The FlySight 2 speed skydive against the bundled sit-fly model A at the log's 85 kg:
  // the tunnel jumper flown from the exit (4354 m, the aircraft's 55.8 m/s ground speed)
  // in calm air to the deployment altitude; the log's vertical speed, the 6-DOF's and
  // the quasi-steady one at every 10 m; the drag-area ratio with the propagated u; the
  // exit mass at which the steady speeds agree.
  TempDir dir("log-model");
  const auto track = fs2_dir() / "TRACK.CSV";
  const auto r = run_sitfly({"log", track.string(), "-o", (dir / "out").string(), "--mass", "85",
                             "--model", model_a(), "--comparison-wind", "calm"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("comparison: flight/tunnel drag area"), std::string::npos) << r.out;
  const auto j = read_json(dir / "out" / "jump.json");
  const auto& c = j["comparison"];
  ASSERT_TRUE(c.is_object());
  EXPECT_EQ(c["configuration"], "A");
  EXPECT_EQ(c["mass_kg"].get<double>(), 85.0);
  EXPECT_FALSE(c["mass_assumed"].get<bool>());
  EXPECT_EQ(c["wind"], "calm");
  EXPECT_EQ(c["exit"]["altitude_m"], j["exit"]["altitude_m"]);
  const auto v0 = j["exit"]["ground_velocity_mps"];
  EXPECT_NEAR(std::hypot(v0[0].get<double>(), v0[1].get<double>()), 55.8, 1.0);
  // Step 2 of validation/log_comparison.hpp: the ratio and its first-order u.
  const double cds = c["flight_drag_area_m2"].get<double>();
  const double u_cds = c["u_flight_drag_area_m2"].get<double>();
  EXPECT_DOUBLE_EQ(cds, 85.0 * j["identified"]["drag_area_per_kg_m2pkg"].get<double>());
  EXPECT_DOUBLE_EQ(u_cds, 85.0 * j["identified"]["u_drag_area_per_kg_m2pkg"].get<double>());
  const auto& t = c["tunnel"];
  const double tds = t["drag_area_m2"].get<double>();
  EXPECT_DOUBLE_EQ(tds, t["Cx"].get<double>() * t["area_m2"].get<double>());
  const double ratio = c["drag_area_ratio"].get<double>();
  EXPECT_DOUBLE_EQ(ratio, cds / tds);
  EXPECT_NEAR(c["u_drag_area_ratio"].get<double>(),
              ratio * std::hypot(u_cds / cds, t["u_drag_area_m2"].get<double>() / tds),
              1e-12 * ratio);
  EXPECT_GT(t["u_Cx"].get<double>(), 0.0);
  // Step 3: the matching mass, bracketed; the 6-DOF at it.
  ASSERT_TRUE(c["matching_mass_kg"].is_number()) << c["matching_statement"];
  EXPECT_GT(c["u_matching_mass_kg"].get<double>(), 0.0);
  EXPECT_EQ(c["simulated"]["status"], "ok");
  EXPECT_EQ(c["simulated"]["end_event"], "open");
  EXPECT_EQ(c["matched"]["status"], "ok");
  // Step 1: the table from the exit to the deployment, every 10 m.
  const auto rows = comparison_rows(dir / "out" / "comparison.csv");
  ASSERT_GT(rows.size(), 300U);
  EXPECT_LE(rows.front()[0], c["exit"]["altitude_m"].get<double>());
  EXPECT_GE(rows.back()[0], c["deployment_altitude_m"].get<double>());
  int with_log = 0;
  for (const auto& row : rows) {
    with_log += std::isfinite(row[1]) ? 1 : 0;
    EXPECT_TRUE(std::isfinite(row[3]));  // the quasi-steady speed is defined everywhere
  }
  EXPECT_GT(with_log, static_cast<int>(rows.size()) - 5);
  // The speed skydive peaks at 132 m/s; the sit-flyer at ~85.
  double log_max = 0.0, sim_max = 0.0;
  for (const auto& row : rows) {
    log_max = std::isfinite(row[1]) ? std::max(log_max, row[1]) : log_max;
    sim_max = std::isfinite(row[2]) ? std::max(sim_max, row[2]) : sim_max;
  }
  EXPECT_GT(log_max, 125.0);
  EXPECT_LT(sim_max, 100.0);
  // The model and its pose are read, so in the provenance.
  bool model_listed = false;
  for (const auto& in : j["provenance"]["inputs"]) {
    model_listed = model_listed || in["sha256"] == sha256_hex_of_file(model_a());
  }
  EXPECT_TRUE(model_listed);
  // Through the identified wind (the default) the comparison is still written.
  ASSERT_EQ(run_sitfly({"log", track.string(), "-o", (dir / "wind").string(), "--mass", "85",
                        "--model", model_a()})
                .status,
            0);
  EXPECT_EQ(read_json(dir / "wind" / "jump.json")["comparison"]["wind"], "identified");
}

TEST_F(LogCli, SimulatedRoundTripHoldsTheModelItWasFlownWith) {
  // `sitfly simulate` of model A at 70 kg thrown in trim at 40 m/s east, as a noisy FlySight 2
  // track, held against the same model: the ratio is 1 and the matching mass 70 kg within
  // 2 u (the rate over 20 seeds: LogComparison.SimulatedLogGivesRatioOne...).
  // Thrown in trim (pitched at the static trim alpha relative to the horizontal throw;
  // log_comparison_test.cpp says why): the trim alpha from a first flight's summary.
  TempDir dir("log-model-sim");
  ASSERT_EQ(run_sitfly({"simulate", "--model", model_a(), "--altitude", "1500", "--output-interval",
                        "1", "-o", (dir / "trim").string()})
                .status,
            0);
  const std::string pitch_deg =
      fmt::format("{}", read_json(dir / "trim" / "summary.json")["trim_alpha_deg"].get<double>());
  ASSERT_EQ(run_sitfly({"simulate", "--model", model_a(), "--altitude", "4000", "--open-altitude",
                        "1000", "--initial-speed", "40", "--heading", "90", "--pitch", pitch_deg,
                        "-o", (dir / "sim").string(), "--flysight", (dir / "fs").string(),
                        "--gnss-noise-seed", "1"})
                .status,
            0);
  const auto r = run_sitfly({"log", (dir / "fs" / "TRACK.CSV").string(), "-o",
                             (dir / "log").string(), "--mass", "70", "--model", model_a()});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto c = read_json(dir / "log" / "jump.json")["comparison"];
  EXPECT_NEAR(c["drag_area_ratio"].get<double>(), 1.0, 2.0 * c["u_drag_area_ratio"].get<double>());
  EXPECT_NEAR(c["matching_mass_kg"].get<double>(), 70.0,
              2.0 * c["u_matching_mass_kg"].get<double>());
  EXPECT_LT(c["rms_vertical_speed_difference_mps"].get<double>(), 3.0);
  // No --mass: 70 kg assumed and said.
  ASSERT_EQ(run_sitfly({"log", (dir / "fs" / "TRACK.CSV").string(), "-o", (dir / "nm").string(),
                        "--model", model_a()})
                .status,
            0);
  const auto n = read_json(dir / "nm" / "jump.json")["comparison"];
  EXPECT_TRUE(n["mass_assumed"].get<bool>());
  EXPECT_EQ(n["mass_kg"].get<double>(), 70.0);
}

TEST_F(LogCli, ModelWithoutAJumpIsADiagnosticAndBadModelOptionsAreFatal) {
  TempDir dir("log-model-bad");
  const auto r = run_sitfly(
      {"log", fs1("test-data-05-warm-up.CSV"), "-o", (dir / "nj").string(), "--model", model_a()});
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("(no_comparison)"), std::string::npos) << r.err;
  EXPECT_TRUE(read_json(dir / "nj" / "jump.json")["comparison"].is_null());
  EXPECT_FALSE(fs::exists(dir / "nj" / "comparison.csv"));
  const std::string out = (dir / "out").string();
  const std::string log = fs1("test-data-00.CSV");
  SITFLY_EXPECT_FATAL(run_sitfly({"log", log, "-o", out, "--height", "1.8"}), "log",
                      "--height needs --model");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"log", log, "-o", out, "--model", model_a(), "--comparison-wind", "gusty"}),
      "log", "--comparison-wind: unknown 'gusty' (identified, calm)");
  SITFLY_EXPECT_FATAL(run_sitfly({"log", log, "-o", out, "--model", (dir / "none.json").string()}),
                      "log", "none.json: cannot open file");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace sitfly

namespace sitfly {
namespace {

/// The data-name attributes of an SVG's series, in order, once each.
std::vector<std::string> series_names(const std::string& svg) {
  std::vector<std::string> names;
  const std::string key = "data-name=\"";
  for (std::size_t p = svg.find(key); p != std::string::npos; p = svg.find(key, p + 1)) {
    const std::size_t b = p + key.size();
    const std::string n = svg.substr(b, svg.find('"', b) - b);
    if (!n.empty() && std::find(names.begin(), names.end(), n) == names.end()) {
      names.push_back(n);
    }
  }
  return names;
}

TEST_F(LogCli, ReportAddsAPagePerLogWithItsFigures) {
  // Two `sitfly log` outputs: the FlySight 2 jump against model A (comparison.csv), and
  // test-data-00 without a model or a mass (per-kg areas). `sitfly report --log` adds a
  // section for each, with vertical speed vs altitude, drag area vs time and the ground
  // track with the wind.
  TempDir dir("log-report");
  const std::string l1 = (dir / "fs2").string();
  const std::string l2 = (dir / "fs1").string();
  ASSERT_EQ(run_sitfly({"log", (fs2_dir() / "TRACK.CSV").string(), "-o", l1, "--mass", "85",
                        "--model", model_a(), "--comparison-wind", "calm"})
                .status,
            0);
  ASSERT_EQ(run_sitfly({"log", fs1("test-data-00.CSV"), "-o", l2}).status, 0);
  const std::string ident = (cli_test::source_dir() / "identification" / "sitfly-2010").string();
  const fs::path out = dir / "report";
  const auto r = run_sitfly({"report", ident, "--log", l1, "--log", l2, "-o", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = cli_test::read_all(out / "report.html");
  EXPECT_NE(html.find("<h2 id=\"log-1\">Jump log " + l1 + "</h2>"), std::string::npos);
  EXPECT_NE(html.find("<h2 id=\"log-2\">Jump log " + l2 + "</h2>"), std::string::npos);
  EXPECT_NE(html.find("flight/tunnel drag-area ratio"), std::string::npos);
  const auto svg = [&](const std::string& id) {
    const fs::path f = out / "figures" / (id + ".svg");
    EXPECT_TRUE(fs::exists(f)) << f;
    const std::string text = fs::exists(f) ? cli_test::read_all(f) : std::string();
    EXPECT_NE(html.find(text), std::string::npos) << id << " is not inlined in the page";
    return text;
  };
  const auto v1 = series_names(svg("fig-log-1-vertical-speed"));
  ASSERT_EQ(v1.size(), 4U);
  EXPECT_EQ(v1[0], "log");
  EXPECT_EQ(v1[1], "tunnel model A, 6-DOF from the exit at 85 kg");
  EXPECT_EQ(v1[2], "quasi-steady v_t cos gamma");
  EXPECT_EQ(v1[3].rfind("6-DOF at the matching mass ", 0), 0U) << v1[3];
  // The drag area's figure: the flight phases of jump.json (named spans, drawn first),
  // then its series.
  std::vector<std::string> drag_names;
  const auto j1 = read_json(fs::path(l1) / "jump.json");
  for (const auto& phase : j1["phases"]["phases"]) {
    const std::string kind = phase["kind"].get<std::string>();
    if (std::find(drag_names.begin(), drag_names.end(), kind) == drag_names.end()) {
      drag_names.push_back(kind);
    }
  }
  EXPECT_FALSE(drag_names.empty());
  drag_names.insert(drag_names.end(),
                    {"per sample (smoothed accelerations)", "identified (fit window, 1-sigma band)",
                     "tunnel Cx S at trim"});
  EXPECT_EQ(series_names(svg("fig-log-1-drag-area")), drag_names);
  EXPECT_NE(svg("fig-log-1-drag-area").find(">drag area CdS (m^2)<"), std::string::npos);
  EXPECT_EQ(series_names(svg("fig-log-1-ground-track")),
            (std::vector<std::string>{"freefall", "under canopy",
                                      "identified wind at its knots (10 s of drift)"}));
  // Without a model: the log alone; without a mass: per kg.
  EXPECT_EQ(series_names(svg("fig-log-2-vertical-speed")), (std::vector<std::string>{"log"}));
  EXPECT_NE(svg("fig-log-2-drag-area").find(">drag area per kg CdS/m (m^2/kg)<"),
            std::string::npos);
  // The log's files are inputs of the report.
  EXPECT_NE(html.find("fs2/jump.json"), std::string::npos);
  EXPECT_NE(html.find("fs2/comparison.csv"), std::string::npos);
  // Same inputs, same bytes.
  const auto again =
      run_sitfly({"report", ident, "--log", l1, "--log", l2, "-o", (dir / "again").string()});
  ASSERT_EQ(again.status, 0);
  EXPECT_EQ(cli_test::read_all(dir / "again" / "report.html"), html);
}

TEST_F(LogCli, ReportOfSeveralJumpsPutsTheirWindsOnOneFigure) {
  // `sitfly log LOG1 LOG2 -o DIR` then `sitfly report --log DIR`: a page per jump (DIR/jump-k)
  // with its wind and phase figures, and the winds of both on one figure with the
  // difference, their series those of winds.json. Bad winds.json and a missing jump-k are
  // fatal in one line.
  TempDir dir("log-report-winds");
  const fs::path day = dir / "day";
  ASSERT_EQ(run_sitfly({"log", fs1("test-data-00.CSV"), (fs2_dir() / "TRACK.CSV").string(), "-o",
                        day.string()})
                .status,
            0);
  const std::string ident = (cli_test::source_dir() / "identification" / "sitfly-2010").string();
  const fs::path out = dir / "report";
  const auto r = run_sitfly({"report", ident, "--log", day.string(), "-o", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = cli_test::read_all(out / "report.html");
  EXPECT_NE(html.find("<h2 id=\"log-2\">Jump log " + (day / "jump-2").string() + "</h2>"),
            std::string::npos);
  EXPECT_NE(html.find("<h2 id=\"winds-1\">Winds of 2 jumps "), std::string::npos);
  const auto svg = [&](const std::string& id) {
    return cli_test::read_all(out / "figures" / (id + ".svg"));
  };
  const auto count = [](const std::string& text, const std::string& needle) {
    std::size_t n = 0;
    for (auto i = text.find(needle); i != std::string::npos; i = text.find(needle, i + 1)) {
      ++n;
    }
    return n;
  };
  for (int k = 1; k <= 2; ++k) {
    SCOPED_TRACE(k);
    const auto j = read_json(day / fmt::format("jump-{}", k) / "jump.json");
    // The wind figure: a span per circling band not determined, a point per determined one.
    std::size_t undetermined = 0, determined = 0;
    for (const auto& c : j["circling_wind"]) {
      for (const auto& b : c["bands"]) {
        (b["determined"].get<bool>() ? determined : undetermined) += 1;
      }
    }
    const std::string w = svg(fmt::format("fig-log-{}-wind", k));
    EXPECT_EQ(count(w, "class=\"span\""), undetermined);
    EXPECT_EQ(count(w, "r=\"3\" data-x="), 2 * determined);  // north and east
    EXPECT_NE(w.find("data-name=\"freefall fit north (1-sigma band)\""), std::string::npos);
    // The phases on the drag-area figure.
    EXPECT_EQ(count(svg(fmt::format("fig-log-{}-drag-area", k)), "class=\"span\""),
              j["phases"]["phases"].size());
  }
  const auto winds = read_json(day / "winds.json");
  const std::string w = svg("fig-winds-1-winds");
  for (const char* name : {"jump 1 north", "jump 1 east", "jump 2 north", "jump 2 east"}) {
    EXPECT_NE(w.find("data-name=\"" + std::string(name) + "\""), std::string::npos) << name;
  }
  EXPECT_EQ(w.find("nan"), std::string::npos);
  EXPECT_NE(svg("fig-winds-1-differences").find("data-name=\"jump 2 - jump 1 north\""),
            std::string::npos);
  ASSERT_GT(winds["rows"].size(), 0U);
  // Bad inputs: each fatal in one line, nothing written.
  const fs::path out2 = dir / "report2";
  const std::string original = cli_test::read_all(day / "winds.json");
  auto bad = winds;
  bad["rows"][0]["winds"].erase(1);
  cli_test::write_all(day / "winds.json", bad.dump());
  SITFLY_EXPECT_FATAL(run_sitfly({"report", ident, "--log", day.string(), "-o", out2.string()}),
                      "report",
                      fmt::format("winds.json: the row at {} m holds 1 winds and ",
                                  format_double(winds["rows"][0]["altitude_m"].get<double>())));
  bad = winds;
  bad["format"] = "sitfly-jump/1";
  cli_test::write_all(day / "winds.json", bad.dump());
  SITFLY_EXPECT_FATAL(run_sitfly({"report", ident, "--log", day.string(), "-o", out2.string()}),
                      "report", "winds.json: not a sitfly-winds/1 file (key 'format')");
  cli_test::write_all(day / "winds.json", original);
  fs::remove_all(day / "jump-2");
  SITFLY_EXPECT_FATAL(run_sitfly({"report", ident, "--log", day.string(), "-o", out2.string()}),
                      "report", "jump-2: not a `sitfly log` output directory: no jump.json");
  EXPECT_FALSE(fs::exists(out2));
}

TEST_F(LogCli, ReportWithABadLogDirectoryIsFatalInOneLine) {
  TempDir dir("log-report-bad");
  const std::string ident = (cli_test::source_dir() / "identification" / "sitfly-2010").string();
  const std::string out = (dir / "report").string();
  SITFLY_EXPECT_FATAL(run_sitfly({"report", ident, "--log", (dir / "missing").string(), "-o", out}),
                      "report", "missing: no such log directory");
  fs::create_directories(dir / "empty");
  SITFLY_EXPECT_FATAL(run_sitfly({"report", ident, "--log", (dir / "empty").string(), "-o", out}),
                      "report", "empty: not a `sitfly log` output directory: no jump.json");
  cli_test::write_all(dir / "other" / "jump.json", "{\"format\": \"sitfly-validation/1\"}");
  SITFLY_EXPECT_FATAL(run_sitfly({"report", ident, "--log", (dir / "other").string(), "-o", out}),
                      "report", "jump.json: not a sitfly-jump/1 file (key 'format')");
  cli_test::write_all(dir / "nocsv" / "jump.json", "{\"format\": \"sitfly-jump/1\"}");
  SITFLY_EXPECT_FATAL(run_sitfly({"report", ident, "--log", (dir / "nocsv").string(), "-o", out}),
                      "report", "jump.csv: cannot open file");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace sitfly

namespace sitfly {
namespace {

TEST_F(LogCli, FitThatFailsIsADiagnosticAndTheRestIsWritten) {
  // The real test-data-00 cut at its first row faster than 22 m/s (a unit switched off
  // 2.3 s after the exit): a jump, but the fit window [exit + 2 s, deployment - 1 s] is
  // empty, so the flight identification fails: `fit_failed`, `identified: null`, the
  // events and air data still written; with --model nothing to compare (`no_comparison`).
  TempDir dir("log-fitfail");
  std::istringstream in(cli_test::read_all(fs1("test-data-00.CSV")));
  std::string line, cut;
  long n = 0;
  while (std::getline(in, line)) {
    cut += line + "\n";
    if (++n > 2) {
      std::istringstream fields(line);
      std::string f;
      for (int k = 0; k < 7; ++k) {
        std::getline(fields, f, ',');
      }
      if (std::stod(f) > 22.0) {
        break;
      }
    }
  }
  cli_test::write_all(dir / "cut.CSV", cut);
  const auto r = run_sitfly(
      {"log", (dir / "cut.CSV").string(), "-o", (dir / "out").string(), "--model", model_a()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("flight identification over [1484.9, 1484.2] s: 0 usable samples"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("too few for the 10 parameters (fit_failed)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--model: no identified flight to compare with (no_comparison)"),
            std::string::npos)
      << r.err;
  const auto j = read_json(dir / "out" / "jump.json");
  EXPECT_TRUE(j["jump"].get<bool>());
  EXPECT_TRUE(j["identified"].is_null());
  EXPECT_TRUE(j["comparison"].is_null());
  EXPECT_NEAR(j["freefall_time_s"].get<double>(), 2.3, 0.01);
  EXPECT_EQ(lines_of(dir / "out" / "jump.csv"), n - 2 + 1);
}

}  // namespace
}  // namespace sitfly
