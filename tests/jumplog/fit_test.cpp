// Events on the real logs and on simulated jumps; the output-error fit and its stated
// uncertainty: the round trip (point-mass flight -> GNSS noise -> FlySight 2 TRACK.CSV
// -> reader -> analysis) over many seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>

#include <fmt/format.h>

#include "atmosphere/atmosphere.hpp"
#include "common/random.hpp"
#include "jumplog/air_data.hpp"
#include "jumplog/analysis.hpp"
#include "jumplog/events.hpp"
#include "jumplog/median.hpp"
#include "jumplog/output.hpp"
#include "jumplog/phases.hpp"
#include "jumplog/reader.hpp"
#include "jumplog/round_trip.hpp"
#include "jumplog/wind.hpp"
#include "jumplog_data.hpp"

namespace sitfly::jumplog {
namespace {

using jumplog_test::fs1;
using jumplog_test::fs2_dir;

/// A sit-fly-like jump: CdS/m 0.004 m^2/kg (0.32 m^2 at 80 kg, ~63 m/s in sea-level
/// air), ClS/m 0.001, exit at 4000 m from an aircraft at 36 m/s ground speed, a wind
/// linear in altitude (so every knot grid of the fit can represent it).
PointMassFlight sitfly_jump() {
  PointMassFlight f;
  f.drag_area_per_kg_m2pkg = 0.004;
  f.lift_area_per_kg_m2pkg = 0.001;
  f.exit_altitude_m = 4000.0;
  f.v0_W_mps = Eigen::Vector3d(35.0, 10.0, 0.0);
  f.deploy_altitude_m = 1000.0;
  f.ground_altitude_m = 200.0;
  f.wind.altitude_m = {0.0, 5000.0};
  f.wind.wind_NE_mps = {Eigen::Vector2d(2.0, -3.0), Eigen::Vector2d(15.0, 8.0)};
  return f;
}

Analysis analyse_flight(const PointMassFlight& f, std::uint64_t seed, bool drag_per_band = false,
                        bool steady_phase_only = true) {
  const auto track = add_gnss_noise(fly_point_mass(f), NoiseModel{}, seed);
  const std::string text = flysight2_track_csv(track);
  AnalysisOptions o;
  o.fit.drag_per_band = drag_per_band;
  // The point mass's glide keeps its heading (its lift is in the vertical plane of the
  // airspeed, as the fit's): the freefall determines the wind, no glide ambiguity.
  o.fit.glide_ambiguity = false;
  o.fit_steady_phase_only = steady_phase_only;
  o.mass_kg = 80.0;
  return analyse(parse_track(text, fmt::format("sim-{}.csv", seed), {}), o);
}

TEST(JumpEvents, RealLogsGiveTheirExitDeploymentAndLanding) {
  struct Case {
    std::filesystem::path file;
    double exit_m, deploy_lo_m, deploy_hi_m;
    bool observed;
  };
  // Exit altitudes from tests/data/flysight/README.md (~4.2 and ~4.4 km MSL); test-data-07
  // has no usable solution during its climb above 2.2 km and the first 25 s of freefall
  // (hAcc 100-400 m), so its exit is not observed.
  const std::vector<Case> cases = {
      {fs1("test-data-00.CSV"), 4200.0, 900.0, 1500.0, true},
      {fs2_dir() / "TRACK.CSV", 4400.0, 900.0, 1500.0, true},
      {fs1("test-data-07-BAD-ISC.CSV"), -1.0, 850.0, 1000.0, false},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file.string());
    const Analysis a = analyse(read_track(c.file));
    const Events& e = a.events;
    ASSERT_TRUE(e.jump) << e.statement;
    EXPECT_EQ(e.exit_observed, c.observed);
    if (c.observed) {
      EXPECT_NEAR(e.exit.altitude_m, c.exit_m, 100.0);
      // Speed skydives: the freefall from ~4 km to ~1 km takes 30-45 s.
      EXPECT_GT(e.freefall_time_s, 30.0);
      EXPECT_LT(e.freefall_time_s, 45.0);
    }
    EXPECT_GT(e.deployment.altitude_m, c.deploy_lo_m);
    EXPECT_LT(e.deployment.altitude_m, c.deploy_hi_m);
    ASSERT_TRUE(e.landing.has_value());
    EXPECT_LT(e.landing->altitude_m, e.deployment.altitude_m - 600.0);
    EXPECT_GT(e.landing->t_s, e.deployment.t_s + 60.0);  // minutes under canopy
    // Speed skydivers accelerate through most of the fall, then slow down: no 5 s of
    // steady sea-level-equivalent speed; not a hop-and-pop either.
    EXPECT_FALSE(e.hop_and_pop);
  }
  // The figures docs/jumplog.md quotes, to its precision (1 m, 0.1 s).
  {
    const Events e = analyse(read_track(fs1("test-data-00.CSV"))).events;
    EXPECT_NEAR(e.exit.altitude_m, 4192.0, 0.5);
    EXPECT_NEAR(e.exit.t_s, 1482.9, 0.05);
    EXPECT_NEAR(e.deployment.altitude_m, 1149.0, 0.5);
    EXPECT_NEAR(e.freefall_time_s, 36.4, 0.05);
  }
  {
    const Events e = analyse(read_track(fs2_dir() / "TRACK.CSV")).events;
    EXPECT_NEAR(e.exit.altitude_m, 4354.0, 0.5);
    EXPECT_NEAR(e.deployment.altitude_m, 1125.0, 0.5);
    EXPECT_NEAR(e.freefall_time_s, 38.3, 0.05);
    ASSERT_TRUE(e.landing.has_value());
    EXPECT_NEAR(e.landing->altitude_m, 184.0, 0.5);
  }
  EXPECT_NEAR(analyse(read_track(fs1("test-data-07-BAD-ISC.CSV"))).events.deployment.altitude_m,
              902.0, 0.5);
}

TEST(JumpEvents, GapInsideTheFreefallLeavesTheExitWhereItWas) {
  // test-data-00 with 2 s of rows taken out where the jumper falls at 60 m/s: the exit
  // walk goes on across the gap (both sides are faster than 10 m/s) and finds the same
  // exit, instead of extrapolating a crossing over the gap (which put it 1.9 s early).
  const Track whole = read_track(fs1("test-data-00.CSV"));
  std::ifstream in(fs1("test-data-00.CSV"), std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string cut;
  std::size_t pos = 0;
  long line = 0, dropped = 0;
  bool fast = false;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string row = text.substr(pos, end + 1 - pos);
    ++line;
    if (line > 2 && !fast) {
      std::size_t f = 0;
      for (int k = 0; k < 6; ++k) {
        f = row.find(',', f) + 1;
      }
      fast = std::stod(row.substr(f)) > 60.0;
    }
    if (fast && dropped < 20) {
      ++dropped;
    } else {
      cut += row;
    }
    pos = end + 1;
  }
  ASSERT_EQ(dropped, 20);
  const Analysis a = analyse(whole);
  const Analysis g = analyse(parse_track(cut, "gap.CSV", {}));
  ASSERT_TRUE(g.events.jump);
  bool gap = false;
  for (const auto& d : g.diagnostics) {
    gap = gap || d.rule == "time_gap";
  }
  EXPECT_TRUE(gap);
  EXPECT_TRUE(g.events.exit_observed);
  EXPECT_DOUBLE_EQ(g.events.exit.t_s, a.events.exit.t_s);
  EXPECT_DOUBLE_EQ(g.events.exit.altitude_m, a.events.exit.altitude_m);
}

TEST(JumpEvents, UnitOnTheGroundHasNoJump) {
  const Analysis a = analyse(read_track(fs1("test-data-05-warm-up.CSV")));
  EXPECT_FALSE(a.events.jump);
  EXPECT_NE(a.events.statement.find("no jump"), std::string::npos) << a.events.statement;
  EXPECT_FALSE(a.fit.has_value());
  EXPECT_FALSE(analyse(read_track(fs1("test-data-04-DOS-CRLF.CSV"))).events.jump);
}

TEST(JumpEvents, SimulatedJumpHasItsSteadyStretchAndHopAndPopHasNone) {
  const PointMassFlight f = sitfly_jump();
  const Analysis a = analyse_flight(f, 1);
  const Events& e = a.events;
  ASSERT_TRUE(e.jump);
  EXPECT_TRUE(e.exit_observed);
  EXPECT_NEAR(e.exit.t_s, f.before_exit_s, 0.3);
  EXPECT_NEAR(e.exit.altitude_m, f.exit_altitude_m, 10.0);
  EXPECT_NEAR(e.deployment.altitude_m, f.deploy_altitude_m, 40.0);
  ASSERT_TRUE(e.landing.has_value());
  EXPECT_NEAR(e.landing->altitude_m, f.ground_altitude_m, 15.0);
  ASSERT_TRUE(e.steady.has_value()) << e.statement;
  EXPECT_GT(e.steady->t_end_s - e.steady->t_start_s, 20.0);
  // In steady fall v_D^2 rho CdS/m (1 + small lift term) = 2 g: v_sl ~ sqrt(2g/(rho0 k)).
  const double v_sl =
      std::sqrt(2 * 9.80665 / (atmosphere::kSeaLevelDensity_kgm3 * f.drag_area_per_kg_m2pkg));
  EXPECT_NEAR(e.steady->sea_level_equivalent_vertical_speed_mps, v_sl, 0.05 * v_sl);
  EXPECT_FALSE(e.hop_and_pop);

  PointMassFlight hop = f;
  hop.deploy_altitude_m = f.exit_altitude_m - 250.0;  // ~8 s of freefall
  const Analysis b = analyse_flight(hop, 2);
  ASSERT_TRUE(b.events.jump);
  EXPECT_TRUE(b.events.hop_and_pop) << b.events.statement;
  EXPECT_FALSE(b.events.steady.has_value());
  EXPECT_LT(b.events.freefall_time_s, 12.0);
}

TEST(PointMassFlight, GlidesAtTheRatioOfLiftToDrag) {
  // In calm air the steady glide has |v_h| / v_D = ClS / CdS and the air force balances
  // the weight: 1/2 rho V^2 sqrt(CdS^2 + ClS^2) / m = g (the lift on the upper side).
  PointMassFlight f = sitfly_jump();
  f.wind = {};
  f.v0_W_mps = Eigen::Vector3d(20.0, 0.0, 0.0);
  const auto track = fly_point_mass(f);
  const atmosphere::Us1976 air;
  int checked = 0;
  for (std::size_t i = 1; i + 1 < track.size(); ++i) {
    const TrackPoint& p = track[i];
    if (p.hmsl_m > 1500.0 || p.hmsl_m < 1200.0) {
      continue;
    }
    // The air force is m (dv/dt - g e_D): the fall still slows as the air thickens.
    const Eigen::Vector3d a =
        (track[i + 1].v_W_mps - track[i - 1].v_W_mps) / (track[i + 1].t_s - track[i - 1].t_s);
    const Eigen::Vector3d f_aero =
        a - Eigen::Vector3d(0.0, 0.0, atmosphere::gravity_mps2(p.hmsl_m));
    const double vh = std::hypot(p.v_W_mps.x(), p.v_W_mps.y());
    EXPECT_NEAR(vh / p.v_W_mps.z(), 0.25, 0.01);
    EXPECT_GT(p.v_W_mps.x(), 0.0);  // still gliding the way it went
    const double V = p.v_W_mps.norm();
    const double k = std::hypot(f.drag_area_per_kg_m2pkg, f.lift_area_per_kg_m2pkg);
    EXPECT_NEAR(0.5 * air.at(p.hmsl_m).density_kgm3 * V * V * k, f_aero.norm(), 1e-3);
    // Drag along -v, lift across it: their ratio is ClS / CdS.
    const Eigen::Vector3d e_v = p.v_W_mps / V;
    const double drag = -f_aero.dot(e_v);
    EXPECT_NEAR((f_aero + drag * e_v).norm() / drag, 0.25, 1e-3);
    EXPECT_LT((f_aero + drag * e_v).z(), 0.0);  // the lift holds the jumper up
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(JumpAirData, PerSampleAreasAndSeaLevelSpeedInTheSteadyFall) {
  const PointMassFlight f = sitfly_jump();
  // The fit over the whole freefall: its wind covers the steady stretch's altitudes.
  const Analysis a = analyse_flight(f, 3, false, false);
  ASSERT_TRUE(a.events.steady.has_value());
  const atmosphere::Us1976 air;
  double sum_kd = 0.0, sum_kl = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < a.track.samples.size(); ++i) {
    const GnssSample& s = a.track.samples[i];
    // Within the steady stretch and the fit's window (the altitudes its wind covers).
    if (s.t_s < std::max(a.events.steady->t_start_s, a.fit->t_start_s) ||
        s.t_s > std::min(a.events.steady->t_end_s, a.fit->t_end_s)) {
      continue;
    }
    const AirSample& x = a.air[i];
    EXPECT_NEAR(x.rho_kgm3, air.at(s.hmsl_m).density_kgm3, 1e-12);
    EXPECT_NEAR(x.sea_level_vertical_speed_mps,
                s.v_W_mps.z() * std::sqrt(x.rho_kgm3 / atmosphere::kSeaLevelDensity_kgm3), 1e-12);
    EXPECT_NEAR(x.q_Pa, 0.5 * x.rho_kgm3 * x.airspeed_W_mps.squaredNorm(), 1e-9);
    sum_kd += x.drag_area_per_kg_m2pkg;
    sum_kl += x.lift_area_per_kg_m2pkg;
    ++n;
  }
  ASSERT_GT(n, 100);
  // The smoothed accelerations give CdS/m and ClS/m back on average (white velocity
  // noise of 0.3 m/s: each sample's CdS/m has a noise of ~3 %; ClS/m, a magnitude, is
  // biased up by the noise across v_a).
  EXPECT_NEAR(sum_kd / n, f.drag_area_per_kg_m2pkg, 0.02 * f.drag_area_per_kg_m2pkg);
  EXPECT_NEAR(sum_kl / n, f.lift_area_per_kg_m2pkg, 0.3 * f.lift_area_per_kg_m2pkg);
  // jump.csv: the mass scales the areas.
  const std::string csv = jump_csv(a);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t_s,altitude_m,v_north_mps,v_east_mps,v_down_mps,rho_kgm3,q_Pa,"
            "sea_level_vertical_speed_mps,drag_area_m2,lift_area_m2,airspeed_mps,"
            "drag_area_per_kg_m2pkg,lift_area_per_kg_m2pkg,north_m,east_m,line,flags");
}

TEST(JumpAirData, BarometricDensityIsTheStandardScaledByTheDaysPressureRatio) {
  const Track t = read_track(fs2_dir() / "TRACK.CSV");
  double r = 0.0;
  const auto rho = densities(t, DensitySource::kBaro, &r);
  const auto std_rho = densities(t, DensitySource::kUs1976);
  // The field is at ~180 m MSL: the day's pressure within a few % of the standard's.
  EXPECT_GT(r, 0.97);
  EXPECT_LT(r, 1.03);
  EXPECT_NE(r, 1.0);
  for (std::size_t i = 0; i < t.samples.size(); i += 97) {
    EXPECT_NEAR(rho[i], r * std_rho[i], 1e-15) << i;
  }
  // Without the sensor file: the standard.
  ReadOptions o;
  o.read_sensor = false;
  EXPECT_FALSE(barometric_pressure_ratio(read_track(fs2_dir() / "TRACK.CSV", o)));
}

TEST(JumpFit, NoiselessTrackGivesTheTruth) {
  const PointMassFlight f = sitfly_jump();
  const auto track = fly_point_mass(f);
  AnalysisOptions o;
  o.fit.wind_knot_spacing_m = 1000.0;
  o.fit.drag_per_band = false;
  o.fit.glide_ambiguity = false;  // the point mass's glide does not turn
  o.mass_kg = 80.0;
  const Analysis a = analyse(parse_track(flysight2_track_csv(track), "perfect.csv", {}), o);
  ASSERT_TRUE(a.fit && a.fit->ok) << (a.fit ? a.fit->message : "no fit");
  EXPECT_NEAR(a.fit->drag_area_per_kg_m2pkg, f.drag_area_per_kg_m2pkg, 2e-3 * 0.004);
  EXPECT_NEAR(a.fit->lift_area_per_kg_m2pkg, f.lift_area_per_kg_m2pkg, 2e-2 * 0.001);
  for (std::size_t k = 0; k < a.fit->wind.altitude_m.size(); ++k) {
    const Eigen::Vector2d truth = f.wind.at(a.fit->wind.altitude_m[k]);
    EXPECT_NEAR((a.fit->wind.wind_NE_mps[k] - truth).norm(), 0.0, 0.05) << k;
  }
}

TEST(JumpFit, RoundTripCoverageOverFiftySeeds) {
  // 50 noisy tracks of the same jump (u-blox-like white noise, NoiseModel{}): the
  // identified CdS/m and the wind at every knot must hold the truth within 2 stated u
  // (expected 95.4 %), and the z-scores must have an RMS near 1 (u neither too small nor
  // too large). Binomial: at p = 0.954 and n = 50 draws, P(fewer than 44 covered) < 1 %.
  const PointMassFlight f = sitfly_jump();
  int drag_in = 0, lift_in = 0, wind_in = 0, wind_n = 0, fits = 0;
  double z2_drag = 0.0, z2_wind = 0.0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Analysis a = analyse_flight(f, seed);
    ASSERT_TRUE(a.fit && a.fit->ok) << seed << ": " << (a.fit ? a.fit->message : "no fit");
    ++fits;
    const FitResult& r = *a.fit;
    const double zd =
        (r.drag_area_per_kg_m2pkg - f.drag_area_per_kg_m2pkg) / r.u_drag_area_per_kg_m2pkg;
    z2_drag += zd * zd;
    drag_in += std::abs(zd) <= 2.0 ? 1 : 0;
    const double zl =
        (r.lift_area_per_kg_m2pkg - f.lift_area_per_kg_m2pkg) / r.u_lift_area_per_kg_m2pkg;
    lift_in += std::abs(zl) <= 2.0 ? 1 : 0;
    for (std::size_t k = 0; k < r.wind.altitude_m.size(); ++k) {
      const Eigen::Vector2d truth = f.wind.at(r.wind.altitude_m[k]);
      for (int c = 0; c < 2; ++c) {
        const double z = (r.wind.wind_NE_mps[k][c] - truth[c]) / r.u_wind_NE_mps[k][c];
        z2_wind += z * z;
        wind_in += std::abs(z) <= 2.0 ? 1 : 0;
        ++wind_n;
      }
    }
    // The drag area in m^2 of jump.json is the same number times the mass.
    EXPECT_NEAR(r.drag_area_per_kg_m2pkg * 80.0, f.drag_area_per_kg_m2pkg * 80.0,
                6.0 * r.u_drag_area_per_kg_m2pkg * 80.0);
  }
  const double rms_drag = std::sqrt(z2_drag / fits);
  const double rms_wind = std::sqrt(z2_wind / wind_n);
  RecordProperty("drag_coverage", drag_in);
  RecordProperty("wind_coverage_permille", 1000 * wind_in / wind_n);
  std::cout << fmt::format(
      "round trip over {} seeds: CdS/m within 2u in {}/{} ({} %), ClS/m {}/{}, wind components "
      "{}/{} ({} %); z RMS drag {}, wind {}\n",
      fits, drag_in, fits, 100.0 * drag_in / fits, lift_in, fits, wind_in, wind_n,
      100.0 * wind_in / wind_n, rms_drag, rms_wind);
  EXPECT_GE(drag_in, 44);
  EXPECT_GE(lift_in, 44);
  EXPECT_GE(wind_in, static_cast<int>(0.88 * wind_n));
  EXPECT_GT(rms_drag, 0.6);
  EXPECT_LT(rms_drag, 1.4);
  EXPECT_GT(rms_wind, 0.6);
  EXPECT_LT(rms_wind, 1.4);
}

