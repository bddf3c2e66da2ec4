// The buffered line source of the campaign's file readers (run files, run_reader.hpp;
// a facility's own files, layout_reader.hpp): one 1 MiB buffer (grown only for a longer
// line), lines handed out as views with their 1-based numbers, '\r\n' and '\n' ends, a
// final line without a line end marked (a write that was cut), and, on request, the
// SHA-256 of every byte read (the provenance digest of exactly what was parsed).
//
// Usage:
//   LineReader lines(path, "runs/A_1.csv", /*hash=*/false);
//   std::string_view line;
//   while (lines.read(line)) { ... lines.number() ... lines.unterminated() ... }
#pragma once

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/sha256.hpp"

namespace sitfly::campaign {

class LineReader {
 public:
  /// Opens `path`; throws sitfly::Error "<display>: cannot open run file (...)".
  LineReader(const std::filesystem::path& path, std::string display_name, bool hash_content);

  /// The next line without its line end; false at the end of the file. After the
  /// byte after the line is its line end (or the buffer's end for the last line):
  /// the fast scanners may read it as a sentinel.
  bool read(std::string_view& line);
  /// 1-based number of the line read last.
  long number() const { return number_; }
  /// The line read last ended at the end of the file without a line end.
  bool unterminated() const { return unterminated_; }
  /// SHA-256 (lower-case hex) of the whole file once read() has returned false, with
  /// hashing; nullopt before that or without hashing.
  const std::optional<std::string>& content_sha256();
  const std::string& name() const { return name_; }

 private:
  bool refill();

  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::string name_;
  std::vector<char> buffer_;
  std::optional<Sha256> hash_;
  std::optional<std::string> digest_;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  bool eof_ = false;
  bool unterminated_ = false;
  long number_ = 0;
};

// Defined here so that the readers' line loops inline it.
inline bool LineReader::read(std::string_view& line) {
  while (true) {
    const char* start = buffer_.data() + begin_;
    const auto* nl = static_cast<const char*>(std::memchr(start, '\n', end_ - begin_));
    if (nl != nullptr) {
      std::size_t len = static_cast<std::size_t>(nl - start);
      if (len > 0 && start[len - 1] == '\r') {
        --len;
      }
      line = std::string_view(start, len);
      begin_ += static_cast<std::size_t>(nl - start) + 1;
      ++number_;
      return true;
    }
    if (eof_) {
      if (begin_ == end_) {
        return false;
      }
      std::size_t len = end_ - begin_;
      if (start[len - 1] == '\r') {
        --len;
      }
      line = std::string_view(start, len);
      begin_ = end_;
      ++number_;
      unterminated_ = true;
      return true;
    }
    if (!refill()) {
      eof_ = true;
    }
  }
}

}  // namespace sitfly::campaign
