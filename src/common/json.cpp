// JSON text in: parse_json and read_json_file (json.hpp).
#include "common/json.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "common/csv_table.hpp"

namespace sitfly {

Json parse_json(std::string_view text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // e.byte: 1-based offset of the character the parser stopped at.
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    std::size_t line = 1;
    std::size_t column = 1;
    for (std::size_t i = 0; i < at; ++i) {
      line += text[i] == '\n' ? 1 : 0;
      column = text[i] == '\n' ? 1 : column + 1;
    }
    std::string what = e.what();
    const auto colon = what.rfind(": ");  // "[json.exception.parse_error.101] ...: <what>"
    what = colon == std::string::npos ? what : what.substr(colon + 2);
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
      what = "the file is empty";
    }
    throw Error(
        fmt::format("{}: not valid JSON at line {}, column {}: {}", source, line, column, what));
  } catch (const Json::out_of_range&) {
    throw Error(fmt::format("{}: not valid JSON: a number beyond the range of a double", source));
  }
}

Json read_json_file(const std::filesystem::path& path) {
  return parse_json(read_text_file(path), path.string());
}

}  // namespace sitfly
