// Validation of the bundled campaign's committed identification (identification/
// sitfly-2010/, written by `sitfly pipeline`): it passes; a model altered after fitting
// fails with a verdict that names the broken check.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "aero/model.hpp"
#include "common/units.hpp"
#include "validation/validate.hpp"

namespace sitfly::validation {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::path(SITFLY_SOURCE_DIR) / "identification" / "sitfly-2010";

ValidateOptions options_for(const std::string& configuration) {
  ValidateOptions o;
  o.flight.request.jumper.pose_directory = fs::path(SITFLY_SOURCE_DIR) / "data" / "poses";
  o.table_csv = kDir / (configuration + ".csv");
  return o;
}

const Check* find(const ValidationResult& r, const std::string& name) {
  for (const auto& c : r.checks) {
    if (c.name == name) {
      return &c;
    }
  }
  return nullptr;
}

TEST(Bundled, EveryConfigurationValidates) {
  for (const std::string id : {"A", "B", "C"}) {
    const aero::Model m = aero::read_model_json(kDir / (id + ".json"));
    const ValidationResult r = validate(m, options_for(id));
    // The agreement checks and the consistency checks of the table and the trim: a
    // validation that ran none must not pass here.
    EXPECT_GE(r.checks.size(), 6U) << id;
    for (const auto& c : r.checks) {
      EXPECT_TRUE(c.pass) << id << ": " << c.name << " identified " << c.identified << " simulated "
                          << c.simulated;
    }
    EXPECT_TRUE(r.pass) << id;
    EXPECT_TRUE(r.stability.ok) << r.stability.message;
    EXPECT_LT(r.stability.equilibrium_residual, 1e-6 * 70 * kStandardGravity_mps2);
    // Contract 6: C_R ~ 0.07-0.10 at trim, L/D of order 0.1-0.2.
    EXPECT_GT(r.quasi_steady.C_R, 0.05) << id;
    EXPECT_LT(r.quasi_steady.C_R, 0.15) << id;
  }
}

TEST(Bundled, ModelAlteredAfterFittingFails) {
  aero::Model m = aero::read_model_json(kDir / "A.json");
  // Shift the pitching moment after the fit: the recorded trim and the table no longer
  // describe the model that flies.
  m.coefficients.at(aero::Coefficient::Cm).parameters(0) += 0.01;
  const ValidationResult r = validate(m, options_for("A"));
  EXPECT_FALSE(r.pass);
  const Check* trim = find(r, "recorded trim alpha (MRC) is a root of Cm");
  ASSERT_NE(trim, nullptr);
  EXPECT_FALSE(trim->pass);
  const Check* table = find(r, "tabulated Cm equals the model");
  ASSERT_NE(table, nullptr);
  EXPECT_FALSE(table->pass);
  const Json j = validation_json(m, r, options_for("A"), Json::object());
  EXPECT_EQ(j.at("verdict"), "fail");
}

TEST(Bundled, SideslipStatementOfTheFlightIsListedOnce) {
  // A constant yawing moment Cn = 0.01 (u 1e-5: kept by the 3 u rule) turns the calm,
  // symmetric fall of A: the sideslip grows past the threshold, and validate lists the
  // flight's statement once (copied from the flight's diagnostics), not a second time.
  aero::Model m = aero::read_model_json(kDir / "A.json");
  const aero::CoefficientModel& cx = m.coefficients.at(aero::Coefficient::Cx);
  aero::CoefficientModel cn;
  cn.structure = {aero::StructureKind::kPolynomial, 0};
  cn.parameters = Eigen::VectorXd::Constant(1, 0.01);
  cn.covariance = Eigen::MatrixXd::Constant(1, 1, 1e-10);
  cn.parameter_names = {"a0"};
  cn.alpha_min_rad = cx.alpha_min_rad;
  cn.alpha_max_rad = cx.alpha_max_rad;
  m.coefficients[aero::Coefficient::Cn] = cn;
  const ValidationResult r = validate(m, options_for("A"));
  const auto count = [](const std::vector<Diagnostic>& ds, const std::string& rule) {
    return std::count_if(ds.begin(), ds.end(), [&](const Diagnostic& d) { return d.rule == rule; });
  };
  // Released at rest in calm air without sideslip or rotation: the sideslip grew (from the
  // asymmetry), it was not the initial condition's, though it passes 15 deg within 2 s.
  ASSERT_TRUE(r.simulation.summary.lateral.detected) << r.simulation.summary.lateral.statement;
  EXPECT_EQ(r.simulation.summary.lateral.cause, simulation::Divergence::Cause::kGrowth);
  EXPECT_LT(r.simulation.summary.lateral.t_s, 2.0);
  ASSERT_EQ(count(r.simulation.diagnostics, "lateral_divergence"), 1);
  for (const std::string rule : {"initial_sideslip", "wind_sideslip", "lateral_divergence"}) {
    EXPECT_EQ(count(r.diagnostics, rule), count(r.simulation.diagnostics, rule)) << rule;
  }
}

}  // namespace
}  // namespace sitfly::validation
