// Round trip through the binary: `sitfly synth` then `sitfly reduce`, for body- and
// tunnel-axis balances and both calibration forms. The point means must recover the
// truth within the noise and the reported u must cover the actual error at the stated
// rate: |error| <= 2u for at least 90 % of the points, and u not inflated more than 3x
// the actual spread (rms u <= 3 rms error), per coefficient.
//
// Strong correlation (StrongCorrelation.*: 48 samples per point, tau = 8 samples, ~6
// effective samples): the rule "2u" cannot hold there even for a perfectly estimated
// standard uncertainty, because the rule compares the TRUE error with the ESTIMATED u,
// and u estimated from ~6 effective samples has only a few degrees of freedom:
// error / u is then Student-t distributed and P(|t_nu| <= 2) = 0.82 (nu = 2), 0.86
// (nu = 3), 0.88 (nu = 4), 0.90 (nu = 5). The honest equivalent is tested instead: the
// expanded uncertainty U95 = t_0.975(nu_eff) u (columns U95_*) covers >= 90 % of the
// points, with u still not inflated more than 3x.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <Eigen/LU>

#include "common/atomic_write.hpp"
#include "common/csv_table.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "reduction/reduce.hpp"
#include "synth/spec.hpp"
#include "synth/writer.hpp"

namespace sitfly::synth {
namespace {

namespace fs = std::filesystem;

const char* const kRoundTrip = SITFLY_SOURCE_DIR "/tests/synth/roundtrip.synth.toml";

std::string sitfly_exe() {
  const char* exe = std::getenv("SITFLY_EXE");
  return exe != nullptr ? exe : SITFLY_BINARY_DIR "/src/cli/sitfly";
}

int run(const std::string& command) {
  return std::system((command + " 2>&1").c_str());
}

/// Replace the whole line that starts with `key` by `line`.
std::string replace_line(std::string text, const std::string& key, const std::string& line) {
  const auto at = text.find("\n" + key);
  EXPECT_NE(at, std::string::npos) << key;
  const auto end = text.find('\n', at + 1);
  return text.replace(at + 1, end - at - 1, line);
}

template <typename M>
std::string toml_matrix_line(const M& m) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    s += i == 0 ? "[" : ", [";
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      s += (j == 0 ? "" : ", ") + toml_float(m(i, j));
    }
    s += "]";
  }
  return s + "]";
}

/// The round-trip spec text for one balance variant.
std::string variant(BalanceAxes axes, CalibrationForm form) {
  std::string text = read_text_file(kRoundTrip);
  if (axes == BalanceAxes::kTunnel) {
    text = replace_line(text, "axes = ", "axes = \"tunnel\"");
  }
  if (form == CalibrationForm::kIterative) {
    // Same balance, calibrated the other way round: r = L^-1 F + small H(F) terms.
    const Spec base = parse_spec(text, kRoundTrip);
    Matrix6x21d q = Matrix6x21d::Zero();
    q(2, 11) = 3e-7;
    q(0, 0) = -2e-7;
    q(4, 15) = 1e-6;
    text = replace_line(text, "form = ", "form = \"iterative\"");
    text = replace_line(
        text, "linear = ", "linear = " + toml_matrix_line(Matrix6d(base.balance.linear.inverse())));
    text = replace_line(text, "quadratic = ", "quadratic = " + toml_matrix_line(q));
  }
  return text;
}

struct Coverage {
  int points = 0;
  std::array<int, 6> covered{};      ///< |e| <= 2u
  std::array<int, 6> covered_U95{};  ///< |e| <= U95
  std::array<double, 6> sum_e2{};
  std::array<double, 6> sum_u2{};
};

enum class Rule { kTwoU, kExpanded95 };

struct Variant {
  Rule rule = Rule::kTwoU;
  int samples_per_point = 0;  ///< 0: the spec's 300
  int points = 71;            ///< wind-run points: 71 at 1 deg steps, 281 at 0.25 deg
};

