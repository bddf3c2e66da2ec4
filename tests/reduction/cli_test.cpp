// `sitfly reduce` through the binary (SITFLY_EXE, set by ctest): exit status, stderr
// summary, outputs present; fatal input gives one line naming the file and status 1.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <algorithm>
#include <cstdlib>
#include <map>

#include "../campaign/tiny_campaign.hpp"
#include "common/csv_table.hpp"
#include "common/json.hpp"

namespace sitfly::reduction {
namespace {

using sitfly::testing::replace_all;
using sitfly::testing::TinyCampaign;

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

CliRun run_reduce(const TinyCampaign& t) {
  const char* exe = std::getenv("SITFLY_EXE");
  CliRun r;
  const auto out = t.dir / "stdout.txt";
  const auto err = t.dir / "stderr.txt";
  const std::string cmd =
      fmt::format("'{}' reduce '{}' -o '{}' > '{}' 2> '{}'", exe, t.dir.string(),
                  (t.dir / "out").string(), out.string(), err.string());
  const int rc = std::system(cmd.c_str());
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_text_file(out);
  r.err = read_text_file(err);
  return r;
}

class ReduceCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // Unset means the suite runs outside ctest: fail, never pass by skipping.
    ASSERT_NE(std::getenv("SITFLY_EXE"), nullptr) << "SITFLY_EXE not set (run under ctest)";
  }
};

TEST_F(ReduceCli, ReducesAndSummarisesRejections) {
  TinyCampaign t("cli-ok");
  t.runs["runs/A_1.csv"].points.push_back({3, "data", 0, 0, 2.0, {}, 4});
  t.write();
  const CliRun r = run_reduce(t);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2 points reduced from 2 of 2 runs"), std::string::npos) << r.out;
  // The point without wind is a rejection (a point dropped). Neither run of the tiny
  // campaign closes with a zero point: two no_end_zero, notices (both runs reduced).
  EXPECT_NE(r.err.find("sitfly reduce: rejections: 1 wind_off\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sitfly reduce: notices: 2 no_end_zero\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("runs/A_1.csv:16 [A-1/3]: mean q 2 Pa"), std::string::npos) << r.err;
  EXPECT_EQ(read_csv_file(t.dir / "out" / "coefficients.csv").rows.size(), 2U);
  const Json log = parse_json(read_text_file(t.dir / "out" / "reduction.json"), "reduction.json");
  EXPECT_EQ(log["rejections_by_rule"], Json({{"wind_off", 1}}));
  EXPECT_EQ(log["notices_by_rule"], Json({{"no_end_zero", 2}}));
  EXPECT_EQ(log["counts"]["points_rejected"], 1);  // a rejection count is of points dropped
  std::map<std::string, std::string> kind_of;
  for (const Json& d : log["diagnostics"]) {
    kind_of[d["rule"].get<std::string>()] = d["kind"].get<std::string>();
  }
  EXPECT_EQ(kind_of["wind_off"], "rejection");
  EXPECT_EQ(kind_of["no_end_zero"], "notice");
}

TEST_F(ReduceCli, RunWithoutAnEndZeroIsNamedOnStderr) {
  TinyCampaign t("cli-endzero");
  // A-1 closes with a zero point (its drift is corrected); A-tare does not.
  t.runs["runs/A_1.csv"].points.push_back({3, "zero", 0, 0, 0, {}, 4});
  t.write();
  const CliRun r = run_reduce(t);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("runs/A_tare.csv:27: the run does not end with a zero point (last zero at "
                       "line 4, data up to line 27): the zero drift after it is not corrected "
                       "(no_end_zero)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("runs/A_1.csv:"), std::string::npos) << r.err;  // it has its end zero
  // The result on stdout, the diagnostics on stderr.
  EXPECT_NE(r.out.find("sitfly reduce: campaign 'tiny': 2 points reduced"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.err.find("points reduced"), std::string::npos) << r.err;
  const std::string log = read_text_file(t.dir / "out" / "reduction.json");
  EXPECT_NE(log.find("\"rule\": \"no_end_zero\""), std::string::npos);
}

void expect_fatal(const CliRun& r, const std::string& message) {
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "sitfly reduce: " + message + "\n");
}

TEST_F(ReduceCli, NoManifest) {
  TinyCampaign t("cli-nomanifest");
  t.write();
  std::filesystem::remove(t.dir / "campaign.toml");
  const CliRun r = run_reduce(t);
  expect_fatal(r, (t.dir / "campaign.toml").string() +
                      ": no manifest (campaign.toml) in the campaign directory");
  EXPECT_FALSE(std::filesystem::exists(t.dir / "out" / "coefficients.csv"));
}

TEST_F(ReduceCli, MalformedToml) {
  TinyCampaign t("cli-toml");
  replace_all(t.manifest, "name = \"tiny\"", "name = tiny");
  t.write();
  const CliRun r = run_reduce(t);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("sitfly reduce: campaign.toml:2:", 0), 0U) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

TEST_F(ReduceCli, UnknownTareReference) {
  TinyCampaign t("cli-tare");
  replace_all(t.manifest, "tare = \"A-tare\"", "tare = \"nope\"");
  t.write();
  expect_fatal(run_reduce(t),
               "campaign.toml: run[1].tare: run 'A-1' references unknown tare run 'nope'");
}

TEST_F(ReduceCli, MissingColumn) {
  TinyCampaign t("cli-column");
  t.runs["runs/A_1.csv"].header =
      "time_s,point,phase,alpha_deg,beta_deg,q_Pa,p_Pa,T_K,N1,N2,AF,S1,RM";
  t.write();
  expect_fatal(run_reduce(t),
               "runs/A_1.csv:3: header lacks column(s) 'S2' (needed: the standard "
               "columns and every balance channel)");
}

}  // namespace
}  // namespace sitfly::reduction
