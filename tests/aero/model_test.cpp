// Tests of the coefficient bases and of Model evaluation (src/aero/model.hpp).
#include <cmath>

#include <gtest/gtest.h>

#include "aero/model.hpp"
#include "aero/table.hpp"
#include "common/csv_table.hpp"
#include "common/units.hpp"

namespace sitfly::aero {
namespace {

TEST(Names, RoundTrip) {
  for (const auto c : kAllCoefficients) {
    ASSERT_TRUE(coefficient_from_name(name(c)).has_value());
    EXPECT_EQ(*coefficient_from_name(name(c)), c);
  }
  EXPECT_FALSE(coefficient_from_name("CD").has_value());
}

TEST(Structure, LabelParseAndCounts) {
  const Structure f3{StructureKind::kFourier, 3};
  EXPECT_EQ(f3.label(), "fourier-3");
  EXPECT_EQ(f3.parameter_count(Coefficient::Cm), 7);
  const Structure p2{StructureKind::kPolynomial, 2};
  EXPECT_EQ(p2.label(), "polynomial-2");
  EXPECT_EQ(p2.parameter_count(Coefficient::Cx), 3);
  const Structure cf{StructureKind::kCrossFlow, 0};
  EXPECT_EQ(cf.parameter_count(Coefficient::Cx), 4);
  EXPECT_EQ(cf.parameter_count(Coefficient::Cz), 4);
  EXPECT_EQ(cf.parameter_count(Coefficient::Cm), 3);
  const Structure polar{StructureKind::kPolar, 0};
  EXPECT_EQ(polar.parameter_count(Coefficient::Cx), 3);
  EXPECT_EQ(polar.parameter_count(Coefficient::Cz), 0);
  for (const auto& s : {f3, p2, cf, polar}) {
    const auto back = parse_structure(s.label());
    ASSERT_TRUE(back.has_value()) << s.label();
    EXPECT_EQ(back->kind, s.kind);
    EXPECT_EQ(back->order, s.order);
    EXPECT_EQ(structure_parameter_names(s, Coefficient::Cx).size(),
              static_cast<std::size_t>(s.parameter_count(Coefficient::Cx)));
  }
  EXPECT_FALSE(parse_structure("fourier-").has_value());
  EXPECT_FALSE(parse_structure("fourier-x").has_value());
  EXPECT_FALSE(parse_structure("spline-3").has_value());
  EXPECT_FALSE(parse_structure("polynomial--1").has_value());
}

TEST(Evaluate, FourierByHand) {
  const Structure s{StructureKind::kFourier, 2};
  const double p[] = {0.5, 0.1, -0.2, 0.03, 0.04};
  const double a = kPi / 3.0;
  const double expected =
      0.5 + 0.1 * 0.5 - 0.2 * std::sqrt(3.0) / 2.0 + 0.03 * (-0.5) + 0.04 * std::sqrt(3.0) / 2.0;
  EXPECT_NEAR(evaluate_structure<double>(s, Coefficient::Cm, p, a, 0.0), expected, 1e-15);
}

TEST(Evaluate, PolynomialByHand) {
  const Structure s{StructureKind::kPolynomial, 2};
  const double p[] = {1.0, 2.0, 3.0};
  EXPECT_DOUBLE_EQ(evaluate_structure<double>(s, Coefficient::Cx, p, 0.5, 0.0), 1.0 + 1.0 + 0.75);
}

TEST(Evaluate, CrossFlowMatchesSpecWindAxes) {
  const Structure s{StructureKind::kCrossFlow, 0};
  const double p[] = {0.3, 0.2, 0.4, 1.1};  // CA0, CA1, CN1, CN2
  // alpha = 0: pure axial force, Cx = CA0 + CA1, no lift.
  EXPECT_NEAR(evaluate_structure<double>(s, Coefficient::Cx, p, 0.0, 0.0), 0.5, 1e-15);
  EXPECT_NEAR(evaluate_structure<double>(s, Coefficient::Cz, p, 0.0, 0.0), 0.0, 1e-15);
  // alpha = 90 deg: the normal force is the drag, the axial force CA0 gives -lift.
  EXPECT_NEAR(evaluate_structure<double>(s, Coefficient::Cx, p, kPi / 2, 0.0), 1.1, 1e-15);
  EXPECT_NEAR(evaluate_structure<double>(s, Coefficient::Cz, p, kPi / 2, 0.0), -0.3, 1e-15);
  // Any alpha: the spec's D and Lift from body loads X = -CA qS, Z = -CN qS (q S = 1).
  for (const double a_deg : {-40.0, -5.0, 12.0, 35.0}) {
    const double a = deg_to_rad(a_deg);
    const double ca = 0.3 + 0.2 * std::cos(a) * std::abs(std::cos(a));
    const double cn = 0.4 * std::sin(2 * a) + 1.1 * std::sin(a) * std::abs(std::sin(a));
    const double X = -ca;
    const double Z = -cn;
    const double D = -(X * std::cos(a) + Z * std::sin(a));
    const double L = X * std::sin(a) - Z * std::cos(a);
    EXPECT_NEAR(evaluate_structure<double>(s, Coefficient::Cx, p, a, 0.0), D, 1e-15);
    EXPECT_NEAR(evaluate_structure<double>(s, Coefficient::Cz, p, a, 0.0), L, 1e-15);
  }
  const double m[] = {0.01, -0.05, 0.02};
  const double a = deg_to_rad(-30.0);
  EXPECT_NEAR(evaluate_structure<double>(s, Coefficient::Cm, m, a, 0.0),
              0.01 - 0.05 * std::sin(2 * a) - 0.02 * 0.25, 1e-15);
}

TEST(Evaluate, PolarByHand) {
  const Structure s{StructureKind::kPolar, 0};
  const double p[] = {0.8, 0.5, 0.1};
  EXPECT_DOUBLE_EQ(evaluate_structure<double>(s, Coefficient::Cx, p, 0.3, 0.5), 0.8 + 0.5 * 0.16);
  EXPECT_THROW(evaluate_structure<double>(s, Coefficient::Cz, p, 0.3, 0.5), std::invalid_argument);
}

TEST(Evaluate, GradientMatchesFiniteDifferences) {
  const std::vector<std::pair<Structure, Coefficient>> cases = {
      {{StructureKind::kFourier, 3}, Coefficient::Cm},
      {{StructureKind::kPolynomial, 4}, Coefficient::Cz},
      {{StructureKind::kCrossFlow, 0}, Coefficient::Cx},
      {{StructureKind::kCrossFlow, 0}, Coefficient::Cz},
      {{StructureKind::kCrossFlow, 0}, Coefficient::Cn},
      {{StructureKind::kPolar, 0}, Coefficient::Cx}};
  for (const auto& [s, c] : cases) {
    const int n = s.parameter_count(c);
    Eigen::VectorXd p(n);
    for (int i = 0; i < n; ++i) {
      p[i] = 0.1 * (i + 1) * (i % 2 == 0 ? 1 : -1);
    }
    const double a = 0.37;
    const double cz = 0.6;
    Eigen::VectorXd g;
    double dcz = 0;
    const double v = structure_value_and_gradient(s, c, p, a, cz, &g, &dcz);
    EXPECT_DOUBLE_EQ(v, evaluate_structure<double>(s, c, p.data(), a, cz));
    const double h = 1e-6;
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd pp = p;
      Eigen::VectorXd pm = p;
      pp[i] += h;
      pm[i] -= h;
      const double fd = (evaluate_structure<double>(s, c, pp.data(), a, cz) -
                         evaluate_structure<double>(s, c, pm.data(), a, cz)) /
                        (2 * h);
      EXPECT_NEAR(g[i], fd, 1e-8) << s.label() << " parameter " << i;
    }
    const double fd_cz = (evaluate_structure<double>(s, c, p.data(), a, cz + h) -
                          evaluate_structure<double>(s, c, p.data(), a, cz - h)) /
                         (2 * h);
    EXPECT_NEAR(dcz, fd_cz, 1e-8) << s.label();
  }
}

Model linear_model() {
  Model m;
  m.configuration = "A";
  CoefficientModel cm;
  cm.structure = {StructureKind::kPolynomial, 1};
  cm.parameter_names = {"p0", "p1"};
  cm.parameters = Eigen::Vector2d(0.1, -0.5);
  cm.covariance.resize(2, 2);
  cm.covariance << 4e-4, 1e-4, 1e-4, 9e-4;
  cm.alpha_min_rad = -0.5;
  cm.alpha_max_rad = 0.6;
  m.coefficients[Coefficient::Cm] = cm;
  CoefficientModel cz;
  cz.structure = {StructureKind::kFourier, 0};
  cz.parameter_names = {"a0"};
  cz.parameters = Eigen::VectorXd::Constant(1, 0.2);
  cz.covariance = Eigen::MatrixXd::Constant(1, 1, 1e-4);
  cz.alpha_min_rad = -0.4;
  cz.alpha_max_rad = 0.7;
  m.coefficients[Coefficient::Cz] = cz;
  return m;
}

TEST(Model, ValueClampsOutsideRange) {
  const Model m = linear_model();
  EXPECT_DOUBLE_EQ(m.value(Coefficient::Cm, 0.2), 0.1 - 0.5 * 0.2);
  EXPECT_DOUBLE_EQ(m.value(Coefficient::Cm, 2.0), 0.1 - 0.5 * 0.6);
  EXPECT_DOUBLE_EQ(m.value(Coefficient::Cm, -3.0), 0.1 + 0.5 * 0.5);
  EXPECT_DOUBLE_EQ(m.value(Coefficient::Cx, 0.2), 0.0);  // not identified
  const auto [lo, hi] = m.alpha_range_rad();
  EXPECT_DOUBLE_EQ(lo, -0.4);
  EXPECT_DOUBLE_EQ(hi, 0.6);
  EXPECT_TRUE(m.evaluate(0.0).in_range);
  EXPECT_FALSE(m.evaluate(0.65).in_range);
  EXPECT_DOUBLE_EQ(m.evaluate(0.65).C[Coefficient::Cz], 0.2);
}

TEST(Model, StandardUncertaintyByHand) {
  const Model m = linear_model();
  const double a = 0.3;
  EXPECT_NEAR(m.standard_uncertainty(Coefficient::Cm, a),
              std::sqrt(4e-4 + 2 * a * 1e-4 + a * a * 9e-4), 1e-15);
  EXPECT_NEAR(m.standard_uncertainty(Coefficient::Cz, a), 1e-2, 1e-15);
  EXPECT_EQ(m.standard_uncertainty(Coefficient::Cn, a), 0.0);
}

TEST(Model, PolarUsesCzAndItsBand) {
  Model m = linear_model();
  CoefficientModel cx;
  cx.structure = {StructureKind::kPolar, 0};
  cx.parameter_names = {"Cx0", "k", "Cz0"};
  cx.parameters = Eigen::Vector3d(0.7, 2.0, 0.1);
  cx.covariance = Eigen::Matrix3d::Zero();
  cx.covariance(0, 0) = 1e-6;
  cx.alpha_min_rad = -0.4;
  cx.alpha_max_rad = 0.6;
  m.coefficients[Coefficient::Cx] = cx;
  EXPECT_DOUBLE_EQ(m.value(Coefficient::Cx, 0.0), 0.7 + 2.0 * 0.01);
  // dCx/dCz = 2 k (Cz - Cz0) = 0.4; u_Cz = 0.01; dCx/dCz0 enters with zero variance.
  EXPECT_NEAR(m.standard_uncertainty(Coefficient::Cx, 0.0), std::sqrt(1e-6 + 0.16 * 1e-4), 1e-15);
}

TEST(Table, EndsAreExactAndNoBreakpointsLieAHairApart) {
  // Range [-0.4, 0.6] rad = [-22.918, 34.377] deg: 1 deg multiples from -22 to 34; the
  // upper end is 0.377 deg past 34, so it takes 34's place; -22.918 is 0.918 from -22.
  Model m = linear_model();
  m.reference = {0.25, 0.5, Eigen::Vector3d(0.01, 0.0, -0.02), 1.7};
  const ModelTable t = tabulate(m, 1.0);
  ASSERT_GE(t.alpha_deg.size(), 3U);
  EXPECT_EQ(t.alpha_deg.front(), rad_to_deg(-0.4));
  EXPECT_EQ(t.alpha_deg[1], -22.0);
  EXPECT_EQ(t.alpha_deg.back(), rad_to_deg(0.6));
  EXPECT_EQ(t.alpha_deg[t.alpha_deg.size() - 2], 33.0);
  for (std::size_t i = 1; i < t.alpha_deg.size(); ++i) {
    const double step = t.alpha_deg[i] - t.alpha_deg[i - 1];
    EXPECT_GE(step, 0.5) << i;
    EXPECT_LT(step, 1.5) << i;
  }
  // The CSV carries the reference; a zero structure is marked and has no band.
  CoefficientModel zero;
  zero.structure = {StructureKind::kZero, 0};
  zero.alpha_min_rad = -0.5;
  zero.alpha_max_rad = 0.7;
  m.coefficients[Coefficient::Cy] = zero;
  const std::string csv = table_csv(tabulate(m, 1.0));
  EXPECT_EQ(csv.substr(0, csv.find("alpha_deg")),
            "# reference_area_m2: 0.25\n# reference_length_m: 0.5\n"
            "# mrc_in_body_m: [0.01, 0, -0.02]\n# full_scale_length_m: 1.7\n"
            "# fixed_zero: Cy (structure zero: 0 by choice, not measured; no u)\n");
  const CsvTable parsed = parse_csv(csv, "table.csv");
  ASSERT_FALSE(parsed.rows.empty());
  for (const auto& row : parsed.rows) {
    EXPECT_EQ(row.fields[parsed.require_column("Cy")], "0");
    EXPECT_EQ(row.fields[parsed.require_column("u_Cy")], "");
    EXPECT_NE(row.fields[parsed.require_column("u_Cm")], "");
  }
}

}  // namespace
}  // namespace sitfly::aero
