// reduce_campaign() end to end on tiny campaigns, with hand-computed results; every
// bad-input row of docs/reduction.md ("input problem -> message -> what is still
// produced") with its message and what is still reduced.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include "../campaign/tiny_campaign.hpp"
#include "campaign/campaign.hpp"
#include "common/csv_table.hpp"
#include "common/number_format.hpp"
#include "common/sha256.hpp"
#include "common/units.hpp"
#include "reduction/reduce.hpp"
#include "reduction/steps.hpp"
#include "reduction/writer.hpp"

namespace sitfly::reduction {
namespace {

using sitfly::testing::PointSpec;
using sitfly::testing::replace_all;
using sitfly::testing::RunText;
using sitfly::testing::TinyCampaign;

constexpr double kG = kStandardGravity_mps2;

Result reduce(const TinyCampaign& t) {
  t.write();
  return reduce_campaign(campaign::read_campaign(t.dir));
}

const Diagnostic* find_rule(const Result& r, const std::string& rule) {
  for (const auto& d : r.diagnostics) {
    if (d.rule == rule) {
      return &d;
    }
  }
  return nullptr;
}

// Replace line `n` (1-based) of a text.
std::string with_line(const std::string& text, int n, const std::string& line) {
  std::istringstream in(text);
  std::string out;
  std::string l;
  int k = 0;
  while (std::getline(in, l)) {
    out += (++k == n ? line : l) + "\n";
  }
  return out;
}

// One row of the 6x21 quadratic matrix with a single non-zero entry.
std::string qrow(int index = -1, double value = 0.0) {
  std::string s = "[";
  for (int i = 0; i < 21; ++i) {
    s += (i > 0 ? "," : "") + (i == index ? fmt::format("{}", value) : std::string("0"));
  }
  return s + "]";
}

std::array<double, 6> arr(const Vector6d& v) {
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

// Notices drop nothing (the run or point is reduced); every other rule drops a sample,
// point or run. The rules the reduction and the readers give, each on its side.
TEST(Reduce, NoticesAreTheRulesThatDropNothing) {
  for (const char* rule : {"no_end_zero", "zero_lines_unused"}) {
    EXPECT_TRUE(is_notice_rule(rule)) << rule;
  }
  for (const char* rule : {"duplicate_point", "no_valid_samples", "wind_off", "time_not_increasing",
                           "calibration_failed", "over_capacity", "field_count", "non_numeric",
                           "not_finite", "bad_phase", "truncated_line", "no_tare", ""}) {
    EXPECT_FALSE(is_notice_rule(rule)) << rule;
  }
}

// The default wind points: X = -49 N, Z = -24.5 N, M = 6.125 N m at q = 980 Pa, S = 0.25.
TEST(Reduce, HandComputedCoefficients) {
  TinyCampaign t("hand");
  const Result r = reduce(t);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.points.size(), 2U);
  EXPECT_TRUE(sitfly::testing::besides_no_end_zero(r.diagnostics).empty());
  EXPECT_NE(find_rule(r, "no_end_zero"), nullptr);  // its run ends on data
  const ReducedPoint& p = r.points[0];
  EXPECT_EQ(p.configuration, "A");
  EXPECT_EQ(p.run, "A-1");
  EXPECT_EQ(p.point, 1);
  EXPECT_EQ(p.n, 4U);
  EXPECT_NEAR(p.C[Coefficient::Cx], 0.2, 1e-14);   // D = 49 N over qS = 245 N
  EXPECT_NEAR(p.C[Coefficient::Cz], 0.1, 1e-14);   // Lift = 24.5 N
  EXPECT_NEAR(p.C[Coefficient::Cm], 0.05, 1e-14);  // M = 6.125 N m over qSh = 122.5 N m
  EXPECT_NEAR(p.C[Coefficient::Cy], 0.0, 1e-15);
  EXPECT_EQ(p.u, PerCoefficient<double>{});  // noise free, no stated uncertainties
  const double rho = 101325.0 / (287.05 * 288.15);
  EXPECT_DOUBLE_EQ(p.rho_kgm3, rho);
  EXPECT_DOUBLE_EQ(p.V_mps, std::sqrt(2 * 980.0 / rho));
  const double mu = 1.458e-6 * std::pow(288.15, 1.5) / (288.15 + 110.4);
  EXPECT_NEAR(p.Re, rho * p.V_mps * 0.5 / mu, 1e-6);
  // alpha = 5 deg: D = 49 cos a + 24.5 sin a, Lift = -49 sin a + 24.5 cos a.
  const double a = deg_to_rad(5.0);
  const ReducedPoint& p2 = r.points[1];
  EXPECT_NEAR(p2.C[Coefficient::Cx], (49 * std::cos(a) + 24.5 * std::sin(a)) / 245.0, 1e-14);
  EXPECT_NEAR(p2.C[Coefficient::Cz], (-49 * std::sin(a) + 24.5 * std::cos(a)) / 245.0, 1e-14);
  EXPECT_DOUBLE_EQ(p2.alpha_deg, 5.0);
  EXPECT_DOUBLE_EQ(p2.alpha_set_deg, 5.0);
  EXPECT_EQ(r.counts.samples_read, 24U + 12U);
  EXPECT_EQ(r.counts.points_reduced, 2U);
}

TEST(Reduce, ZeroDriftIsRemovedLinearlyInTime) {
  TinyCampaign t("drift");
  RunText& w = t.runs["runs/A_1.csv"];
  w.points[1].raw[0] += 3.0;  // zero offset on every reading ...
  w.points[2].raw[0] += 3.0;
  w.points[0].raw[0] = 3.0;
  w.points.push_back({99, "zero", 0, 0, 0, {3.0, 0, 0, 0, 0, 0}, 4});
  w.drift_per_s = {0.5, 0, -0.2, 0, 0.01, 0};  // ... that drifts
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U) << r.message;
  EXPECT_NEAR(r.points[0].C[Coefficient::Cx], 0.2, 1e-13);
  EXPECT_NEAR(r.points[1].C[Coefficient::Cm], 0.05 / 1.0 * std::cos(0.0), 1e-13);
  const RunReport& run = r.runs[1];
  ASSERT_EQ(run.zeros.size(), 2U);
  // zero points at mean times 0.15 s and 1.35 s: drift 1.2 s * rate.
  EXPECT_NEAR(run.zeros[0].time_s, 0.15, 1e-12);
  EXPECT_NEAR(run.zeros[1].time_s, 1.35, 1e-12);
  EXPECT_NEAR(run.zeros[1].reading[0] - run.zeros[0].reading[0], 0.6, 1e-12);
  EXPECT_NEAR(run.zeros[1].reading[2] - run.zeros[0].reading[2], -0.24, 1e-12);
}

// A linear-in-alpha tare f(a) = (0.2 a, 0, -0.1 a, 0, 0.01 a, 0) (a in degrees).
Vector6d tare_at(double a_deg) {
  Vector6d f;
  f << 0.2 * a_deg, 0, -0.1 * a_deg, 0, 0.01 * a_deg, 0;
  return f;
}

TEST(Reduce, TareRunInterpolatedInAlphaIsSubtracted) {
  TinyCampaign t("tare");
  for (auto& p : t.runs["runs/A_tare.csv"].points) {
    if (p.phase == "data") {
      p.raw = arr(tare_at(p.alpha_deg));
    }
  }
  RunText& w = t.runs["runs/A_1.csv"];
  w.points[2].alpha_deg = 2.5;  // between tare points 0 and 5 deg
  for (std::size_t i = 1; i < w.points.size(); ++i) {
    const Vector6d aero(Eigen::Map<const Vector6d>(w.points[i].raw.data()));
    w.points[i].raw = arr(aero + tare_at(w.points[i].alpha_deg));
  }
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U) << r.message;
  const double a = deg_to_rad(2.5);
  EXPECT_NEAR(r.points[1].C[Coefficient::Cx], (49 * std::cos(a) + 24.5 * std::sin(a)) / 245.0,
              1e-13);
  EXPECT_NEAR(r.points[1].C[Coefficient::Cm], 0.05, 1e-13);
}

