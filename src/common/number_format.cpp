#include "common/number_format.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "common/text.hpp"

namespace sitfly {
std::string format_double(double x) {
  if (std::isnan(x)) {
    return "nan";
  }
  if (std::isinf(x)) {
    return x > 0 ? "inf" : "-inf";
  }
  if (x == 0.0) {
    return "0";  // also folds -0 so outputs do not depend on the sign of zero
  }
  return fmt::format("{}", x);
}

std::string format_double(double x, int significant_digits) {
  if (!std::isfinite(x)) {
    return format_double(x);
  }
  if (x == 0.0) {
    return "0";
  }
  return fmt::format("{:.{}g}", x, significant_digits);
}

double round_significant(double x, int significant_digits) {
  if (!std::isfinite(x) || x == 0.0) {
    return x;
  }
  const std::string text = fmt::format("{:.{}e}", x, significant_digits - 1);
  double out = x;
  std::from_chars(text.data(), text.data() + text.size(), out);
  return out;
}

std::optional<double> parse_double(std::string_view text) {
  text = trim_blanks(text);
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
  }
  if (text.empty()) {
    return std::nullopt;
  }
  double value = 0.0;
  const auto* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (result.ec != std::errc{} || result.ptr != end || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<long long> parse_integer(std::string_view text) {
  text = trim_blanks(text);
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
  }
  long long value = 0;
  const auto* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (text.empty() || result.ec != std::errc{} || result.ptr != end) {
    return std::nullopt;
  }
  return value;
}

}  // namespace sitfly
