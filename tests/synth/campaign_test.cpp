// The written campaign: determinism, file contents in the spec format, and an
// end-to-end check with the independent oracle reduction (oracle.hpp): without noise
// and calibration error the truth comes back to the readings' quantisation.
#include <cmath>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>
#include <toml++/toml.h>
#include <Eigen/LU>

#include "common/csv_table.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "oracle.hpp"
#include "synth/calibration.hpp"
#include "synth/synth.hpp"

namespace sitfly::synth {
namespace {

namespace fs = std::filesystem;

const char* const kBundled = SITFLY_SOURCE_DIR "/tunnel_data/sitfly-2010.synth.toml";
const char* const kRoundTrip = SITFLY_SOURCE_DIR "/tests/synth/roundtrip.synth.toml";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SITFLY_BINARY_DIR) / "test-synth" / name;
  fs::remove_all(p);
  return p;
}

const File& file(const Result& r, const std::string& path) {
  for (const auto& f : r.files) {
    if (f.path == path) {
      return f;
    }
  }
  throw std::runtime_error("no file " + path);
}

TEST(Synthesize, SameSeedGivesByteIdenticalFilesOtherSeedOtherSamples) {
  const Spec spec = read_spec(kRoundTrip);
  const Result a = synthesize(spec, {7});
  const Result b = synthesize(spec, {7});
  const Result c = synthesize(spec, {8});
  ASSERT_EQ(a.files.size(), b.files.size());
  for (std::size_t i = 0; i < a.files.size(); ++i) {
    EXPECT_EQ(a.files[i].path, b.files[i].path);
    EXPECT_TRUE(a.files[i].content == b.files[i].content) << a.files[i].path;
  }
  EXPECT_EQ(file(a, "campaign.toml").content, file(c, "campaign.toml").content);
  EXPECT_NE(file(a, "runs/R_1.csv").content, file(c, "runs/R_1.csv").content);
}

TEST(Synthesize, BundledCampaignIsUpToDateWithItsSpec) {
  const Spec spec = read_spec(kBundled);
  const Result r = synthesize(spec, {spec.seed});
  for (const auto& f : r.files) {
    const fs::path committed = fs::path(SITFLY_SOURCE_DIR) / "tunnel_data/sitfly-2010" / f.path;
    ASSERT_TRUE(fs::exists(committed)) << committed;
    EXPECT_TRUE(read_text_file(committed) == f.content)
        << f.path << " differs: regenerate with sitfly synth " << kBundled;
  }
  EXPECT_TRUE(r.diagnostics.empty());
}

TEST(Synthesize, ManifestAndBalanceFollowTheFormat) {
  const Spec spec = read_spec(kRoundTrip);
  const Result r = synthesize(spec, {7});
  const toml::table manifest = toml::parse(file(r, "campaign.toml").content);
  EXPECT_EQ(manifest["format"].value<std::string>(), "tunnel-campaign/1");
  EXPECT_EQ(manifest["facility"]["test_section"].value<std::string>(), "closed");
  EXPECT_EQ(manifest["facility"]["width_m"].value_exact<double>(), 1.2);
  EXPECT_EQ(manifest["model"]["mrc_in_body_m"][2].value_exact<double>(), -0.03);
  EXPECT_EQ(manifest["balance"]["calibration"].value<std::string>(), "balance.toml");
  EXPECT_EQ(manifest["configuration"][0]["pose"].value<std::string>(), "sitfly-a");
  EXPECT_EQ(manifest["run"][1]["tare"].value<std::string>(), "R-tare");
  EXPECT_EQ(manifest["run"][0]["kind"].value<std::string>(), "tare");
  EXPECT_FALSE(manifest["model"]["mass_kg"]);  // declare_mass = false: tare runs only

  const toml::table balance = toml::parse(file(r, "balance.toml").content);
  EXPECT_EQ(balance["format"].value<std::string>(), "balance-calibration/1");
  const Calibration declared = declared_calibration(spec.balance);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      EXPECT_EQ(balance["linear"][i][j].value_exact<double>(), declared.linear(i, j));
    }
    EXPECT_EQ(balance["quadratic"][i][20].value_exact<double>(), declared.quadratic(i, 20));
    EXPECT_EQ(balance["load_uncertainty"][i].value_exact<double>(),
              spec.balance.load_uncertainty[i]);
  }
  EXPECT_NE(declared.linear(0, 2), spec.balance.linear(0, 2));  // the calibration error
}