Vector6d weight_loads(double m, const Eigen::Vector3d& c, double a) {
  const Eigen::Vector3d F(-m * kG * std::sin(a), 0.0, m * kG * std::cos(a));
  Vector6d w;
  w << F, c.cross(F);
  return w;
}

TEST(Reduce, AnalyticTareFromMassAndCg) {
  TinyCampaign t("analytic");
  replace_all(t.manifest, "full_scale_length_m = 1.7\n",
              "full_scale_length_m = 1.7\nmass_kg = 3.9\ncg_from_bmc_m = [0.01, 0.0, 0.02]\n");
  replace_all(t.manifest, "tare = \"A-tare\"\n", "");
  const Eigen::Vector3d c(0.01, 0.0, 0.02);
  RunText& w = t.runs["runs/A_1.csv"];
  w.points[2].alpha_deg = 20.0;
  for (std::size_t i = 1; i < w.points.size(); ++i) {
    const double a = deg_to_rad(w.points[i].alpha_deg);
    const Vector6d aero(Eigen::Map<const Vector6d>(w.points[i].raw.data()));
    w.points[i].raw = arr(aero + weight_loads(3.9, c, a) - weight_loads(3.9, c, 0.0));
  }
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U) << r.message;
  const double a = deg_to_rad(20.0);
  EXPECT_NEAR(r.points[1].C[Coefficient::Cx], (49 * std::cos(a) + 24.5 * std::sin(a)) / 245.0,
              1e-12);
  EXPECT_NEAR(r.points[1].C[Coefficient::Cm], 0.05, 1e-12);
}