bool has_rule(const Analysis& a, const std::string& rule) {
  return std::any_of(a.diagnostics.begin(), a.diagnostics.end(),
                     [&](const Diagnostic& d) { return d.rule == rule; });
}

TEST(JumpFit, IterationLimitIsAReportedOutcomeNotASilentFallback) {
  // The sit-fly jump (ClS/m 0.001), seed 1, constant drag area. Ceres needs 11 iterations
  // with the lift free and 5 with it held at 0 (Ceres 2.x, measured): at a limit of 8 the
  // free attempt stops unfinished, and the fit falls back to the lift held at 0. That is
  // reported (fit_iteration_limit, lift_held, jump.json) and the drag area is flagged as
  // conditional on no lift, which it is: it carries the lift's share of the force.
  const auto track = add_gnss_noise(fly_point_mass(sitfly_jump()), NoiseModel{}, 1);
  const Track t = parse_track(flysight2_track_csv(track), "sim.csv", {});
  AnalysisOptions o;
  o.fit.drag_per_band = false;
  o.mass_kg = 80.0;
  const Analysis full = analyse(t, o);
  ASSERT_TRUE(full.fit && full.fit->ok);
  EXPECT_TRUE(full.fit->lift_identified);
  EXPECT_FALSE(full.fit->iteration_limit_reached);
  EXPECT_EQ(full.fit->lift_held_reason, "");
  EXPECT_FALSE(has_rule(full, "fit_iteration_limit"));
  EXPECT_FALSE(has_rule(full, "lift_held"));
  const Json jf = jump_json(full, Json::object());
  EXPECT_TRUE(jf["identified"]["lift_identified"].get<bool>());
  EXPECT_TRUE(jf["identified"]["lift_held_reason"].is_null());
  EXPECT_FALSE(jf["identified"]["drag_conditional_on_zero_lift"].get<bool>());
  EXPECT_FALSE(jf["identified"]["iteration_limit_reached"].get<bool>());

  o.fit.max_iterations = 8;
  const Analysis held = analyse(t, o);
  ASSERT_TRUE(held.fit && held.fit->ok) << held.fit->message;
  const FitResult& r = *held.fit;
  EXPECT_FALSE(r.lift_identified);
  EXPECT_EQ(r.lift_area_per_kg_m2pkg, 0.0);
  EXPECT_TRUE(r.iteration_limit_reached);
  EXPECT_EQ(r.lift_held_reason.rfind("iteration_limit: Ceres stopped at the iteration limit (8 "
                                     "iterations, FitOptions::max_iterations) with the lift "
                                     "area free",
                                     0),
            0U)
      << r.lift_held_reason;
  // Said once: the iteration limit's diagnostic says the lift was then held (no second
  // lift_held diagnostic, no Ceres internals, the residual statement without the reason).
  EXPECT_TRUE(has_rule(held, "fit_iteration_limit"));
  EXPECT_FALSE(has_rule(held, "lift_held"));
  EXPECT_EQ(r.residual_statement.find("iteration_limit"), std::string::npos);
  EXPECT_NE(r.residual_statement.find("conditional on no lift"), std::string::npos);
  const Json jh = jump_json(held, Json::object());
  EXPECT_FALSE(jh["identified"]["lift_identified"].get<bool>());
  EXPECT_EQ(jh["identified"]["lift_held_reason"], r.lift_held_reason);
  EXPECT_TRUE(jh["identified"]["drag_conditional_on_zero_lift"].get<bool>());
  EXPECT_TRUE(jh["identified"]["iteration_limit_reached"].get<bool>());
  // Conditional indeed: without the lift the drag area is off the truth by many u.
  EXPECT_GT(std::abs(r.drag_area_per_kg_m2pkg - 0.004), 5.0 * r.u_drag_area_per_kg_m2pkg);
  EXPECT_LT(std::abs(full.fit->drag_area_per_kg_m2pkg - 0.004),
            3.0 * full.fit->u_drag_area_per_kg_m2pkg);

  // At a limit of 3 neither attempt finishes: no fit, and the message says both.
  o.fit.max_iterations = 3;
  const Analysis none = analyse(t, o);
  ASSERT_TRUE(none.fit);
  EXPECT_FALSE(none.fit->ok);
  EXPECT_TRUE(none.fit->iteration_limit_reached);
  EXPECT_NE(none.fit->message.find("with the lift area free"), std::string::npos);
  EXPECT_NE(none.fit->message.find("; then iteration_limit: Ceres stopped at the iteration "
                                   "limit (3 iterations, FitOptions::max_iterations) with the "
                                   "lift area held at 0"),
            std::string::npos)
      << none.fit->message;
  EXPECT_TRUE(has_rule(none, "fit_iteration_limit"));
  EXPECT_TRUE(has_rule(none, "fit_failed"));
  EXPECT_TRUE(jump_json(none, Json::object())["identified"].is_null());
}

