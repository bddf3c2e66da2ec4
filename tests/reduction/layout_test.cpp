// The reduction of a facility's own files and of turned balances, in the library:
// [balance] mount_rotation (an inverted and a rolled balance reduce to the coefficients
// of the same loads given in campaign axes), and the real LabVIEW files of a university
// tunnel (tests/data/lvm-ojf) read through a layout as the spec's example does, with the
// zero from the wind-off run and the set conditions from the lab book.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "../campaign/tiny_campaign.hpp"
#include "campaign/campaign.hpp"
#include "common/units.hpp"
#include "reduction/reduce.hpp"
#include "reduction/writer.hpp"

namespace sitfly::reduction {
namespace {

using sitfly::testing::replace_all;
using sitfly::testing::TinyCampaign;
namespace fs = std::filesystem;

/// The tiny campaign with a weight in its tare sweep and in its wind run.
void add_weight(TinyCampaign& t) {
  auto& tare = t.runs["runs/A_tare.csv"];
  for (std::size_t i = 1; i < tare.points.size(); ++i) {
    tare.points[i].raw = {2.0 + static_cast<double>(i),       0.3,
                          30.0 - static_cast<double>(i),      0.1,
                          0.5 + 0.1 * static_cast<double>(i), -0.2};
  }
  auto& wind = t.runs["runs/A_1.csv"];
  for (std::size_t i = 1; i < wind.points.size(); ++i) {  // alpha 0 and 5: tare points 3 and 4
    for (std::size_t k = 0; k < 6; ++k) {
      wind.points[i].raw[k] += tare.points[i + 2].raw[k];
    }
    wind.points[i].raw[1] += 7.5;  // a side force and yawing moment too
    wind.points[i].raw[5] += 1.25;
  }
}

/// Readings of a balance turned by R (balance -> campaign axes): F_balance = R^T F.
void turn_readings(TinyCampaign& t, const Eigen::Matrix3d& R) {
  for (auto& [file, run] : t.runs) {
    for (auto& p : run.points) {
      const Eigen::Vector3d F(p.raw[0], p.raw[1], p.raw[2]);
      const Eigen::Vector3d M(p.raw[3], p.raw[4], p.raw[5]);
      const Eigen::Vector3d Fb = R.transpose() * F;
      const Eigen::Vector3d Mb = R.transpose() * M;
      p.raw = {Fb[0], Fb[1], Fb[2], Mb[0], Mb[1], Mb[2]};
    }
  }
}

std::string reduced_csv(const TinyCampaign& t) {
  t.write();
  const Result r = reduce_campaign(campaign::read_campaign(t.dir));
  EXPECT_TRUE(sitfly::testing::besides_no_end_zero(r.diagnostics).empty());
  EXPECT_EQ(r.points.size(), 2U);
  return coefficients_csv(r);
}

void expect_turned_balance_reduces_as_campaign_axes(const std::string& rotation,
                                                    const Eigen::Matrix3d& R) {
  TinyCampaign plain("mount-plain");
  add_weight(plain);
  TinyCampaign turned("mount-turned");
  add_weight(turned);
  turn_readings(turned, R);
  replace_all(turned.manifest, "calibration = \"balance.toml\"",
              "calibration = \"balance.toml\"\nmount_rotation = " + rotation);
  const std::string want = reduced_csv(plain);
  EXPECT_TRUE(reduced_csv(turned) == want) << rotation;
  // Without its mount_rotation the turned balance gives other coefficients.
  TinyCampaign unrotated("mount-unrotated");
  add_weight(unrotated);
  turn_readings(unrotated, R);
  EXPECT_FALSE(reduced_csv(unrotated) == want);
}

TEST(MountRotation, InvertedBalanceReducesAsTheSameLoadsInCampaignAxes) {
  // Model hung inverted: balance x and z opposite to the campaign's (180 deg about y).
  expect_turned_balance_reduces_as_campaign_axes(
      "[[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]",
      Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal());
}

TEST(MountRotation, BalanceRolledNinetyDegreesReducesAsCampaignAxes) {
  Eigen::Matrix3d R;
  R << 1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0;
  expect_turned_balance_reduces_as_campaign_axes(
      "[[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]", R);
}

TEST(LayoutReduce, OwnZeroLinesUnusedWithABorrowedZeroAreListed) {
  // A-1's own start zero reads 1 on every channel; the tare's point at alpha 0 reads 0.
  TinyCampaign t("borrowed-zero");
  t.runs["runs/A_1.csv"].points[0].raw = {1, 1, 1, 1, 1, 1};
  replace_all(t.manifest, "tare = \"A-tare\"",
              "tare = \"A-tare\"\nzero = { run = \"A-tare\", alpha_deg = 0.0 }");
  t.write();
  const Result r = reduce_campaign(campaign::read_campaign(t.dir));
  const std::vector<Diagnostic> diagnostics = sitfly::testing::besides_no_end_zero(r.diagnostics);
  ASSERT_EQ(diagnostics.size(), 1U);
  EXPECT_EQ(diagnostics[0].rule, "zero_lines_unused");
  EXPECT_EQ(diagnostics[0].message,
            "the run takes its zero from run 'A-tare' (zero = { run = ... }); its own 4 zero-phase "
            "lines are not used");
  ASSERT_EQ(r.points.size(), 2U);
  TinyCampaign plain("own-zero");
  plain.write();
  const Result want = reduce_campaign(campaign::read_campaign(plain.dir));
  EXPECT_EQ(r.points[0].C[Coefficient::Cx], want.points[0].C[Coefficient::Cx]);
  EXPECT_EQ(r.runs[1].zeros.size(), 1U);
  EXPECT_EQ(r.runs[1].zeros[0].first_line, 16);  // the tare's point at alpha 0
}

// The OJF files' six channels are loads already: an identity calibration, an open jet
// without corrections, S = h = 1 and the MRC at the balance centre, so the coefficients
// are the body-axis loads over q (spec "Axes and signs").
constexpr const char* kOjfManifest = R"(format = "tunnel-campaign/1"
name = "ojf-kite"
description = "two real LabVIEW files of the TU Delft OJF, read as they are"

[facility]
name = "TU Delft Open Jet Facility"
test_section = "open"
diameter_m = 2.85
min_q_Pa = 20.0

[facility.corrections]
lift_interference_delta = 0.0

[model]
name = "TU Delft V3 LEI kite, rigid subscale"
reference_area_m2 = 1.0
reference_length_m = 1.0

[balance]
calibration = "balance.toml"

[[layout]]
id = "ojf"
format = "labview-lvm"

[layout.columns]
FX = "Untitled"
FY = "Untitled 1"
FZ = "Untitled 2"
MX = "Untitled 3"
MY = "Untitled 4"
MZ = { index = 7 }

[[configuration]]
id = "normal"

[[run]]
id = "aoa16-v00"
file = "raw/normal_aoa_16_vw_00.lvm"
layout = "ojf"
configuration = "normal"
kind = "tare"
zero = { run = "aoa16-v00" }
set = { alpha_deg = 16.05, beta_deg = 0.0, q_Pa = 0.0, p_Pa = 100650.0, T_K = 302.95 }

[[run]]
id = "aoa16-v10"
file = "raw/normal_aoa_16_vw_10.lvm"
layout = "ojf"
configuration = "normal"
kind = "wind"
tare = "aoa16-v00"
zero = { run = "aoa16-v00" }
set = { alpha_deg = 16.05, beta_deg = 0.0, q_Pa = 58.0, p_Pa = 100640.0, T_K = 301.55 }
)";

constexpr const char* kOjfBalance = R"(format = "balance-calibration/1"
name = "OJF six-component balance, channels already in N and N m"
axes = "body"
form = "direct"
channels = ["FX", "FY", "FZ", "MX", "MY", "MZ"]
linear = [[1,0,0,0,0,0],[0,1,0,0,0,0],[0,0,1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]]
capacity = [2000.0, 2000.0, 2000.0, 500.0, 500.0, 500.0]
)";

