// Export formats (src/export/export.hpp): the JSBSim file is well-formed XML and its
// tables equal the model at the grid; CSV and JSON tables equal the model.
#include <cctype>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>

#include <gtest/gtest.h>

#include "aero/table.hpp"
#include "common/csv_table.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "export/export.hpp"
#include "test_models.hpp"
#include "xml_reader.hpp"

namespace sitfly::exporting {
namespace {

using aero::Coefficient;
using aero::StructureKind;
using test_support::Node;
using test_support::XmlReader;

TEST(XmlReader, RejectsMalformed) {
  EXPECT_THROW(XmlReader("<a><b></a>").document(), std::runtime_error);
  EXPECT_THROW(XmlReader("<a>x < y</a>").document(), std::runtime_error);
  EXPECT_THROW(XmlReader("<a><!-- x -- y --></a>").document(), std::runtime_error);
  EXPECT_NO_THROW(
      XmlReader("<?xml version=\"1.0\"?><!-- c --><a k='v'>t &amp; u<b/></a>").document());
}

aero::Model model() {
  return test_models::mixed_model();
}

TEST(Jsbsim, ParsesAndTablesEqualTheModel) {
  const aero::Model m = model();
  const std::string xml = export_jsbsim(m, ExportOptions{});
  const auto root = XmlReader(xml).document();
  ASSERT_EQ(root->name, "aerodynamics");
  const auto axes = root->all("axis");
  ASSERT_EQ(axes.size(), 4U);
  const std::map<std::string, Coefficient> axis_of = {{"DRAG", Coefficient::Cx},
                                                      {"LIFT", Coefficient::Cz},
                                                      {"PITCH", Coefficient::Cm},
                                                      {"YAW", Coefficient::Cn}};
  for (const Node* axis : axes) {
    const Coefficient c = axis_of.at(axis->attribute("name"));
    const Node* fn = axis->child("function");
    ASSERT_NE(fn, nullptr);
    const Node* prod = fn->child("product");
    ASSERT_NE(prod, nullptr);
    std::vector<std::string> props;
    for (const Node* p : prod->all("property")) {
      props.push_back(p->text);
    }
    std::vector<std::string> expected = {"aero/qbar-psf", "metrics/Sw-sqft"};
    if (c == Coefficient::Cm || c == Coefficient::Cn) {
      expected.push_back("metrics/cbarw-ft");
    }
    EXPECT_EQ(props, expected);
    const Node* table = prod->child("table");
    ASSERT_NE(table, nullptr);
    const Node* iv = table->child("independentVar");
    ASSERT_NE(iv, nullptr);
    EXPECT_EQ(iv->attribute("lookup"), "row");
    EXPECT_EQ(iv->text, "aero/alpha-rad");
    std::istringstream data(table->child("tableData")->text);
    std::string a_text;
    std::string v_text;
    int rows = 0;
    double last = -1e9;
    while (data >> a_text >> v_text) {
      const double a = *parse_double(a_text);
      const double v = *parse_double(v_text);
      EXPECT_GT(a, last);  // strictly increasing breakpoints
      last = a;
      EXPECT_EQ(v, m.value(c, a)) << "alpha " << a;  // exact: shortest round-trip text
      ++rows;
    }
    EXPECT_EQ(rows, 72);  // -30.5, -30 .. 40
  }
  EXPECT_NE(xml.find("clamps a table lookup outside its range"), std::string::npos);
  const double scale = 1.7 / 0.5;  // full-scale stature / tunnel reference length
  EXPECT_NE(xml.find("<wingarea unit=\"M2\"> " + format_double(0.25 * scale * scale) + " <"),
            std::string::npos);
  EXPECT_NE(xml.find("<chord unit=\"M\"> 1.7 </chord>"), std::string::npos);
}

TEST(Csv, TableEqualsModel) {
  const aero::Model m = model();
  const auto t = parse_csv(export_csv(m, ExportOptions{2.0}), "A.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"alpha_deg", "Cx", "Cz", "Cm", "Cn", "u_Cx", "u_Cz",
                                                "u_Cm", "u_Cn"}));
  EXPECT_EQ(t.rows.front().fields[0], "-30.5");
  EXPECT_EQ(t.rows.back().fields[0], "40");
  for (const auto& row : t.rows) {
    const double a = deg_to_rad(*parse_double(row.fields[0]));
    EXPECT_EQ(*parse_double(row.fields[3]), m.value(Coefficient::Cm, a));
    EXPECT_EQ(*parse_double(row.fields[7]), m.standard_uncertainty(Coefficient::Cm, a));
  }
}

TEST(Json, TableEqualsModel) {
  const aero::Model m = model();
  const Json j = Json::parse(export_json(m, ExportOptions{}));
  EXPECT_EQ(j["format"], "sitfly-aero-table/1");
  EXPECT_EQ(j["pose"], "sitfly-a");
  const auto& alpha = j["alpha_deg"];
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    const double a = deg_to_rad(alpha[i].get<double>());
    EXPECT_EQ(j["coefficients"]["Cx"][i].get<double>(), m.value(Coefficient::Cx, a));
    EXPECT_EQ(j["u"]["Cz"][i].get<double>(), m.standard_uncertainty(Coefficient::Cz, a));
  }
}

TEST(Format, Names) {
  EXPECT_EQ(format_from_name("jsbsim"), Format::kJsbsim);
  EXPECT_FALSE(format_from_name("xml").has_value());
}

}  // namespace
}  // namespace sitfly::exporting