TEST(JumpFit, RealLogsAreIdentifiedWithTheirResidualCheck) {
  // The figures docs/jumplog.md quotes, to its precision. FlySight 2: the steady phase is
  // the head-down fall [1735.6, 1750.6] s, CdS/m 0.00070 +- 0.000032 m^2/kg (0.060 m^2 at
  // 85 kg), chi2/dof 2.1. test-data-00: the steady phase [1488.9, 1505.9] s, CdS/m
  // 0.00113 +- 0.0000275, chi2/dof 0.63.
  {
    const Analysis a = analyse(read_track(fs2_dir() / "TRACK.CSV"));
    ASSERT_TRUE(a.fit && a.fit->ok) << (a.fit ? a.fit->message : "no fit");
    ASSERT_TRUE(a.phases.found) << a.phases.statement;
    EXPECT_NEAR(a.fit->t_start_s, 1735.6, 0.05);
    EXPECT_NEAR(a.fit->t_end_s, 1750.6, 0.05);
    EXPECT_NEAR(a.fit->drag_area_per_kg_m2pkg, 0.00070, 0.000005);
    EXPECT_NEAR(a.fit->u_drag_area_per_kg_m2pkg, 0.000032, 0.0000005);
    EXPECT_NEAR(a.fit->chi2_per_dof, 2.1, 0.05);
  }
  {
    const Analysis a = analyse(read_track(fs1("test-data-00.CSV")));
    ASSERT_TRUE(a.fit && a.fit->ok) << (a.fit ? a.fit->message : "no fit");
    ASSERT_TRUE(a.phases.found) << a.phases.statement;
    EXPECT_NEAR(a.fit->t_start_s, 1488.9, 0.05);
    EXPECT_NEAR(a.fit->t_end_s, 1505.9, 0.05);
    EXPECT_NEAR(a.fit->drag_area_per_kg_m2pkg, 0.00113, 0.000005);
    EXPECT_NEAR(a.fit->u_drag_area_per_kg_m2pkg, 0.0000275, 0.0000005);
    EXPECT_NEAR(a.fit->chi2_per_dof, 0.63, 0.005);
  }
}

}  // namespace
}  // namespace sitfly::jumplog

