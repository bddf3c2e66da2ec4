// Kill safety: a sitfly command killed (SIGKILL) at a random moment never leaves a
// half-written output. Every output file is either absent or byte-identical to the same
// file of an uninterrupted run, and the temporaries of the killed process are gone once
// the next run writes its outputs.
//
// Kill times are drawn from a fixed-seed generator over the duration of an
// uninterrupted run, so the test is reproducible.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "common/csv_table.hpp"

extern char** environ;

namespace sitfly {
namespace {

namespace fs = std::filesystem;

std::string sitfly_exe() {
  const char* exe = std::getenv("SITFLY_EXE");
  return exe != nullptr ? exe : std::string(SITFLY_BINARY_DIR) + "/src/cli/sitfly";
}

/// Start `args` (args[0] is the program), return its pid.
pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const auto& a : args) {
    argv.push_back(const_cast<char*>(a.c_str()));
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(rc, 0) << "cannot start " << args[0];
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

/// The visible outputs under `dir` (not the dot-temporaries of a killed process), by
/// path relative to `dir`, with their bytes.
std::map<std::string, std::string> outputs(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) {
    return out;
  }
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename().string().front() == '.') {
      continue;
    }
    out[fs::relative(e.path(), dir).string()] = read_text_file(e.path());
  }
  return out;
}

/// Each output left by a killed run is one of the clean run's, byte for byte (a file cut
/// anywhere, even at a line end, differs). Returns how many there were.
std::size_t expect_whole_or_absent(const fs::path& dir,
                                   const std::map<std::string, std::string>& clean) {
  const auto left = outputs(dir);
  for (const auto& [name, bytes] : left) {
    const auto it = clean.find(name);
    if (it == clean.end()) {
      ADD_FAILURE() << name << ": not an output of the clean run";
      continue;
    }
    EXPECT_TRUE(bytes == it->second)
        << name << ": " << bytes.size() << " bytes, the clean run's " << it->second.size()
        << " bytes differ (a partial or different output)";
  }
  return left.size();
}

int count_temporaries(const fs::path& dir) {
  int n = 0;
  if (!fs::exists(dir)) {
    return 0;
  }
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename().string().find(".tmp-") != std::string::npos) {
      ++n;
    }
  }
  return n;
}

void kill_at_random_points(const std::vector<std::string>& command, const fs::path& out_dir,
                           int trials) {
  // An uninterrupted run: its duration and its outputs, the reference every killed run's
  // outputs are compared with (the outputs are deterministic: same inputs, same bytes).
  fs::remove_all(out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  const int clean_status = wait_for(spawn(command));
  const double full_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(clean_status) && WEXITSTATUS(clean_status) == 0)
      << command[1] << " failed on its own";
  const auto clean = outputs(out_dir);
  ASSERT_GT(clean.size(), 1U);

  std::mt19937_64 rng(20101213);
  int partial = 0;  // kills that left some but not all outputs
  for (int i = 0; i < trials; ++i) {
    fs::remove_all(out_dir);
    const double at_s = full_s * static_cast<double>(rng() % 1000) / 1000.0;
    const pid_t pid = spawn(command);
    std::this_thread::sleep_for(std::chrono::duration<double>(at_s));
    kill(pid, SIGKILL);
    wait_for(pid);
    SCOPED_TRACE("killed after " + std::to_string(at_s) + " s");
    const std::size_t left = expect_whole_or_absent(out_dir, clean);
    partial += left > 0 && left < clean.size() ? 1 : 0;
  }
  std::cout << command[1] << ": " << partial << " of " << trials
            << " kills left some but not all outputs\n";
  // The next uninterrupted run publishes everything, the same bytes, and leaves no
  // temporaries behind.
  const int again = wait_for(spawn(command));
  ASSERT_TRUE(WIFEXITED(again) && WEXITSTATUS(again) == 0);
  EXPECT_EQ(expect_whole_or_absent(out_dir, clean), clean.size());
  EXPECT_EQ(count_temporaries(out_dir), 0);
}

TEST(KillSafety, ReduceOutputsAreWholeOrAbsent) {
  // Paths of this process only: two suites running at once (several worktrees on one
  // machine) must not remove each other's outputs.
  const fs::path out =
      fs::temp_directory_path() / ("sitfly_kill_reduce-" + std::to_string(::getpid()));
  kill_at_random_points(
      {sitfly_exe(), "reduce", std::string(SITFLY_SOURCE_DIR) + "/tunnel_data/sitfly-2010", "-o",
       out.string()},
      out, 12);
  fs::remove_all(out);
}

TEST(KillSafety, PipelineOutputsAreWholeOrAbsent) {
  const fs::path work =
      fs::temp_directory_path() / ("sitfly_kill_pipeline-" + std::to_string(::getpid()));
  const fs::path out = work / "out";
  // A small Monte Carlo (every output file is still written; what is checked is their
  // publication, not their statistics): the default's 6000 draws with the body rate model
  // made the ten runs of this test take ~10 min.
  kill_at_random_points(
      {sitfly_exe(), "pipeline", std::string(SITFLY_SOURCE_DIR) + "/tunnel_data/sitfly-2010", "-o",
       out.string(), "--montecarlo", "40", "--sobol", "10", "--fit-draws", "20"},
      out, 8);
  fs::remove_all(work);
}

}  // namespace
}  // namespace sitfly
