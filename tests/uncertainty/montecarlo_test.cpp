// Monte Carlo: deterministic draws, thread-count independence, shards merge exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../validation/scoped_temp_dir.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/quantile.hpp"
#include "common/units.hpp"
#include "uncertainty/montecarlo.hpp"

namespace sitfly::uncertainty {
namespace {

namespace fs = std::filesystem;

aero::Model two_parameter_model() {
  aero::Model m;
  m.configuration = "T";
  m.reference.area_m2 = 0.25;
  m.reference.length_m = 0.5;
  aero::CoefficientModel cx;
  cx.structure = {aero::StructureKind::kPolynomial, 1};
  cx.parameter_names = {"p0", "p1"};
  cx.parameters = Eigen::Vector2d(0.8, 0.1);
  cx.covariance = Eigen::Matrix2d{{4e-4, 1e-4}, {1e-4, 1e-4}};
  cx.alpha_min_rad = -0.5;
  cx.alpha_max_rad = 0.5;
  m.coefficients[aero::Coefficient::Cx] = cx;
  return m;
}

/// A cheap stand-in for a flight: metrics are smooth functions of the parameters.
DrawMetrics fake_flight(const simulation::FlightRequest& j) {
  const auto& p = j.aero.models.front().coefficients.at(aero::Coefficient::Cx).parameters;
  DrawMetrics d;
  d.speed_at_altitude_mps = {60.0 / std::sqrt(p(0)), 61.0 / std::sqrt(p(0))};
  d.fall_time_s = 30.0 * std::sqrt(p(0));
  d.drift_m = 300.0 * p(1);
  return d;
}

MonteCarloOptions options(long n, int threads) {
  MonteCarloOptions o;
  o.draws = n;
  o.seed = 42;
  o.threads = threads;
  o.altitudes_m = {1000.0, 500.0};
  return o;
}

simulation::FlightRequest nominal(const aero::Model& m) {
  simulation::FlightRequest j;
  j.aero.models = {m};
  j.jumper.pose_angles = body::Pose{};
  return j;
}

TEST(Gaussian, HasZeroMeanAndUnitVariance) {
  GaussianSource g(7);
  const int n = 200000;
  double s = 0;
  double ss = 0;
  for (int i = 0; i < n; ++i) {
    const double x = g.next();
    s += x;
    ss += x * x;
  }
  const double mean = s / n;
  const double var = ss / n - mean * mean;
  // 5 standard errors: 5/sqrt(n) for the mean, 5 sqrt(2/n) for the variance.
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0, 5.0 * std::sqrt(2.0 / n));
}

TEST(Draws, FollowTheCovariance) {
  const aero::Model m = two_parameter_model();
  const int n = 20000;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  std::vector<Eigen::Vector2d> p;
  for (int k = 0; k < n; ++k) {
    p.push_back(
        perturbed_model(m, draw_seed(1, k)).coefficients.at(aero::Coefficient::Cx).parameters);
    mean += p.back() / n;
  }
  for (const auto& v : p) {
    cov += (v - mean) * (v - mean).transpose() / (n - 1);
  }
  EXPECT_NEAR(mean(0), 0.8, 5 * std::sqrt(4e-4 / n));
  EXPECT_NEAR(mean(1), 0.1, 5 * std::sqrt(1e-4 / n));
  // Standard error of a sample variance: sigma^2 sqrt(2/n).
  EXPECT_NEAR(cov(0, 0), 4e-4, 5 * 4e-4 * std::sqrt(2.0 / n));
  EXPECT_NEAR(cov(1, 1), 1e-4, 5 * 1e-4 * std::sqrt(2.0 / n));
  // Standard error of a sample covariance: sqrt((s11 s22 + s12^2) / n).
  EXPECT_NEAR(cov(0, 1), 1e-4, 5 * std::sqrt((4e-4 * 1e-4 + 1e-8) / n));
  // Same seed, same draw.
  EXPECT_EQ(perturbed_model(m, 99).coefficients.at(aero::Coefficient::Cx).parameters,
            perturbed_model(m, 99).coefficients.at(aero::Coefficient::Cx).parameters);
}

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  const std::vector<double> v = {1, 2, 3, 4, 5};
  EXPECT_DOUBLE_EQ(quantile(v, 0.025), 1.1);  // h = 4 * 0.025 = 0.1
  EXPECT_DOUBLE_EQ(quantile(v, 0.975), 4.9);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile({7.0}, 0.975), 7.0);
}

