// Identification of whole configurations on synthetic data of known truth
// (src/identification/identify.hpp, trim.hpp).
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aero/table.hpp"
#include "binomial.hpp"
#include "common/units.hpp"
#include "identification/identify.hpp"
#include "identification/trim.hpp"
#include "synthetic.hpp"

namespace sitfly::identification {
namespace {

using aero::Coefficient;
using aero::Structure;
using aero::StructureKind;

/// A bluff-body-like truth for configuration k: cross-flow forces, a restoring Cm, small
/// lateral coefficients (all within the candidate families or close to them).
testing::Truth truth_of(int k) {
  return [k](Coefficient c, double a) {
    const double s = std::sin(a);
    const double co = std::cos(a);
    const double ca = 0.30 + 0.05 * k + 0.45 * co * std::abs(co);
    const double cn = 0.25 * 2 * s * co + (0.9 + 0.1 * k) * s * std::abs(s);
    switch (c) {
      case Coefficient::Cx:
        return ca * co + cn * s;
      case Coefficient::Cz:
        return cn * co - ca * s;
      case Coefficient::Cm:
        return 0.015 * (k + 1) - 0.09 * std::sin(2 * a) + 0.03 * s * std::abs(s);
      case Coefficient::Cy:
        return 0.01 - 0.02 * s;
      case Coefficient::Cl:
        return -0.004 + 0.006 * s;
      case Coefficient::Cn:
        return 0.02 * std::sin(2 * a);
    }
    return 0.0;
  };
}

const std::array<double, 6> kU = {0.008, 0.005, 0.008, 0.002, 0.003, 0.002};  // Cx..Cn

CampaignInfo campaign() {
  CampaignInfo info;
  info.name = "synthetic";
  info.reference.area_m2 = 0.25;
  info.reference.length_m = 0.5;
  info.pose_of = {{"A", "sitfly-a"}, {"B", "sitfly-b"}, {"C", "sitfly-c"}};
  return info;
}

/// The averaging of the truth-recovery runs: BIC weights (the default), or
/// SITFLY_TRUTH_AVERAGING=none|aicc|bic for the measurements in docs/identification.md.
Averaging truth_averaging() {
  const char* e = std::getenv("SITFLY_TRUTH_AVERAGING");
  const std::string v = e == nullptr ? "" : e;
  return v == "none" ? Averaging::kNone
                     : (v == "aicc" ? Averaging::kAICc : IdentifyOptions{}.averaging);
}

/// The structures truth_of() is made of: the "oracle" fit knows them and flies the
/// selected structure alone with its own (exact) band.
IdentifyOptions oracle_options() {
  IdentifyOptions o;
  o.averaging = Averaging::kNone;
  o.fixed = {{Coefficient::Cx, {StructureKind::kCrossFlowJoint, 0}},
             {Coefficient::Cz, {StructureKind::kCrossFlowJoint, 0}},
             {Coefficient::Cm, {StructureKind::kCrossFlow, 0}},
             {Coefficient::Cy, {StructureKind::kFourier, 1}},
             {Coefficient::Cl, {StructureKind::kFourier, 1}},
             {Coefficient::Cn, {StructureKind::kCrossFlow, 0}}};
  return o;
}

/// Failures of the truth-recovery rule for one noise seed, keyed "configuration
/// coefficient" (empty: pass). `oracle`: fit the true structures instead of selecting.
std::map<std::string, std::string> truth_recovery_failures(std::uint64_t seed, bool verbose,
                                                           bool oracle = false) {
  // Three configurations like the bundled campaign: 2 x 15, 3 x 20 and 1 x 16 points.
  const std::vector<std::tuple<std::string, int, int>> confs = {
      {"A", 2, 15}, {"B", 3, 20}, {"C", 1, 16}};
  std::map<std::string, std::string> failures;
  testing::Normal noise(seed);
  for (std::size_t k = 0; k < confs.size(); ++k) {
    const auto& [id, runs, per_run] = confs[k];
    const auto truth = truth_of(static_cast<int>(k));
    const auto pts =
        testing::make_points(id, truth, kU, testing::sweep_rad(-30.0, 40.0, per_run), runs, noise);
    IdentifyOptions o;
    o.averaging = truth_averaging();
    if (oracle) {
      o = oracle_options();
    }
    const auto r = identify_configuration(id, pts, campaign(), o);
    EXPECT_EQ(r.model.pose, "sitfly-" + std::string(1, static_cast<char>('a' + k)));
    const auto table = aero::tabulate(r.model, 1.0);
    for (const auto c : aero::kAllCoefficients) {
      if (!r.model.has(c)) {
        failures[fmt::format("{} {}", id, aero::name(c))] = "not identified";
        continue;
      }
      const auto& cm = r.model.coefficients.at(c);
      int inside = 0;
      double sum_band2 = 0.0;
      double sum_within2 = 0.0;
      double sum_spread2 = 0.0;
      double p_eff = 0.0;
      const auto m = static_cast<double>(table.alpha_deg.size());
      for (std::size_t i = 0; i < table.alpha_deg.size(); ++i) {
        const double a = deg_to_rad(table.alpha_deg[i]);
        const aero::Band b = r.model.band(c, a);
        EXPECT_EQ(b.u, table.u.at(c)[i]);  // the table's band is the model's band
        sum_band2 += b.u * b.u;
        sum_within2 += b.u_within * b.u_within;
        sum_spread2 += b.spread * b.spread;
        p_eff += b.effective_parameters / m;
        if (std::abs(table.value.at(c)[i] - truth(c, a)) <= 3.0 * b.u) {
          ++inside;
        }
      }
      const double frac = inside / m;
      const double rms_band = std::sqrt(sum_band2 / m);
      const double rms_within = std::sqrt(sum_within2 / m);
      const double rms_spread = std::sqrt(sum_spread2 / m);
      const double u_point = kU[static_cast<std::size_t>(c)];
      const double n = runs * per_run;
      const double leverage_band = u_point * std::sqrt(p_eff / n);
      const double scale = cm.fit["covariance_scale"].get<double>();
      const std::string line = fmt::format(
          "seed {} {} {}: {} ({} members) within 3 sigma at {:.0f}% of {} grid points, rms band "
          "{:.3g} = within {:.3g} + spread {:.3g} u sqrt(p/N) (p_eff {:.2f}), scale {:.3g}",
          seed, id, aero::name(c), cm.structure.label(),
          std::max<std::size_t>(1, cm.members.size()), 100 * frac, table.alpha_deg.size(),
          rms_band / leverage_band, rms_within / leverage_band, rms_spread / leverage_band, p_eff,
          scale);
      if (verbose) {
        std::cout << line << "\n";
      }
      // Not inflated: the members' own bands average about u sqrt(p/N) (mean leverage p/N,
      // Klein & Morelli sec. 5.2, with p the weighted parameter count), the covariance was
      // hardly scaled up (the stated u are right here), and the averaged band exceeds the
      // members' own bands by no more than the between-structure spread computed from the
      // members (sqrt(a + b) <= sqrt(a) + sqrt(b)).
      const bool inflated = rms_within >= 1.5 * leverage_band || scale >= 2.0 ||
                            rms_band > rms_within + rms_spread + 1e-15;
      if (frac < 0.90 || inflated) {
        std::string members;
        for (const auto& e : cm.fit["model_average"]["members"]) {
          members += fmt::format(" {}:{:.3f}", e["structure"].get<std::string>(),
                                 e["weight"].get<double>());
        }
        failures[fmt::format("{} {}", id, aero::name(c))] = line + ";" + members;
      }
    }
  }
  return failures;
}

TEST(Identify, TruthRecoveryWithinOwnBands) {
  // The rule on every seed of 1..10 (SITFLY_TRUTH_SEEDS=N: 1..N), for each
  // coefficient of each configuration: within 3 of its own 1-sigma bands of the truth at
  // >= 90 % of the grid, bands not inflated (truth_recovery_failures()).
  //
  // The rule is a statistical event, not a certainty: even the oracle (the TRUE
  // structures fitted, their exact bands, no selection) misses it when the noise pushes
  // the fitted curve 3 sigma off over a tenth of the range (measured over seeds 1..50:
  // docs/identification.md). So a coefficient may fail only where the oracle fails on
  // the same data, and the identified models may fail no more often than the oracle.
  int n_seeds = 10;
  if (const char* e = std::getenv("SITFLY_TRUTH_SEEDS")) {
    n_seeds = std::atoi(e);
  }
  int pass = 0;
  int oracle_pass = 0;
  int failures = 0;
  int oracle_failures = 0;
  for (int seed = 1; seed <= n_seeds; ++seed) {
    const auto f = truth_recovery_failures(static_cast<std::uint64_t>(seed), seed == 3);
    const auto o = truth_recovery_failures(static_cast<std::uint64_t>(seed), false, true);
    pass += f.empty() ? 1 : 0;
    oracle_pass += o.empty() ? 1 : 0;
    failures += static_cast<int>(f.size());
    oracle_failures += static_cast<int>(o.size());
    for (const auto& [key, line] : o) {
      std::cout << "oracle fails (noise alone): " << line << "\n";
    }
    for (const auto& [key, line] : f) {
      std::cout << "identified fails: " << line << "\n";
      EXPECT_EQ(o.count(key), 1U) << "fails where the true structure passes: " << line;
    }
  }
  std::cout << fmt::format(
      "truth recovery over seeds 1..{}: identified passes {} seeds ({} coefficient failures), "
      "oracle {} seeds ({} coefficient failures)\n",
      n_seeds, pass, failures, oracle_pass, oracle_failures);
  EXPECT_LE(failures, oracle_failures);
}

TEST(Identify, IntervalCoverageOver200Draws) {
  // Known model: Cm = fourier-1 with stated u right; 95 % intervals of its 3 parameters.
  const std::vector<double> p_true = {0.02, -0.01, -0.12};
  const Structure s{StructureKind::kFourier, 1};
  IdentifyOptions opt;
  opt.coefficients = {Coefficient::Cm};
  opt.fixed[Coefficient::Cm] = s;
  testing::Normal noise(2024);
  const auto alphas = testing::sweep_rad(-30.0, 40.0, 18);
  int covered = 0;
  int total = 0;
  const int draws = 200;
  for (int d = 0; d < draws; ++d) {
    const auto truth = [&](Coefficient, double a) {
      return aero::evaluate_structure<double>(s, Coefficient::Cm, p_true.data(), a, 0.0);
    };
    const auto pts = testing::make_points("A", truth, kU, alphas, 1, noise);
    const auto r = identify_configuration("A", pts, campaign(), opt);
    const auto& fit = r.model.coefficients.at(Coefficient::Cm).fit;
    for (std::size_t i = 0; i < p_true.size(); ++i) {
      const double lo = fit["ci95_low"][i].get<double>();
      const double hi = fit["ci95_high"][i].get<double>();
      covered += (lo <= p_true[i] && p_true[i] <= hi) ? 1 : 0;
      ++total;
    }
  }
  const double coverage = static_cast<double>(covered) / total;
  std::cout << fmt::format("95% intervals covered the truth in {:.1f}% of {} cases\n",
                           100 * coverage, total);
  EXPECT_GE(coverage, 0.90);
  EXPECT_LE(coverage, 0.99);
}

std::string error_of(const std::vector<Point>& pts, const IdentifyOptions& opt) {
  try {
    identify_configuration("A", pts, campaign(), opt);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Identify, TooFewPointsForAnOrder) {
  testing::Normal noise(5);
  const auto pts =
      testing::make_points("A", truth_of(0), kU, testing::sweep_rad(-30, 40, 8), 1, noise);
  IdentifyOptions opt;
  opt.coefficients = {Coefficient::Cm};
  opt.fixed[Coefficient::Cm] = {StructureKind::kFourier, 4};
  EXPECT_EQ(error_of(pts, opt),
            "configuration A, Cm: no candidate structure could be fitted; fourier-4: not tried: "
            "9 parameters need at least 12 points and 11 distinct alpha values (have 8 and 8)");
}

TEST(Identify, DuplicatedAlphaOnly) {
  testing::Normal noise(6);
  const auto pts =
      testing::make_points("A", truth_of(0), kU, std::vector<double>(10, 0.2), 2, noise);
  EXPECT_EQ(error_of(pts, IdentifyOptions{}),
            "configuration A, Cz: the 20 usable points lie at 1 distinct alpha value (11.459 to "
            "11.459 deg); an alpha sweep needs at least 3");
}

TEST(Identify, AllZeroWeights) {
  testing::Normal noise(7);
  auto u = kU;
  u[static_cast<std::size_t>(Coefficient::Cz)] = 0.0;
  const auto pts =
      testing::make_points("A", truth_of(0), u, testing::sweep_rad(-30, 40, 12), 1, noise);
  EXPECT_EQ(error_of(pts, IdentifyOptions{}),
            "configuration A, Cz: no point with a usable weight (every u_Cz is zero, negative or "
            "not finite)");
}

TEST(Identify, BadPointsBecomeDiagnostics) {
  testing::Normal noise(8);
  auto pts = testing::make_points("A", truth_of(0), kU, testing::sweep_rad(-30, 40, 15), 1, noise);
  pts[3].u[Coefficient::Cm] = -1.0;
  pts[4].value[Coefficient::Cm] = std::nan("");
  const auto r = identify_configuration("A", pts, campaign(), IdentifyOptions{});
  ASSERT_EQ(r.diagnostics.size() >= 2, true);
  EXPECT_EQ(r.diagnostics[0].rule, "unusable_uncertainty");
  EXPECT_EQ(r.diagnostics[0].point, "A-1/4");
  EXPECT_EQ(r.diagnostics[1].rule, "non_finite_value");
  EXPECT_EQ(r.diagnostics[1].point, "A-1/5");
  EXPECT_EQ(r.model.coefficients.at(Coefficient::Cm).fit["n_points"], 13);
  // No NaN anywhere in the model file.
  const std::string text = dump_json(aero::to_json(r.model));
  EXPECT_EQ(text.find(": nan"), std::string::npos);
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find(": inf"), std::string::npos);
  EXPECT_EQ(text.find("null"), std::string::npos);
}

TEST(Identify, RobustLossAtConfigurationLevel) {
  testing::Normal noise(9);
  auto pts = testing::make_points("A", truth_of(0), kU, testing::sweep_rad(-30, 40, 20), 1, noise);
  IdentifyOptions plain;
  plain.coefficients = {Coefficient::Cm};
  plain.fixed[Coefficient::Cm] = {StructureKind::kCrossFlow, 0};
  IdentifyOptions robust = plain;
  robust.selection.fit.loss = Loss::kHuber;
  robust.selection.fit.loss_scale = 1.5;
  const auto clean = identify_configuration("A", pts, campaign(), plain);
  pts[10].value[Coefficient::Cm] += 0.3;  // 100 sigma
  const auto p = identify_configuration("A", pts, campaign(), plain);
  const auto h = identify_configuration("A", pts, campaign(), robust);
  const auto& p0 = clean.model.coefficients.at(Coefficient::Cm).parameters;
  const double move_plain = (p.model.coefficients.at(Coefficient::Cm).parameters - p0).norm();
  const double move_robust = (h.model.coefficients.at(Coefficient::Cm).parameters - p0).norm();
  EXPECT_LT(move_robust, 0.1 * move_plain);
  EXPECT_EQ(h.model.coefficients.at(Coefficient::Cm).fit["loss"], "huber");
  EXPECT_EQ(h.model.coefficients.at(Coefficient::Cm).fit["loss_scale_u"], 1.5);
}

TEST(Identify, PolarUsesIdentifiedCz) {
  // Cx is an exact parabolic polar of Cz. A statistical claim over
  // SITFLY_IDENTIFY_SEEDS (default 40) noise seeds: the polar candidate is selected in at
  // least 75 % of them (lower 95 % Wilson bound), and where it is, its k lies within 5
  // standard errors of the truth 0.8 every time (measured: docs/identification.md).
  const auto truth = [](Coefficient c, double a) {
    const double cz = 0.05 + 0.9 * std::sin(a);
    if (c == Coefficient::Cz) {
      return cz;
    }
    if (c == Coefficient::Cx) {
      return 0.6 + 0.8 * (cz - 0.1) * (cz - 0.1);
    }
    return 0.01 * a;
  };
  const int n_seeds = testing::env_int("SITFLY_IDENTIFY_SEEDS", 40);
  testing::Rate polar;
  std::map<std::string, int> instead;
  for (int seed = 1; seed <= n_seeds; ++seed) {
    testing::Normal noise(static_cast<std::uint64_t>(seed));
    const auto pts = testing::make_points("A", truth, kU, testing::sweep_rad(-40, 40, 25), 2, noise,
                                          {true, false, true, false, true, false});
    const auto r = identify_configuration("A", pts, campaign(), IdentifyOptions{});
    ASSERT_TRUE(r.model.has(Coefficient::Cx));
    EXPECT_FALSE(r.model.has(Coefficient::Cy));
    const auto& cx = r.model.coefficients.at(Coefficient::Cx);
    ++polar.n;
    if (cx.structure.label() != "polar") {
      ++instead[cx.structure.label()];
      continue;
    }
    ++polar.k;
    // k of the polar member (the first of its three parameters is Cx0).
    Eigen::Index k = 1;
    for (const auto& m : cx.members) {
      if (m.structure.kind == StructureKind::kPolar) {
        k = m.offset + 1;
      }
    }
    EXPECT_NEAR(cx.parameters[k], 0.8, 5 * std::sqrt(cx.covariance(k, k))) << "seed " << seed;
  }
  std::string other;
  for (const auto& [label, n] : instead) {
    other += fmt::format(" {} x{}", label, n);
  }
  std::cout << "polar selected for Cx in " << polar.text() << " seeds; instead:" << other << "\n";
  EXPECT_GE(polar.low(), 0.75) << polar.text();
}

TEST(Identify, JointCrossFlowSeparatesCN1) {
  // truth_of(0): CA = 0.30 + 0.45 cos a |cos a|, CN = 0.25 sin 2a + 0.9 sin a |sin a|.
  // Per coefficient CN1 is not identifiable over |alpha| < 90 deg; the joint fit of Cx
  // and Cz recovers all four parameters.
  testing::Normal noise(21);
  const auto pts =
      testing::make_points("A", truth_of(0), kU, testing::sweep_rad(-30, 40, 20), 3, noise);
  IdentifyOptions opt;
  opt.coefficients = {Coefficient::Cx, Coefficient::Cz};
  opt.fixed[Coefficient::Cx] = {StructureKind::kCrossFlowJoint, 0};
  const auto r = identify_configuration("A", pts, campaign(), opt);
  const auto& cx = r.model.coefficients.at(Coefficient::Cx);
  const auto& cz = r.model.coefficients.at(Coefficient::Cz);
  EXPECT_EQ(cx.structure.label(), "crossflow-joint");
  EXPECT_EQ(cz.structure.label(), "crossflow-joint");
  EXPECT_EQ(cx.parameters, cz.parameters);  // one parameter vector
  EXPECT_EQ(cx.covariance, cz.covariance);  // one covariance, shared
  const std::vector<double> truth = {0.30, 0.45, 0.25, 0.9};
  for (Eigen::Index i = 0; i < 4; ++i) {
    const double se = std::sqrt(cx.covariance(i, i));
    EXPECT_GT(se, 0.0);
    EXPECT_NEAR(cx.parameters[i], truth[static_cast<std::size_t>(i)], 4 * se) << i;
  }
  EXPECT_TRUE(cx.fit["held_at_zero"].empty());
  // Both curves, evaluated through the model, match the truth within their bands.
  for (double a_deg = -30; a_deg <= 40; a_deg += 5) {
    const double a = deg_to_rad(a_deg);
    for (const auto c : {Coefficient::Cx, Coefficient::Cz}) {
      EXPECT_NEAR(r.model.value(c, a), truth_of(0)(c, a), 4 * r.model.standard_uncertainty(c, a));
    }
  }
}

TEST(Identify, JointCompetesOnTheSumOfCriteria) {
  // Selected freely: the joint candidate is in both logs with the pair's scores, and the
  // cross-flow truth gives it most of the weight.
  testing::Normal noise(22);
  const auto pts =
      testing::make_points("B", truth_of(1), kU, testing::sweep_rad(-30, 40, 20), 3, noise);
  IdentifyOptions opt;
  opt.coefficients = {Coefficient::Cx, Coefficient::Cz};
  const auto r = identify_configuration("B", pts, campaign(), opt);
  for (const auto c : {Coefficient::Cx, Coefficient::Cz}) {
    const auto& sel = r.selection.at(c);
    const Candidate& joint = sel.candidates.back();
    ASSERT_EQ(joint.structure.label(), "crossflow-joint");
    ASSERT_EQ(joint.status, Candidate::Status::kAccepted);
    const auto& log = r.model.coefficients.at(c).fit["selection"];
    EXPECT_EQ(log.back()["scores_of"], "Cx+Cz");
  }
  // The pair's joint BIC against the best separate pair.
  const auto& sx = r.selection.at(Coefficient::Cx);
  const auto& sz = r.selection.at(Coefficient::Cz);
  EXPECT_EQ(sx.candidates.back().scores.bic, sz.candidates.back().scores.bic);
  const auto& cx = r.model.coefficients.at(Coefficient::Cx);
  double wj = cx.structure.kind == StructureKind::kCrossFlowJoint && cx.members.empty() ? 1 : 0;
  for (const auto& m : cx.members) {
    if (m.structure.kind == StructureKind::kCrossFlowJoint) {
      wj = m.weight;
    }
  }
  std::cout << "joint weight " << wj << ", Cx " << cx.structure.label() << "\n";
  EXPECT_EQ(cx.structure.label(), "crossflow-joint");  // 4 parameters beat 2 x 3 on the sum
  EXPECT_GT(wj, 0.0);
  // The same joint weight in Cz (draw_parameters() picks the pair together).
  double wjz = 0;
  for (const auto& m : r.model.coefficients.at(Coefficient::Cz).members) {
    if (m.structure.kind == StructureKind::kCrossFlowJoint) {
      wjz = m.weight;
    }
  }
  if (!cx.members.empty()) {
    EXPECT_EQ(wj, wjz);
  }
}

TEST(Identify, SymmetricJumperLateralIsZero) {
  // Lateral coefficients pure noise about 0. Deterministic: a coefficient identified as
  // zero flies as exactly 0 with u = 0 and is written as structure "zero" with no
  // parameter. Statistical, over SITFLY_IDENTIFY_SEEDS (default 40) noise seeds x 3
  // coefficients: zero is chosen in at least 80 % of the cases (lower 95 % Wilson
  // bound; measured rate in docs/identification.md).
  const auto truth = [](Coefficient c, double a) {
    if (c == Coefficient::Cy || c == Coefficient::Cl || c == Coefficient::Cn) {
      return 0.0;
    }
    return truth_of(0)(c, a);
  };
  const int n_seeds = testing::env_int("SITFLY_IDENTIFY_SEEDS", 40);
  testing::Rate zero;
  int checked = 0;
  for (int seed = 1; seed <= n_seeds; ++seed) {
    testing::Normal noise(static_cast<std::uint64_t>(22 + seed));
    const auto pts =
        testing::make_points("A", truth, kU, testing::sweep_rad(-30, 40, 15), 2, noise);
    const auto r = identify_configuration("A", pts, campaign(), IdentifyOptions{});
    const Json j = aero::to_json(r.model);
    const auto back = aero::model_from_json(j, "A.json");
    for (const auto c : {Coefficient::Cy, Coefficient::Cl, Coefficient::Cn}) {
      const auto& cm = r.model.coefficients.at(c);
      ++zero.n;
      if (cm.structure.kind != StructureKind::kZero) {
        continue;
      }
      ++zero.k;
      ++checked;
      EXPECT_TRUE(cm.members.empty());
      EXPECT_EQ(cm.parameters.size(), 0);
      EXPECT_EQ(r.model.value(c, 0.2), 0.0);
      EXPECT_EQ(r.model.standard_uncertainty(c, 0.2), 0.0);
      EXPECT_EQ(cm.fit["model_average"]["weights"], "none");
      EXPECT_EQ(j["coefficients"][std::string(aero::name(c))]["structure"], "zero");
      EXPECT_EQ(back.value(c, 0.3), 0.0);
    }
  }
  std::cout << "lateral pure noise identified as zero in " << zero.text() << " cases\n";
  EXPECT_EQ(zero.n, 3 * n_seeds);
  EXPECT_GT(checked, 0);
  EXPECT_GE(zero.low(), 0.80) << zero.text();
}

aero::Model cm_model(double m0, double m1) {
  aero::Model m;
  m.configuration = "T";
  aero::CoefficientModel cm;
  cm.structure = {StructureKind::kCrossFlow, 0};
  cm.parameter_names = aero::structure_parameter_names(cm.structure, Coefficient::Cm);
  cm.parameters = Eigen::Vector3d(m0, m1, 0.0);
  cm.covariance = Eigen::Matrix3d::Zero();
  cm.covariance(0, 0) = 1e-6;
  cm.alpha_min_rad = deg_to_rad(-30);
  cm.alpha_max_rad = deg_to_rad(40);
  m.coefficients[Coefficient::Cm] = cm;
  return m;
}

TEST(Trim, StableTrimByHand) {
  // Cm = 0.02 - 0.1 sin 2a = 0 at a = asin(0.2)/2; dCm/da = -0.2 cos 2a.
  const auto t = find_trim(cm_model(0.02, -0.1));
  ASSERT_TRUE(t.found) << t.statement;
  const double a = 0.5 * std::asin(0.2);
  EXPECT_NEAR(t.alpha_rad, a, 1e-9);
  EXPECT_NEAR(t.dCm_dalpha_per_rad, -0.2 * std::cos(2 * a), 1e-6);
  // u_alpha = u_Cm / |slope| with u_Cm = 1e-3 (only m0 uncertain).
  EXPECT_NEAR(t.u_alpha_rad, 1e-3 / (0.2 * std::cos(2 * a)), 1e-8);
  EXPECT_EQ(t.statement.substr(0, 20), "stable trim at 5.77 ");
}

TEST(Trim, NoStableTrimIsStated) {
  const auto t = find_trim(cm_model(0.2, -0.05));
  EXPECT_FALSE(t.found);
  EXPECT_EQ(t.statement, "no stable trim in [-30.0, 40.0] deg: Cm > 0 throughout");
  const auto u = find_trim(cm_model(0.02, 0.1));  // crosses upward: unstable
  EXPECT_FALSE(u.found);
  EXPECT_EQ(
      u.statement,
      "no stable trim in [-30.0, 40.0] deg: Cm crosses zero only upward (unstable equilibrium "
      "at -5.77 deg)");
}

}  // namespace
}  // namespace sitfly::identification
