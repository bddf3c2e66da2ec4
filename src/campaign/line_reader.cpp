// The buffered line source: line_reader.hpp.
#include "campaign/line_reader.hpp"

#include <cerrno>

#include <fmt/format.h>

#include "common/error.hpp"

namespace sitfly::campaign {
namespace {
constexpr std::size_t kInitialBuffer = std::size_t{1} << 20;
}  // namespace

LineReader::LineReader(const std::filesystem::path& path, std::string display_name,
                       bool hash_content)
    : file_(std::fopen(path.c_str(), "rb")),
      name_(std::move(display_name)),
      buffer_(kInitialBuffer) {
  if (hash_content) {
    hash_.emplace();
  }
  if (!file_) {
    throw Error(fmt::format("{}: cannot open run file ({})", name_, std::strerror(errno)));
  }
  std::setvbuf(file_.get(), nullptr, _IONBF, 0);  // read straight into buffer_, no stdio copy
}

bool LineReader::refill() {
  // Move the partial line to the front, grow when a single line fills the buffer.
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buffer_.size()) {
    buffer_.resize(buffer_.size() * 2);
  }
  const std::size_t got = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_.get());
  if (got == 0) {
    if (std::ferror(file_.get()) != 0) {
      throw Error(fmt::format("{}:{}: read error", name_, number_ + 1));
    }
    return false;
  }
  if (hash_) {
    hash_->update(buffer_.data() + end_, got);
  }
  end_ += got;
  return true;
}

const std::optional<std::string>& LineReader::content_sha256() {
  if (hash_ && !digest_ && eof_ && begin_ == end_) {
    digest_ = hash_->hex_digest();
  }
  return digest_;
}

}  // namespace sitfly::campaign
