// Small text helpers shared by every reader.
#pragma once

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

/// XML/HTML text and attribute value: the five special characters &, <, >, ", ' escaped.
std::string xml_escape(std::string_view text);

}  // namespace sitfly
