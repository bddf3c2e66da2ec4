// Checks of the Python keyword arguments, with the CLI's one-line message form
// (`mass_kg: '-1' is not a finite number > 0`, src/cli/option_domain.hpp) under the
// keyword's name, and the enum-by-name reads of the stages (`criterion: unknown 'x'`).
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/number_format.hpp"

namespace sitfly::python {

/// sitfly::Error "<name>: '<value>' is not <domain>" unless `ok`.
inline void require(bool ok, const char* name, double value, const char* domain) {
  if (!ok) {
    throw Error(fmt::format("{}: '{}' is not {}", name, format_double(value), domain));
  }
}
inline double positive(double v, const char* name) {
  require(std::isfinite(v) && v > 0.0, name, v, "a finite number > 0");
  return v;
}
inline double non_negative(double v, const char* name) {
  require(std::isfinite(v) && v >= 0.0, name, v, "a finite number >= 0");
  return v;
}
inline double finite(double v, const char* name) {
  require(std::isfinite(v), name, v, "a finite number");
  return v;
}
inline long at_least(long v, long lo, const char* name) {
  if (v < lo) {
    throw Error(fmt::format("{}: '{}' is not an integer >= {}", name, v, lo));
  }
  return v;
}

/// `from_name(text)` or sitfly::Error "<name>: unknown '<text>' (<choices>)".
template <class F>
auto by_name(F from_name, const std::string& text, const char* name, const char* choices) {
  const auto v = from_name(text);
  if (!v) {
    throw Error(fmt::format("{}: unknown '{}' ({})", name, text, choices));
  }
  return *v;
}

}  // namespace sitfly::python
