// Keeps the bad-input matrices honest: every table row of README.md's "## Bad input"
// section (and of the reduction's longer table in docs/reduction.md, which the README
// links) names at least one test in its last column, and every test named there exists.
//
// How: test names are the backticked `Suite.Name` words of the last cell; each must
// match a `TEST(Suite, Name)`, `TEST_F(Suite, Name)` or `TEST_P(Suite, Name)` in some
// tests/**/*.cpp source. `Suite.*` asks for any test of the suite, `Suite.Prefix*` (or
// `Suite.Prefix…`) for one whose name starts with Prefix.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace sitfly {
namespace {

namespace fs = std::filesystem;

/// "Suite.Name" of every TEST/TEST_F/TEST_P in tests/.
std::set<std::string> defined_tests() {
  std::set<std::string> out;
  const std::regex re(R"(\bTEST(?:_F|_P)?\(\s*([A-Za-z0-9_]+)\s*,\s*([A-Za-z0-9_]+)\s*\))");
  for (const auto& e : fs::recursive_directory_iterator(cli_test::source_dir() / "tests")) {
    if (!e.is_regular_file() || e.path().extension() != ".cpp") {
      continue;
    }
    const std::string text = cli_test::read_all(e.path());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
         ++it) {
      out.insert((*it)[1].str() + "." + (*it)[2].str());
    }
  }
  return out;
}

struct Row {
  int line = 0;
  std::string last_cell;
};

/// Table rows (not the header or the --- separator) of the section that starts with
/// `heading` (up to the next "## " heading, or the file's end when `heading` is empty
/// and `header_start` picks the table by its header's first cell).
std::vector<Row> table_rows(const fs::path& file, const std::string& heading,
                            const std::string& header_start) {
  std::vector<Row> rows;
  std::istringstream in(cli_test::read_all(file));
  std::string line;
  int n = 0;
  bool in_section = heading.empty();
  bool in_table = false;
  bool seen_header = false;
  while (std::getline(in, line)) {
    ++n;
    if (!heading.empty() && line.rfind("## ", 0) == 0) {
      in_section = line == heading;
      continue;
    }
    if (!in_section) {
      continue;
    }
    if (line.rfind('|', 0) != 0) {
      in_table = false;
      continue;
    }
    if (!in_table) {
      in_table = true;
      seen_header = line.rfind(header_start, 0) == 0;
      continue;  // the header row
    }
    if (!seen_header || line.rfind("|---", 0) == 0 || line.rfind("| ---", 0) == 0) {
      continue;
    }
    std::string trimmed = line;
    while (!trimmed.empty() && (trimmed.back() == ' ' || trimmed.back() == '|')) {
      trimmed.pop_back();
    }
    rows.push_back({n, trimmed.substr(trimmed.rfind('|') + 1)});
  }
  return rows;
}

/// Backticked Suite.Name words of a cell.
std::vector<std::string> named_tests(const std::string& cell) {
  std::vector<std::string> out;
  const std::regex re(R"(`([A-Z][A-Za-z0-9_]*\.[A-Za-z0-9_]*(?:\*|…)?)`)");
  for (auto it = std::sregex_iterator(cell.begin(), cell.end(), re); it != std::sregex_iterator();
       ++it) {
    out.push_back((*it)[1].str());
  }
  return out;
}

bool exists(const std::string& pattern, const std::set<std::string>& tests) {
  std::string prefix = pattern;
  bool wildcard = false;
  for (const std::string tail : {"*", "…"}) {
    if (prefix.size() >= tail.size() &&
        prefix.compare(prefix.size() - tail.size(), tail.size(), tail) == 0) {
      prefix.erase(prefix.size() - tail.size());
      wildcard = true;
    }
  }
  if (!wildcard) {
    return tests.count(pattern) != 0U;
  }
  const auto it = tests.lower_bound(prefix);
  return it != tests.end() && it->rfind(prefix, 0) == 0;
}

void check_table(const fs::path& file, const std::vector<Row>& rows, std::size_t min_rows) {
  const auto tests = defined_tests();
  ASSERT_GT(tests.size(), 100U) << "test sources not found";
  EXPECT_GE(rows.size(), min_rows) << file << ": the table was not found or is short";
  for (const auto& row : rows) {
    const auto names = named_tests(row.last_cell);
    EXPECT_FALSE(names.empty()) << file.string() << ":" << row.line
                                << ": a row of the bad-input matrix names no test";
    for (const auto& name : names) {
      EXPECT_TRUE(exists(name, tests))
          << file.string() << ":" << row.line << ": test " << name << " does not exist";
    }
  }
}

TEST(BadInputMatrix, EveryReadmeRowNamesTestsThatExist) {
  const fs::path readme = cli_test::source_dir() / "README.md";
  check_table(readme, table_rows(readme, "## Bad input", "| "), 40);
}

TEST(BadInputMatrix, EveryReductionRowNamesTestsThatExist) {
  const fs::path doc = cli_test::source_dir() / "docs" / "reduction.md";
  check_table(doc, table_rows(doc, "", "| input problem |"), 15);
}

TEST(BadInputMatrix, PatternMatching) {
  const std::set<std::string> tests = {"A.Bc", "A.Bd", "Cd.E"};
  EXPECT_TRUE(exists("A.Bc", tests));
  EXPECT_FALSE(exists("A.B", tests));
  EXPECT_TRUE(exists("A.B*", tests));
  EXPECT_TRUE(exists("A.*", tests));
  EXPECT_FALSE(exists("C.*", tests));
  EXPECT_TRUE(exists("Cd.…", tests));
  EXPECT_EQ(named_tests("| `A.B`, `C.D*` and `x` `E.`|"),
            (std::vector<std::string>{"A.B", "C.D*", "E."}));
}

}  // namespace
}  // namespace sitfly
