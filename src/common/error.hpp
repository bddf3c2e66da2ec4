// Errors and diagnostics shared by every stage.
//
// Three tiers (as in Ceres): programmer misuse is an assert; input that makes a whole
// job impossible (no manifest, malformed TOML, unknown channel) throws sitfly::Error,
// whose message names the file and the rule broken and which the CLI prints as one
// line; a problem confined to one sample or point becomes a Diagnostic that is listed
// in the stage's log and the rest of the work goes on.
#pragma once

#include <stdexcept>
#include <string>

namespace sitfly {

/// A fatal input or configuration error. what() is one line: "<where>: <problem>".
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// One rejected sample, point, candidate... and why. Never silently dropped: every
/// Diagnostic produced is written to the stage's log (e.g. reduction.json).
struct Diagnostic {
  std::string file;     ///< file the problem was found in (may be empty)
  long line = 0;        ///< 1-based line number in that file, 0 when not applicable
  std::string point;    ///< run/point identifier, e.g. "A-1/7", empty when not applicable
  std::string rule;     ///< short machine-readable rule name, e.g. "over_capacity"
  std::string message;  ///< human sentence with the values involved
};

/// "file:line: [point] message (rule)" — the one-line form used on stderr.
std::string to_string(const Diagnostic& d);

}  // namespace sitfly
