// A run file cut mid-write (the acquisition stopped): the campaign still reduces, the
// complete points of that run are kept, and the cut line is reported with its file and
// line number in reduction.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/csv_table.hpp"
#include "common/json.hpp"

namespace sitfly {
namespace {

namespace fs = std::filesystem;

TEST(TruncatedRun, CompletePointsReduceAndTheCutIsReported) {
  const fs::path work = fs::temp_directory_path() / "sitfly_truncated_run";
  fs::remove_all(work);
  fs::create_directories(work);
  fs::copy(fs::path(SITFLY_SOURCE_DIR) / "tunnel_data" / "sitfly-2010", work / "campaign",
           fs::copy_options::recursive);
  const fs::path run = work / "campaign" / "runs" / "A_1.csv";
  const std::string text = read_text_file(run);
  // Cut two thirds in, in the middle of a line.
  std::size_t cut = text.size() * 2 / 3;
  while (text[cut] == '\n' || text[cut - 1] == '\n') {
    ++cut;
  }
  fs::resize_file(run, cut);
  const long cut_line =
      1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(cut), '\n'));

  const char* exe = std::getenv("SITFLY_EXE");
  ASSERT_NE(exe, nullptr);
  const std::string command = std::string(exe) + " reduce " + (work / "campaign").string() +
                              " -o " + (work / "out").string() + " 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);

  const CsvTable table = read_csv_file(work / "out" / "coefficients.csv");
  const std::size_t run_col = table.require_column("run");
  int a1_points = 0;
  for (const auto& row : table.rows) {
    a1_points += row.fields[run_col] == "A-1" ? 1 : 0;
  }
  EXPECT_GT(a1_points, 5);   // the points before the cut
  EXPECT_LT(a1_points, 15);  // but not the whole sweep of 15

  const Json log = Json::parse(read_text_file(work / "out" / "reduction.json"));
  bool reported = false;
  for (const auto& d : log.at("diagnostics")) {
    if (d.at("file").get<std::string>() == "runs/A_1.csv" && d.at("line").get<long>() == cut_line) {
      reported = true;
    }
  }
  EXPECT_TRUE(reported) << "no diagnostic for runs/A_1.csv:" << cut_line;
  fs::remove_all(work);
}

}  // namespace
}  // namespace sitfly