/// Mean of the six channels of an LVM excerpt's data lines (its own plain parse).
std::vector<double> channel_means(const fs::path& file, std::size_t& rows) {
  std::ifstream in(file);
  std::string line;
  std::vector<double> sum(6, 0.0);
  rows = 0;
  int header_ends = 0;
  while (std::getline(in, line)) {
    if (line.rfind("***End_of_Header***", 0) == 0) {
      ++header_ends;
      std::getline(in, line);  // the blank line, or the names line
      continue;
    }
    if (header_ends < 2 || line.empty() || line[0] < '0' || line[0] > '9') {
      continue;
    }
    std::istringstream fields(line);
    double x = 0.0;
    fields >> x;
    for (double& s : sum) {
      fields >> x;
      s += x;
    }
    ++rows;
  }
  for (double& s : sum) {
    s /= static_cast<double>(rows);
  }
  return sum;
}

TEST(LabviewLvm, RealOjfFilesReduceAsTheSpecExampleDoes) {
  TinyCampaign t("ojf");
  const fs::path data = fs::path(SITFLY_SOURCE_DIR) / "tests/data/lvm-ojf";
  t.manifest = kOjfManifest;
  t.balance = kOjfBalance;
  t.runs.clear();
  for (const char* f : {"normal_aoa_16_vw_00.lvm", "normal_aoa_16_vw_10.lvm"}) {
    std::ifstream in(data / f, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    t.raw_runs[std::string("raw/") + f] = text.str();
  }
  t.write();
  const campaign::Campaign c = campaign::read_campaign(t.dir);
  const Result r = reduce_campaign(c);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(sitfly::testing::besides_no_end_zero(r.diagnostics).empty());
  ASSERT_EQ(r.points.size(), 1U);
  const ReducedPoint& p = r.points[0];
  EXPECT_EQ(p.n, 200U);  // one segment, one point
  EXPECT_EQ(p.first_line, 23);
  EXPECT_EQ(p.last_line, 222);
  EXPECT_NEAR(p.alpha_set_deg, 16.05, 1e-12);
  EXPECT_NEAR(p.q_Pa, 58.0, 1e-12);
  std::size_t rows_off = 0;
  std::size_t rows_on = 0;
  const auto off = channel_means(data / "normal_aoa_16_vw_00.lvm", rows_off);
  const auto on = channel_means(data / "normal_aoa_16_vw_10.lvm", rows_on);
  ASSERT_EQ(rows_off, 200U);
  ASSERT_EQ(rows_on, 200U);
  // Net loads: wind on minus the wind-off zero (the wind-off run's own tare is then 0).
  double F[6];
  for (int k = 0; k < 6; ++k) {
    F[k] = on[static_cast<std::size_t>(k)] - off[static_cast<std::size_t>(k)];
  }
  const double a = deg_to_rad(16.05);
  const double q = 58.0;
  EXPECT_NEAR(p.C[Coefficient::Cx], -(F[0] * std::cos(a) + F[2] * std::sin(a)) / q, 1e-9);
  EXPECT_NEAR(p.C[Coefficient::Cy], F[1] / q, 1e-9);
  EXPECT_NEAR(p.C[Coefficient::Cz], (F[0] * std::sin(a) - F[2] * std::cos(a)) / q, 1e-9);
  EXPECT_NEAR(p.C[Coefficient::Cl], F[3] / q, 1e-9);
  EXPECT_NEAR(p.C[Coefficient::Cm], F[4] / q, 1e-9);
  EXPECT_NEAR(p.C[Coefficient::Cn], F[5] / q, 1e-9);
  EXPECT_TRUE(p.has_type_a);
  EXPECT_GT(p.uA[Coefficient::Cz], 0.0);
}

}  // namespace
}  // namespace sitfly::reduction