TEST(Reduce, SupportTareScaledByQ) {
  TinyCampaign t("support");
  t.manifest += "\n[[run]]\nid = \"S-1\"\nfile = \"runs/S_1.csv\"\nkind = \"support\"\n";
  replace_all(t.manifest, "tare = \"A-tare\"\n", "tare = \"A-tare\"\nsupport = \"S-1\"\n");
  // Support drag coefficient-like loads per unit q: X = -0.01 N/Pa, M = 0.002 N m/Pa.
  RunText s;
  s.points.push_back({0, "zero", 0, 0, 0, {}, 4});
  for (int i = 0; i < 3; ++i) {
    s.points.push_back({i + 1, "data", -5.0 + 5.0 * i, 0, 500, {-5.0, 0, 0, 0, 1.0, 0}, 4});
  }
  t.runs["runs/S_1.csv"] = s;
  RunText& w = t.runs["runs/A_1.csv"];
  for (std::size_t i = 1; i < w.points.size(); ++i) {
    w.points[i].raw[0] += -0.01 * 980;
    w.points[i].raw[4] += 0.002 * 980;
  }
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U) << r.message;
  EXPECT_NEAR(r.points[0].C[Coefficient::Cx], 0.2, 1e-13);
  EXPECT_NEAR(r.points[0].C[Coefficient::Cm], 0.05, 1e-13);
  EXPECT_EQ(r.runs[2].points_reduced, 3U);
}

TEST(Reduce, TunnelAxisBalanceIsRotatedIntoBodyAxes) {
  TinyCampaign t("tunnelaxes");
  replace_all(t.balance, "axes = \"body\"", "axes = \"tunnel\"");
  RunText& w = t.runs["runs/A_1.csv"];
  w.points[2].alpha_deg = 8.0;
  w.points[2].beta_deg = 10.0;
  // Body loads F_B, measured in tunnel axes: F_T = R_BT^T F_B.
  Vector6d F_B;
  F_B << -49, 3, -24.5, 0.5, 6.125, -1;
  const double a = deg_to_rad(8.0);
  const double b = deg_to_rad(10.0);
  const Eigen::Matrix3d R = body_from_tunnel(a, b);
  Vector6d F_T;
  F_T << R.transpose() * F_B.head<3>(), R.transpose() * F_B.tail<3>();
  w.points[2].raw = arr(F_T);
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U) << r.message << " " << to_string(r.diagnostics.at(0));
  const PerCoefficient<double> expected = coefficients(F_B, a, b, 980.0, 0.25, 0.5);
  for (const Coefficient c : kAllCoefficients) {
    EXPECT_NEAR(r.points[1].C[c], expected[c], 1e-13) << name(c);
  }
  // In tunnel axes the drag is simply -X_T.
  EXPECT_NEAR(r.points[1].C[Coefficient::Cx], -F_T[0] / 245.0, 1e-13);
}

TEST(Reduce, MomentTransferToTheMrc) {
  TinyCampaign t("transfer");
  replace_all(t.manifest, "mrc_from_bmc_m = [0.0, 0.0, 0.0]", "mrc_from_bmc_m = [0.1, 0.0, -0.05]");
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  // d x F with F = (-49, 0, -24.5): (0*-24.5 - (-0.05)*0, -0.05*-49 - 0.1*-24.5, 0) = (0, 4.9, 0)
  EXPECT_NEAR(r.points[0].C[Coefficient::Cm], (6.125 - 4.9) / 122.5, 1e-14);
}

TEST(Reduce, UpflowAndClosedSectionCorrections) {
  TinyCampaign t("closed");
  replace_all(t.manifest, "test_section = \"open\"", "test_section = \"closed\"");
  replace_all(t.manifest, "width_m = 2.0\nheight_m = 2.0", "width_m = 1.5\nheight_m = 1.5");
  replace_all(t.manifest, "upflow_deg = 0.0", "upflow_deg = 0.2");
  replace_all(t.manifest, "lift_interference_delta = 0.0", "lift_interference_delta = 0.125");
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  const ReducedPoint& p = r.points[0];
  const double a = deg_to_rad(0.2);
  const double Cxu = (49 * std::cos(a) + 24.5 * std::sin(a)) / 245.0;
  const double Czu = (-49 * std::sin(a) + 24.5 * std::cos(a)) / 245.0;
  const double eps_sb = 0.9 * 0.0105 / std::pow(2.25, 1.5);
  const double eps_wb = 1.25 * Cxu * 0.25 / 2.25;
  const double f2 = std::pow(1 + eps_sb + eps_wb, 2);
  const double k = 0.125 * 0.25 / 2.25;
  const double Cz = Czu / f2;
  EXPECT_NEAR(p.eps_sb, eps_sb, 1e-15);
  EXPECT_NEAR(p.eps_wb, eps_wb, 1e-15);
  EXPECT_NEAR(p.q_corr_Pa, 980 * f2, 1e-11);
  EXPECT_NEAR(p.C[Coefficient::Cz], Cz, 1e-14);
  EXPECT_NEAR(p.C[Coefficient::Cx], Cxu / f2 + k * Cz * Cz, 1e-14);
  EXPECT_NEAR(p.dCx_lift, k * Cz * Cz, 1e-15);
  EXPECT_NEAR(p.dalpha_deg, rad_to_deg(k * Cz), 1e-13);
  EXPECT_NEAR(p.alpha_deg, 0.2 + rad_to_deg(k * Cz), 1e-13);
  EXPECT_DOUBLE_EQ(p.alpha_set_deg, 0.0);
  EXPECT_NEAR(p.V_mps, std::sqrt(2 * 980 * f2 / p.rho_kgm3), 1e-12);
}

