// The zero structure, model-averaged coefficients, the joint cross-flow structure and
// Monte Carlo draws (src/aero/model.hpp, model_draw.cpp, model_json.cpp).
#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "aero/model.hpp"
#include "common/error.hpp"

namespace sitfly::aero {
namespace {

CoefficientModel single(Structure s, Coefficient c, const Eigen::VectorXd& p,
                        const Eigen::MatrixXd& cov) {
  CoefficientModel m;
  m.structure = s;
  m.parameter_names = structure_parameter_names(s, c);
  m.parameters = p;
  m.covariance = cov;
  m.alpha_min_rad = -0.5;
  m.alpha_max_rad = 0.7;
  return m;
}

/// Cm = 0.4 x fourier-0 (a0 = 0.02, var 1e-6) + 0.6 x polynomial-1 (0.01 + 0.1 a, diag
/// variances 4e-6, 9e-6).
CoefficientModel averaged_cm() {
  CoefficientModel m;
  m.structure = {StructureKind::kPolynomial, 1};
  m.parameter_names = {"fourier-0:a0", "polynomial-1:p0", "polynomial-1:p1"};
  m.parameters = Eigen::Vector3d(0.02, 0.01, 0.1);
  m.covariance = Eigen::Matrix3d::Zero();
  m.covariance(0, 0) = 1e-6;
  m.covariance(1, 1) = 4e-6;
  m.covariance(2, 2) = 9e-6;
  m.members = {{{StructureKind::kFourier, 0}, 0.4, 0, 1},
               {{StructureKind::kPolynomial, 1}, 0.6, 1, 2}};
  m.alpha_min_rad = -0.5;
  m.alpha_max_rad = 0.7;
  return m;
}

Model base_model() {
  Model m;
  m.campaign = "t";
  m.configuration = "A";
  m.reference.area_m2 = 0.25;
  m.reference.length_m = 0.5;
  return m;
}

TEST(ZeroStructure, EvaluatesToZeroWithNoBand) {
  const Structure z{StructureKind::kZero, 0};
  EXPECT_EQ(z.label(), "zero");
  EXPECT_EQ(parse_structure("zero")->kind, StructureKind::kZero);
  for (const auto c : kAllCoefficients) {
    EXPECT_TRUE(z.applies_to(c));
    EXPECT_EQ(z.parameter_count(c), 0);
  }
  Model m = base_model();
  m.coefficients[Coefficient::Cy] =
      single(z, Coefficient::Cy, Eigen::VectorXd(0), Eigen::MatrixXd(0, 0));
  EXPECT_EQ(m.value(Coefficient::Cy, 0.2), 0.0);
  EXPECT_EQ(m.standard_uncertainty(Coefficient::Cy, 0.2), 0.0);
  EXPECT_EQ(m.evaluate(0.2).C[Coefficient::Cy], 0.0);
}

TEST(Average, ValueAndUnconditionalBandByHand) {
  Model m = base_model();
  m.coefficients[Coefficient::Cm] = averaged_cm();
  const double a = 0.3;
  const double f1 = 0.02;
  const double f2 = 0.01 + 0.1 * a;
  const double f = 0.4 * f1 + 0.6 * f2;
  const double v1 = 1e-6;
  const double v2 = 4e-6 + a * a * 9e-6;
  // Buckland et al. 1997: sum w sqrt(var + (f_i - f)^2).
  const double u =
      0.4 * std::sqrt(v1 + (f1 - f) * (f1 - f)) + 0.6 * std::sqrt(v2 + (f2 - f) * (f2 - f));
  EXPECT_NEAR(m.value(Coefficient::Cm, a), f, 1e-15);
  EXPECT_NEAR(m.standard_uncertainty(Coefficient::Cm, a), u, 1e-15);
  const Band b = m.band(Coefficient::Cm, a);
  EXPECT_NEAR(b.u_within, 0.4 * std::sqrt(v1) + 0.6 * std::sqrt(v2), 1e-15);
  EXPECT_NEAR(b.spread, 0.4 * std::abs(f1 - f) + 0.6 * std::abs(f2 - f), 1e-15);
  EXPECT_NEAR(b.effective_parameters, 0.4 * 1 + 0.6 * 2, 1e-15);
  EXPECT_LE(b.u, b.u_within + b.spread);
}

TEST(JointCrossFlow, SameBasisAsCrossFlowForCxAndCzOnly) {
  const Structure j{StructureKind::kCrossFlowJoint, 0};
  const Structure s{StructureKind::kCrossFlow, 0};
  EXPECT_EQ(parse_structure("crossflow-joint")->kind, StructureKind::kCrossFlowJoint);
  EXPECT_TRUE(j.applies_to(Coefficient::Cx));
  EXPECT_TRUE(j.applies_to(Coefficient::Cz));
  EXPECT_FALSE(j.applies_to(Coefficient::Cm));
  EXPECT_EQ(j.parameter_count(Coefficient::Cm), 0);
  const double p[] = {0.3, 0.4, 0.25, 0.9};
  for (const auto c : {Coefficient::Cx, Coefficient::Cz}) {
    EXPECT_EQ(evaluate_structure<double>(j, c, p, 0.4, 0.0),
              evaluate_structure<double>(s, c, p, 0.4, 0.0));
  }
}

Model joint_model() {
  Model m = base_model();
  const Eigen::Vector4d p(0.3, 0.45, 0.25, 0.9);
  Eigen::Matrix4d cov = Eigen::Matrix4d::Identity() * 1e-4;
  cov(0, 1) = cov(1, 0) = -5e-5;
  for (const auto c : {Coefficient::Cx, Coefficient::Cz}) {
    // Half joint, half a per-coefficient fourier-1.
    CoefficientModel cm;
    cm.structure = {StructureKind::kCrossFlowJoint, 0};
    cm.parameters = Eigen::VectorXd(7);
    cm.parameters << p, 0.2, 0.1, -0.3;
    cm.covariance = Eigen::MatrixXd::Zero(7, 7);
    cm.covariance.topLeftCorner(4, 4) = cov;
    cm.covariance.bottomRightCorner(3, 3) = Eigen::Matrix3d::Identity() * 1e-6;
    for (const auto& n : structure_parameter_names(cm.structure, c)) {
      cm.parameter_names.push_back("crossflow-joint:" + n);
    }
    for (const auto& n : {"a0", "a1", "b1"}) {
      cm.parameter_names.push_back(std::string("fourier-1:") + n);
    }
    cm.members = {{{StructureKind::kCrossFlowJoint, 0}, 0.7, 0, 4},
                  {{StructureKind::kFourier, 1}, 0.3, 4, 3}};
    cm.alpha_min_rad = -0.5;
    cm.alpha_max_rad = 0.7;
    m.coefficients[c] = cm;
  }
  m.coefficients[Coefficient::Cm] = averaged_cm();
  m.coefficients[Coefficient::Cn] =
      single({StructureKind::kZero, 0}, Coefficient::Cn, Eigen::VectorXd(0), Eigen::MatrixXd(0, 0));
  return m;
}

TEST(Draw, JointBlockDrawnOnceAndMembersPickedByWeight) {
  const Model m = joint_model();
  std::mt19937_64 rng(11);
  const auto normal = [&rng] {  // Box-Muller
    const double u1 = (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.141592653589793 * u2);
  };
  const int draws = 4000;
  int joint = 0;
  double sum = 0.0;
  double sum2 = 0.0;
  const double a = 0.3;
  for (int k = 0; k < draws; ++k) {
    const Model d = draw_parameters(m, normal);
    const auto& cx = d.coefficients.at(Coefficient::Cx);
    const auto& cz = d.coefficients.at(Coefficient::Cz);
    EXPECT_TRUE(cx.members.empty());
    ASSERT_EQ(cx.structure.kind, cz.structure.kind);  // picked together
    if (cx.structure.kind == StructureKind::kCrossFlowJoint) {
      ++joint;
      EXPECT_EQ(cx.parameters, cz.parameters);  // one draw of the shared block
    }
    EXPECT_EQ(d.value(Coefficient::Cn, a), 0.0);
    const double v = d.value(Coefficient::Cm, a);
    sum += v;
    sum2 += v * v;
  }
  // Binomial(4000, 0.7): sd 29.
  EXPECT_NEAR(joint, 0.7 * draws, 4 * 29.0);
  // The draws of Cm average to the averaged value; their spread is that of the mixture,
  // sqrt(sum w (var_i + (f_i - f)^2)), between u_within and the band u.
  const double mean = sum / draws;
  const double sd = std::sqrt(sum2 / draws - mean * mean);
  const Band b = m.band(Coefficient::Cm, a);
  const double f1 = 0.02;
  const double f2 = 0.01 + 0.1 * a;
  const double mix = std::sqrt(0.4 * (1e-6 + (f1 - b.value) * (f1 - b.value)) +
                               0.6 * (4e-6 + a * a * 9e-6 + (f2 - b.value) * (f2 - b.value)));
  EXPECT_NEAR(mean, b.value, 4 * mix / std::sqrt(draws));
  EXPECT_NEAR(sd, mix, 0.05 * mix);
}

TEST(ModelJsonAverage, RoundTripAndValidation) {
  const Model m = joint_model();
  const auto path = std::filesystem::path(SITFLY_BINARY_DIR) / "test_aero" / "avg.json";
  write_model_json(m, path);
  const Model back = read_model_json(path);
  for (const auto c : {Coefficient::Cx, Coefficient::Cz, Coefficient::Cm, Coefficient::Cn}) {
    const auto& a = m.coefficients.at(c);
    const auto& b = back.coefficients.at(c);
    EXPECT_EQ(b.structure.label(), a.structure.label());
    EXPECT_EQ(b.parameter_names, a.parameter_names);
    EXPECT_EQ(b.parameters, a.parameters);
    ASSERT_EQ(b.members.size(), a.members.size());
    for (std::size_t i = 0; i < a.members.size(); ++i) {
      EXPECT_EQ(b.members[i].weight, a.members[i].weight);
      EXPECT_EQ(b.members[i].offset, a.members[i].offset);
    }
    EXPECT_EQ(back.value(c, 0.3), m.value(c, 0.3));
    EXPECT_EQ(back.standard_uncertainty(c, 0.3), m.standard_uncertainty(c, 0.3));
  }
  // Weights not summing to 1.
  Json j = to_json(m);
  j["coefficients"]["Cm"]["average"][0]["weight"] = 0.5;
  EXPECT_THROW(
      {
        try {
          model_from_json(j, "m.json");
        } catch (const Error& e) {
          EXPECT_STREQ(e.what(),
                       "m.json: key 'coefficients.Cm.average': member weights must sum to 1");
          throw;
        }
      },
      Error);
  // crossflow-joint in Cx only.
  Json k = to_json(m);
  k["coefficients"].erase("Cz");
  try {
    model_from_json(k, "m.json");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(
        e.what(),
        "m.json: key 'coefficients': crossflow-joint must be a structure of both Cx and Cz");
  }
  // The zero structure carries no parameter.
  Json z = to_json(m);
  EXPECT_EQ(z["coefficients"]["Cn"]["structure"], "zero");
  EXPECT_TRUE(z["coefficients"]["Cn"]["parameters"].empty());
}

}  // namespace
}  // namespace sitfly::aero
