// The bundled campaign in a facility's own forms (tunnel_data/sitfly-2010-export: a
// semicolon-separated, decimal-comma export with a units line, clock times crossing
// midnight, p in hPa and T in deg C; tunnel_data/sitfly-2010-lvm: LabVIEW measurement
// files, one segment per point), each described by a [[layout]] in its campaign.toml:
// they are what `sitfly synth --layout` writes, and they reduce to the coefficients and
// uncertainties of the run-file form, byte for byte.
#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "campaign/campaign.hpp"
#include "common/csv_table.hpp"
#include "reduction/reduce.hpp"
#include "reduction/writer.hpp"
#include "synth/synth.hpp"

namespace sitfly::synth {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = SITFLY_SOURCE_DIR;

void expect_up_to_date(FileForm form, const std::string& directory, const std::string& flag) {
  const Spec spec = read_spec(kSource / "tunnel_data/sitfly-2010.synth.toml");
  const Result r = synthesize(spec, {spec.seed, form});
  for (const auto& f : r.files) {
    const fs::path committed = kSource / "tunnel_data" / directory / f.path;
    ASSERT_TRUE(fs::exists(committed)) << committed;
    EXPECT_TRUE(read_text_file(committed) == f.content)
        << f.path << " differs: regenerate with sitfly synth tunnel_data/sitfly-2010.synth.toml "
        << "-o tunnel_data/" << directory << " --layout " << flag;
  }
}

TEST(SynthLayouts, BundledExportCampaignIsUpToDateWithItsSpec) {
  expect_up_to_date(FileForm::kExport, "sitfly-2010-export", "export");
}

TEST(SynthLayouts, BundledLvmCampaignIsUpToDateWithItsSpec) {
  expect_up_to_date(FileForm::kLvm, "sitfly-2010-lvm", "lvm");
}

std::string reduced(const std::string& directory) {
  const auto c = campaign::read_campaign(kSource / "tunnel_data" / directory);
  const reduction::Result r = reduction::reduce_campaign(c);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.diagnostics.empty()) << directory;
  EXPECT_EQ(r.points.size(), 60U) << directory;
  return reduction::coefficients_csv(r);
}

TEST(SynthLayouts, RunFilesExportAndLvmReduceToIdenticalCoefficientsAndUncertainties) {
  const std::string run_files = reduced("sitfly-2010");
  const auto export_form = campaign::read_campaign(kSource / "tunnel_data/sitfly-2010-export");
  ASSERT_EQ(export_form.layouts.size(), 1U);
  EXPECT_EQ(export_form.layouts[0].delimiter, campaign::Delimiter::kSemicolon);
  EXPECT_EQ(export_form.layouts[0].decimal, ',');
  EXPECT_TRUE(export_form.layouts[0].columns[campaign::kTimeQ]->clock);
  EXPECT_TRUE(reduced("sitfly-2010-export") == run_files);
  EXPECT_TRUE(reduced("sitfly-2010-lvm") == run_files);
}

TEST(SynthLayouts, UnknownLayoutIsFatalAndWritesNothing) {
  const char* exe = std::getenv("SITFLY_EXE");
  ASSERT_NE(exe, nullptr) << "SITFLY_EXE not set (run under ctest)";
  const fs::path out = fs::path(SITFLY_BINARY_DIR) / "test-synth" / "layout-unknown";
  fs::remove_all(out);
  const fs::path err = fs::path(SITFLY_BINARY_DIR) / "test-synth" / "layout-unknown.err";
  const std::string cmd = fmt::format("'{}' synth '{}' -o '{}' --layout csv 2> '{}'", exe,
                                      (kSource / "tunnel_data/sitfly-2010.synth.toml").string(),
                                      out.string(), err.string());
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WEXITSTATUS(status) == 1) << status;
  EXPECT_EQ(read_text_file(err), "sitfly synth: --layout: unknown 'csv' (export, lvm)\n");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace sitfly::synth