TEST(Reduce, TypeBFromLoadAndQUncertainty) {
  TinyCampaign t("typeb");
  replace_all(t.balance, "load_uncertainty = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]",
              "load_uncertainty = [0.49, 0.0, 0.245, 0.0, 0.1225, 0.0]");
  Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  // alpha = 0: Cx = -X/qS, Cz = -Z/qS, Cm = M/qSh: u = 0.49/245, 0.245/245, 0.1225/122.5.
  EXPECT_NEAR(r.points[0].uB[Coefficient::Cx], 0.002, 1e-15);
  EXPECT_NEAR(r.points[0].uB[Coefficient::Cz], 0.001, 1e-15);
  EXPECT_NEAR(r.points[0].uB[Coefficient::Cm], 0.001, 1e-15);
  EXPECT_NEAR(r.points[0].uA[Coefficient::Cx], 0.0, 1e-15);
  EXPECT_NEAR(r.points[0].u[Coefficient::Cx], 0.002, 1e-15);
  // alpha = 5 deg: u(Cx)^2 = (cos a 0.49/245)^2 + (sin a 0.245/245)^2.
  const double a = deg_to_rad(5.0);
  EXPECT_NEAR(r.points[1].uB[Coefficient::Cx], std::hypot(std::cos(a) * 0.002, std::sin(a) * 0.001),
              1e-15);

  TinyCampaign q("typebq");
  replace_all(q.manifest, "q_uncertainty_rel = 0.0", "q_uncertainty_rel = 0.01");
  r = reduce(q);
  // C ~ 1/q: u(C) = C u_rel to first order (central difference: C u_rel / (1 - u_rel^2)).
  EXPECT_NEAR(r.points[0].uB[Coefficient::Cx], 0.2 * 0.01 / (1 - 1e-4), 1e-15);
  EXPECT_NEAR(r.points[0].uB[Coefficient::Cm], 0.05 * 0.01 / (1 - 1e-4), 1e-15);

  TinyCampaign g("typebalpha");
  replace_all(g.manifest, "alpha_uncertainty_deg = 0.0", "alpha_uncertainty_deg = 0.1");
  r = reduce(g);
  // dCx/dalpha = (-49 sin a + 24.5 cos a)/245 = Cz at alpha = 0: u = 0.1 * u_a (rad).
  const double ua = deg_to_rad(0.1);
  EXPECT_NEAR(r.points[0].uB[Coefficient::Cx], 0.1 * std::sin(ua) / 1.0, 1e-12);
}

TEST(Reduce, SingleSamplePointsKeepTypeBAndAreFlagged) {
  TinyCampaign t("single");
  replace_all(t.balance, "load_uncertainty = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]",
              "load_uncertainty = [0.49, 0.0, 0.0, 0.0, 0.0, 0.0]");
  for (auto& [file, run] : t.runs) {
    for (auto& p : run.points) {
      p.samples = 1;
    }
  }
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  EXPECT_FALSE(r.points[0].has_type_a);
  EXPECT_EQ(r.points[0].flags, std::vector<std::string>{"single_sample"});
  EXPECT_EQ(r.points[0].n, 1U);
  EXPECT_NEAR(r.points[0].u[Coefficient::Cx], 0.002, 1e-15);
  const CsvTable csv = parse_csv(coefficients_csv(r), "coefficients.csv");
  EXPECT_EQ(csv.rows[0].fields[csv.require_column("uA_Cx")], "");
  EXPECT_EQ(csv.rows[0].fields[csv.require_column("flags")], "single_sample");
  EXPECT_NEAR(*parse_double(csv.rows[0].fields[csv.require_column("u_Cx")]), 0.002, 1e-15);
}

