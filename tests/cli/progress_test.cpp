// The progress reporter (cli/progress.hpp) serving several runs in turn, as `sitfly
// pipeline` gives one to every configuration's Monte Carlo: each run's time and rate are
// counted from its own start, not from the first run's.
#include "cli/progress.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace sitfly::cli {
namespace {

/// The "done in T s" times of the finished lines in `text`.
std::vector<double> done_times(const std::string& text) {
  std::vector<double> out;
  const std::regex re(R"(done in ([0-9.]+) s)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it) {
    out.push_back(std::stod((*it)[1].str()));
  }
  return out;
}

TEST(Progress, EachRunOfOneReporterIsTimedFromItsOwnStart) {
  ::setenv("SITFLY_PROGRESS_DELAY_S", "0", 1);
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  {
    const auto progress = progress_reporter("monte carlo", false);
    // Run 1: 0.6 s. Then 0.6 s of other work. Run 2 (announced by (0, total), as the
    // pipeline does) and run 3 (not announced: it follows a finished run) take ~0 s.
    progress(0, 2);
    progress(1, 2);
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    progress(2, 2);
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    progress(0, 3);
    for (long i = 1; i <= 3; ++i) {
      progress(i, 3);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    progress(1, 1);
  }
  std::cerr.rdbuf(old);
  const std::vector<double> t = done_times(captured.str());
  ASSERT_EQ(t.size(), 3U) << captured.str();
  EXPECT_GE(t[0], 0.55) << captured.str();
  // Counted from the first run's start these would be >= 1.2 s and >= 1.8 s.
  EXPECT_LT(t[1], 0.3) << captured.str();
  EXPECT_LT(t[2], 0.3) << captured.str();
  EXPECT_NE(captured.str().find("monte carlo: 3/3 done in"), std::string::npos);
  EXPECT_EQ(progress_reporter("x", true), nullptr);
}

}  // namespace
}  // namespace sitfly::cli
