#include "common/error.hpp"

#include <fmt/format.h>

namespace sitfly {

std::string to_string(const Diagnostic& d) {
  std::string where = d.file;
  if (d.line > 0) {
    where += fmt::format(":{}", d.line);
  }
  if (!d.point.empty()) {
    where += where.empty() ? d.point : fmt::format(" [{}]", d.point);
  }
  return fmt::format("{}: {} ({})", where.empty() ? "sitfly" : where, d.message, d.rule);
}

}  // namespace sitfly