TEST(Reduce, IterativeCalibrationEndToEnd) {
  TinyCampaign t("iterative");
  replace_all(t.balance, "form = \"direct\"", "form = \"iterative\"");
  t.balance += "quadratic = [" + qrow(0, 0.001) + "," + qrow() + "," + qrow(1, 0.002) + "," +
               qrow() + "," + qrow(2, 0.0005) + "," + qrow() + "]\n";
  // r = F + Q H(F): r1 = X + 0.001 X^2, r3 = Z + 0.002 X Y, r5 = M + 0.0005 X Z.
  RunText& w = t.runs["runs/A_1.csv"];
  for (std::size_t i = 1; i < w.points.size(); ++i) {
    auto& raw = w.points[i].raw;
    const double X = raw[0];
    const double Y = raw[1];
    const double Z = raw[2];
    raw[0] = X + 0.001 * X * X;
    raw[2] = Z + 0.002 * X * Y;
    raw[4] = raw[4] + 0.0005 * X * Z;
  }
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U) << r.message;
  EXPECT_NEAR(r.points[0].C[Coefficient::Cx], 0.2, 1e-12);
  EXPECT_NEAR(r.points[0].C[Coefficient::Cm], 0.05, 1e-12);
}

TEST(Reduce, OutputsAreDeterministicAndHoldTheContract) {
  TinyCampaign t("outputs");
  const Result r = reduce(t);
  const auto c = campaign::read_campaign(t.dir);
  const auto out = t.dir / "out";
  write_outputs(c, r, {}, out);
  const std::string csv1 = read_text_file(out / "coefficients.csv");
  const std::string json1 = read_text_file(out / "reduction.json");
  write_outputs(c, reduce_campaign(c), {}, out);
  EXPECT_EQ(read_text_file(out / "coefficients.csv"), csv1);
  EXPECT_EQ(read_text_file(out / "reduction.json"), json1);
  EXPECT_EQ(csv1.rfind("configuration,run,point,alpha_set_deg,alpha_deg,beta_deg,q_Pa,q_corr_Pa,"
                       "V_mps,Re,n,Cx,Cy,Cz,Cl,Cm,Cn,u_Cx,u_Cy,u_Cz,u_Cl,u_Cm,u_Cn,eps_sb,eps_wb,"
                       "dalpha_deg,dCx_lift,uA_Cx",
                       0),
            0U);
  const Json j = Json::parse(json1);
  EXPECT_EQ(j["campaign"]["name"], "tiny");
  EXPECT_EQ(j["campaign"]["model"]["reference_area_m2"], 0.25);
  EXPECT_EQ(j["campaign"]["configurations"][0]["pose"], "sitfly-a");
  EXPECT_EQ(j["provenance"]["tool"], "sitfly");
  EXPECT_EQ(j["provenance"]["inputs"]["runs/A_1.csv"],
            sha256_hex(read_text_file(t.dir / "runs/A_1.csv")));
  EXPECT_EQ(j["provenance"]["inputs"].size(), 4U);
  EXPECT_EQ(j["counts"]["points_reduced"], 2);
}

// ---- Bad input: each row of the table in docs/reduction.md -----------------------------

TEST(BadInput, NonNumericFieldRejectsTheSample) {
  TinyCampaign t("nonnumeric");
  t.raw_runs["runs/A_1.csv"] = with_line(t.runs["runs/A_1.csv"].text(), 9,
                                         "0.5,1,data,0,0,980,101325,288.15,-49,0,abc,0,6.125,0");
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  const Diagnostic* d = find_rule(r, "non_numeric");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(to_string(*d), "runs/A_1.csv:9: column 'AF': 'abc' is not a number (non_numeric)");
  EXPECT_EQ(r.points[0].n, 3U);
  EXPECT_EQ(r.points[0].flags, std::vector<std::string>{"samples_rejected"});
  EXPECT_NEAR(r.points[0].C[Coefficient::Cx], 0.2, 1e-14);
  EXPECT_EQ(r.counts.samples_rejected, 1U);
}

TEST(BadInput, NaNRejectsTheSample) {
  TinyCampaign t("nan");
  t.raw_runs["runs/A_1.csv"] = with_line(t.runs["runs/A_1.csv"].text(), 13,
                                         "1.0,2,data,5,0,NaN,101325,288.15,-49,0,-24.5,0,6.125,0");
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  const Diagnostic* d = find_rule(r, "not_finite");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->line, 13);
  EXPECT_EQ(d->message, "column 'q_Pa': 'NaN' is not a finite number (NaN or infinite)");
  EXPECT_EQ(r.points[1].n, 3U);
}

TEST(BadInput, WrongFieldCountRejectsTheSample) {
  TinyCampaign t("fields");
  t.raw_runs["runs/A_1.csv"] = with_line(t.runs["runs/A_1.csv"].text(), 10, "0.6,1,data,0");
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  ASSERT_NE(find_rule(r, "field_count"), nullptr);
  EXPECT_EQ(find_rule(r, "field_count")->message, "line has 4 fields, the header has 14");
}

