#include "campaign/run_reader.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

namespace sitfly::campaign {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

constexpr std::size_t kMaxFields = 256;
constexpr std::size_t kInitialBuffer = std::size_t{1} << 20;

// Split on commas into `fields` (at most kMaxFields); returns the number of fields.
std::size_t split(std::string_view line, std::array<std::string_view, kMaxFields>& fields) {
  std::size_t n = 0;
  const char* p = line.data();
  const char* const end = p + line.size();
  while (true) {
    const auto* comma =
        static_cast<const char*>(std::memchr(p, ',', static_cast<std::size_t>(end - p)));
    const char* stop = comma != nullptr ? comma : end;
    if (n == kMaxFields) {
      return kMaxFields + 1;
    }
    fields[n++] = std::string_view(p, static_cast<std::size_t>(stop - p));
    if (comma == nullptr) {
      return n;
    }
    p = comma + 1;
  }
}

enum class NumberStatus { kOk, kNonNumeric, kNotFinite };

NumberStatus parse_number(std::string_view text, double& value) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
  }
  if (text.empty()) {
    return NumberStatus::kNonNumeric;
  }
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, value);
  if (r.ec == std::errc::result_out_of_range) {
    return NumberStatus::kNotFinite;
  }
  if (r.ec != std::errc{} || r.ptr != end) {
    return NumberStatus::kNonNumeric;
  }
  return std::isfinite(value) ? NumberStatus::kOk : NumberStatus::kNotFinite;
}

}  // namespace

std::vector<std::string> locate_columns(const std::vector<std::string>& header,
                                        const std::array<std::string, 6>& channels,
                                        RunColumns& columns) {
  std::vector<std::string> missing;
  auto find = [&](std::string_view name, std::size_t& index) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) {
        index = i;
        return;
      }
    }
    missing.emplace_back(name);
  };
  columns.field_count = header.size();
  find("time_s", columns.time);
  find("point", columns.point);
  find("phase", columns.phase);
  find("alpha_deg", columns.alpha);
  find("beta_deg", columns.beta);
  find("q_Pa", columns.q);
  find("p_Pa", columns.p);
  find("T_K", columns.T);
  for (std::size_t c = 0; c < 6; ++c) {
    find(channels[c], columns.channel[c]);
    columns.channel_name[c] = channels[c];
  }
  return missing;
}

LineStatus parse_run_line(std::string_view line, const RunColumns& columns, PhaseFilter filter,
                          RunSample& sample, std::string& rule, std::string& message) {
  std::array<std::string_view, kMaxFields> fields;
  const std::size_t n = split(line, fields);
  if (n != columns.field_count) {
    if (filter == PhaseFilter::kZeroOnly) {
      return LineStatus::kSkipped;
    }
    rule = "field_count";
    message =
        fmt::format("line has {} fields, the header has {}",
                    n > kMaxFields ? fmt::format("more than {}", kMaxFields) : std::to_string(n),
                    columns.field_count);
    return LineStatus::kRejected;
  }
  const std::string_view phase = trim(fields[columns.phase]);
  if (phase == "zero") {
    sample.phase = Phase::kZero;
  } else if (phase == "data") {
    sample.phase = Phase::kData;
  } else {
    if (filter == PhaseFilter::kZeroOnly) {
      return LineStatus::kSkipped;
    }
    rule = "bad_phase";
    message = fmt::format("phase '{}' is neither 'zero' nor 'data'", phase);
    return LineStatus::kRejected;
  }
  if ((filter == PhaseFilter::kZeroOnly && sample.phase != Phase::kZero) ||
      (filter == PhaseFilter::kDataOnly && sample.phase != Phase::kData)) {
    return LineStatus::kOtherPhase;
  }

  auto number = [&](std::size_t index, std::string_view name, double& value) {
    const NumberStatus st = parse_number(fields[index], value);
    if (st == NumberStatus::kOk) {
      return true;
    }
    if (st == NumberStatus::kNonNumeric) {
      rule = "non_numeric";
      message = fmt::format("column '{}': '{}' is not a number", name, trim(fields[index]));
    } else {
      rule = "not_finite";
      message = fmt::format("column '{}': '{}' is not a finite number (NaN or infinite)", name,
                            trim(fields[index]));
    }
    return false;
  };

  if (!number(columns.time, "time_s", sample.time_s)) {
    return LineStatus::kRejected;
  }
  {
    std::string_view text = trim(fields[columns.point]);
    if (!text.empty() && text.front() == '+') {
      text.remove_prefix(1);
    }
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, sample.point);
    if (text.empty() || r.ec != std::errc{} || r.ptr != end) {
      rule = "non_numeric";
      message = fmt::format("column 'point': '{}' is not an integer", trim(fields[columns.point]));
      return LineStatus::kRejected;
    }
  }
  if (!number(columns.alpha, "alpha_deg", sample.alpha_deg) ||
      !number(columns.beta, "beta_deg", sample.beta_deg) ||
      !number(columns.q, "q_Pa", sample.q_Pa) || !number(columns.p, "p_Pa", sample.p_Pa) ||
      !number(columns.T, "T_K", sample.T_K)) {
    return LineStatus::kRejected;
  }
  for (std::size_t c = 0; c < 6; ++c) {
    if (!number(columns.channel[c], columns.channel_name[c], sample.raw[c])) {
      return LineStatus::kRejected;
    }
  }
  return LineStatus::kSample;
}

