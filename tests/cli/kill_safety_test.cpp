// Kill safety: a sitfly command killed (SIGKILL) at a random moment never leaves a
// half-written output. Every output file is either absent or complete and valid, and
// the temporaries of the killed process are gone once the next run writes its outputs.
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
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "common/csv_table.hpp"
#include "common/error.hpp"
#include "common/json.hpp"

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

/// Each visible output is complete: CSV files parse with a rectangular table, JSON
/// files parse. Returns the number of visible files.
int check_outputs_whole(const fs::path& dir) {
  int visible = 0;
  if (!fs::exists(dir)) {
    return 0;
  }
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) {
      continue;
    }
    const std::string name = e.path().filename().string();
    if (name.front() == '.') {
      continue;  // a temporary of the killed process: not an output
    }
    ++visible;
    const std::string text = read_text_file(e.path());
    EXPECT_FALSE(text.empty()) << e.path();
    EXPECT_EQ(text.back(), '\n') << e.path() << " does not end with a newline";
    if (e.path().extension() == ".csv") {
      EXPECT_NO_THROW((void)parse_csv(text, e.path().string())) << e.path();
    } else if (e.path().extension() == ".json") {
      EXPECT_TRUE(Json::accept(text)) << e.path() << " is not valid JSON";
    }
  }
  return visible;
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
  // Duration of an uninterrupted run.
  fs::remove_all(out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  const int clean = wait_for(spawn(command));
  const double full_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(clean) && WEXITSTATUS(clean) == 0) << command[1] << " failed on its own";
  const int complete_files = check_outputs_whole(out_dir);
  ASSERT_GT(complete_files, 0);

  std::mt19937_64 rng(20101213);
  for (int i = 0; i < trials; ++i) {
    fs::remove_all(out_dir);
    const double at_s = full_s * static_cast<double>(rng() % 1000) / 1000.0;
    const pid_t pid = spawn(command);
    std::this_thread::sleep_for(std::chrono::duration<double>(at_s));
    kill(pid, SIGKILL);
    wait_for(pid);
    SCOPED_TRACE("killed after " + std::to_string(at_s) + " s");
    check_outputs_whole(out_dir);
  }
  // The next uninterrupted run publishes everything and leaves no temporaries behind.
  const int again = wait_for(spawn(command));
  ASSERT_TRUE(WIFEXITED(again) && WEXITSTATUS(again) == 0);
  EXPECT_EQ(check_outputs_whole(out_dir), complete_files);
  EXPECT_EQ(count_temporaries(out_dir), 0);
}

TEST(KillSafety, ReduceOutputsAreWholeOrAbsent) {
  const fs::path out = fs::temp_directory_path() / "sitfly_kill_reduce";
  kill_at_random_points(
      {sitfly_exe(), "reduce", std::string(SITFLY_SOURCE_DIR) + "/tunnel_data/sitfly-2010", "-o",
       out.string()},
      out, 12);
  fs::remove_all(out);
}

TEST(KillSafety, PipelineOutputsAreWholeOrAbsent) {
  const fs::path work = fs::temp_directory_path() / "sitfly_kill_pipeline";
  const fs::path out = work / "out";
  kill_at_random_points(
      {sitfly_exe(), "pipeline", std::string(SITFLY_SOURCE_DIR) + "/tunnel_data/sitfly-2010", "-o",
       out.string()},
      out, 8);
  fs::remove_all(work);
}

}  // namespace
}  // namespace sitfly
