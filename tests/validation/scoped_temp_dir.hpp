// A fresh directory under the system temporary directory, unique to this process and
// this object (pid + a per-process counter + a clock reading), removed on destruction.
// Two runs of the same test suite at once (the normal and the sanitizer build, or ctest
// -j) never share it. A run that crashed cannot remove its directory; the next one with
// the same tag removes those whose process no longer exists. Used by tests/validation,
// tests/export and tests/pipeline.
#pragma once

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <system_error>

namespace sitfly::test_support {

class ScopedTempDir {
 public:
  explicit ScopedTempDir(const std::string& tag) {
    remove_stale(tag);
    static std::atomic<int> counter{0};
    const auto ticks = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = std::filesystem::temp_directory_path() /
            ("sitfly-" + tag + "-" + std::to_string(static_cast<long>(::getpid())) + "-" +
             std::to_string(counter++) + "-" + std::to_string(static_cast<long long>(ticks)));
    std::filesystem::create_directories(path_);
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;
  ~ScopedTempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  /// Remove "sitfly-<tag>-<pid>-..." left by processes that no longer exist.
  static void remove_stale(const std::string& tag) {
    const std::string prefix = "sitfly-" + tag + "-";
    std::error_code ec;
    for (const auto& e :
         std::filesystem::directory_iterator(std::filesystem::temp_directory_path(), ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind(prefix, 0) != 0) {
        continue;
      }
      const std::string rest = name.substr(prefix.size());
      const auto dash = rest.find('-');
      if (dash == std::string::npos || dash == 0 || rest.find_first_not_of("0123456789") != dash) {
        continue;
      }
      const auto pid = static_cast<pid_t>(std::stol(rest.substr(0, dash)));
      if (::kill(pid, 0) != 0 && errno == ESRCH) {
        std::error_code ignored;
        std::filesystem::remove_all(e.path(), ignored);
      }
    }
  }

  std::filesystem::path path_;
};

}  // namespace sitfly::test_support