RunFileReader::RunFileReader(const std::filesystem::path& path, std::string display_name,
                             const std::array<std::string, 6>& channels)
    : file_(std::fopen(path.c_str(), "rb")),
      name_(std::move(display_name)),
      buffer_(kInitialBuffer) {
  if (!file_) {
    throw Error(fmt::format("{}: cannot open run file ({})", name_, std::strerror(errno)));
  }
  std::string_view line;
  while (read_line(line)) {
    const std::string_view t = trim(line);
    if (t.empty()) {
      continue;
    }
    if (t.front() == '#') {
      std::string_view body = trim(t.substr(1));
      const auto colon = body.find(':');
      if (colon == std::string_view::npos) {
        metadata_.emplace_back(std::string(body), std::string());
      } else {
        metadata_.emplace_back(std::string(trim(body.substr(0, colon))),
                               std::string(trim(body.substr(colon + 1))));
      }
      continue;
    }
    has_header_ = true;
    std::array<std::string_view, kMaxFields> fields;
    const std::size_t n = split(t, fields);
    if (n > kMaxFields) {
      throw Error(
          fmt::format("{}:{}: header has more than {} columns", name_, line_number_, kMaxFields));
    }
    for (std::size_t i = 0; i < n; ++i) {
      header_.emplace_back(trim(fields[i]));
    }
    break;
  }
  if (has_header_) {
    const auto missing = locate_columns(header_, channels, columns_);
    if (!missing.empty()) {
      throw Error(
          fmt::format("{}:{}: header lacks column(s) '{}' (needed: the standard columns "
                      "and every balance channel)",
                      name_, line_number_, fmt::join(missing, "', '")));
    }
  }
}

bool RunFileReader::read_line(std::string_view& line) {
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
      ++line_number_;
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
      ++line_number_;
      return true;
    }
    // Move the partial line to the front, grow when a single line fills the buffer.
    if (begin_ > 0) {
      std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
      end_ -= begin_;
      begin_ = 0;
    }
    if (end_ == buffer_.size()) {
      buffer_.resize(buffer_.size() * 2);
    }
    const std::size_t got =
        std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_.get());
    if (got == 0) {
      if (std::ferror(file_.get()) != 0) {
        throw Error(fmt::format("{}:{}: read error", name_, line_number_ + 1));
      }
      eof_ = true;
    }
    end_ += got;
  }
}

RunFileReader::Status RunFileReader::next(RunSample& sample, Diagnostic& diagnostic,
                                          PhaseFilter filter) {
  if (!has_header_) {
    return kEnd;
  }
  std::string_view line;
  while (read_line(line)) {
    if (line.empty() || trim(line).empty()) {
      continue;
    }
    const LineStatus st = parse_run_line(line, columns_, filter, sample, rule_, message_);
    if (st == LineStatus::kSkipped) {
      continue;
    }
    if (st == LineStatus::kOtherPhase) {
      ++other_phase_;
      continue;
    }
    sample.line = line_number_;
    if (st == LineStatus::kSample) {
      return kSample;
    }
    diagnostic = Diagnostic{name_, line_number_, "", rule_, message_};
    return kRejected;
  }
  return kEnd;
}

}  // namespace sitfly::campaign
