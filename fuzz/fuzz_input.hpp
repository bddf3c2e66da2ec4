// Helpers for the fuzz targets: the readers under test take file paths, so each input is
// written to an in-memory file (memfd) and handed over by its /proc path. Only
// sitfly::Error may escape a reader: any other exception is a bug and aborts the run.
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "common/error.hpp"

namespace sitfly::fuzz {

/// An anonymous in-memory file holding the fuzz input.
class MemoryFile {
 public:
  MemoryFile(const std::uint8_t* data, std::size_t size) : fd_(::memfd_create("fuzz", 0)) {
    std::size_t written = 0;
    while (fd_ >= 0 && written < size) {
      const ssize_t n = ::write(fd_, data + written, size - written);
      if (n <= 0) {
        break;
      }
      written += static_cast<std::size_t>(n);
    }
  }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  ~MemoryFile() {
    if (fd_ >= 0) {
      ::close(fd_);
    }
  }
  std::filesystem::path path() const { return "/proc/self/fd/" + std::to_string(fd_); }

 private:
  int fd_;
};

/// Run `body`; sitfly::Error is the readers' documented failure, anything else aborts.
template <typename F>
void expect_only_sitfly_errors(F&& body) {
  try {
    body();
  } catch (const sitfly::Error&) {
    // a clear, one-line rejection: fine
  } catch (const std::exception& e) {
    std::cerr << "fuzz: reader let a foreign exception escape: " << e.what() << "\n";
    std::abort();
  }
}

}  // namespace sitfly::fuzz
