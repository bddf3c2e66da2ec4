// The JSBSim aircraft export (src/export/jsbsim_aircraft.hpp): every file is well-formed
// XML, every file the script names exists, the mass balance is the body model's after
// the frame change, the aerodynamic tables are the model at the grid and the drop is the
// paper's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "../validation/scoped_temp_dir.hpp"
#include "common/csv_table.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "export/jsbsim_aircraft.hpp"
#include "export/jsbsim_flight.hpp"
#include "test_models.hpp"
#include "xml_reader.hpp"

namespace sitfly::exporting {
namespace {

namespace fs = std::filesystem;
using aero::Coefficient;
using aero::StructureKind;
using test_support::Node;
using test_support::XmlReader;

aero::Model model() {
  return test_models::mixed_model();
}

body::Pose pose() {
  return body::find_pose("sitfly-a", fs::path(SITFLY_SOURCE_DIR) / "data" / "poses");
}

double number(const Node* n) {
  EXPECT_NE(n, nullptr);
  if (n == nullptr) {
    return std::nan("");
  }
  const auto v = parse_double(n->text);
  EXPECT_TRUE(v.has_value()) << n->name << ": '" << n->text << "'";
  return v.value_or(std::nan(""));
}

/// The <location name=...> child of `parent` as (x, y, z).
Eigen::Vector3d location(const Node* parent, const std::string& name) {
  for (const Node* l : parent->all("location")) {
    if (l->attribute("name") == name) {
      EXPECT_EQ(l->attribute("unit"), "M");
      return {number(l->child("x")), number(l->child("y")), number(l->child("z"))};
    }
  }
  ADD_FAILURE() << "no location " << name;
  return Eigen::Vector3d::Constant(std::nan(""));
}

struct Built {
  JsbsimAircraft aircraft;
  std::map<std::string, std::unique_ptr<Node>> parsed;  // by relative path
};

Built build(const JsbsimAircraftOptions& options) {
  Built b;
  b.aircraft = jsbsim_aircraft(model(), body::make_jumper(70.0, 1.7), pose(), options);
  for (const auto& f : b.aircraft.files) {
    b.parsed[f.relative_path.generic_string()] = XmlReader(f.text).document();
  }
  return b;
}

TEST(JsbsimAircraft, FilesParseAndEveryFileTheScriptNamesExists) {
  JsbsimAircraftOptions o;
  const Built b = build(o);
  EXPECT_EQ(b.aircraft.name, "synthetic-A");
  ASSERT_EQ(b.parsed.size(), 4U);
  const std::string n = b.aircraft.name;
  EXPECT_EQ(b.parsed.at("aircraft/" + n + "/" + n + ".xml")->name, "fdm_config");
  EXPECT_EQ(b.parsed.at("aircraft/" + n + "/reset00.xml")->name, "initialize");
  EXPECT_EQ(b.parsed.at("aircraft/" + n + "/" + n + "-set.xml")->name, "PropertyList");
  const Node* script = b.parsed.at("scripts/" + n + "_drop.xml").get();
  ASSERT_EQ(script->name, "runscript");

  // Written to disk, the files JSBSim will look for are where it looks:
  // <root>/aircraft/<aircraft>/<aircraft>.xml and <root>/aircraft/<aircraft>/<init>.xml.
  const test_support::ScopedTempDir dir("jsbsim-aircraft");
  const auto written = write_jsbsim_aircraft(b.aircraft, dir.path());
  EXPECT_EQ(written.size(), 4U);
  const Node* use = script->child("use");
  ASSERT_NE(use, nullptr);
  const std::string ac = use->attribute("aircraft");
  const fs::path ac_dir = dir.path() / "aircraft" / ac;
  EXPECT_TRUE(fs::is_regular_file(ac_dir / (ac + ".xml")));
  EXPECT_TRUE(fs::is_regular_file(ac_dir / (use->attribute("initialize") + ".xml")));
  EXPECT_TRUE(fs::is_regular_file(ac_dir / (ac + "-set.xml")));
  // Files on disk are the texts built, and parse.
  for (const auto& f : b.aircraft.files) {
    EXPECT_EQ(read_text_file(dir.path() / f.relative_path), f.text) << f.relative_path;
  }
  // The FlightGear entry names the JSBSim aircraft.
  const Node* sim = b.parsed.at("aircraft/" + n + "/" + n + "-set.xml")->child("sim");
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->child("flight-model")->text, "jsb");
  EXPECT_EQ(sim->child("aero")->text, ac);
  // The aircraft: fdm_config version 2.0, every required section, no engine.
  const Node* fdm = b.parsed.at("aircraft/" + n + "/" + n + ".xml").get();
  EXPECT_EQ(fdm->attribute("name"), ac);
  EXPECT_EQ(fdm->attribute("version"), "2.0");
  for (const char* section : {"fileheader", "metrics", "mass_balance", "ground_reactions",
                              "propulsion", "flight_control", "aerodynamics"}) {
    EXPECT_NE(fdm->child(section), nullptr) << section;
  }
  EXPECT_TRUE(fdm->child("propulsion")->children.empty());
  EXPECT_EQ(fdm->child("ground_reactions")->all("contact").size(), 6U);
}

TEST(JsbsimAircraft, MassBalanceIsTheBodyModelInTheStructuralFrame) {
  const Built b = build({});
  const std::string n = b.aircraft.name;
  const Node* mb = b.parsed.at("aircraft/" + n + "/" + n + ".xml")->child("mass_balance");
  ASSERT_NE(mb, nullptr);
  EXPECT_EQ(mb->attribute("negated_crossproduct_inertia"), "true");
  for (const char* k : {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"}) {
    EXPECT_EQ(mb->child(k)->attribute("unit"), "KG*M2") << k;
  }
  EXPECT_EQ(mb->child("emptywt")->attribute("unit"), "KG");
  const body::MassProperties mp = body::mass_properties(body::make_jumper(70.0, 1.7), pose());
  EXPECT_EQ(number(mb->child("emptywt")), 70.0);
  EXPECT_DOUBLE_EQ(mp.mass_kg, 70.0);

  // JSBSim's reading (FGMassBalance::Load, negated products): body-axis tensor
  //   [[ixx, -ixy, ixz], [-ixy, iyy, -iyz], [ixz, -iyz, izz]]  must be J_B about the CoM.
  const double ixx = number(mb->child("ixx")), iyy = number(mb->child("iyy"));
  const double izz = number(mb->child("izz")), ixy = number(mb->child("ixy"));
  const double ixz = number(mb->child("ixz")), iyz = number(mb->child("iyz"));
  const Eigen::Matrix3d J_jsbsim{{ixx, -ixy, ixz}, {-ixy, iyy, -iyz}, {ixz, -iyz, izz}};
  EXPECT_EQ(J_jsbsim, mp.inertia_about_com_kgm2);  // exact: sign flips and round-trip text
  // Hand check of one element: the sit-fly pose has a large x-z product; the paper's
  // positive product Jxz = sum m x z (B) is written negated (x_S = -x_B, z_S = -z_B keep
  // the product, "negated" flips it).
  const body::InertiaComponents jc = body::components(mp.inertia_about_com_kgm2);
  EXPECT_GT(std::abs(jc.Jxz), 0.1);
  EXPECT_EQ(ixz, -jc.Jxz);
  EXPECT_EQ(ixy, jc.Jxy);
  EXPECT_EQ(iyz, jc.Jyz);
  EXPECT_EQ(ixx, jc.Jx);

  // CG: p_S = (-x_B, y_B, -z_B) from the mid-hip point.
  const Eigen::Vector3d cg = location(mb, "CG");
  EXPECT_EQ(cg.x(), -mp.com_m.x());
  EXPECT_EQ(cg.y(), mp.com_m.y());
  EXPECT_EQ(cg.z(), -mp.com_m.z());
  EXPECT_EQ(b.aircraft.mass.com_m, mp.com_m);
}

TEST(JsbsimAircraft, InertiaConversionByHand) {
  // J_B with the paper's products Jxy = 0.1, Jxz = 0.2, Jyz = 0.3 (J_B(0,1) = -Jxy ...).
  const Eigen::Matrix3d J_B{{1.0, -0.1, -0.2}, {-0.1, 2.0, -0.3}, {-0.2, -0.3, 3.0}};
  const JsbsimInertia i = jsbsim_inertia(J_B);
  EXPECT_EQ(i.ixx, 1.0);
  EXPECT_EQ(i.iyy, 2.0);
  EXPECT_EQ(i.izz, 3.0);
  // J_S = R J_B R, R = diag(-1, 1, -1): J_S(0,1) = +0.1, J_S(0,2) = -0.2, J_S(1,2) = +0.3.
  EXPECT_EQ(i.ixy, 0.1);
  EXPECT_EQ(i.ixz, -0.2);
  EXPECT_EQ(i.iyz, 0.3);
  EXPECT_EQ(structural_from_body({1.0, 2.0, 3.0}), Eigen::Vector3d(-1.0, 2.0, -3.0));
}

TEST(JsbsimAircraft, MetricsAreFullScale) {
  const Built b = build({});
  const std::string n = b.aircraft.name;
  const Node* m = b.parsed.at("aircraft/" + n + "/" + n + ".xml")->child("metrics");
  ASSERT_NE(m, nullptr);
  const double scale = 1.7 / 0.5;  // L/h
  EXPECT_EQ(m->child("wingarea")->attribute("unit"), "M2");
  EXPECT_EQ(number(m->child("wingarea")), 0.25 * scale * scale);
  EXPECT_EQ(number(m->child("chord")), 1.7);
  EXPECT_EQ(number(m->child("wingspan")), 1.7);
  // AERORP = the MRC at full scale, (0.01, 0, -0.02) * 3.4 in B -> (-0.034, 0, 0.068) in S.
  const Eigen::Vector3d rp = location(m, "AERORP");
  EXPECT_EQ(rp.x(), -0.01 * scale);
  EXPECT_EQ(rp.y(), 0.0);
  EXPECT_EQ(rp.z(), 0.02 * scale);
  EXPECT_EQ(location(m, "VRP"), Eigen::Vector3d::Zero());
  // The eyepoint is the head, above the hips: toward -x_B, i.e. +x_S.
  EXPECT_GT(location(m, "EYEPOINT").x(), 0.3);
}

TEST(JsbsimAircraft, AeroTablesEqualTheModelAndDerivativesAreWritten) {
  JsbsimAircraftOptions o;
  o.aero.derivatives.Cmq = -0.25;
  o.aero.derivatives.Cn_beta = 0.06;
  o.aero.derivatives.Cy_beta = -0.4;
  o.aero.table_Cn = false;  // the lateral decision: Cn(alpha) flown as 0
  const Built b = build(o);
  const std::string n = b.aircraft.name;
  const Node* aero_el = b.parsed.at("aircraft/" + n + "/" + n + ".xml")->child("aerodynamics");
  ASSERT_NE(aero_el, nullptr);
  const aero::Model m = model();
  std::map<std::string, std::vector<std::string>> functions;  // axis -> function names
  int tables = 0;
  for (const Node* axis : aero_el->all("axis")) {
    for (const Node* fn : axis->all("function")) {
      functions[axis->attribute("name")].push_back(fn->attribute("name"));
      const Node* prod = fn->child("product");
      ASSERT_NE(prod, nullptr);
      if (const Node* table = prod->child("table")) {
        const std::map<std::string, Coefficient> of = {
            {"DRAG", Coefficient::Cx}, {"LIFT", Coefficient::Cz}, {"PITCH", Coefficient::Cm}};
        const Coefficient c = of.at(axis->attribute("name"));
        std::istringstream data(table->child("tableData")->text);
        std::string a_text, v_text;
        int rows = 0;
        while (data >> a_text >> v_text) {
          const double a = *parse_double(a_text);
          EXPECT_EQ(*parse_double(v_text), m.value(c, a)) << "alpha " << a;
          ++rows;
        }
        EXPECT_EQ(rows, 72);  // -30.5, -30 .. 40 deg
        ++tables;
      } else {
        ASSERT_NE(prod->child("value"), nullptr) << fn->attribute("name");
      }
    }
  }
  EXPECT_EQ(tables, 3);
  EXPECT_EQ(functions["SIDE"], (std::vector<std::string>{"aero/coefficient/Cy_beta"}));
  EXPECT_EQ(functions["PITCH"],
            (std::vector<std::string>{"aero/coefficient/Cm", "aero/coefficient/Cmq"}));
  EXPECT_EQ(functions["YAW"], (std::vector<std::string>{"aero/coefficient/Cn_beta"}));
  // Cmq: qbar S L ci2vel q value.
  for (const Node* axis : aero_el->all("axis")) {
    if (axis->attribute("name") != "PITCH") {
      continue;
    }
    const Node* prod = axis->all("function")[1]->child("product");
    std::vector<std::string> props;
    for (const Node* p : prod->all("property")) {
      props.push_back(p->text);
    }
    EXPECT_EQ(props,
              (std::vector<std::string>{"aero/qbar-psf", "metrics/Sw-sqft", "metrics/cbarw-ft",
                                        "aero/ci2vel", "velocities/q-aero-rad_sec"}));
    EXPECT_EQ(number(prod->child("value")), -0.25);
  }
}

TEST(JsbsimAircraft, TheDropIsThePapers) {
  JsbsimAircraftOptions o;
  o.theta_rad = deg_to_rad(-80.0);  // alpha_trim - 90 deg for a 10 deg trim
  const Built b = build(o);
  const std::string n = b.aircraft.name;
  const Node* ic = b.parsed.at("aircraft/" + n + "/reset00.xml").get();
  EXPECT_EQ(ic->attribute("name"), "reset00");
  EXPECT_EQ(number(ic->child("altitudeAGL")), 2000.0);
  EXPECT_EQ(ic->child("altitudeAGL")->attribute("unit"), "M");
  EXPECT_EQ(number(ic->child("elevation")), 0.0);
  for (const char* v : {"ubody", "vbody", "wbody", "phi"}) {
    EXPECT_EQ(number(ic->child(v)), 0.0) << v;  // at rest, wings level
  }
  EXPECT_EQ(ic->child("theta")->attribute("unit"), "DEG");
  EXPECT_NEAR(number(ic->child("theta")), -80.0, 1e-12);
  // Latitude where the WGS-84 normal gravity at sea level is standard gravity
  // (Somigliana: g(45.5 deg) = 9.80665 m/s^2 to 1e-6).
  const double phi = deg_to_rad(number(ic->child("latitude")));
  const double s2 = std::sin(phi) * std::sin(phi);
  const double g =
      9.7803253359 * (1 + 0.00193185265241 * s2) / std::sqrt(1 - 0.00669437999013 * s2);
  EXPECT_NEAR(g, kStandardGravity_mps2, 1e-5);

  const Node* script = b.parsed.at("scripts/" + n + "_drop.xml").get();
  EXPECT_EQ(script->child("use")->attribute("initialize"), "reset00");
  const Node* run = script->child("run");
  ASSERT_NE(run, nullptr);
  EXPECT_EQ(run->attribute("start"), "0");
  EXPECT_EQ(run->attribute("end"), "600");
  const Node* event = run->child("event");
  ASSERT_NE(event, nullptr);
  EXPECT_NE(event->child("condition")->text.find("position/h-agl-ft le 3.28083989501312"),
            std::string::npos)
      << event->child("condition")->text;  // 1 m in feet
  EXPECT_EQ(event->child("set")->attribute("name"), "simulation/terminate");
  const Node* out = script->child("output");
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->attribute("type"), "CSV");
  EXPECT_EQ(out->attribute("name"), n + "_drop.csv");
  std::vector<std::string> props;
  for (const Node* p : out->all("property")) {
    props.push_back(p->text);
  }
  for (const char* p :
       {"position/h-sl-meters", "velocities/vt-fps", "position/distance-from-start-mag-mt"}) {
    EXPECT_NE(std::find(props.begin(), props.end(), p), props.end()) << p;
  }
}

TEST(JsbsimAircraft, BadInputsAreRefused) {
  JsbsimAircraftOptions o;
  o.name = "my plane";
  try {
    (void)build(o);
    FAIL() << "accepted a name with a blank";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--name 'my plane': use letters, digits, '-' and '_' only");
  }
  o.name.clear();
  o.drop_altitude_m = 0.0;
  try {
    (void)build(o);
    FAIL() << "accepted a drop at ground level";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--altitude 0 m must be above the ground altitude 0 m");
  }
  aero::Model m = model();
  m.coefficients.erase(Coefficient::Cm);
  try {
    (void)jsbsim_aircraft(m, body::make_jumper(70.0, 1.7), pose(), {});
    FAIL() << "accepted a model without Cm";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "configuration A: a JSBSim aircraft needs identified Cx, Cz and Cm");
  }
}

