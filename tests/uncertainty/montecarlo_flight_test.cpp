// Monte Carlo flights of the bundled model A (montecarlo_flight.hpp): the default
// numerics (Dormand-Prince 1e-7) give the distribution RK4 at 2 ms gives, the drawn
// factor and temperature act on the fall rate as the physics says, and jumper-level
// inputs widen the fit-only interval.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "uncertainty/montecarlo_flight.hpp"
#include "validation/validate.hpp"

namespace sitfly::uncertainty {
namespace {

namespace fs = std::filesystem;
const fs::path kSource(SITFLY_SOURCE_DIR);

const aero::Model& model_a() {
  static const aero::Model m =
      aero::read_model_json(kSource / "identification" / "sitfly-2010" / "A.json");
  return m;
}

validation::FlightSetup paper_case() {
  validation::FlightSetup s;  // 70 kg, the model's 1.7 m, 2000 m from rest
  s.request.jumper.pose_directory = kSource / "data" / "poses";
  return s;
}

const std::vector<double> kAltitudes_m = MonteCarloOptions{}.altitudes_m;

/// Largest |a - b| / |b| over the metrics of two runs of the same draws.
double max_relative_difference(const std::vector<DrawResult>& a, const std::vector<DrawResult>& b,
                               const std::vector<double>& altitudes_m) {
  double worst = 0.0;
  for (const auto& def : metric_definitions(altitudes_m)) {
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_TRUE(a[k].metrics.ok && b[k].metrics.ok);
      const double x = def.get(a[k].metrics);
      const double y = def.get(b[k].metrics);
      worst = std::max(worst, std::abs(x - y) / std::abs(y));
    }
  }
  return worst;
}

TEST(MonteCarloFlight, DefaultNumericsGiveTheDistributionOfRk4) {
  // Every draw flown twice: the per-draw outputs agree to far below the spread, so the
  // distributions (every quantile) agree a fortiori.
  MonteCarloOptions o;
  o.draws = 24;
  o.inputs = drawable_inputs(InputSet::all(), {});
  MonteCarloNumerics rk4;
  rk4.integrator = simulation::Integrator::kRk4;
  rk4.step_s = 2e-3;
  const auto a = run_montecarlo(model_a(), paper_case(), o);
  const auto b = run_montecarlo(model_a(), paper_case(), o, rk4);
  EXPECT_LT(max_relative_difference(a, b, o.altitudes_m), 2e-5);
  const auto sa = summarise(a, o.altitudes_m);
  const auto sb = summarise(b, o.altitudes_m);
  for (std::size_t i = 0; i < sa.size(); ++i) {
    const double width = sb[i].p97_5 - sb[i].p2_5;
    EXPECT_GT(width, 0.0);
    EXPECT_LT(std::abs(sa[i].p2_5 - sb[i].p2_5), 1e-3 * width) << sa[i].name;
    EXPECT_LT(std::abs(sa[i].p97_5 - sb[i].p97_5), 1e-3 * width) << sa[i].name;
  }
}

TEST(MonteCarloFlight, ScaleFactorAndWarmAirActOnTheFallRate) {
  const simulation::FlightRequest nominal = nominal_request(model_a(), paper_case());
  const MonteCarloNumerics numerics;
  const DrawMetrics base = fly_draw(nominal, numerics, kAltitudes_m);
  ASSERT_TRUE(base.ok) << base.message;
  // All coefficients x f: v_t = sqrt(2 m g / (rho S C_R f)) ~ f^-1/2 (quasi_steady.hpp).
  simulation::FlightRequest scaled = nominal;
  scaled.aero.coefficient_scale = 1.21;
  const DrawMetrics s = fly_draw(scaled, numerics, kAltitudes_m);
  // +15 K at the same pressure: rho ~ 1/T, v_t ~ sqrt(T).
  simulation::FlightRequest warm = nominal;
  warm.environment.temperature_offset_K = 15.0;
  const DrawMetrics w = fly_draw(warm, numerics, kAltitudes_m);
  const atmosphere::Us1976 air;
  for (std::size_t i = 0; i < kAltitudes_m.size(); ++i) {
    if (kAltitudes_m[i] > 1000.0) {
      continue;  // still accelerating at 1500 m: not yet at v_t
    }
    const double v = base.speed_at_altitude_mps[i];
    // Below 1000 m the jumper lags v_t by under 1 % (docs/validation.md): 1 % tolerance.
    EXPECT_NEAR(s.speed_at_altitude_mps[i] / v, 1.0 / 1.1, 0.01) << kAltitudes_m[i];
    const double t = air.at(kAltitudes_m[i]).temperature_K;
    EXPECT_NEAR(w.speed_at_altitude_mps[i] / v, std::sqrt((t + 15.0) / t), 0.01);
  }
  EXPECT_LT(w.fall_time_s, base.fall_time_s);
  EXPECT_GT(s.fall_time_s, base.fall_time_s);
}

TEST(MonteCarloFlight, DrawsFlyWithTheSetupsDragRiseWithMach) {
  // From 30 km the jumper passes Mach 0.6 (docs/simulation.md): with the bluff-body
  // drag rise (K >= 1, > 1 above Mach 0.6) every draw falls slower, hence longer; the
  // provenance says so, so shards flown with and without it do not merge.
  validation::FlightSetup high = paper_case();
  high.request.initial.altitude_m = 30000.0;
  MonteCarloOptions o;
  o.draws = 3;
  const auto none = run_montecarlo(model_a(), high, o);
  high.request.aero.compressibility = simulation::Compressibility::kBluffBody;
  const auto rise = run_montecarlo(model_a(), high, o);
  ASSERT_EQ(none.size(), rise.size());
  for (std::size_t k = 0; k < none.size(); ++k) {
    ASSERT_TRUE(none[k].metrics.ok && rise[k].metrics.ok) << k;
    EXPECT_GT(rise[k].metrics.fall_time_s, none[k].metrics.fall_time_s + 0.5) << k;
  }
  simulation::FlightRequest f;
  EXPECT_FALSE(montecarlo_flight_json(f, {}).contains("compressibility"));
  f.aero.compressibility = simulation::Compressibility::kBluffBody;
  EXPECT_EQ(montecarlo_flight_json(f, {}).at("compressibility"), "bluff-body");
}

TEST(MonteCarloFlight, NominalDrawFliesAsValidatesLongitudinalFlight) {
  // The same jumper, aerodynamics (the body model by default) and numerics (RK4 at 2 ms)
  // as validate's agreement-table flight: the same fall to the event tolerances.
  validation::ValidateOptions vo;
  vo.flight = paper_case();
  const validation::ValidationResult v = validation::validate(model_a(), vo);
  ASSERT_EQ(v.longitudinal_simulation.status, simulation::Status::kOk);
  MonteCarloNumerics rk4;
  rk4.integrator = simulation::Integrator::kRk4;
  rk4.step_s = vo.flight.numerics.step_s;
  const simulation::FlightRequest nominal = nominal_request(model_a(), paper_case());
  const DrawMetrics m = fly_draw(nominal, rk4, kAltitudes_m);
  ASSERT_TRUE(m.ok) << m.message;
  const auto& s = v.longitudinal_simulation.summary;
  EXPECT_NEAR(m.fall_time_s, s.fall_time_s, 1e-6);
  EXPECT_NEAR(m.drift_m, s.drift_m, 1e-4);
  // And the strip estimates fly differently (so the check above can tell them apart).
  simulation::FlightRequest strip = nominal;
  strip.aero.rate_model = simulation::RateModel::kStrip;
  const DrawMetrics k = fly_draw(strip, rk4, kAltitudes_m);
  std::cout << "fall " << m.fall_time_s << " vs strip " << k.fall_time_s << ", drift " << m.drift_m
            << " vs " << k.drift_m << "\n";
  EXPECT_GT(std::abs(k.drift_m - m.drift_m), 1e-2);
}

TEST(MonteCarloFlight, JumperInputsWidenTheFitOnlyInterval) {
  MonteCarloOptions o;
  o.draws = 40;
  const auto fit = summarise(run_montecarlo(model_a(), paper_case(), o), o.altitudes_m);
  o.inputs = drawable_inputs(InputSet::all(), {});
  const auto all = summarise(run_montecarlo(model_a(), paper_case(), o), o.altitudes_m);
  // Speed at 1000 m: the fit alone spreads by ~0.1 m/s; mass (1.5 kg: ~0.8 m/s) and the
  // scale factor (8 %: ~3 m/s) spread it by metres per second.
  EXPECT_GT(all[1].std, 10.0 * fit[1].std);
  EXPECT_NEAR(all[1].mean, fit[1].mean, 0.05 * fit[1].mean);
}

TEST(MonteCarloFlight, EveryChoiceOfTheRequestReachesTheDraws) {
  // A draw is the nominal request with the drawn fields perturbed: every other choice
  // (table, rig, derivatives, lateral rule, compressibility, Earth, gravity, wind, the
  // initial state, the stops) is the request's, whatever the inputs drawn.
  validation::FlightSetup setup = paper_case();
  simulation::FlightRequest& r = setup.request;
  r.jumper.body.table = body::TableSource::kDeLeva;
  r.jumper.body.rig_mass_kg = 11.0;
  r.aero.rate_model = simulation::RateModel::kStrip;
  r.aero.identified.derivatives.Cmq = -30.0;
  r.aero.identified.lateral_at_zero_beta = aero::LateralAtZeroBeta::kZero;
  r.aero.identified.reference_area_m2 = 0.6;
  r.aero.compressibility = simulation::Compressibility::kBluffBody;
  r.environment.earth = simulation::EarthModel::kWgs84Rotating;
  r.environment.latitude_rad = 0.8;
  r.environment.wind = atmosphere::WindProfile({{0.0, {0.0, 5.0, 0.0}}, {3000.0, {0.0, 9.0, 0.0}}});
  r.initial.altitude_m = 3000.0;
  r.initial.v_WRo_W_mps = {30.0, 0.0, 0.0};
  r.open_altitude_m = 900.0;
  r.ground_altitude_m = 100.0;
  const simulation::FlightRequest nominal = nominal_request(model_a(), setup);
  MonteCarloOptions o;
  o.draws = 6;
  o.threads = 1;
  o.inputs = drawable_inputs(InputSet::all(), r.environment.wind);
  std::vector<simulation::FlightRequest> draws;
  const DrawSimulator capture = [&draws](const simulation::FlightRequest& d) {
    draws.push_back(d);  // one thread
    return DrawMetrics{};
  };
  (void)run_draws(nominal, capture, o);
  ASSERT_EQ(draws.size(), 6U);
  const auto choices = [](const simulation::FlightRequest& q) {
    Json j = simulation::request_json(q);
    for (const char* drawn : {"mass_kg", "stature_m", "coefficient_scale", "temperature_offset_K",
                              "wind_scale", "wind_direction_deg"}) {
      j.erase(drawn);
    }
    return j;
  };
  const Json expected = choices(nominal);
  for (const char* key : {"segment_table", "rig_mass_kg", "derivatives", "lateral_zero_beta",
                          "reference_area_m2", "compressibility", "earth", "latitude_deg",
                          "wind_knots_m_mps", "initial_velocity_NED_mps", "open_altitude_m"}) {
    EXPECT_TRUE(expected.contains(key)) << key;
  }
  EXPECT_EQ(expected.at("rate_model"), "strip");
  for (const auto& d : draws) {
    EXPECT_EQ(choices(d), expected);
    EXPECT_EQ(d.jumper.pose_directory, nominal.jumper.pose_directory);
    EXPECT_NE(d.jumper.mass_kg, nominal.jumper.mass_kg);  // and the drawn ones are drawn
    EXPECT_NE(d.environment.wind_scale, 1.0);
    EXPECT_NE(d.jumper.pose_angles->angles_rad, nominal.jumper.pose_angles->angles_rad);
  }
}

}  // namespace
}  // namespace sitfly::uncertainty