namespace sitfly::jumplog {
namespace {

// Without a known wind the glide angle does not cut the freefall (phases.hpp): an unknown
// wind moves the split of the air force into drag and lift. 40 s of per-sample air data,
// the drag area per kg up by 0.15 in ln at 20 s (a change of position), the glide angle
// atan(ClS / CdS) up by 0.5 rad at 12 s (what an unknown wind can do): two pieces, cut at
// 20 s, and the glide angle not reported; with the wind known, three.
TEST(JumpPhases, TheGlideAngleCutsOnlyWhereTheWindIsKnown) {
  Track track;
  std::vector<AirSample> air;
  for (int i = 0; i <= 400; ++i) {
    GnssSample s;
    s.t_s = 0.1 * i;
    s.hmsl_m = 4000.0 - 50.0 * s.t_s;
    track.samples.push_back(s);
    AirSample a;
    a.drag_area_per_kg_m2pkg = s.t_s < 20.0 ? 0.004 : 0.004 * std::exp(0.15);
    a.lift_area_per_kg_m2pkg = a.drag_area_per_kg_m2pkg * std::tan(s.t_s < 12.0 ? 0.1 : 0.6);
    a.sea_level_vertical_speed_mps = 60.0;
    air.push_back(a);
  }
  Events e;
  e.jump = true;
  e.exit.t_s = 0.0;
  e.exit.altitude_m = 4000.0;
  const Phases unknown = find_phases(track, air, e, 0.0, 40.0, false);
  ASSERT_EQ(unknown.phases.size(), 3U) << unknown.statement;  // exit and two pieces
  EXPECT_NEAR(unknown.phases[2].t_start_s, 20.0, 1e-9);
  for (const auto& p : unknown.phases) {
    EXPECT_TRUE(std::isnan(p.glide_angle_rad)) << p.kind;
  }
  const Phases known = find_phases(track, air, e, 0.0, 40.0, true);
  ASSERT_EQ(known.phases.size(), 4U) << known.statement;
  EXPECT_NEAR(known.phases[2].t_start_s, 12.0, 1e-9);
  EXPECT_NEAR(known.phases[3].t_start_s, 20.0, 1e-9);
  EXPECT_NEAR(known.phases[1].glide_angle_rad, 0.1, 1e-9);
}

}  // namespace
}  // namespace sitfly::jumplog

