// Every numeric option of every subcommand has a declared domain (cli/option_domain.hpp),
// and a value outside it is refused the same way everywhere: exit 1, one stderr line
// `sitfly CMD: --NAME: 'VALUE' is not DOMAIN`, nothing written.
//
// Table-driven through the binary: the commands come from `sitfly --help`, each
// command's numeric options and their domains from `sitfly CMD --help` (which prints
// `arg {DOMAIN}`; a numeric option declared without a domain makes the command refuse
// to run, so --help exiting 0 shows that every numeric option has one). For each option
// the values just outside its domain (and NaN, infinities, text) are run with otherwise
// valid arguments, which would write outputs if the value got through.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "common/number_format.hpp"

namespace sitfly {
namespace {

using cli_test::file_count;
using cli_test::run_sitfly;
using cli_test::TempDir;
namespace fs = std::filesystem;

class CliOptionDomains : public ::testing::Test {
 protected:
  void SetUp() override { cli_test::require_binary(); }
};

/// The subcommands listed by `sitfly --help`.
std::vector<std::string> listed_commands() {
  const auto r = run_sitfly({"--help"});
  std::vector<std::string> out;
  std::istringstream in(r.out);
  std::string line;
  bool in_list = false;
  const std::regex re(R"(^  ([a-z]+) +\S.*$)");
  while (std::getline(in, line)) {
    if (line == "commands:") {
      in_list = true;
      continue;
    }
    std::smatch m;
    if (in_list && std::regex_match(line, m, re)) {
      out.push_back(m[1].str());
    }
  }
  return out;
}

struct NumericOption {
  std::string name;    ///< long name, without "--"
  std::string domain;  ///< as printed, e.g. "a finite number > 0"
};

/// The options of `sitfly CMD --help` that print a domain.
std::vector<NumericOption> numeric_options(const std::string& command, int* status) {
  const auto r = run_sitfly({command, "--help"});
  *status = r.status;
  std::vector<NumericOption> out;
  const std::regex re(R"(--([A-Za-z][A-Za-z0-9-]*)(?: \])? arg(?: \(=[^)]*\))? \{([^}]*)\})");
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), re); it != std::sregex_iterator();
       ++it) {
    out.push_back({(*it)[1].str(), (*it)[2].str()});
  }
  return out;
}

/// Values outside `domain` (its printed form): NaN, infinities and text always; then
/// the values just beyond each bound, and a fraction for an integer.
std::vector<std::string> bad_values(const std::string& domain) {
  std::vector<std::string> out = {"nan", "inf", "-inf", "abc", "1x"};
  std::smatch m;
  const std::regex one_sided(R"(^a finite number (>|>=|<|<=) (\S+)$)");
  const std::regex both(R"(^a number in ([\[(])(\S+), (\S+)([\])])$)");
  const std::regex int_lo(R"(^an integer >= (-?\d+)$)");
  const std::regex int_both(R"(^an integer in \[(-?\d+), (\d+)\]$)");
  const auto num = [](const std::string& s) { return *parse_double(s); };
  const auto text = [](double x) { return format_double(x); };
  if (std::regex_match(domain, m, one_sided)) {
    const double b = num(m[2].str());
    const std::string op = m[1].str();
    if (op == ">") {
      out.insert(out.end(), {text(b), text(b - 1.0), text(b - 1e-3)});
    } else if (op == ">=") {
      out.insert(out.end(), {text(b - 1.0), text(b - 1e-3)});
    } else if (op == "<") {
      out.insert(out.end(), {text(b), text(b + 1.0)});
    } else {
      out.insert(out.end(), {text(b + 1.0), text(b + 1e-3)});
    }
  } else if (std::regex_match(domain, m, both)) {
    const double lo = num(m[2].str());
    const double hi = num(m[3].str());
    out.push_back(m[1].str() == "(" ? text(lo) : text(lo - 1e-3));
    out.push_back(m[4].str() == ")" ? text(hi) : text(hi + 1e-3));
    out.insert(out.end(), {text(lo - 1.0), text(hi + 1.0)});
  } else if (std::regex_match(domain, m, int_lo)) {
    const long long lo = std::stoll(m[1].str());
    out.insert(out.end(), {std::to_string(lo - 1), std::to_string(lo) + ".5", "1e3"});
  } else if (std::regex_match(domain, m, int_both)) {
    out.insert(out.end(), {std::to_string(std::stoll(m[1].str()) - 1),
                           std::to_string(std::stoll(m[2].str()) + 1), "0.5"});
  } else if (domain != "a finite number") {
    ADD_FAILURE() << "unknown domain text '" << domain << "'";
  }
  return out;
}

const fs::path kBundled = cli_test::source_dir() / "identification" / "sitfly-2010";
const fs::path kCampaign = cli_test::source_dir() / "tunnel_data" / "sitfly-2010";

/// Arguments with which CMD would run and write to `out` (a command not listed here is
/// given just `-o OUT`: its bad values must still be refused before anything else).
std::vector<std::string> valid_arguments(const std::string& command, const fs::path& out) {
  const std::string model = (kBundled / "A.json").string();
  const std::map<std::string, std::vector<std::string>> table = {
      {"synth", {(cli_test::source_dir() / "tunnel_data" / "sitfly-2010.synth.toml").string()}},
      {"reduce", {kCampaign.string()}},
      {"identify", {(kBundled / "coefficients.csv").string()}},
      {"export", {model, "--format", "jsbsim-aircraft"}},
      {"simulate", {"-m", model}},
      {"validate", {"--model", model}},
      {"report", {kBundled.string()}},
      {"pipeline", {kCampaign.string()}},
  };
  std::vector<std::string> args = {command};
  if (const auto it = table.find(command); it != table.end()) {
    args.insert(args.end(), it->second.begin(), it->second.end());
  }
  args.insert(args.end(), {"-o", (command == "body" ? out / "body.json" : out).string()});
  return args;
}

