// Jumper-level Monte Carlo inputs (jumper_inputs.hpp) and the variance shares (sobol.hpp):
// draws follow their spreads, a fit-only run draws what it drew before, the air and
// wind transforms, and the Sobol estimators recover known indices over many seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "../validation/scoped_temp_dir.hpp"
#include "atmosphere/atmosphere.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/sutherland.hpp"
#include "common/units.hpp"
#include "uncertainty/jumper_inputs.hpp"
#include "uncertainty/montecarlo.hpp"
#include "uncertainty/sobol.hpp"

namespace sitfly::uncertainty {
namespace {

namespace fs = std::filesystem;

aero::Model one_parameter_model() {
  aero::Model m;
  m.configuration = "T";
  aero::CoefficientModel cx;
  cx.structure = {aero::StructureKind::kPolynomial, 0};
  cx.parameter_names = {"p0"};
  cx.parameters = Eigen::VectorXd::Constant(1, 0.8);
  cx.covariance = Eigen::MatrixXd::Constant(1, 1, 1e-4);
  cx.alpha_min_rad = -0.5;
  cx.alpha_max_rad = 0.5;
  m.coefficients[aero::Coefficient::Cx] = cx;
  return m;
}

simulation::FlightRequest nominal() {
  simulation::FlightRequest j;
  j.aero.models = {one_parameter_model()};
  j.jumper.mass_kg = 70.0;
  j.jumper.stature_m = 1.7;
  j.jumper.pose_angles = body::Pose{};
  return j;
}

TEST(JumperInputs, FitOnlyDrawsWhatTheFitAloneDrew) {
  const simulation::FlightRequest n = nominal();
  for (long k = 0; k < 20; ++k) {
    const std::uint64_t s = draw_seed(42, k);
    const simulation::FlightRequest d =
        draw_jumper(n, InputSpreads{}, InputSet::fit_only(), input_seeds(s));
    EXPECT_EQ(d.aero.models.front().coefficients.at(aero::Coefficient::Cx).parameters,
              perturbed_model(n.aero.models.front(), s)
                  .coefficients.at(aero::Coefficient::Cx)
                  .parameters);
    EXPECT_EQ(d.jumper.mass_kg, 70.0);
    EXPECT_EQ(d.jumper.stature_m, 1.7);
    EXPECT_EQ(d.aero.coefficient_scale, 1.0);
    EXPECT_EQ(d.environment.temperature_offset_K, 0.0);
    EXPECT_EQ(d.jumper.pose_angles->angles_rad, n.jumper.pose_angles->angles_rad);
  }
}

TEST(JumperInputs, DrawsFollowTheirSpreads) {
  const simulation::FlightRequest n = nominal();
  InputSpreads spreads;
  spreads.mass_kg = 3.0;
  spreads.joint_deg[static_cast<std::size_t>(body::Joint::kLeftKneeFlexion)] = 10.0;
  const int draws = 20000;
  double sm = 0, ssm = 0, sl = 0, ssl = 0, sk = 0, ssk = 0, below_one = 0;
  for (int k = 0; k < draws; ++k) {
    const simulation::FlightRequest d =
        draw_jumper(n, spreads, InputSet::all(), input_seeds(draw_seed(3, k)));
    sm += d.jumper.mass_kg - 70.0;
    ssm += (d.jumper.mass_kg - 70.0) * (d.jumper.mass_kg - 70.0);
    const double l = std::log(d.aero.coefficient_scale);
    sl += l;
    ssl += l * l;
    const double knee = rad_to_deg((*d.jumper.pose_angles)[body::Joint::kLeftKneeFlexion]);
    sk += knee;
    ssk += knee * knee;
    below_one += d.aero.coefficient_scale < 1.0 ? 1 : 0;
  }
  const double n_d = draws;
  // 5 standard errors: sigma/sqrt(n) for a mean, sigma^2 sqrt(2/n) for a variance.
  EXPECT_NEAR(sm / n_d, 0.0, 5 * 3.0 / std::sqrt(n_d));
  EXPECT_NEAR(ssm / n_d, 9.0, 5 * 9.0 * std::sqrt(2.0 / n_d));
  EXPECT_NEAR(sl / n_d, 0.0, 5 * 0.08 / std::sqrt(n_d));
  EXPECT_NEAR(ssl / n_d, 0.0064, 5 * 0.0064 * std::sqrt(2.0 / n_d));
  EXPECT_NEAR(ssk / n_d, 100.0, 5 * 100.0 * std::sqrt(2.0 / n_d));
  EXPECT_NEAR(sk / n_d, 0.0, 5 * 10.0 / std::sqrt(n_d));
  // Median 1: half the factors below 1 (binomial standard error 0.5/sqrt(n)).
  EXPECT_NEAR(below_one / n_d, 0.5, 5 * 0.5 / std::sqrt(n_d));
}

TEST(JumperInputs, ASpreadOfZeroHoldsTheInputAndInputsAreIndependent) {
  const simulation::FlightRequest n = nominal();
  InputSpreads spreads;
  spreads.mass_kg = 0.0;
  double cross = 0.0;
  const int draws = 4000;
  for (int k = 0; k < draws; ++k) {
    const simulation::FlightRequest d =
        draw_jumper(n, spreads, InputSet::all(), input_seeds(draw_seed(5, k)));
    EXPECT_EQ(d.jumper.mass_kg, 70.0);
    cross += (d.jumper.stature_m - 1.7) / 0.01 * d.environment.temperature_offset_K / 8.0;
  }
  // Correlation of two independent standard normals: standard error 1/sqrt(n).
  EXPECT_NEAR(cross / draws, 0.0, 5.0 / std::sqrt(static_cast<double>(draws)));
}

TEST(JumperInputs, InputSetAndSpreadOverridesParse) {
  EXPECT_EQ(to_string(parse_input_set("all")),
            "fit,mass,stature,pose,scale,temperature,wind-scale,wind-direction");
  EXPECT_EQ(to_string(parse_input_set("fit")), "fit");
  EXPECT_EQ(to_string(parse_input_set("mass,fit")), "fit,mass");
  EXPECT_THROW((void)parse_input_set("fit,weight"), Error);
  EXPECT_THROW((void)parse_input_set(""), Error);
  InputSpreads s;
  apply_spread_override(&s, "mass=3");
  apply_spread_override(&s, "knee_flexion=8");
  apply_spread_override(&s, "right_elbow_flexion=1");
  apply_spread_override(&s, "wind-direction=45");
  EXPECT_EQ(s.mass_kg, 3.0);
  EXPECT_EQ(s.joint_deg[static_cast<std::size_t>(body::Joint::kLeftKneeFlexion)], 8.0);
  EXPECT_EQ(s.joint_deg[static_cast<std::size_t>(body::Joint::kRightKneeFlexion)], 8.0);
  EXPECT_EQ(s.joint_deg[static_cast<std::size_t>(body::Joint::kRightElbowFlexion)], 1.0);
  EXPECT_EQ(s.joint_deg[static_cast<std::size_t>(body::Joint::kLeftElbowFlexion)], 5.0);
  EXPECT_EQ(s.wind_direction_deg, 45.0);
  for (const char* bad : {"mass", "mass=-1", "mass=nan", "weight=3", "mass=x"}) {
    EXPECT_THROW(apply_spread_override(&s, bad), Error) << bad;
  }
}

TEST(JumperInputs, TemperatureOffsetKeepsThePressureOfTheAltitude) {
  const atmosphere::Us1976 standard;
  const atmosphere::OffsetAtmosphere same(0.0);
  const atmosphere::OffsetAtmosphere warm(15.0);
  for (const double z : {0.0, 1000.0, 2000.0, 11000.0}) {
    const auto s = standard.at(z);
    EXPECT_EQ(same.at(z).density_kgm3, s.density_kgm3);
    const auto w = warm.at(z);
    EXPECT_EQ(w.pressure_Pa, s.pressure_Pa);
    EXPECT_DOUBLE_EQ(w.temperature_K, s.temperature_K + 15.0);
    // Perfect gas: rho T and a^2 / T unchanged.
    EXPECT_NEAR(w.density_kgm3 * w.temperature_K, s.density_kgm3 * s.temperature_K, 1e-12 * 1e3);
    EXPECT_NEAR(w.speed_of_sound_mps * w.speed_of_sound_mps / w.temperature_K,
                s.speed_of_sound_mps * s.speed_of_sound_mps / s.temperature_K, 1e-9);
    EXPECT_GT(w.dynamic_viscosity_Pas, s.dynamic_viscosity_Pas);  // gases: mu grows with T
    // Sutherland's law at the offset temperature (US 1976 eq. 51).
    EXPECT_DOUBLE_EQ(w.dynamic_viscosity_Pas, sutherland_viscosity_Pas(w.temperature_K));
  }
  EXPECT_THROW((void)atmosphere::OffsetAtmosphere(-400.0).at(0.0), Error);
}

TEST(JumperInputs, WindIsScaledAndTurnedClockwise) {
  const atmosphere::WindProfile p({{0.0, Eigen::Vector3d(10.0, 0.0, 1.0)}});
  const auto t = atmosphere::transformed_wind(p, 0.5, deg_to_rad(90.0));
  const Eigen::Vector3d w = t.at(0.0);
  EXPECT_NEAR(w.x(), 0.0, 1e-12);  // from north-going to east-going
  EXPECT_NEAR(w.y(), 5.0, 1e-12);
  EXPECT_NEAR(w.z(), 0.5, 1e-12);
}

// ---- Sobol indices ----------------------------------------------------------------------

/// Standardised inputs of a draw (mass, stature, temperature: spreads 1.5, 0.01, 8).
struct Z {
  double m, s, t;
};
Z standardised(const simulation::FlightRequest& d) {
  return {(d.jumper.mass_kg - 70.0) / 1.5, (d.jumper.stature_m - 1.7) / 0.01,
          d.environment.temperature_offset_K / 8.0};
}

MonteCarloOptions sobol_options(std::uint64_t seed, long m) {
  MonteCarloOptions o;
  o.draws = m;
  o.sobol_base = m;
  o.seed = seed;
  o.threads = 2;
  o.inputs = parse_input_set("mass,stature,temperature");
  o.altitudes_m = {};
  return o;
}

TEST(Sobol, DesignMapsRunsToSamples) {
  SobolDesign d;
  d.draws = 10;
  d.base = 4;
  d.inputs = {Input::kMass, Input::kScale};
  EXPECT_EQ(d.total_runs(), 10 + 4 * 3);
  EXPECT_EQ(d.run(3).matrix, SobolDesign::Matrix::kA);
  EXPECT_EQ(d.run(11).matrix, SobolDesign::Matrix::kB);
  EXPECT_EQ(d.run(11).row, 1);
  EXPECT_EQ(d.run(19).matrix, SobolDesign::Matrix::kAB);
  EXPECT_EQ(d.run(19).input_position, 1);
  EXPECT_EQ(d.run(19).row, 1);
  // A_B^(scale) row 1: A's seeds but the scale input's from B row 1.
  const auto a = d.seeds(9, 1);
  const auto b = d.seeds(9, 11);
  const auto ab = d.seeds(9, 19);
  for (int i = 0; i < kInputCount; ++i) {
    const auto u = static_cast<std::size_t>(i);
    EXPECT_NE(a[u], b[u]);
    EXPECT_EQ(ab[u], static_cast<Input>(i) == Input::kScale ? b[u] : a[u]);
  }
  d.base = 11;
  EXPECT_THROW(d.check(), Error);
}

TEST(Sobol, RecoversKnownIndicesOverManySeeds) {
  // Y1 = 2 zm + zs (additive): S = ST = (4/5, 1/5, 0).
  // Y2 = zm + zm zt (interaction): V = 2, S = (1/2, 0, 0), ST = (1, 0, 1/2).
  const DrawSimulator f = [](const simulation::FlightRequest& d) {
    const Z z = standardised(d);
    DrawMetrics m;
    m.fall_time_s = 2.0 * z.m + z.s;
    m.drift_m = z.m + z.m * z.t;
    return m;
  };
  const double s1[] = {0.8, 0.2, 0.0};
  const double s2[] = {0.5, 0.0, 0.0};
  const double st2[] = {1.0, 0.0, 0.5};
  int outside = 0;
  int checks = 0;
  const int seeds = 20;
  for (int seed = 1; seed <= seeds; ++seed) {
    const MonteCarloOptions o = sobol_options(static_cast<std::uint64_t>(seed), 1000);
    const auto runs = run_draws(nominal(), f, o);
    const auto shares = variance_shares(design(o), runs, o.altitudes_m);
    ASSERT_EQ(shares.size(), 2U);
    for (int i = 0; i < 3; ++i) {
      const auto& a = shares[0].shares[static_cast<std::size_t>(i)];
      const auto& b = shares[1].shares[static_cast<std::size_t>(i)];
      // Each estimate within 4 of its own standard errors of the truth.
      outside += std::abs(a.first_order - s1[i]) > 4 * a.first_order_se + 1e-12 ? 1 : 0;
      outside += std::abs(b.first_order - s2[i]) > 4 * b.first_order_se + 1e-12 ? 1 : 0;
      outside += std::abs(a.total - s1[i]) > 4 * a.total_se + 1e-12 ? 1 : 0;
      outside += std::abs(b.total - st2[i]) > 4 * b.total_se + 1e-12 ? 1 : 0;
      checks += 4;
    }
  }
  // At 4 standard errors a normal estimate falls outside with probability 6e-5: over
  // 240 checks, none is expected (one allowed for the error of the error).
  EXPECT_LE(outside, 1) << "of " << checks;
}

TEST(Sobol, ADominantShareIsStatedToBetterThanFivePercentAtTheDefaultBase) {
  // Y = 3 zm + 0.5 zs: S = (36/37, 1/37, 0) = (0.973, 0.027, 0). At the pipeline's base
  // of 200 the dominant share's 95 % interval (1.96 standard errors) is narrower than
  // +-0.05 at every one of 40 seeds, and the standard errors are honest: the z of the
  // three first-order shares has an RMS near 1 over the 120 cases (its own standard
  // error ~0.065) and at least 108 of 120 fall within 2 (expected 114).
  const DrawSimulator f = [](const simulation::FlightRequest& d) {
    const Z z = standardised(d);
    DrawMetrics m;
    m.fall_time_s = 3.0 * z.m + 0.5 * z.s;
    m.drift_m = 1.0;
    return m;
  };
  const double truth[] = {36.0 / 37.0, 1.0 / 37.0, 0.0};
  double z2 = 0.0, worst_half_width = 0.0;
  int within = 0, n = 0;
  for (int seed = 1; seed <= 40; ++seed) {
    const MonteCarloOptions o = sobol_options(static_cast<std::uint64_t>(seed) + 100U, 200);
    const auto shares = variance_shares(design(o), run_draws(nominal(), f, o), o.altitudes_m);
    for (int i = 0; i < 3; ++i) {
      const VarianceShare& v = shares[0].shares[static_cast<std::size_t>(i)];
      const double z = (v.first_order - truth[i]) / v.first_order_se;
      z2 += z * z;
      within += std::abs(z) <= 2.0 ? 1 : 0;
      ++n;
    }
    worst_half_width = std::max(worst_half_width, 1.96 * shares[0].shares[0].first_order_se);
  }
  const double z_rms = std::sqrt(z2 / n);
  std::cout << "dominant share: widest 95 % half-width " << worst_half_width << "; z RMS " << z_rms
            << ", " << within << " of " << n << " within 2 se\n";
  EXPECT_LT(worst_half_width, 0.05);
  EXPECT_GT(z_rms, 0.8);
  EXPECT_LT(z_rms, 1.25);
  EXPECT_GE(within, 108);
}

TEST(Sobol, ShardedDesignMergesToTheUnshardedIndices) {
  const DrawSimulator f = [](const simulation::FlightRequest& d) {
    const Z z = standardised(d);
    DrawMetrics m;
    m.fall_time_s = z.m + 0.5 * z.s * z.t;
    m.drift_m = z.t;
    return m;
  };
  const MonteCarloOptions whole_options = sobol_options(11, 64);
  const auto whole = run_draws(nominal(), f, whole_options);
  const test_support::ScopedTempDir temp("sobol-shards");
  std::vector<fs::path> files;
  for (int i = 1; i <= 3; ++i) {
    MonteCarloOptions o = whole_options;
    o.shard_index = i;
    o.shard_count = 3;
    files.push_back(temp.path() / ("s" + std::to_string(i) + ".json"));
    write_file_atomic(files.back(),
                      dump_json(shard_json(run_draws(nominal(), f, o), o, Json::object())));
  }
  MonteCarloOptions merged_options;
  Json provenance;
  const auto merged = merge_shards(files, &merged_options, &provenance);
  EXPECT_EQ(dump_json(montecarlo_json(merged, merged_options, provenance)),
            dump_json(montecarlo_json(whole, whole_options, Json::object())));
  EXPECT_EQ(montecarlo_csv(merged, merged_options.altitudes_m, merged_options.inputs, 64),
            montecarlo_csv(whole, whole_options.altitudes_m, whole_options.inputs, 64));
}

TEST(Sobol, AnInputThatChangesNothingHasZeroShares) {
  // Y = zm: S = ST = (1, 0, 0). What Janon et al.'s first-order estimator promises for an
  // input that changes nothing is not an estimate of exactly 0: f(B) and f(A_B^(i)) are
  // then independent draws, and S_i is their sample correlation, 0 +- ~1/sqrt(M). Held:
  //  - exactly (every seed): the total shares of stature and temperature are 0 (Jansen's
  //    terms f(A) - f(A_B^(i)) vanish), mass's first-order share is 1 with SE 0 (the pairs
  //    are equal), and an output that does not vary has no share (NaN);
  //  - the SE is honest: over 100 seeds (M = 200) stature's first-order estimate is within
  //    2 of its stated SE in at least 90 (p = 0.9545 if it is: P(more than 10 outside) =
  //    0.6 %, binomial), and its z has an RMS in [0.8, 1.2] (its standard error ~0.07).
  //    Temperature's estimate is the same number (both A_B^(i) give f(A), the output
  //    depending on mass alone), so it is not counted twice. Measured: 96 of 100, z RMS 0.93.
  const DrawSimulator f = [](const simulation::FlightRequest& d) {
    DrawMetrics m;
    m.fall_time_s = standardised(d).m;
    m.drift_m = 1.0;  // constant: no share can be stated
    return m;
  };
  int within = 0;
  double z2 = 0.0;
  constexpr int kSeeds = 100;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    const MonteCarloOptions o = sobol_options(static_cast<std::uint64_t>(seed) + 1000U, 200);
    const auto shares = variance_shares(design(o), run_draws(nominal(), f, o), o.altitudes_m);
    const VarianceShare& mass = shares[0].shares[0];
    const VarianceShare& stature = shares[0].shares[1];
    const VarianceShare& temperature = shares[0].shares[2];
    EXPECT_EQ(mass.first_order, 1.0);
    EXPECT_EQ(mass.first_order_se, 0.0);
    EXPECT_EQ(stature.total, 0.0);
    EXPECT_EQ(temperature.total, 0.0);
    EXPECT_EQ(temperature.first_order, stature.first_order);
    ASSERT_GT(stature.first_order_se, 0.0);
    const double z = stature.first_order / stature.first_order_se;
    within += std::abs(z) <= 2.0 ? 1 : 0;
    z2 += z * z;
    EXPECT_TRUE(std::isnan(shares[1].shares[0].first_order));
  }
  const double z_rms = std::sqrt(z2 / kSeeds);
  std::cout << "an input that changes nothing: first-order share within 2 se in " << within
            << " of " << kSeeds << ", z RMS " << z_rms << "\n";
  EXPECT_GE(within, 90);
  EXPECT_GT(z_rms, 0.8);
  EXPECT_LT(z_rms, 1.2);
}

}  // namespace
}  // namespace sitfly::uncertainty
