// The Monte Carlo draws of the paper's case flown today against the same draws recorded
// from the body model as it was summed strip by strip (tests/data/montecarlo-reference):
// the closed-form body loads, the increment over the measured attitude and the set-up
// reused between draws change no output of any draw by more than 1e-6 relative
// (docs/validation.md, "Speed").
#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "../cli/cli_run.hpp"
#include "common/csv_table.hpp"

namespace sitfly::uncertainty {
namespace {

using cli_test::run_sitfly;
using cli_test::TempDir;

TEST(MonteCarloReference, EveryDrawOfTheBodyModelIsTheRecordedOneTo1e6) {
  const TempDir dir("mc-reference");
  const auto out = dir / "out";
  const cli_test::Run r = run_sitfly(
      {"validate", "--model",
       (cli_test::source_dir() / "tests" / "data" / "montecarlo-reference" / "A.json").string(),
       "--pose-dir", (cli_test::source_dir() / "data" / "poses").string(), "--montecarlo", "300",
       "--threads", "2", "--quiet", "-o", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const CsvTable got = parse_csv(cli_test::read_all(out / "montecarlo.csv"), "montecarlo.csv");
  const CsvTable want = read_csv_file(cli_test::source_dir() / "tests" / "data" /
                                      "montecarlo-reference" / "A-300-draws.csv");
  ASSERT_EQ(got.header, want.header);
  ASSERT_EQ(got.rows.size(), 300U);
  ASSERT_EQ(got.rows.size(), want.rows.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < want.rows.size(); ++i) {
    for (std::size_t c = 0; c < want.header.size(); ++c) {
      const std::string& name = want.header[c];
      const std::string& a = got.rows[i].fields[c];
      const std::string& b = want.rows[i].fields[c];
      if (name == "draw" || name == "seed" || name == "ok") {
        EXPECT_EQ(a, b) << "draw " << i << " " << name;
        continue;
      }
      const double x = std::stod(a), y = std::stod(b);
      const double rel = std::abs(x - y) / std::abs(y);
      worst = std::max(worst, rel);
      EXPECT_LE(rel, 1e-6) << "draw " << i << " " << name << ": " << a << " vs " << b;
    }
  }
  RecordProperty("largest_relative_difference", std::to_string(worst));
  std::cout << "largest relative difference over 300 draws: " << worst << "\n";
}

}  // namespace
}  // namespace sitfly::uncertainty