TEST(BadInput, OverCapacityRejectsTheSample) {
  TinyCampaign t("capacity");
  t.raw_runs["runs/A_1.csv"] = with_line(t.runs["runs/A_1.csv"].text(), 8,
                                         "0.4,1,data,0,0,980,101325,288.15,-450,0,-24.5,0,6.125,0");
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  const Diagnostic* d = find_rule(r, "over_capacity");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(
      to_string(*d),
      "runs/A_1.csv:8 [A-1/1]: load X = -450 exceeds the balance capacity 400 (over_capacity)");
  EXPECT_EQ(r.points[0].n, 3U);
}

TEST(BadInput, FailedCalibrationSolveRejectsTheSample) {
  TinyCampaign t("newton");
  replace_all(t.balance, "form = \"direct\"", "form = \"iterative\"");
  // r1 = X + 0.005 X^2: no real X for r1 < -50.
  t.balance += "quadratic = [" + qrow(0, 0.005) + "," + qrow() + "," + qrow() + "," + qrow() + "," +
               qrow() + "," + qrow() + "]\n";
  RunText& w = t.runs["runs/A_1.csv"];
  for (std::size_t i = 1; i < w.points.size(); ++i) {
    w.points[i].raw[0] = -49 + 0.005 * 49 * 49;  // the exact reading of X = -49
  }
  t.raw_runs["runs/A_1.csv"] =
      with_line(w.text(), 9, "0.5,1,data,0,0,980,101325,288.15,-60,0,-24.5,0,6.125,0");
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U) << r.message;
  const Diagnostic* d = find_rule(r, "calibration_failed");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->line, 9);
  EXPECT_EQ(d->message.rfind("calibration Newton solve did not converge in 50 steps", 0), 0U)
      << d->message;
  EXPECT_NEAR(r.points[0].C[Coefficient::Cx], 0.2, 1e-12);
  EXPECT_EQ(r.points[0].n, 3U);
}

TEST(BadInput, WindOffDataPointRejectsThePoint) {
  TinyCampaign t("windoff");
  t.runs["runs/A_1.csv"].points.push_back({3, "data", 0, 0, 5.0, {-0.2, 0, 0, 0, 0, 0}, 4});
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  const Diagnostic* d = find_rule(r, "wind_off");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(to_string(*d),
            "runs/A_1.csv:16 [A-1/3]: mean q 5 Pa is below min_q_Pa 20 Pa: the "
            "wind was off (wind_off)");
  EXPECT_EQ(r.counts.points_rejected, 1U);
}

TEST(BadInput, AngleOutsideTheTareSweepRejectsThePoint) {
  TinyCampaign t("sweep");
  t.runs["runs/A_1.csv"].points.push_back(
      {3, "data", 10.06, 0, 980, {-49, 0, -24.5, 0, 6.125, 0}, 4});
  t.runs["runs/A_1.csv"].points.push_back(
      {4, "data", 10.04, 0, 980, {-49, 0, -24.5, 0, 6.125, 0}, 4});
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 3U);  // 10.04 is within the 0.05 deg tolerance
  EXPECT_EQ(r.points[2].point, 4);
  const Diagnostic* d = find_rule(r, "outside_tare_sweep");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(to_string(*d),
            "runs/A_1.csv:16 [A-1/3]: alpha 10.06 deg is outside the tare sweep "
            "[-10, 10] deg (tolerance 0.05 deg) (tare run 'A-tare') "
            "(outside_tare_sweep)");
}

// Run A-2 (wind, configuration A, tare A-tare) in runs/A_2.csv; the caller writes the file.
void add_second_wind_run(TinyCampaign& t) {
  t.manifest +=
      "\n[[run]]\nid = \"A-2\"\nfile = \"runs/A_2.csv\"\nconfiguration = \"A\"\n"
      "kind = \"wind\"\ntare = \"A-tare\"\n";
}

// runs/A_2.csv: a copy of run A-1 without its start zero point (returned for more edits).
RunText without_start_zero(TinyCampaign& t) {
  RunText w = t.runs["runs/A_1.csv"];
  w.points.erase(w.points.begin());
  t.runs["runs/A_2.csv"] = w;
  return w;
}

TEST(BadInput, EmptyRunIsRejectedTheRestReduced) {
  TinyCampaign t("emptyrun");
  add_second_wind_run(t);
  t.raw_runs["runs/A_2.csv"] = "";
  Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  const Diagnostic* d = find_rule(r, "empty_run");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(to_string(*d),
            "runs/A_2.csv [A-2]: run 'A-2' rejected: the run file has no header "
            "line and no samples (empty_run)");
  EXPECT_EQ(r.runs[2].status, RunStatus::kRejected);
  EXPECT_EQ(r.counts.runs_rejected, 1U);
  // Header only: also empty.
  t.raw_runs["runs/A_2.csv"] = RunText{}.text();
  r = reduce(t);
  ASSERT_NE(find_rule(r, "empty_run"), nullptr);
  EXPECT_EQ(find_rule(r, "empty_run")->message, "run 'A-2' rejected: the run file has no samples");
  EXPECT_EQ(r.points.size(), 2U);
}