TEST(Synthesize, RunFilesStartAndEndWithZerosAndCountSamples) {
  const Spec spec = read_spec(kRoundTrip);
  const Result r = synthesize(spec, {7});
  const CsvTable t = parse_csv(file(r, "runs/R_1.csv").content, "R_1.csv");
  const std::vector<std::string> header = {"time_s", "point", "phase", "alpha_deg", "beta_deg",
                                           "q_Pa",   "p_Pa",  "T_K",   "N1",        "N2",
                                           "AF",     "S1",    "S2",    "RM"};
  EXPECT_EQ(t.header, header);
  ASSERT_EQ(t.rows.size(), 50U + 71U * 300U + 50U);
  EXPECT_EQ(t.rows.front().fields[2], "zero");
  EXPECT_EQ(t.rows.back().fields[2], "zero");
  EXPECT_EQ(t.rows[50].fields[1], "1");
  EXPECT_EQ(t.rows[50].fields[3], "-30");
  EXPECT_EQ(t.rows[50 + 70 * 300].fields[3], "40");
  double previous = -1.0;
  for (const auto& row : t.rows) {
    const double time = parse_double(row.fields[0]).value();
    ASSERT_GT(time, previous);
    previous = time;
  }
  EXPECT_LT(parse_double(t.rows.front().fields[5]).value(), 1.0);  // wind off
  EXPECT_NEAR(parse_double(t.rows[50].fields[5]).value(), 980.0, 20.0);
  const CsvTable avg = parse_csv(file(r, "runs/R_avg.csv").content, "R_avg.csv");
  EXPECT_EQ(avg.rows.size(), 1U + 15U + 1U);  // one line per point
  EXPECT_EQ(r.samples,
            static_cast<long>(t.rows.size() + avg.rows.size() +
                              parse_csv(file(r, "runs/R_tare.csv").content, "x").rows.size()));
}

TEST(Synthesize, TruthTableHoldsTheTruth) {
  const Spec spec = read_spec(kRoundTrip);
  const CsvTable t = parse_csv(truth_table_csv(spec), "truth.csv");
  ASSERT_EQ(t.rows.size(), 181U);
  const auto& row = t.rows[100];  // alpha = 10 deg
  EXPECT_EQ(row.fields[0], "R");
  EXPECT_EQ(row.fields[1], "10");
  const PerCoefficient<double> c = spec.configurations[0].truth.evaluate(deg_to_rad(10.0));
  for (const Coefficient k : kAllCoefficients) {
    EXPECT_EQ(parse_double(row.fields[2 + index(k)]).value(), c[k]);
  }
}

/// The round-trip spec without any noise or systematic error.
Spec noise_free(Spec s) {
  s.noise = NoiseSpec{};
  s.noise.wind_off_q_noise_Pa = 0.0;
  s.noise.zero_offset_mV_per_V << 0.01, -0.02, 0.03, 0.0, 0.005, -0.004;  // offsets: exact
  s.noise.zero_drift_mV_per_V_per_s = Vector6d::Constant(2e-6);           // linear: exact
  s.balance.calibration_error_rel.setZero();
  return s;
}

void expect_oracle_recovers_truth(const Spec& spec, const std::string& name) {
  const fs::path dir = scratch(name);
  write_campaign(synthesize(spec, {1}), dir);
  const auto points = testing::oracle_reduce(spec, dir);
  ASSERT_FALSE(points.empty());
  // Readings carry 6 decimals (0.5e-6 mV/V): |L| row sums <= 250 N per mV/V give
  // <= 1.3e-4 N, i.e. <= 6e-7 in a force coefficient (qS = 245 N) per sample.
  for (const auto& p : points) {
    const PerCoefficient<double> t =
        spec.configuration("R").truth.evaluate(deg_to_rad(p.alpha_deg));
    for (const Coefficient k : kAllCoefficients) {
      EXPECT_NEAR(p.C[k], t[k], 2e-6)
          << name << " " << p.run << "/" << p.point << " " << sitfly::name(k);
    }
    // Flow angle: set + upflow + k Cz (1e-9 deg: angles are exact in the files).
    const double k_lift = spec.facility.lift_interference_delta * spec.model.reference_area_m2 /
                          spec.facility.section_area_m2();
    EXPECT_NEAR(
        p.alpha_deg,
        p.alpha_set_deg + spec.facility.upflow_deg + rad_to_deg(k_lift * t[Coefficient::Cz]), 1e-6);
  }
}