// The aircraft of a flight request: the flight's drop and trim pitch, and one pose only.
TEST(JsbsimAircraftOfFlight, CarriesTheFlightsDropAndRefusesAPoseSchedule) {
  simulation::FlightRequest request;
  request.aero.models = {model()};
  request.jumper.pose = "sitfly-a";
  request.jumper.pose_directory = fs::path(SITFLY_SOURCE_DIR) / "data" / "poses";
  request.initial.altitude_m = 3000.0;
  request.ground_altitude_m = 400.0;
  request.initial.theta_rad = deg_to_rad(-80.0);
  const JsbsimAircraft a = jsbsim_aircraft_of_flight(request, {});
  EXPECT_DOUBLE_EQ(a.theta_rad, deg_to_rad(-80.0));
  ASSERT_EQ(a.files.size(), 4U);
  EXPECT_NE(a.files[1].text.find("<altitudeAGL unit=\"M\"> 2600 </altitudeAGL>"), std::string::npos)
      << a.files[1].text;
  request.jumper.pose_schedule = "limbs.toml";
  try {
    (void)jsbsim_aircraft_of_flight(request, {});
    FAIL() << "accepted a pose schedule";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "limbs.toml: a JSBSim aircraft flies one pose (its mass balance is frozen), not "
                 "a pose schedule");
  }
  request.aero.models.clear();
  EXPECT_THROW((void)jsbsim_aircraft_of_flight(request, {}), Error);
}

}  // namespace
}  // namespace sitfly::exporting