TEST(MonteCarlo, SameSeedSameResultWhateverTheThreadCount) {
  const aero::Model m = two_parameter_model();
  const auto one = run_draws(nominal(m), fake_flight, options(37, 1));
  const auto two = run_draws(nominal(m), fake_flight, options(37, 2));
  const auto five = run_draws(nominal(m), fake_flight, options(37, 5));
  const std::string a = dump_json(montecarlo_json(one, options(37, 1), Json::object()));
  EXPECT_EQ(a, dump_json(montecarlo_json(two, options(37, 2), Json::object())));
  EXPECT_EQ(a, dump_json(montecarlo_json(five, options(37, 5), Json::object())));
  EXPECT_EQ(montecarlo_csv(one, {1000, 500}), montecarlo_csv(two, {1000, 500}));
  // A different seed gives different draws.
  auto other = options(37, 2);
  other.seed = 43;
  EXPECT_NE(a, dump_json(montecarlo_json(run_draws(nominal(m), fake_flight, other), other,
                                         Json::object())));
}

TEST(MonteCarlo, ShardsMergeToTheUnshardedResult) {
  const aero::Model m = two_parameter_model();
  const Json provenance = {{"model", "T.json"}};
  const auto whole = run_draws(nominal(m), fake_flight, options(23, 2));
  const test_support::ScopedTempDir temp("mc-shards");
  const fs::path& dir = temp.path();
  std::vector<fs::path> files;
  long covered = 0;
  for (int i = 1; i <= 4; ++i) {
    auto o = options(23, 1);
    o.shard_index = i;
    o.shard_count = 4;
    const auto part = run_draws(nominal(m), fake_flight, o);
    covered += static_cast<long>(part.size());
    files.push_back(dir / ("shard-" + std::to_string(i) + ".json"));
    write_file_atomic(files.back(), dump_json(shard_json(part, o, provenance)));
  }
  EXPECT_EQ(covered, 23);
  MonteCarloOptions merged_options;
  Json merged_provenance;
  // Order of the files does not matter.
  std::swap(files[0], files[2]);
  const auto merged = merge_shards(files, &merged_options, &merged_provenance);
  EXPECT_EQ(merged_provenance, provenance);
  EXPECT_EQ(dump_json(montecarlo_json(merged, merged_options, merged_provenance)),
            dump_json(montecarlo_json(whole, options(23, 2), provenance)));
  EXPECT_EQ(montecarlo_csv(merged, merged_options.altitudes_m), montecarlo_csv(whole, {1000, 500}));
  // Shard 3 of a different run (other seed, or other inputs) does not merge with the
  // other three.
  for (const bool other_seed : {true, false}) {
    auto o = options(23, 1);
    if (other_seed) {
      o.seed = 7;
    } else {
      o.inputs.set(Input::kMass);
    }
    o.shard_index = 3;
    o.shard_count = 4;
    const fs::path foreign = dir / "foreign.json";
    write_file_atomic(foreign,
                      dump_json(shard_json(run_draws(nominal(m), fake_flight, o), o, provenance)));
    std::vector<fs::path> mixed = files;
    mixed[0] = foreign;  // files[0] is shard 3 since the swap
    try {
      (void)merge_shards(mixed, &merged_options, &merged_provenance);
      FAIL() << "merged a foreign shard";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("differ from"), std::string::npos) << e.what();
    }
  }

  // A missing shard is refused with a message that says so.
  files.pop_back();
  try {
    (void)merge_shards(files, &merged_options, &merged_provenance);
    FAIL() << "merged an incomplete set";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the shards hold"), std::string::npos) << e.what();
  }
  // The same shard twice is refused.
  files.push_back(files.front());
  try {
    (void)merge_shards(files, &merged_options, &merged_provenance);
    FAIL() << "merged a duplicate";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is also in another shard"), std::string::npos)
        << e.what();
  }
}

TEST(MonteCarlo, ShardOutOfRangeIsRefused) {
  auto o = options(10, 1);
  o.shard_index = 3;
  o.shard_count = 2;
  try {
    (void)shard_range(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--shard 3/2: need 1 <= i <= n");
  }
}

TEST(MonteCarlo, StatisticsOfKnownDraws) {
  std::vector<DrawResult> d(5);
  for (int k = 0; k < 5; ++k) {
    d[k].index = k;
    d[k].metrics.speed_at_altitude_mps = {60.0 + k};
    d[k].metrics.fall_time_s = 30.0;
    d[k].metrics.drift_m = 100.0 * k;
  }
  d[4].metrics.ok = false;  // left out of the statistics
  const auto s = summarise(d, {1000.0});
  ASSERT_EQ(s.size(), 3U);
  EXPECT_EQ(s[0].column, "speed_1000m_mps");
  EXPECT_EQ(s[0].count, 4);
  EXPECT_DOUBLE_EQ(s[0].mean, 61.5);
  EXPECT_DOUBLE_EQ(s[0].std, std::sqrt(5.0 / 3.0));
  EXPECT_DOUBLE_EQ(s[0].p2_5, 60.075);  // h = 3 * 0.025
  EXPECT_DOUBLE_EQ(s[2].p97_5, 292.5);
}

}  // namespace
}  // namespace sitfly::uncertainty
