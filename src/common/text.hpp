// Small text helpers shared by every reader.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace sitfly {

/// `s` without leading blanks (space, tab) and trailing blanks (space, tab, CR).
inline std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

/// The word of `candidates` nearest to `word` by edit distance (Levenshtein: one
/// insertion, deletion or substitution of a character each counts 1), when that distance
/// is at most a third of the word's length (at least 1, at most 3): the spelling a typo
/// most likely meant. Empty when none is that close; ties go to the first candidate.
std::string nearest_word(std::string_view word, std::span<const std::string_view> candidates);

/// A count with its noun, in the singular for one: "1 point", "2 points", "0 points";
/// `plural` when the noun does not just take an s ("1 diagnosis", "2 diagnoses").
inline std::string counted(long long n, std::string_view noun, std::string_view plural = {}) {
  std::string out = std::to_string(n) + " ";
  if (n == 1 || n == -1) {
    return out.append(noun);
  }
  return plural.empty() ? out.append(noun).append("s") : out.append(plural);
}

/// XML/HTML text and attribute value: the five special characters &, <, >, ", ' escaped.
std::string xml_escape(std::string_view text);

}  // namespace sitfly
