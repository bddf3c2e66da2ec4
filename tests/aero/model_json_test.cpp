// Round trip and validation of `<configuration>.json` (src/aero/model.hpp).
#include <filesystem>

#include <gtest/gtest.h>

#include "aero/model.hpp"
#include "common/error.hpp"

namespace sitfly::aero {
namespace {

Model sample_model() {
  Model m;
  m.campaign = "sitfly-2010";
  m.configuration = "B";
  m.pose = "sitfly-b";
  m.reference.area_m2 = 0.25;
  m.reference.length_m = 0.5;
  m.reference.p_RoMrc_B_m = Eigen::Vector3d(0.01, 0.0, -0.02);
  m.reference.full_scale_length_m = 1.7;
  m.trim = {true, 0.1234, 0.01, -0.3, "stable trim at 7.07 deg"};
  CoefficientModel cz;
  cz.structure = {StructureKind::kFourier, 1};
  cz.parameter_names = structure_parameter_names(cz.structure, Coefficient::Cz);
  cz.parameters = Eigen::Vector3d(0.1, -0.2, 0.3);
  cz.covariance = Eigen::Matrix3d::Identity() * 1e-4;
  cz.covariance(0, 1) = cz.covariance(1, 0) = 2e-5;
  cz.alpha_min_rad = -0.7;
  cz.alpha_max_rad = 0.6;
  cz.fit = Json{{"n_points", 20}};
  m.coefficients[Coefficient::Cz] = cz;
  CoefficientModel cx;
  cx.structure = {StructureKind::kPolar, 0};
  cx.parameter_names = structure_parameter_names(cx.structure, Coefficient::Cx);
  cx.parameters = Eigen::Vector3d(0.8, 0.4, 0.05);
  cx.covariance = Eigen::Matrix3d::Identity() * 1e-5;
  cx.alpha_min_rad = -0.7;
  cx.alpha_max_rad = 0.6;
  m.coefficients[Coefficient::Cx] = cx;
  CoefficientModel cm;
  cm.structure = {StructureKind::kFourier, 0};
  cm.parameter_names = {"a0"};
  cm.parameters = Eigen::VectorXd::Constant(1, -0.01);
  cm.covariance = Eigen::MatrixXd::Constant(1, 1, 1e-6);
  cm.alpha_min_rad = -0.7;
  cm.alpha_max_rad = 0.6;
  m.coefficients[Coefficient::Cm] = cm;
  m.provenance = Json{{"tool", "sitfly"}};
  return m;
}

TEST(ModelJson, RoundTripThroughFile) {
  const Model m = sample_model();
  const auto path = std::filesystem::path(SITFLY_BINARY_DIR) / "test_aero" / "B.json";
  write_model_json(m, path);
  const Model back = read_model_json(path);
  EXPECT_EQ(back.campaign, m.campaign);
  EXPECT_EQ(back.configuration, "B");
  EXPECT_EQ(back.pose, "sitfly-b");
  EXPECT_EQ(back.reference.p_RoMrc_B_m, m.reference.p_RoMrc_B_m);
  EXPECT_EQ(back.trim.alpha_rad, m.trim.alpha_rad);
  EXPECT_EQ(back.trim.statement, m.trim.statement);
  ASSERT_EQ(back.coefficients.size(), 3U);
  for (const auto& [c, cm] : m.coefficients) {
    const auto& b = back.coefficients.at(c);
    EXPECT_EQ(b.structure.label(), cm.structure.label());
    EXPECT_EQ(b.parameters, cm.parameters);
    EXPECT_EQ(b.covariance, cm.covariance);
    EXPECT_EQ(b.alpha_min_rad, cm.alpha_min_rad);
  }
  for (const double a : {-1.0, -0.3, 0.0, 0.5, 1.0}) {
    EXPECT_EQ(back.value(Coefficient::Cx, a), m.value(Coefficient::Cx, a));
    EXPECT_EQ(back.standard_uncertainty(Coefficient::Cx, a),
              m.standard_uncertainty(Coefficient::Cx, a));
  }
  // Same model, same bytes.
  EXPECT_EQ(dump_json(to_json(back)), dump_json(to_json(m)));
}

std::string error_of(const Json& j) {
  try {
    model_from_json(j, "B.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ModelJson, ErrorsNameTheKey) {
  const Json good = to_json(sample_model());
  Json j = good;
  j["format"] = "other/2";
  EXPECT_EQ(error_of(j), "B.json: key 'format': expected 'sitfly-aero-model/1', found 'other/2'");
  j = good;
  j["coefficients"]["Cz"]["parameters"] = Json::array({1.0, 2.0});
  EXPECT_EQ(error_of(j),
            "B.json: key 'coefficients.Cz.parameters': expected an array of 3 numbers");
  j = good;
  j["coefficients"]["Cz"].erase("covariance");
  EXPECT_EQ(error_of(j), "B.json: key 'coefficients.Cz.covariance': missing");
  j = good;
  j["coefficients"].erase("Cz");
  EXPECT_EQ(error_of(j),
            "B.json: key 'coefficients.Cx.structure': the polar form needs Cz in the same model");
  j = good;
  j["coefficients"]["Cm"]["structure"] = "polar";
  EXPECT_EQ(error_of(j),
            "B.json: key 'coefficients.Cm.structure': structure 'polar' is not defined for Cm");
  j = good;
  j["coefficients"]["CD"] = j["coefficients"]["Cm"];
  EXPECT_EQ(error_of(j),
            "B.json: key 'coefficients.CD': unknown coefficient (expected Cx, Cy, Cz, Cl, Cm, Cn)");
  j = good;
  j["reference"]["area_m2"] = -1.0;
  EXPECT_EQ(error_of(j), "B.json: key 'reference.area_m2': must be positive");
  j = good;
  j["coefficients"]["Cz"]["covariance"][0][1] = 1.0;
  EXPECT_EQ(error_of(j), "B.json: key 'coefficients.Cz.covariance': matrix is not symmetric");
}

TEST(ModelJson, NumberBeyondDoubleIsAnError) {
  // fuzz/regressions/fuzz_model_json/crash-4e447c...: nlohmann throws out_of_range.
  const auto path = std::filesystem::path(SITFLY_BINARY_DIR) / "test_aero" / "overflow.json";
  std::filesystem::create_directories(path.parent_path());
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("[7e422", f);
    std::fclose(f);
  }
  EXPECT_THROW(read_model_json(path), Error);
}

TEST(ModelJson, NotJsonIsAnError) {
  const auto path = std::filesystem::path(SITFLY_BINARY_DIR) / "test_aero" / "bad.json";
  std::filesystem::create_directories(path.parent_path());
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("{ not json", f);
    std::fclose(f);
  }
  try {
    read_model_json(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: not valid JSON"), std::string::npos);
  }
}

}  // namespace
}  // namespace sitfly::aero
