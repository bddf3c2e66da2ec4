// A small CSV table: header + rows of text fields, each row remembering its line.
//
// For the moderate files sitfly reads and writes (coefficients.csv, wind and pose
// tables, exported tables). Run files, which can hold millions of samples, have their
// own streaming reader in campaign/. Fields are comma separated, surrounding blanks are
// trimmed, lines starting with '#' before the header are metadata, blank lines skipped.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sitfly {

struct CsvRow {
  long line = 0;  ///< 1-based line number in the file
  std::vector<std::string> fields;
};

struct CsvTable {
  std::string source;                                         ///< file name used in messages
  std::vector<std::pair<std::string, std::string>> metadata;  ///< "# key: value" lines
  std::vector<std::string> header;
  std::vector<CsvRow> rows;

  /// Index of a column, or nullopt.
  std::optional<std::size_t> column(std::string_view name) const;
  /// Index of a column; throws sitfly::Error "<source>: missing column '<name>'".
  std::size_t require_column(std::string_view name) const;
};

/// The comma-separated fields of one line, each trimmed of blanks (trim_blanks), as
/// views into `line`: "a, b,,c" gives "a", "b", "", "c" (no quoting: the tables sitfly
/// reads hold no commas in a field).
std::vector<std::string_view> split_fields(std::string_view line);

/// Parse CSV text. Throws sitfly::Error when there is no header or a row has a
/// different number of fields than the header (naming the line).
CsvTable parse_csv(std::string_view text, std::string source);
/// Read and parse a CSV file. Throws sitfly::Error naming the file.
CsvTable read_csv_file(const std::filesystem::path& path);
/// Read a whole file into a string. Throws sitfly::Error naming the file.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace sitfly
