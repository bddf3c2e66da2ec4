// `sitfly simulate --scenario FILE.json` and `--earth wgs84-rotating` through the real
// binary: the check-case outputs, and bad scenario files / Earth options as one-line
// fatal errors that write nothing (README.md "## Bad input", simulate).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_run.hpp"
#include "common/json.hpp"
#include "common/number_format.hpp"

namespace sitfly {
namespace {

using cli_test::read_all;
using cli_test::run_sitfly;
using cli_test::TempDir;
using cli_test::write_all;
namespace fs = std::filesystem;

const fs::path kCase =
    cli_test::source_dir() / "tests" / "data" / "nesc-check-cases" / "case-07" / "scenario.json";
const std::string kModel =
    (cli_test::source_dir() / "identification" / "sitfly-2010" / "A.json").string();

class ScenarioCli : public ::testing::Test {
 protected:
  void SetUp() override { cli_test::require_binary(); }
};

TEST_F(ScenarioCli, FliesACheckCaseWithTheSpecsColumns) {
  TempDir dir("scenario-ok");
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"simulate", "--scenario", kCase.string(), "-o", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("ok: flew the duration 30 s", 0), 0U) << r.out;
  const std::string csv = read_all(out / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t_s,latitude_deg,longitude_deg,altitude_m,v_north_mps,v_east_mps,v_down_mps,phi_deg,"
            "theta_deg,psi_deg,P_radps,Q_radps,R_radps,north_m,east_m,U_mps,V_mps,W_mps,alpha_deg,"
            "beta_deg,airspeed_mps,q_Pa,rho_kgm3,mach");
  std::size_t rows = 0;
  for (char c : csv) {
    rows += c == '\n' ? 1 : 0;
  }
  EXPECT_EQ(rows, 302U);  // header + t = 0, 0.1, ..., 30
  const Json s = Json::parse(read_all(out / "summary.json"));
  EXPECT_EQ(s["end_event"], "duration");
  EXPECT_EQ(s["environment"]["earth"], "wgs84-rotating");
  EXPECT_EQ(s["environment"]["gravity"], "j2");
  EXPECT_EQ(s["aerodynamics"]["kind"], "constant-coefficients");
  // Same inputs, same bytes.
  const fs::path out2 = dir / "out2";
  ASSERT_EQ(run_sitfly({"simulate", "--scenario", kCase.string(), "-o", out2.string()}).status, 0);
  EXPECT_EQ(csv, read_all(out2 / "trajectory.csv"));
}

TEST_F(ScenarioCli, ACannonballFiredFromSeaLevelFliesToGroundImpact) {
  // Scenarios 9 and 10's start (NASA TM-2015-218675): at sea level, climbing.
  TempDir dir("scenario-cannonball");
  std::string text = read_all(kCase);
  auto set = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  set("\"altitude_m\": 9144.0", "\"altitude_m\": 0.0");
  set("\"v_east_mps\": 0.0", "\"v_east_mps\": 300.0");
  set("\"v_down_mps\": 0.0", "\"v_down_mps\": -100.0");
  const fs::path file = dir / "cannonball.json";
  write_all(file, text);
  const fs::path out = dir / "out";
  const auto r = run_sitfly({"simulate", "--scenario", file.string(), "-o", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("ok: reached the ground altitude 0 m at t = ", 0), 0U) << r.out;
  const Json s = Json::parse(read_all(out / "summary.json"));
  EXPECT_EQ(s["end_event"], "ground");
  // Vacuum would land at 2 v_up / g = 20.4 s; the sphere's drag brings it down sooner.
  EXPECT_GT(s["fall_time_s"].get<double>(), 15.0);
  EXPECT_LT(s["fall_time_s"].get<double>(), 20.4);
}

TEST_F(ScenarioCli, ADragFreeShotFromSeaLevelFollowsItsParabolaToTheGroundOrTheDuration) {
  // tests/data/sea-level-shot: scenario 1's sphere (no drag) over the flat Earth with
  // constant gravity, fired from sea level at 300 m/s east and 100 m/s up:
  // every row of trajectory.csv is the parabola h = 100 t - g0 t^2 / 2, east = 300 t, to
  // RK4's round-off (it integrates a quadratic exactly; CheckCaseFeatures.
  // ACannonballFiredFromSeaLevelFliesItsParabolaToGroundImpact states the 3e-8 m), the
  // CSV printing each double in its shortest round-trip text. With 30 s it ends at the
  // ground at 2 v_up / g0 = 20.394 s; with 10 s, at the duration, aloft at 509.7 m.
  Json j = Json::parse(
      read_all(cli_test::source_dir() / "tests" / "data" / "sea-level-shot" / "scenario.json"));
  const double g0 = 9.80665;
  TempDir dir("scenario-parabola");
  for (const double duration : {30.0, 10.0}) {
    j["duration_s"] = duration;
    const fs::path file = dir / fmt::format("shot-{}.json", duration);
    write_all(file, j.dump(1));
    const fs::path out = dir / fmt::format("out-{}", duration);
    const auto r = run_sitfly({"simulate", "--scenario", file.string(), "-o", out.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const Json s = Json::parse(read_all(out / "summary.json"));
    const std::string csv = read_all(out / "trajectory.csv");
    // The columns by name (the header), each row's values in their order.
    const auto split = [](const std::string& line) {
      std::vector<std::string> cells;
      for (std::size_t at = 0;;) {
        const std::size_t end = line.find(',', at);
        cells.push_back(line.substr(at, end == std::string::npos ? end : end - at));
        if (end == std::string::npos) {
          return cells;
        }
        at = end + 1;
      }
    };
    std::size_t eol = csv.find('\n');
    const std::vector<std::string> header = split(csv.substr(0, eol));
    const auto column = [&](const std::string& name) {
      const auto it = std::find(header.begin(), header.end(), name);
      EXPECT_NE(it, header.end()) << name;
      return static_cast<std::size_t>(it - header.begin());
    };
    const std::size_t ct = column("t_s"), ch = column("altitude_m"), ce = column("east_m"),
                      cd = column("v_down_mps");
    std::size_t rows = 0;
    double last_t = 0.0, last_h = 0.0;
    for (std::size_t at = eol + 1; at < csv.size(); at = eol + 1) {
      eol = csv.find('\n', at);
      const std::vector<std::string> cells = split(csv.substr(at, eol - at));
      ASSERT_EQ(cells.size(), header.size());
      const double t = parse_double(cells[ct]).value(), h = parse_double(cells[ch]).value();
      EXPECT_NEAR(h, 100.0 * t - 0.5 * g0 * t * t, 3e-8) << t;
      EXPECT_NEAR(parse_double(cells[ce]).value(), 300.0 * t, 3e-8) << t;
      EXPECT_NEAR(parse_double(cells[cd]).value(), -100.0 + g0 * t, 1e-9) << t;
      last_t = t;
      last_h = h;
      ++rows;
    }
    if (duration == 30.0) {
      EXPECT_EQ(r.out.rfind("ok: reached the ground altitude 0 m at t = ", 0), 0U) << r.out;
      EXPECT_EQ(s["end_event"], "ground");
      EXPECT_NEAR(last_t, 2.0 * 100.0 / g0, 1e-8);
      EXPECT_NEAR(last_h, 0.0, 1e-6);
      EXPECT_GT(rows, 204U);  // t = 0, 0.1, ..., 20.3 and the impact
    } else {
      EXPECT_EQ(r.out.rfind("ok: flew the duration 10 s", 0), 0U) << r.out;
      EXPECT_EQ(s["end_event"], "duration");
      EXPECT_EQ(last_t, 10.0);
      EXPECT_NEAR(last_h, 1000.0 - 0.5 * g0 * 100.0, 1e-8);
      EXPECT_EQ(rows, 101U);
    }
  }
}

TEST_F(ScenarioCli, BadScenarioFilesAreFatalNameTheKeyAndWriteNothing) {
  TempDir dir("scenario-bad");
  const fs::path out = dir / "out";
  const std::string good = read_all(kCase);
  const fs::path bad = dir / "bad.json";
  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    write_all(bad, text);
    return run_sitfly({"simulate", "--scenario", bad.string(), "-o", out.string()});
  };
  SITFLY_EXPECT_FATAL(with("\"latitude_deg\": 0.0", "\"latitude_deg\": 91"), "simulate",
                      bad.string() + ": initial.latitude_deg: must be in [-90, 90] deg (got 91)");
  SITFLY_EXPECT_FATAL(with("\"mass_kg\": 14.5939029372", "\"mass_kg\": 0"), "simulate",
                      bad.string() + ": body.mass_kg: must be a positive number (got 0)");
  SITFLY_EXPECT_FATAL(with("\"type\": \"steady\"", "\"type\": \"gust\""), "simulate",
                      bad.string() + ": wind.type: must be steady or linear-in-altitude");
  SITFLY_EXPECT_FATAL(with("\"earth\": \"wgs84-rotating\"", "\"earth\": \"round\""), "simulate",
                      bad.string() + ": earth: must be wgs84-rotating or flat (got \"round\")");
  SITFLY_EXPECT_FATAL(with("\"CD\": 0.1", "\"CDrag\": 0.1"), "simulate",
                      bad.string() + ": aero.CDrag: unknown key");
  SITFLY_EXPECT_FATAL(with("\"Ixx\": 4.880944613990913", "\"Ixx\": 40"), "simulate",
                      bad.string() + ": body.inertia_about_com_kgm2: must be a physical inertia");
  SITFLY_EXPECT_FATAL(with("\"altitude_m\": 9144.0", "\"altitude_m\": 0"), "simulate",
                      bad.string() +
                          ": initial.altitude_m: 0 m (the ground) needs a climbing start, "
                          "initial.v_down_mps < 0 (got 0)");
  SITFLY_EXPECT_FATAL(with("{", "["), "simulate", bad.string() + ": not valid JSON");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"simulate", "--scenario", (dir / "none.json").string(), "-o", out.string()}),
      "simulate", (dir / "none.json").string() + ": cannot open file");
  SITFLY_EXPECT_FATAL(
      run_sitfly({"simulate", "--scenario", kCase.string(), "-m", kModel, "-o", out.string()}),
      "simulate", "--scenario and --model exclude each other");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ScenarioCli, BadEarthOptionsAreFatalAndWriteNothing) {
  TempDir dir("earth-bad");
  const fs::path out = dir / "out";
  SITFLY_EXPECT_FATAL(
      run_sitfly({"simulate", "-m", kModel, "--earth", "sphere", "-o", out.string()}), "simulate",
      "--earth: 'sphere' is not flat or wgs84-rotating");
  SITFLY_EXPECT_FATAL(run_sitfly({"simulate", "-m", kModel, "--gravity", "j2", "-o", out.string()}),
                      "simulate", "--gravity: j2 needs --earth wgs84-rotating");
  SITFLY_EXPECT_FATAL(run_sitfly({"simulate", "-m", kModel, "--earth", "wgs84-rotating",
                                  "--latitude", "100", "-o", out.string()}),
                      "simulate", "--latitude: '100' is not");
  SITFLY_EXPECT_FATAL(run_sitfly({"simulate", "-m", kModel, "--earth", "wgs84-rotating", "--mode",
                                  "longitudinal", "-o", out.string()}),
                      "simulate", "--mode longitudinal needs --earth flat");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ScenarioCli, TheJumperOverTheRoundEarthReportsLatitudeAndLongitude) {
  TempDir dir("earth-jumper");
  const fs::path out = dir / "out";
  const auto r =
      run_sitfly({"simulate", "-m", kModel, "--earth", "wgs84-rotating", "--latitude", "47.5",
                  "--longitude", "8.5", "--output-interval", "1", "-o", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = read_all(out / "trajectory.csv");
  EXPECT_EQ(csv.rfind("t_s,latitude_deg,longitude_deg,altitude_m,", 0), 0U);
  // The first row: t = 0 at the drop point.
  const std::size_t a = csv.find('\n') + 1;
  std::string row = csv.substr(a, csv.find('\n', a) - a);
  double v[4] = {};
  for (double& x : v) {
    const std::size_t comma = row.find(',');
    x = std::stod(row.substr(0, comma));
    row = row.substr(comma + 1);
  }
  EXPECT_EQ(v[0], 0.0);
  EXPECT_NEAR(v[1], 47.5, 1e-12);
  EXPECT_NEAR(v[2], 8.5, 1e-12);
  EXPECT_NEAR(v[3], 2000.0, 1e-8);
  const Json s = Json::parse(read_all(out / "summary.json"));
  EXPECT_EQ(s["end_event"], "ground");
  EXPECT_GT(s["drift_m"].get<double>(), 50.0);
  // The round Earth's gravity by default is WGS-84's with J2: the same flight as with
  // --gravity j2, byte for byte, and not the point mass's inverse square.
  EXPECT_EQ(s["environment"]["gravity"], "j2");
  const auto with_gravity = [&](const std::string& g) {
    const fs::path o = dir / g;
    EXPECT_EQ(run_sitfly({"simulate", "-m", kModel, "--earth", "wgs84-rotating", "--latitude",
                          "47.5", "--longitude", "8.5", "--output-interval", "1", "--gravity", g,
                          "-o", o.string()})
                  .status,
              0);
    return read_all(o / "trajectory.csv");
  };
  EXPECT_EQ(with_gravity("j2"), csv);
  EXPECT_NE(with_gravity("inverse-square"), csv);
}

}  // namespace
}  // namespace sitfly
