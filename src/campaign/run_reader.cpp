#include "campaign/run_reader.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>

#include "common/text.hpp"

namespace sitfly::campaign {
namespace {

constexpr std::size_t kMaxFields = 256;
constexpr std::size_t kInitialBuffer = std::size_t{1} << 20;

// The comma-separated fields of one line, as offsets (no per-call initialisation of a
// big array: only the entries written are read). A plain byte loop: fields are short, so
// this beats a memchr call per field.
struct Fields {
  std::size_t count = 0;  // kMaxFields + 1 when there are more fields than that
  const char* base = nullptr;
  std::array<std::uint32_t, kMaxFields + 1>
      start;  // start[i]: offset of field i; start[count]: len + 1

  explicit Fields(std::string_view line) : base(line.data()) {
    start[0] = 0;
    std::size_t n = 0;
    const auto len = static_cast<std::uint32_t>(line.size());
    for (std::uint32_t i = 0; i < len; ++i) {
      if (base[i] == ',') {
        if (n == kMaxFields - 1) {
          count = kMaxFields + 1;
          return;
        }
        start[++n] = i + 1;
      }
    }
    start[++n] = len + 1;
    count = n;
  }
  std::string_view operator[](std::size_t i) const {
    return {base + start[i], static_cast<std::size_t>(start[i + 1] - 1 - start[i])};
  }
};

// The text of field `index` without splitting the whole line (empty view past the end).
std::string_view field_at(std::string_view line, std::size_t index) {
  const char* p = line.data();
  const char* const end = p + line.size();
  for (std::size_t k = 0; k < index; ++k) {
    while (p != end && *p != ',') {
      ++p;
    }
    if (p == end) {
      return {};
    }
    ++p;
  }
  const char* start = p;
  while (p != end && *p != ',') {
    ++p;
  }
  return {start, static_cast<std::size_t>(p - start)};
}

enum class NumberStatus { kOk, kNonNumeric, kNotFinite };

constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                               1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                               1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// Clinger's fast path (W. D. Clinger, "How to read floating point numbers accurately",
// PLDI 1990): a decimal with at most 19 significant digits whose mantissa m < 2^53 and
// exponent |e| <= 22 is exactly m * 10^e or m / 10^-e, one correctly rounded IEEE
// operation, hence the same double std::from_chars gives. Returns false when the text is
// not of that simple form (then std::from_chars decides).
bool parse_simple_decimal(const char* p, const char* end, double& value) {
  bool negative = false;
  if (p != end && *p == '-') {
    negative = true;
    ++p;
  }
  std::uint64_t mantissa = 0;
  int digits = 0;
  int exponent = 0;
  bool any = false;
  for (; p != end && *p >= '0' && *p <= '9'; ++p) {
    any = true;
    if (mantissa != 0 || *p != '0') {
      if (++digits > 19) {
        return false;
      }
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p - '0');
    }
  }
  if (p != end && *p == '.') {
    ++p;
    for (; p != end && *p >= '0' && *p <= '9'; ++p) {
      any = true;
      --exponent;
      if (mantissa != 0 || *p != '0') {
        if (++digits > 19) {
          return false;
        }
        mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p - '0');
      }
    }
  }
  if (!any || p != end || mantissa > (std::uint64_t{1} << 53) || exponent < -22) {
    return false;  // exponents, long or odd forms: std::from_chars
  }
  const auto m = static_cast<double>(mantissa);
  value = exponent < 0 ? m / kPow10[-exponent] : m;
  if (negative) {
    value = -value;
  }
  return true;
}

NumberStatus parse_number(std::string_view text, double& value) {
  text = trim_blanks(text);
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
  }
  if (text.empty()) {
    return NumberStatus::kNonNumeric;
  }
  const char* end = text.data() + text.size();
  if (parse_simple_decimal(text.data(), end, value)) {
    return NumberStatus::kOk;
  }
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

bool parse_run_number(std::string_view text, double& value) {
  return parse_number(text, value) == NumberStatus::kOk;
}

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
  if (filter == PhaseFilter::kZeroOnly) {
    // Zero pass: look at the phase first; only zero lines are split and parsed.
    const std::string_view ph = trim_blanks(field_at(line, columns.phase));
    if (ph == "data") {
      return LineStatus::kOtherPhase;
    }
    if (ph != "zero") {
      return LineStatus::kSkipped;
    }
  }
  const Fields fields(line);
  const std::size_t n = fields.count;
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
  const std::string_view phase = trim_blanks(fields[columns.phase]);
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
      message = fmt::format("column '{}': '{}' is not a number", name, trim_blanks(fields[index]));
    } else {
      rule = "not_finite";
      message = fmt::format("column '{}': '{}' is not a finite number (NaN or infinite)", name,
                            trim_blanks(fields[index]));
    }
    return false;
  };

  if (!number(columns.time, "time_s", sample.time_s)) {
    return LineStatus::kRejected;
  }
  {
    std::string_view text = trim_blanks(fields[columns.point]);
    if (!text.empty() && text.front() == '+') {
      text.remove_prefix(1);
    }
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, sample.point);
    if (text.empty() || r.ec != std::errc{} || r.ptr != end) {
      rule = "non_numeric";
      message =
          fmt::format("column 'point': '{}' is not an integer", trim_blanks(fields[columns.point]));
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
  std::setvbuf(file_.get(), nullptr, _IONBF, 0);  // read straight into buffer_, no stdio copy
  std::string_view line;
  while (read_line(line)) {
    const std::string_view t = trim_blanks(line);
    if (t.empty()) {
      continue;
    }
    if (t.front() == '#') {
      std::string_view body = trim_blanks(t.substr(1));
      const auto colon = body.find(':');
      if (colon == std::string_view::npos) {
        metadata_.emplace_back(std::string(body), std::string());
      } else {
        metadata_.emplace_back(std::string(trim_blanks(body.substr(0, colon))),
                               std::string(trim_blanks(body.substr(colon + 1))));
      }
      continue;
    }
    has_header_ = true;
    const Fields fields(t);
    const std::size_t n = fields.count;
    if (n > kMaxFields) {
      throw Error(
          fmt::format("{}:{}: header has more than {} columns", name_, line_number_, kMaxFields));
    }
    for (std::size_t i = 0; i < n; ++i) {
      header_.emplace_back(trim_blanks(fields[i]));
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
    if (line.empty() || trim_blanks(line).empty()) {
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
