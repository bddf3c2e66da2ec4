// The exported JSBSim aerodynamics, evaluated the way JSBSim defines its functions, give
// the loads sitfly's simulator flies (simulation::IdentifiedAero) for the same air data:
// one state with sideslip and all three rates, at a table breakpoint.
//
// JSBSim's reading (FGAerodynamics): each <function> is the product of its properties,
// values and table; an axis sums its functions; the wind-axis force is (-DRAG, SIDE,
// -LIFT) rotated to body axes with alpha and beta, the moments (ROLL, PITCH, YAW) are in
// body axes about the AERORP. SI values are used for the properties (qbar Pa, Sw m^2,
// cbarw m, ci2vel = cbarw/(2V) s): the products are then N and N m.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "export/export.hpp"
#include "simulation/aero_loads.hpp"
#include "simulation/identified_aero.hpp"
#include "test_models.hpp"
#include "xml_reader.hpp"

namespace sitfly::exporting {
namespace {

using aero::Coefficient;
using aero::StructureKind;
using test_support::Node;
using test_support::XmlReader;

aero::Model full_model() {
  aero::Model m = test_models::empty_model();
  test_models::add(m, Coefficient::Cx, {StructureKind::kPolynomial, 2}, {0.8, 0.05, 0.3}, -30.0,
                   40.0);
  test_models::add(m, Coefficient::Cy, {StructureKind::kPolynomial, 1}, {0.01, -0.02}, -30.0, 40.0);
  test_models::add(m, Coefficient::Cz, {StructureKind::kPolynomial, 1}, {0.05, 0.6}, -30.0, 40.0);
  test_models::add(m, Coefficient::Cl, {StructureKind::kPolynomial, 1}, {0.003, 0.001}, -30.0,
                   40.0);
  test_models::add(m, Coefficient::Cm, {StructureKind::kPolynomial, 1}, {0.02, -0.12}, -30.0, 40.0);
  test_models::add(m, Coefficient::Cn, {StructureKind::kPolynomial, 1}, {-0.004, 0.002}, -30.0,
                   40.0);
  return m;
}

/// Value of one <function>: product of properties, values and the table at alpha.
double function_value(const Node* fn, const std::map<std::string, double>& props,
                      double alpha_rad) {
  const Node* prod = fn->child("product");
  EXPECT_NE(prod, nullptr);
  double v = 1.0;
  for (const auto& c : prod->children) {
    if (c->name == "property") {
      v *= props.at(c->text);
    } else if (c->name == "value") {
      v *= *parse_double(c->text);
    } else if (c->name == "table") {
      EXPECT_EQ(c->child("independentVar")->text, "aero/alpha-rad");
      std::istringstream data(c->child("tableData")->text);
      std::string a, y;
      bool found = false;
      while (data >> a >> y) {
        if (*parse_double(a) == alpha_rad) {  // a breakpoint: JSBSim returns the row value
          v *= *parse_double(y);
          found = true;
        }
      }
      EXPECT_TRUE(found) << "alpha is not a breakpoint";
    } else {
      ADD_FAILURE() << "unexpected element " << c->name;
    }
  }
  return v;
}

TEST(JsbsimLoads, ExportedFunctionsGiveTheSimulatorsLoads) {
  const aero::Model m = full_model();
  const double L = 1.7;
  simulation::IdentifiedAero::Options o;
  o.stature_m = L;
  o.table_step_deg = 0.0;  // exact Model::evaluate
  o.lateral_at_zero_beta = simulation::IdentifiedAero::Options::LateralAtZeroBeta::kIdentified;
  o.derivatives = {-0.5, -0.03, 0.08, -0.2, 0.05, -0.3, -0.04, -0.25};
  const simulation::IdentifiedAero flown(m, o);
  const simulation::Derivatives& d = flown.derivatives();

  JsbsimAeroOptions extra;
  extra.derivatives = {d.Cy_beta, d.Cl_beta, d.Cn_beta, d.Clp, d.Clr, d.Cmq, d.Cnp, d.Cnr};
  const auto root =
      XmlReader(jsbsim_aerodynamics_element(m, ExportOptions{}, extra, "")).document();

  // Air data at the MRC: V = 60 m/s, alpha = 8 deg (a breakpoint), beta = 3 deg, rates.
  const double V = 60.0, alpha = deg_to_rad(8.0), beta = deg_to_rad(3.0), rho = 1.1;
  const Eigen::Vector3d w(0.3, -0.2, 0.4);
  const Eigen::Vector3d v_mrc =
      V * Eigen::Vector3d(std::cos(alpha) * std::cos(beta), std::sin(beta),
                          std::sin(alpha) * std::cos(beta));
  const Eigen::Vector3d p_RoMrc = m.reference.p_RoMrc_B_m * (L / m.reference.length_m);
  // sitfly takes the air data at the MRC from Ro's: v_Ro = v_Mrc - w x p_RoMrc.
  const auto air = simulation::make_air_data(v_mrc - w.cross(p_RoMrc), w, rho, 340.0, 0.0);
  const simulation::AeroLoads sitfly = flown.loads(air);

  const double qbar = 0.5 * rho * V * V;
  const double S = 0.25 * (L / 0.5) * (L / 0.5);
  const std::map<std::string, double> props = {{"aero/qbar-psf", qbar},
                                               {"metrics/Sw-sqft", S},
                                               {"metrics/cbarw-ft", L},
                                               {"aero/ci2vel", L / (2.0 * V)},
                                               {"aero/beta-rad", beta},
                                               {"velocities/p-aero-rad_sec", w.x()},
                                               {"velocities/q-aero-rad_sec", w.y()},
                                               {"velocities/r-aero-rad_sec", w.z()}};
  std::map<std::string, double> axis;
  for (const Node* a : root->all("axis")) {
    for (const Node* fn : a->all("function")) {
      axis[a->attribute("name")] += function_value(fn, props, alpha);
    }
  }
  EXPECT_EQ(axis.size(), 6U);
  // Wind axes -> body axes (x_w along the velocity, z_w in the body x-z plane).
  const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
  const Eigen::Vector3d x_w(ca * cb, sb, sa * cb), y_w(-ca * sb, cb, -sa * sb), z_w(-sa, 0, ca);
  const Eigen::Vector3d F = -axis["DRAG"] * x_w + axis["SIDE"] * y_w - axis["LIFT"] * z_w;
  const Eigen::Vector3d M_rp(axis["ROLL"], axis["PITCH"], axis["YAW"]);
  const Eigen::Vector3d M_Ro = M_rp + p_RoMrc.cross(F);  // moment transfer
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(F(i), sitfly.F_B(i), 1e-9 * sitfly.F_B.norm()) << "force " << i;
    EXPECT_NEAR(M_Ro(i), sitfly.M_Ro_B(i), 1e-9 * sitfly.M_Ro_B.norm()) << "moment " << i;
  }
  // The rate terms matter here (the check is not met by the tables alone).
  EXPECT_GT(std::abs(d.Cmq * L / (2 * V) * w.y() * qbar * S * L), 1e-3 * sitfly.M_Ro_B.norm());
}

}  // namespace
}  // namespace sitfly::exporting