void round_trip(BalanceAxes axes, CalibrationForm form, const std::string& name,
                const Variant& v = {}) {
  const fs::path dir = fs::path(SITFLY_BINARY_DIR) / "test-synth" / ("roundtrip-" + name);
  fs::remove_all(dir);
  std::string text = variant(axes, form);
  if (v.samples_per_point > 0) {
    text = replace_line(text, "samples_per_point = 300",
                        fmt::format("samples_per_point = {}", v.samples_per_point));
  }
  if (v.points == 281) {
    const std::string run = "id = \"R-1\"";
    const std::string sweep = "step = 1.0 }";
    const auto at = text.find(sweep, text.find(run));
    ASSERT_NE(at, std::string::npos);
    text.replace(at, sweep.size(), "step = 0.25 }");
  }
  write_file_atomic(dir / "spec.synth.toml", text);
  const Spec spec = parse_spec(text, dir / "spec.synth.toml");
  const std::string exe = sitfly_exe();
  ASSERT_EQ(run(fmt::format("'{}' synth '{}' -o '{}'", exe, (dir / "spec.synth.toml").string(),
                            (dir / "campaign").string())),
            0);
  const int rc = run(fmt::format("'{}' reduce '{}' -o '{}'", exe, (dir / "campaign").string(),
                                 (dir / "reduced").string()));
  ASSERT_EQ(rc, 0) << "sitfly reduce failed on the synthetic campaign in " << dir;
  const CsvTable t = read_csv_file(dir / "reduced" / "coefficients.csv");
  const auto run_col = t.require_column("run");
  const auto alpha_col = t.require_column("alpha_deg");
  const auto flags_col = t.column("flags");
  const auto& truth = spec.configuration("R").truth;
  Coverage cov;
  int single_sample_rows = 0;
  for (const auto& row : t.rows) {
    if (row.fields[run_col] == "R-avg") {
      EXPECT_TRUE(flags_col && row.fields[*flags_col].find("single_sample") != std::string::npos)
          << "line " << row.line;
      ++single_sample_rows;
      continue;
    }
    ASSERT_EQ(row.fields[run_col], "R-1");
    const double alpha_deg = parse_double(row.fields[alpha_col]).value();
    const PerCoefficient<double> c = truth.evaluate(deg_to_rad(alpha_deg));
    ++cov.points;
    for (std::size_t k = 0; k < 6; ++k) {
      const std::string n(sitfly::name(kAllCoefficients[k]));
      const double value = parse_double(row.fields[t.require_column(n)]).value();
      const double u = parse_double(row.fields[t.require_column("u_" + n)]).value();
      const double U95 = parse_double(row.fields[t.require_column("U95_" + n)]).value();
      const double e = value - c[kAllCoefficients[k]];
      cov.covered[k] += std::abs(e) <= 2.0 * u ? 1 : 0;
      cov.covered_U95[k] += std::abs(e) <= U95 ? 1 : 0;
      cov.sum_e2[k] += e * e;
      cov.sum_u2[k] += u * u;
    }
  }
  EXPECT_EQ(cov.points, v.points);
  EXPECT_EQ(single_sample_rows, 15);
  for (std::size_t k = 0; k < 6; ++k) {
    const double rate_2u = static_cast<double>(cov.covered[k]) / cov.points;
    const double rate_U95 = static_cast<double>(cov.covered_U95[k]) / cov.points;
    const double rms_e = std::sqrt(cov.sum_e2[k] / cov.points);
    const double rms_u = std::sqrt(cov.sum_u2[k] / cov.points);
    fmt::print("{} {}: |e| <= 2u {:.3f}, |e| <= U95 {:.3f}, rms u / rms e {:.2f}\n", name,
               sitfly::name(kAllCoefficients[k]), rate_2u, rate_U95, rms_u / rms_e);
    EXPECT_GE(v.rule == Rule::kTwoU ? rate_2u : rate_U95, 0.9)
        << name << " " << sitfly::name(kAllCoefficients[k]) << ": rms error " << rms_e << ", rms u "
        << rms_u;
    EXPECT_LE(rms_u, 3.0 * rms_e) << name << " " << sitfly::name(kAllCoefficients[k])
                                  << ": rms error " << rms_e;
  }
}

TEST(RoundTrip, BodyBalanceDirectCalibration) {
  round_trip(BalanceAxes::kBody, CalibrationForm::kDirect, "body-direct");
}
TEST(RoundTrip, BodyBalanceIterativeCalibration) {
  round_trip(BalanceAxes::kBody, CalibrationForm::kIterative, "body-iterative");
}
TEST(RoundTrip, TunnelBalanceDirectCalibration) {
  round_trip(BalanceAxes::kTunnel, CalibrationForm::kDirect, "tunnel-direct");
}
TEST(RoundTrip, TunnelBalanceIterativeCalibration) {
  round_trip(BalanceAxes::kTunnel, CalibrationForm::kIterative, "tunnel-iterative");
}

// ~6 effective samples per point (48 samples, tau = 8 samples): the U95 rule, on 281
// points so that the binomial scatter of the coverage (sd 1.5 % at 93 %) is small.
TEST(StrongCorrelation, BodyBalanceDirectCalibration) {
  round_trip(BalanceAxes::kBody, CalibrationForm::kDirect, "strong-body-direct",
             {.rule = Rule::kExpanded95, .samples_per_point = 48, .points = 281});
}
TEST(StrongCorrelation, TunnelBalanceIterativeCalibration) {
  round_trip(BalanceAxes::kTunnel, CalibrationForm::kIterative, "strong-tunnel-iterative",
             {.rule = Rule::kExpanded95, .samples_per_point = 48, .points = 281});
}
// The same spec at ~18 and ~100 effective samples (144 and 800 samples per point).
TEST(ModerateCorrelation, BodyBalanceDirectCalibration) {
  round_trip(BalanceAxes::kBody, CalibrationForm::kDirect, "moderate-body-direct",
             {.rule = Rule::kTwoU, .samples_per_point = 144, .points = 281});
}
TEST(WeakCorrelation, BodyBalanceDirectCalibration) {
  round_trip(BalanceAxes::kBody, CalibrationForm::kDirect, "weak-body-direct",
             {.rule = Rule::kTwoU, .samples_per_point = 800, .points = 281});
}

}  // namespace
}  // namespace sitfly::synth