TEST(BadInput, RunWithoutZeroPointIsRejected) {
  TinyCampaign t("nozero");
  add_second_wind_run(t);
  RunText w = without_start_zero(t);
  Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  const Diagnostic* d = find_rule(r, "no_zero");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->message,
            "run 'A-2' rejected: the run has no usable zero point (spec: every run "
            "starts with a zero point)");
  // A zero point only at the end is not a start zero.
  w.points.push_back({99, "zero", 0, 0, 0, {}, 4});
  t.runs["runs/A_2.csv"] = w;
  r = reduce(t);
  ASSERT_NE(find_rule(r, "no_zero"), nullptr);
  EXPECT_EQ(find_rule(r, "no_zero")->message,
            "run 'A-2' rejected: the run does not start with a zero point (data at line 4, first "
            "zero at line 12)");
}

TEST(Reduce, RunDigestsComeFromTheDataPassAndRejectedRunsAreStillHashed) {
  // Reduced runs carry the SHA-256 of the bytes their data pass read; a run rejected before
  // its file was read whole has none, and the writer hashes its file itself: every input
  // gets the same digest either way.
  TinyCampaign t("digests");
  add_second_wind_run(t);
  without_start_zero(t);
  const Result r = reduce(t);
  ASSERT_EQ(r.runs.size(), 3U);
  for (const RunReport& rep : r.runs) {
    if (rep.status == RunStatus::kReduced) {
      EXPECT_EQ(rep.file_sha256, sha256_hex(read_text_file(t.dir / rep.file))) << rep.id;
    } else {
      EXPECT_EQ(rep.file_sha256, "") << rep.id;
    }
  }
  EXPECT_EQ(r.runs[2].status, RunStatus::kRejected);
  const Json j = reduction_json(campaign::read_campaign(t.dir), r, {});
  for (const char* f :
       {"campaign.toml", "balance.toml", "runs/A_1.csv", "runs/A_2.csv", "runs/A_tare.csv"}) {
    EXPECT_EQ(j["provenance"]["inputs"][f], sha256_hex(read_text_file(t.dir / f))) << f;
  }
}

TEST(BadInput, RejectedTareRunRejectsItsWindRuns) {
  TinyCampaign t("taregone");
  t.raw_runs["runs/A_tare.csv"] = "";
  const Result r = reduce(t);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.points.empty());
  const Diagnostic* d = find_rule(r, "tare_unavailable");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->message, "run 'A-1' rejected: run 'A-tare' could not be reduced");
  EXPECT_EQ(r.message.rfind("campaign 'tiny': no data point could be reduced", 0), 0U);
}

TEST(BadInput, RepeatedPointBlockIsRejected) {
  TinyCampaign t("duplicate");
  t.runs["runs/A_1.csv"].points.push_back({1, "data", 0, 0, 980, {-49, 0, -24.5, 0, 6.125, 0}, 2});
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  const Diagnostic* d = find_rule(r, "duplicate_point");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->message,
            "point 1 appears again (lines 16-17) after other points; the later block "
            "is rejected");
}

TEST(BadInput, TimeNotIncreasingRejectsTheSample) {
  TinyCampaign t("time");
  t.raw_runs["runs/A_1.csv"] = with_line(t.runs["runs/A_1.csv"].text(), 10,
                                         "0.45,1,data,0,0,980,101325,288.15,-49,0,-24.5,0,6.125,0");
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  const Diagnostic* d = find_rule(r, "time_not_increasing");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(to_string(*d),
            "runs/A_1.csv:10 [A-1/1]: time_s 0.45 s does not increase (previous "
            "sample 0.5 s) (time_not_increasing)");
  EXPECT_EQ(r.points[0].n, 3U);
}

TEST(BadInput, PointWithEverySampleRejected) {
  TinyCampaign t("novalid");
  t.runs["runs/A_1.csv"].points[2].raw[0] = -450.0;
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 1U);
  const Diagnostic* d = find_rule(r, "no_valid_samples");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(to_string(*d),
            "runs/A_1.csv:12 [A-1/2]: all 4 samples of the point were rejected "
            "(no_valid_samples)");
  EXPECT_EQ(r.counts.samples_rejected, 4U);
  EXPECT_EQ(r.counts.points_rejected, 1U);
}

// A run file cut mid-write: the text up to the last line, and that line cut to `kept`.
std::string cut_last_line(const std::string& text, const std::string& kept) {
  const std::size_t last = text.rfind('\n', text.size() - 2);  // end of the line before
  return text.substr(0, last + 1) + kept;
}