namespace sitfly::jumplog {
namespace {

/// 40 s of per-sample air data at 10 Hz, the drag area per kg `drag(t)` times
/// exp(noise), the noise Gaussian of sd `noise_sd` in ln (seeded), no lift.
struct AirSeries {
  Track track;
  std::vector<AirSample> air;
  Events events;
};

template <class Drag>
AirSeries air_series(Drag drag, double noise_sd, std::uint64_t seed) {
  AirSeries s;
  Rng rng(seed);
  for (int i = 0; i <= 400; ++i) {
    GnssSample g;
    g.t_s = 0.1 * i;
    g.hmsl_m = 4000.0 - 50.0 * g.t_s;
    s.track.samples.push_back(g);
    AirSample a;
    a.drag_area_per_kg_m2pkg = drag(g.t_s) * std::exp(noise_sd * rng.normal());
    a.sea_level_vertical_speed_mps = 60.0;
    s.air.push_back(a);
  }
  s.events.jump = true;
  s.events.exit.t_s = 0.0;
  s.events.exit.altitude_m = 4000.0;
  return s;
}

// The track-off is a last piece with less drag than the steady fall (the jumper tracks
// away: a flatter, faster body); a last piece with more drag is a transition.
TEST(JumpPhases, TheTrackOffIsALastPieceWithLessDragThanTheSteadyFall) {
  for (const double step : {-0.4, 0.4}) {
    const AirSeries s =
        air_series([&](double t) { return t < 30.0 ? 0.004 : 0.004 * std::exp(step); }, 0.0, 1);
    const Phases p = find_phases(s.track, s.air, s.events, 0.0, 40.0, false);
    ASSERT_TRUE(p.found) << p.statement;
    ASSERT_EQ(p.phases.size(), 3U) << p.statement;  // exit, the steady fall, the last piece
    EXPECT_EQ(p.phases[1].kind, "steady");
    EXPECT_NEAR(p.phases[2].t_start_s, 30.0, 1e-9);
    EXPECT_EQ(p.phases[2].kind, step < 0.0 ? "track_off" : "transition") << step;
  }
}

// A split is kept only where it lowers the sum of squares by more than its penalty
// (phases.cpp): a body that does not change position, seen through noise of sd 0.3 in
// ln CdS per sample, is one steady piece. Measured: 46 of 50 seeds (a rate of ~0.92);
// asserted: at least 41, that rate's binomial 1 % lower bound.
TEST(JumpPhases, NoiseAloneDoesNotCutTheSteadyFall) {
  int one_piece = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const AirSeries s = air_series([](double) { return 0.004; }, 0.3, seed);
    const Phases p = find_phases(s.track, s.air, s.events, 0.0, 40.0, false);
    one_piece += p.found && p.phases.size() == 2U ? 1 : 0;
  }
  std::cout << "noise alone: one steady piece in " << one_piece << " of 50 seeds\n";
  EXPECT_GE(one_piece, 41);
}

}  // namespace
}  // namespace sitfly::jumplog

