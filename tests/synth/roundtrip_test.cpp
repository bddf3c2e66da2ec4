// Round trip through the binary: `sitfly synth` then `sitfly reduce`, for body- and
// tunnel-axis balances and both calibration forms. The point means must recover the
// truth within the noise and the reported u must cover the actual error at the stated
// rate: |error| <= 2u for at least 90 % of the points, and u not inflated more than 3x
// the actual spread (rms u <= 3 rms error), per coefficient.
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
  std::array<int, 6> covered{};
  std::array<double, 6> sum_e2{};
  std::array<double, 6> sum_u2{};
};

void round_trip(BalanceAxes axes, CalibrationForm form, const std::string& name) {
  const fs::path dir = fs::path(SITFLY_BINARY_DIR) / "test-synth" / ("roundtrip-" + name);
  fs::remove_all(dir);
  const std::string text = variant(axes, form);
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
    const Coefficients c = truth.evaluate(deg_to_rad(alpha_deg));
    ++cov.points;
    for (std::size_t k = 0; k < 6; ++k) {
      const std::string n(kCoefficientNames[k]);
      const double value = parse_double(row.fields[t.require_column(n)]).value();
      const double u = parse_double(row.fields[t.require_column("u_" + n)]).value();
      const double e = value - c[static_cast<int>(k)];
      cov.covered[k] += std::abs(e) <= 2.0 * u ? 1 : 0;
      cov.sum_e2[k] += e * e;
      cov.sum_u2[k] += u * u;
    }
  }
  EXPECT_EQ(cov.points, 71);
  EXPECT_EQ(single_sample_rows, 15);
  for (std::size_t k = 0; k < 6; ++k) {
    const double rate = static_cast<double>(cov.covered[k]) / cov.points;
    const double rms_e = std::sqrt(cov.sum_e2[k] / cov.points);
    const double rms_u = std::sqrt(cov.sum_u2[k] / cov.points);
    EXPECT_GE(rate, 0.9) << name << " " << kCoefficientNames[k] << ": rms error " << rms_e
                         << ", rms u " << rms_u;
    EXPECT_LE(rms_u, 3.0 * rms_e) << name << " " << kCoefficientNames[k] << ": rms error " << rms_e;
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

}  // namespace
}  // namespace sitfly::synth
