// read_campaign(): values, and each fatal rule with its one-line message.
#include <gtest/gtest.h>

#include <cmath>

#include "campaign/campaign.hpp"
#include "common/error.hpp"
#include "common/toml_read.hpp"
#include "tiny_campaign.hpp"

namespace sitfly::campaign {
namespace {

using sitfly::testing::replace_all;
using sitfly::testing::TinyCampaign;

std::string error_of(const TinyCampaign& c) {
  c.write();
  try {
    (void)read_campaign(c.dir);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ReadCampaign, ParsesTheManifestAndCalibration) {
  TinyCampaign t("parse");
  replace_all(t.manifest, "upflow_deg = 0.0", "upflow_deg = 0.25");
  replace_all(t.manifest, "mrc_from_bmc_m = [0.0, 0.0, 0.0]", "mrc_from_bmc_m = [0.01, -0.02, 3]");
  t.write();
  const Campaign c = read_campaign(t.dir);
  EXPECT_EQ(c.name, "tiny");
  EXPECT_EQ(c.facility.test_section, TestSection::kOpen);
  EXPECT_DOUBLE_EQ(c.facility.section_area_m2(), 4.0);
  EXPECT_DOUBLE_EQ(c.facility.upflow_deg, 0.25);
  EXPECT_DOUBLE_EQ(c.facility.corrections.maskell_theta, 2.5);
  EXPECT_DOUBLE_EQ(c.model.reference_area_m2, 0.25);
  EXPECT_EQ(c.model.mrc_from_bmc_m, Eigen::Vector3d(0.01, -0.02, 3.0));  // integer accepted
  EXPECT_FALSE(c.model.mass_kg.has_value());
  EXPECT_EQ(c.balance.channels[2], "AF");
  EXPECT_EQ(c.balance.form, CalibrationForm::kDirect);
  EXPECT_TRUE(c.balance.linear.isIdentity());
  EXPECT_TRUE(c.balance.quadratic.isZero());
  EXPECT_DOUBLE_EQ(c.balance.capacity[2], 600.0);
  ASSERT_EQ(c.runs.size(), 2U);
  EXPECT_EQ(c.runs[1].tare, "A-tare");
  EXPECT_EQ(c.runs[1].kind, RunKind::kWind);
  ASSERT_NE(c.find_configuration("A"), nullptr);
  EXPECT_EQ(c.find_configuration("A")->pose, "sitfly-a");
}

TEST(ReadCampaign, DefaultsOfOptionalKeys) {
  TinyCampaign t("defaults");
  replace_all(t.manifest,
              "[facility.corrections]\nsolid_blockage_factor = 0.9\nmaskell_theta = 2.5\n"
              "lift_interference_delta = 0.0\n",
              "");
  replace_all(t.manifest, "tare_angle_tolerance_deg = 0.05\n", "");
  t.write();
  const Campaign c = read_campaign(t.dir);
  EXPECT_DOUBLE_EQ(c.facility.tare_angle_tolerance_deg, 0.05);
  EXPECT_DOUBLE_EQ(c.facility.corrections.solid_blockage_factor, 0.90);
  EXPECT_DOUBLE_EQ(c.facility.corrections.lift_interference_delta, 0.125);
}

TEST(ReadCampaign, CircularSection) {
  TinyCampaign t("circle");
  replace_all(t.manifest, "width_m = 2.0\nheight_m = 2.0\n", "diameter_m = 2.0\n");
  t.write();
  EXPECT_NEAR(read_campaign(t.dir).facility.section_area_m2(), 3.141592653589793, 1e-15);
}

TEST(ReadCampaignErrors, NoManifest) {
  TinyCampaign t("nomanifest");
  t.write();
  std::filesystem::remove(t.dir / "campaign.toml");
  EXPECT_THROW(
      {
        try {
          (void)read_campaign(t.dir);
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("no manifest (campaign.toml)"), std::string::npos);
          throw;
        }
      },
      Error);
}

TEST(ReadCampaignErrors, MalformedTomlNamesFileAndLine) {
  TinyCampaign t("malformed");
  replace_all(t.manifest, "upflow_deg = 0.0", "upflow_deg = = 0.0");
  const std::string e = error_of(t);
  EXPECT_EQ(e.rfind("campaign.toml:10:14: malformed TOML", 0), 0U) << e;
  EXPECT_NE(e.find("malformed TOML"), std::string::npos) << e;
}

TEST(ReadCampaignErrors, MalformedBalanceToml) {
  TinyCampaign t("malformedbal");
  t.balance += "capacity = [\n";
  const std::string e = error_of(t);
  EXPECT_EQ(e.rfind("balance.toml:", 0), 0U) << e;
  EXPECT_NE(e.find("malformed TOML"), std::string::npos) << e;
}

TEST(ReadCampaignErrors, FormatString) {
  TinyCampaign t("format");
  replace_all(t.manifest, "tunnel-campaign/1", "tunnel-campaign/2");
  EXPECT_EQ(error_of(t),
            "campaign.toml: format: expected 'tunnel-campaign/1', found 'tunnel-campaign/2'");
}

TEST(ReadCampaignErrors, MissingRequiredKey) {
  TinyCampaign t("missingkey");
  replace_all(t.manifest, "reference_area_m2 = 0.25\n", "");
  EXPECT_EQ(error_of(t), "campaign.toml: model.reference_area_m2: missing (a number is required)");
}

TEST(ReadCampaignErrors, WrongType) {
  TinyCampaign t("wrongtype");
  replace_all(t.manifest, "min_q_Pa = 20.0", "min_q_Pa = \"twenty\"");
  EXPECT_EQ(error_of(t), "campaign.toml: facility.min_q_Pa: must be a number");
}

TEST(ReadCampaignErrors, BothSectionShapes) {
  TinyCampaign t("shapes");
  replace_all(t.manifest, "height_m = 2.0\n", "height_m = 2.0\ndiameter_m = 2.0\n");
  EXPECT_EQ(error_of(t),
            "campaign.toml: facility.diameter_m: give either width_m + height_m "
            "(rectangular) or diameter_m (circular)");
}

TEST(ReadCampaignErrors, TestSectionValue) {
  TinyCampaign t("section");
  replace_all(t.manifest, "test_section = \"open\"", "test_section = \"slotted\"");
  EXPECT_EQ(
      error_of(t),
      "campaign.toml: facility.test_section: must be \"closed\" or \"open\", found \"slotted\"");
}

TEST(ReadCampaignErrors, LinearMatrixShape) {
  TinyCampaign t("linear");
  replace_all(t.balance, "[0,0,0,0,0,1]]", "[0,0,0,0,1]]");
  EXPECT_EQ(error_of(t), "balance.toml: linear: must be 6 rows (6x6), each a row of 6 numbers");
}

TEST(ReadCampaignErrors, QuadraticMatrixShape) {
  TinyCampaign t("quadratic");
  t.balance += "quadratic = [[0,0,0],[0],[0],[0],[0],[0]]\n";
  EXPECT_EQ(error_of(t),
            "balance.toml: quadratic: must be 6 rows (6x21), each a row of 21 numbers");
}

TEST(ReadCampaignErrors, CapacityMustBePositive) {
  TinyCampaign t("capacity");
  replace_all(t.balance, "capacity = [400.0,", "capacity = [0.0,");
  EXPECT_EQ(error_of(t), "balance.toml: capacity: entry 1 must be > 0, found 0");
}

TEST(ReadCampaignErrors, SingularIterativeCalibration) {
  TinyCampaign t("singular");
  replace_all(t.balance, "form = \"direct\"", "form = \"iterative\"");
  replace_all(t.balance, "[0,0,0,0,0,1]]", "[0,0,0,0,0,0]]");
  EXPECT_EQ(error_of(t),
            "balance.toml: linear: is singular: an iterative calibration needs an "
            "invertible linear matrix");
}

TEST(ReadCampaignErrors, UnknownChannelInRunHeader) {
  TinyCampaign t("channel");
  replace_all(t.balance, "\"RM\"", "\"RM2\"");
  const std::string e = error_of(t);
  EXPECT_EQ(e,
            "runs/A_tare.csv:3: header lacks column(s) 'RM2' (needed: the standard columns and "
            "every balance channel)");
}

TEST(ReadCampaignErrors, MissingStandardColumn) {
  TinyCampaign t("column");
  t.runs["runs/A_1.csv"].header =
      "time_s,point,phase,alpha_deg,beta_deg,q_Pa,p_Pa,Temp,N1,N2,AF,S1,S2,RM";
  EXPECT_EQ(error_of(t),
            "runs/A_1.csv:3: header lacks column(s) 'T_K' (needed: the standard "
            "columns and every balance channel)");
}

TEST(ReadCampaignErrors, UnknownTareReference) {
  TinyCampaign t("taref");
  replace_all(t.manifest, "tare = \"A-tare\"", "tare = \"A-tare-2\"");
  EXPECT_EQ(error_of(t),
            "campaign.toml: run[1].tare: run 'A-1' references unknown tare run 'A-tare-2'");
}

TEST(ReadCampaignErrors, TareReferenceToWrongKind) {
  TinyCampaign t("tarekind");
  replace_all(t.manifest, "tare = \"A-tare\"", "tare = \"A-1\"");
  EXPECT_EQ(error_of(t),
            "campaign.toml: run[1].tare: run 'A-1' references run 'A-1', which is a "
            "wind run, not a tare");
}

TEST(ReadCampaignErrors, UnknownSupportReference) {
  TinyCampaign t("support");
  replace_all(t.manifest, "tare = \"A-tare\"", "tare = \"A-tare\"\nsupport = \"S-9\"");
  EXPECT_EQ(error_of(t),
            "campaign.toml: run[1].support: run 'A-1' references unknown support run 'S-9'");
}

TEST(ReadCampaignErrors, UnknownConfiguration) {
  TinyCampaign t("config");
  replace_all(t.manifest, "configuration = \"A\"\nkind = \"tare\"",
              "configuration = \"B\"\nkind = \"tare\"");
  EXPECT_EQ(
      error_of(t),
      "campaign.toml: run[0].configuration: run 'A-tare' references unknown configuration 'B'");
}

TEST(ReadCampaignErrors, WindRunWithoutAnyTare) {
  TinyCampaign t("notare");
  replace_all(t.manifest, "tare = \"A-tare\"\n", "");
  EXPECT_EQ(error_of(t),
            "campaign.toml: run[1].tare: wind run 'A-1' has no tare run and "
            "model.mass_kg and model.cg_from_bmc_m are not both given (analytic tare)");
}

TEST(ReadCampaignErrors, DuplicateRunId) {
  TinyCampaign t("duprun");
  replace_all(t.manifest, "id = \"A-1\"", "id = \"A-tare\"");
  EXPECT_EQ(error_of(t), "campaign.toml: run[1].id: run 'A-tare' is defined twice");
}

TEST(ReadCampaignErrors, MissingRunFile) {
  TinyCampaign t("nofile");
  replace_all(t.manifest, "runs/A_1.csv", "runs/A_9.csv");
  EXPECT_EQ(error_of(t), "campaign.toml: run[1].file: run 'A-1': file 'runs/A_9.csv' not found");
}

TEST(ReadCampaignErrors, BadConfigurationId) {
  TinyCampaign t("badid");
  replace_all(t.manifest, "id = \"A\"", "id = \"A B\"");
  EXPECT_EQ(error_of(t),
            "campaign.toml: configuration[0].id: 'A B' must be letters, digits, '-' and '_'");
}

// common/toml_read.hpp, the typed reads both TOML readers share.
TEST(TomlRead, NumbersStringsAndSizedArrays) {
  const toml::table t = toml::parse(R"(
i = 3
f = -2.5
b = true
s = "3"
inf = inf
xyz = [1, 2.5, "x"]
empty = []
)");
  EXPECT_EQ(toml_read::number(*t.get("i")), 3.0);
  EXPECT_EQ(toml_read::number(*t.get("f")), -2.5);
  EXPECT_FALSE(toml_read::number(*t.get("b")));                // a boolean is not a number
  EXPECT_FALSE(toml_read::number(*t.get("s")));                // nor is a numeric string
  EXPECT_TRUE(std::isinf(*toml_read::number(*t.get("inf"))));  // finiteness: the caller's
  EXPECT_EQ(toml_read::string(*t.get("s")), "3");
  EXPECT_FALSE(toml_read::string(*t.get("i")));
  EXPECT_EQ(toml_read::array_of_size(t.get("xyz"), 3), t.get("xyz")->as_array());
  EXPECT_EQ(toml_read::array_of_size(t.get("xyz"), 2), nullptr);
  EXPECT_EQ(toml_read::array_of_size(t.get("i"), 1), nullptr);
  EXPECT_EQ(toml_read::array_of_size(t.get("missing"), 0), nullptr);
  EXPECT_NE(toml_read::array_of_size(t.get("empty"), 0), nullptr);
}

TEST(ReadCampaignErrors, VectorWithAStringElement) {
  TinyCampaign t("vecstring");
  replace_all(t.manifest, "mrc_from_bmc_m = [0.0,", "mrc_from_bmc_m = [\"a\",");
  EXPECT_EQ(error_of(t),
            "campaign.toml: model.mrc_from_bmc_m: must be an array of 3 finite numbers");
}

}  // namespace
}  // namespace sitfly::campaign
