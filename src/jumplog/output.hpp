// The outputs of one analysed log (output.cpp): DIR/jump.csv and DIR/jump.json.
#pragma once

#include <string>

#include "common/json.hpp"
#include "jumplog/analysis.hpp"

namespace sitfly::jumplog {

/// DIR/jump.csv: one row per sample (docs/jumplog.md lists the columns).
std::string jump_csv(const Analysis& analysis);
/// DIR/jump.json (format "sitfly-jump/1"); `provenance` is stored as given.
Json jump_json(const Analysis& analysis, const Json& provenance);

}  // namespace sitfly::jumplog