// Every default --help prints reads as the number it is: the shortest text that reads back
// to the same double, never lexical_cast's 17 digits (1e-06, not 9.9999999999999995e-07).
TEST_F(CliOptionDomains, EveryNumericDefaultIsPrintedAsItsShortestText) {
  const auto commands = listed_commands();
  ASSERT_GE(commands.size(), 9U) << "sitfly --help lists no commands";
  const std::regex default_text(R"(\(=([-+0-9.eE]+)\))");
  std::size_t defaults = 0;
  for (const auto& command : commands) {
    const auto r = run_sitfly({command, "--help"});
    ASSERT_EQ(r.status, 0) << command;
    for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), default_text);
         it != std::sregex_iterator(); ++it) {
      const std::string text = (*it)[1].str();
      const auto value = parse_double(text);
      if (!value) {
        continue;  // not a number (a name that happens to match)
      }
      ++defaults;
      EXPECT_EQ(text, format_double(*value)) << "sitfly " << command << " --help";
    }
  }
  EXPECT_GE(defaults, 40U);  // the commands' numeric defaults were seen
}

TEST_F(CliOptionDomains, EveryNumericOptionOfEveryCommandRefusesValuesOutsideItsDomain) {
  const auto commands = listed_commands();
  ASSERT_GE(commands.size(), 9U) << "sitfly --help lists no commands";
  std::size_t options_checked = 0;
  std::size_t runs = 0;
  for (const auto& command : commands) {
    int status = -1;
    const auto options = numeric_options(command, &status);
    ASSERT_EQ(status, 0) << "sitfly " << command << " --help (a numeric option without a domain?)";
    for (const auto& option : options) {
      ++options_checked;
      for (const auto& value : bad_values(option.domain)) {
        SCOPED_TRACE(command + " --" + option.name + " " + value);
        TempDir dir("domain");
        auto args = valid_arguments(command, dir / "out");
        args.push_back("--" + option.name + "=" + value);
        const auto r = run_sitfly(args);
        ++runs;
        SITFLY_EXPECT_FATAL(r, command,
                            "--" + option.name + ": '" + value + "' is not " + option.domain);
        EXPECT_EQ(file_count(dir.path()), 0) << "something was written";
        EXPECT_TRUE(r.out.empty()) << r.out;
      }
    }
  }
  // A change of --help's layout must not make this test check nothing: the nine
  // commands of this version have 67 numeric options between them.
  EXPECT_GE(options_checked, 67U);
  RecordProperty("runs", static_cast<int>(runs));
}

// Values just outside a domain, each refused with its domain named.
TEST_F(CliOptionDomains, ValuesThatUsedToGetThroughAreRefused) {
  struct Case {
    std::string command, option, value, domain;
  };
  const std::vector<Case> cases = {
      {"identify", "parsimony", "nan", "a finite number >= 0"},
      {"identify", "parsimony", "-5", "a finite number >= 0"},
      {"identify", "max-fourier-order", "-1", "an integer >= 0"},
      {"validate", "montecarlo", "-5", "an integer >= 0"},
      {"validate", "threads", "-4", "an integer >= 1"},
      {"validate", "threads", "0", "an integer >= 1"},
      {"validate", "tol-speed", "-1", "a finite number > 0"},
      {"validate", "tol-speed", "nan", "a finite number > 0"},
      {"simulate", "divergence-beta", "-5", "a number in (0, 90]"},
      {"simulate", "output-interval", "-1", "a finite number >= 0"},
      {"pipeline", "threads", "-4", "an integer >= 1"},
      {"simulate", "mass", "1e400", "a finite number > 0"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.command + " --" + c.option + " " + c.value);
    TempDir dir("domain-known");
    auto args = valid_arguments(c.command, dir / "out");
    args.insert(args.end(), {"--" + c.option, c.value});
    const auto r = run_sitfly(args);
    SITFLY_EXPECT_FATAL(r, c.command, "--" + c.option + ": '" + c.value + "' is not " + c.domain);
    EXPECT_EQ(r.err, "sitfly " + c.command + ": --" + c.option + ": '" + c.value + "' is not " +
                         c.domain + "\n");
    EXPECT_EQ(file_count(dir.path()), 0);
  }
}

// The boundary values inside a domain still run (the check is not too strict): a zero
// parsimony margin and a zero output interval are documented values.
TEST_F(CliOptionDomains, ValuesOnTheClosedBoundRun) {
  TempDir dir("domain-ok");
  const auto id =
      run_sitfly({"identify", (kBundled / "coefficients.csv").string(), "-o", (dir / "id").string(),
                  "--parsimony", "0", "--max-fourier-order", "0", "--min-weight", "0"});
  EXPECT_EQ(id.status, 0) << id.err;
  const auto sim = run_sitfly({"simulate", "-m", (kBundled / "A.json").string(), "--max-time",
                               "0.05", "--output-interval", "0", "--divergence-beta", "90", "-o",
                               (dir / "sim").string()});
  EXPECT_EQ(sim.status, 0) << sim.err;
  EXPECT_TRUE(fs::exists(dir / "sim" / "trajectory.csv"));
}

}  // namespace
}  // namespace sitfly