namespace sitfly::jumplog {
namespace {

bool has(const std::vector<Diagnostic>& d, const std::string& rule) {
  return std::any_of(d.begin(), d.end(), [&](const Diagnostic& x) { return x.rule == rule; });
}

// Each outcome of fit_flight's two attempts is said once, with its reason: the lift held
// at 0 because its free fit was rank deficient (or did not converge) is lift_held, named;
// an iteration limit is fit_iteration_limit alone; no fit is fit_failed.
TEST(JumpFit, EachOutcomeOfTheTwoAttemptsIsDiagnosedOnceWithItsReason) {
  FitResult r;
  r.ok = true;
  r.t_start_s = 10.0;
  r.t_end_s = 40.0;
  r.lift_identified = true;
  EXPECT_TRUE(fit_diagnostics(r, "log.csv", 100).empty());

  r.lift_identified = false;
  r.lift_held_reason = "rank_deficient: the Jacobian with the lift area free is rank deficient";
  auto d = fit_diagnostics(r, "log.csv", 100);
  ASSERT_EQ(d.size(), 1U);
  EXPECT_EQ(d[0].rule, "lift_held");
  EXPECT_EQ(d[0].file, "log.csv");
  EXPECT_NE(d[0].message.find("(rank_deficient: the Jacobian"), std::string::npos) << d[0].message;
  EXPECT_NE(d[0].message.find("conditional on no lift"), std::string::npos) << d[0].message;
  r.lift_held_reason = "not_converged: Ceres did not converge with the lift area free: x";
  EXPECT_TRUE(has(fit_diagnostics(r, "log.csv", 100), "lift_held"));

  r.lift_held_reason = "iteration_limit: Ceres stopped at the iteration limit";
  r.iteration_limit_reached = true;
  d = fit_diagnostics(r, "log.csv", 100);
  ASSERT_EQ(d.size(), 1U);
  EXPECT_EQ(d[0].rule, "fit_iteration_limit");
  EXPECT_NE(d[0].message.find("over [10, 40] s: Ceres stopped at the 100-iteration limit (with "
                              "the lift free: the lift was then held at 0)"),
            std::string::npos)
      << d[0].message;

  r.ok = false;
  r.message = "iteration_limit: both";
  d = fit_diagnostics(r, "log.csv", 100);
  EXPECT_TRUE(has(d, "fit_iteration_limit"));
  EXPECT_TRUE(has(d, "fit_failed"));
  EXPECT_FALSE(has(d, "lift_held"));
}

}  // namespace
}  // namespace sitfly::jumplog

namespace sitfly::jumplog {
namespace {

// The phases' noise from a series' differences (median.hpp) is the normal's sigma: over
// 100 seeds of 2000 values of sigma 0.3 about a level with three steps of 2 sigma, the
// mean estimate within 1 % of 0.3 (its standard error there ~0.25 %; without the
// 0.6745 sqrt 2 it is 4.6 % low).
TEST(JumpPhases, TheNoiseFromDifferencesIsTheNormalsSigma) {
  double sum = 0.0;
  for (int seed = 1; seed <= 100; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed) * 977U + 5U);
    std::vector<double> x;
    for (int i = 0; i < 2000; ++i) {
      x.push_back(0.6 * (i / 500) + 0.3 * rng.normal());
    }
    sum += detail::difference_noise_sigma(x);
  }
  std::cout << fmt::format("noise from differences over 100 seeds: mean {:.5f} for 0.3\n",
                           sum / 100.0);
  EXPECT_NEAR(sum / 100.0, 0.3, 0.003);
}

}  // namespace
}  // namespace sitfly::jumplog
