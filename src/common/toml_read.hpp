// Typed reads of toml++ nodes, shared by the campaign reader (campaign/campaign.cpp) and
// the synth spec reader (synth/spec_reader.cpp).
//
// Each function returns the value, or nullopt / nullptr when the node does not hold
// that type; none throws. The readers keep their own error text (the campaign reader
// writes "<file>: <key>: <rule>", the spec reader "<file>:<line>: <key>: <rule>"), so
// this header decides only what counts as a number, a string or an array of a size:
//   - a number is a TOML integer or float (not a boolean, not a numeric string);
//     finiteness (TOML allows inf and nan) is left to the caller;
//   - an array "of size n" has exactly n elements, of any type;
//   - an unknown key is one a table holds that the reader does not know: the first is
//     returned with its line and the nearest known key (a typo's likely meaning), and
//     unknown_key_rule() words it the one way every reader prints it.
// Header-only, so that sitfly_common itself does not depend on toml++; include it only
// from targets that link tomlplusplus::tomlplusplus.
//
// Usage:
//   if (const auto v = toml_read::number(*node)) { ... *v ... }
//   const toml::array* xyz = toml_read::array_of_size(node, 3);  // nullptr otherwise
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "common/text.hpp"

namespace sitfly::toml_read {

/// The value of an integer or floating-point node as a double, else nullopt.
inline std::optional<double> number(const toml::node& n) {
  if (!(n.is_integer() || n.is_floating_point())) {
    return std::nullopt;
  }
  return n.value<double>();
}

/// The value of a string node, else nullopt.
inline std::optional<std::string> string(const toml::node& n) {
  if (!n.is_string()) {
    return std::nullopt;
  }
  return std::string(*n.value<std::string_view>());
}

/// `n` as an array of exactly `size` elements; nullptr when n is null, not an array, or
/// of another size.
inline const toml::array* array_of_size(const toml::node* n, std::size_t size) {
  const toml::array* a = n != nullptr ? n->as_array() : nullptr;
  return a != nullptr && a->size() == size ? a : nullptr;
}

/// A key of a table that is not among the known ones.
struct UnknownKey {
  std::string key;
  long line = 0;           ///< 1-based line of its value in the TOML file
  std::string suggestion;  ///< the nearest known key, empty when none is close
};

/// The first key of `table` (in file order) that is not in `known`, else nullopt.
inline std::optional<UnknownKey> unknown_key(const toml::table& table,
                                             std::span<const std::string_view> known) {
  std::optional<UnknownKey> first;
  for (auto&& [key, node] : table) {
    if (std::find(known.begin(), known.end(), key.str()) != known.end()) {
      continue;
    }
    const long line = static_cast<long>(node.source().begin.line);
    if (!first || line < first->line) {
      first = UnknownKey{std::string(key.str()), line, nearest_word(key.str(), known)};
    }
  }
  return first;
}

/// "unknown key (did you mean <suggestion>?)", or "unknown key" without a suggestion.
inline std::string unknown_key_rule(const UnknownKey& k) {
  return k.suggestion.empty() ? std::string("unknown key")
                              : "unknown key (did you mean " + k.suggestion + "?)";
}

}  // namespace sitfly::toml_read
