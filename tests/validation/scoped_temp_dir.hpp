// A fresh directory under the system temporary directory, unique to this process and
// this object (pid + a per-process counter + a clock reading), removed on destruction.
// Two runs of the same test suite at once (the normal and the sanitizer build, or ctest
// -j) never share it. Used by tests/validation, tests/export and tests/pipeline.
#pragma once

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <system_error>

namespace sitfly::test_support {

class ScopedTempDir {
 public:
  explicit ScopedTempDir(const std::string& tag) {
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
  std::filesystem::path path_;
};

}  // namespace sitfly::test_support