TEST(TruncatedPoint, CutInsideTheLastLineFlagsThePartialPoint) {
  // Lines 12-15 are point 2; line 15 is cut after 6 of its 14 fields.
  TinyCampaign t("cut");
  const Result whole = reduce(t);
  t.raw_runs["runs/A_1.csv"] = cut_last_line(t.runs["runs/A_1.csv"].text(), "1.1,2,data,5,0,98");
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  EXPECT_TRUE(r.points[0].flags.empty());
  EXPECT_EQ(r.points[1].n, 3U);
  EXPECT_EQ(r.points[1].flags, (std::vector<std::string>{"samples_rejected", "truncated"}));
  for (const Coefficient c : kAllCoefficients) {  // the three whole samples: as in the whole file
    EXPECT_NEAR(r.points[1].C[c], whole.points[1].C[c], 1e-14) << name(c);
  }
  const Diagnostic* d = find_rule(r, "truncated_line");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(to_string(*d),
            "runs/A_1.csv:15 [A-1/2]: the file ends inside this line (no line end, 6 of 14 "
            "fields): the acquisition was cut and the line is not used; point 2 is partial: "
            "reduced from the 3 samples before the cut, flagged 'truncated' (truncated_line)");
  EXPECT_EQ(r.counts.samples_rejected, 1U);
  EXPECT_EQ(r.counts.samples_read, whole.counts.samples_read);  // 24 tare + 12 wind lines
  EXPECT_EQ(sitfly::testing::besides_no_end_zero(r.diagnostics).size(),
            1U);  // reported once (the zero pass skips the cut line)
}

TEST(TruncatedPoint, WholeLastLineWithoutLineEndIsStillACut) {
  // The last field may have lost digits ("6.125" -> "6.1"): the line is never used.
  TinyCampaign t("cut-whole");
  std::string text = t.runs["runs/A_1.csv"].text();
  text.pop_back();
  t.raw_runs["runs/A_1.csv"] = text;
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  EXPECT_EQ(r.points[1].n, 3U);
  EXPECT_EQ(r.points[1].flags, (std::vector<std::string>{"samples_rejected", "truncated"}));
  ASSERT_NE(find_rule(r, "truncated_line"), nullptr);
  EXPECT_EQ(find_rule(r, "truncated_line")->point, "A-1/2");
}

TEST(TruncatedPoint, CutInTheFirstLineOfANewPointFlagsNothing) {
  TinyCampaign t("cut-new");
  t.runs["runs/A_1.csv"].points.push_back({3, "data", 10, 0, 980, {-49, 0, -24.5, 0, 6.125, 0}, 1});
  t.raw_runs["runs/A_1.csv"] = cut_last_line(t.runs["runs/A_1.csv"].text(), "1.2,3,data,1");
  const Result r = reduce(t);
  ASSERT_EQ(r.points.size(), 2U);
  EXPECT_TRUE(r.points[1].flags.empty());
  EXPECT_EQ(r.points[1].n, 4U);
  const Diagnostic* d = find_rule(r, "truncated_line");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->line, 16);
  EXPECT_EQ(d->point, "A-1/3");
  EXPECT_NE(d->message.find("; no sample of that point precedes the cut: no data point is partial"),
            std::string::npos)
      << d->message;
}

TEST(TruncatedPoint, CutInTheEndZeroFlagsNothing) {
  for (const std::string kept : {"1.3,0,zero,0,0", "1.3"}) {
    TinyCampaign t("cut-zero");
    t.runs["runs/A_1.csv"].points.push_back({0, "zero", 0, 0, 0, {}, 2});
    t.raw_runs["runs/A_1.csv"] = cut_last_line(t.runs["runs/A_1.csv"].text(), kept);
    const Result r = reduce(t);
    ASSERT_EQ(r.points.size(), 2U);
    EXPECT_TRUE(r.points[1].flags.empty());
    EXPECT_EQ(r.points[1].n, 4U);
    ASSERT_EQ(r.runs[1].zeros.size(), 2U);
    EXPECT_EQ(r.runs[1].zeros[1].samples, 1U);  // the end zero from its whole line only
    const Diagnostic* d = find_rule(r, "truncated_line");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->line, 17);
    EXPECT_EQ(d->point, kept == "1.3" ? "" : "A-1/0");
    EXPECT_NE(d->message.find(kept == "1.3" ? "; it follows a zero line: no data point is partial"
                                            : "; it is a zero line: no data point is partial"),
              std::string::npos)
        << d->message;
  }
}

TEST(BadInput, FatalProblemsThrowOneLine) {
  // Missing column, unknown reference, malformed TOML: nothing can be reduced.
  TinyCampaign t("fatal");
  t.runs["runs/A_1.csv"].header =
      "time_s,point,phase,alpha_deg,beta_deg,q_Pa,p_Pa,T_K,N1,N2,AF,S1,S2";
  t.write();
  EXPECT_THROW((void)campaign::read_campaign(t.dir), Error);
}

}  // namespace
}  // namespace sitfly::reduction