TEST(Synthesize, OracleReductionRecoversTruthBodyDirect) {
  expect_oracle_recovers_truth(noise_free(read_spec(kRoundTrip)), "oracle-body-direct");
}

TEST(Synthesize, OracleReductionRecoversTruthTunnelIterativeWithSupportRun) {
  Spec s = noise_free(read_spec(kRoundTrip));
  s.balance.axes = BalanceAxes::kTunnel;
  s.balance.form = CalibrationForm::kIterative;
  s.balance.linear = s.balance.linear.inverse().eval();
  s.balance.quadratic.setZero();
  s.balance.quadratic(2, 11) = 3e-7;  // r_Z += 3e-7 (AF-load X)^2 ... a small non-linearity
  s.balance.quadratic(0, 0) = -2e-7;
  s.balance.support_loads_per_Pa << -0.004, 0.0, 0.001, 0.0, 0.0002, 0.0;
  s.balance.support_loads_per_Pa_per_rad << 0.001, 0.0, -0.002, 0.0, 0.0001, 0.0;
  RunSpec support = s.runs[0];
  support.id = "S-1";
  support.file = "runs/S_1.csv";
  support.kind = RunKind::kSupport;
  support.samples_per_point = 20;
  s.runs.push_back(support);
  s.runs[1].support = "S-1";
  s.runs.erase(s.runs.begin() + 2);  // no pre-averaged run
  expect_oracle_recovers_truth(s, "oracle-tunnel-iterative-support");
}

TEST(Synthesize, OracleReductionRecoversTruthOpenJetPreAveraged) {
  Spec s = noise_free(read_spec(kRoundTrip));
  s.facility.closed = false;
  s.facility.width_m.reset();
  s.facility.height_m.reset();
  s.facility.diameter_m = 2.0;
  s.facility.lift_interference_delta = -0.25;
  s.runs.erase(s.runs.begin() + 1);  // keep the tare and the pre-averaged run
  expect_oracle_recovers_truth(s, "oracle-open-preaveraged");
}

TEST(Synthesize, NoisyOracleMeansScatterAsTheWakeNoisePredicts) {
  // With only the wake noise on, the point-mean error of Cx has the variance of the mean
  // of N stationary AR(1) samples: sigma^2/N [(1+phi)/(1-phi) - 2 phi (1-phi^N)/(N (1-phi)^2)],
  // phi = exp(-dt/tau) (Box & Jenkins; the sum of the autocovariances).
  Spec s = noise_free(read_spec(kRoundTrip));
  s.noise.wake_std[Coefficient::Cx] = 0.003;
  s.noise.wake_time_s = 0.04;
  s.runs.erase(s.runs.begin() + 2);
  const fs::path dir = scratch("oracle-noisy");
  write_campaign(synthesize(s, {11}), dir);
  const auto points = testing::oracle_reduce(s, dir);
  double sum2 = 0.0;
  for (const auto& p : points) {
    const double e = p.C[Coefficient::Cx] -
                     s.configuration("R").truth.evaluate(deg_to_rad(p.alpha_deg))[Coefficient::Cx];
    sum2 += e * e;
  }
  const double rms = std::sqrt(sum2 / static_cast<double>(points.size()));
  const double phi = std::exp(-0.005 / 0.04);
  const double N = s.acquisition.samples_per_point;
  const double factor = (1.0 + phi) / (1.0 - phi) -
                        2.0 * phi * (1.0 - std::pow(phi, N)) / (N * (1.0 - phi) * (1.0 - phi));
  const double predicted = 0.003 * std::sqrt(factor / N);
  // 71 points: the rms of 71 normal errors lies within +-25 % with > 99.5 % probability.
  EXPECT_GT(rms, 0.75 * predicted);
  EXPECT_LT(rms, 1.25 * predicted);
}

}  // namespace
}  // namespace sitfly::synth
