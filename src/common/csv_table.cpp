#include "common/csv_table.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/error.hpp"

#include "common/text.hpp"

namespace sitfly {

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim_blanks(
        line.substr(start, comma == std::string_view::npos ? line.size() - start : comma - start)));
    if (comma == std::string_view::npos) {
      break;
    }
    start = comma + 1;
  }
  return out;
}

std::optional<std::size_t> CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) {
      return i;
    }
  }
  return std::nullopt;
}

std::size_t CsvTable::require_column(std::string_view name) const {
  if (auto c = column(name)) {
    return *c;
  }
  throw Error(fmt::format("{}: missing column '{}'", source, name));
}

CsvTable parse_csv(std::string_view text, std::string source) {
  CsvTable table;
  table.source = std::move(source);
  long line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const auto raw = text.substr(pos, nl == std::string_view::npos ? text.size() - pos : nl - pos);
    pos = (nl == std::string_view::npos) ? text.size() + 1 : nl + 1;
    ++line_no;
    const auto line = trim_blanks(raw);
    if (line.empty()) {
      continue;
    }
    if (table.header.empty()) {
      if (line.front() == '#') {
        auto body = trim_blanks(line.substr(1));
        const auto colon = body.find(':');
        if (colon != std::string_view::npos) {
          table.metadata.emplace_back(std::string(trim_blanks(body.substr(0, colon))),
                                      std::string(trim_blanks(body.substr(colon + 1))));
        }
        continue;
      }
      for (const std::string_view f : split_fields(line)) {
        table.header.emplace_back(f);
      }
      continue;
    }
    const auto fields = split_fields(line);
    if (fields.size() != table.header.size()) {
      throw Error(fmt::format("{}:{}: expected {} fields as in the header, found {}", table.source,
                              line_no, table.header.size(), fields.size()));
    }
    table.rows.push_back({line_no, std::vector<std::string>(fields.begin(), fields.end())});
  }
  if (table.header.empty()) {
    throw Error(fmt::format("{}: no header line", table.source));
  }
  return table;
}

std::string read_text_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(fmt::format("{}: a directory, not a file", path.string()));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw Error(fmt::format("{}: cannot open file", path.string()));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CsvTable read_csv_file(const std::filesystem::path& path) {
  return parse_csv(read_text_file(path), path.string());
}

}  // namespace sitfly
