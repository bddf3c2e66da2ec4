// JSON for sitfly's outputs and models (nlohmann::json, ordered keys so files read in
// the order they were written), with Eigen vector/matrix conversions, the one form of a
// non-finite number (null) and of a Diagnostic.
//
// Matrices are written as arrays of rows. dump_json() gives the byte-stable text every
// output uses: 2-space indent, trailing newline.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "common/error.hpp"

namespace sitfly {

using Json = nlohmann::ordered_json;

template <typename Derived>
Json to_json_array(const Eigen::MatrixBase<Derived>& m) {
  Json out = Json::array();
  if (m.cols() == 1) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      out.push_back(m(i, 0));
    }
    return out;
  }
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      row.push_back(m(i, j));
    }
    out.push_back(row);
  }
  return out;
}

/// JSON has no NaN or infinity: a finite number, else null (no NaN reaches an output).
inline Json number_or_null(double x) {
  return std::isfinite(x) ? Json(x) : Json(nullptr);
}
/// The inverse of number_or_null: null reads back as NaN.
inline double number_or_nan(const Json& j) {
  return j.is_null() ? std::nan("") : j.get<double>();
}

/// A Diagnostic (common/error.hpp) as the logs write it: file, line, point, rule, message.
inline Json diagnostic_json(const Diagnostic& d) {
  return Json{{"file", d.file},
              {"line", d.line},
              {"point", d.point},
              {"rule", d.rule},
              {"message", d.message}};
}

/// Parse JSON text read from `source`: a text that is not JSON (or holds a number beyond
/// double) throws sitfly::Error "<source>: not valid JSON at line L, column C: <what>",
/// one line without the parser's internals (json.cpp).
Json parse_json(std::string_view text, const std::string& source);
/// The JSON file at `path`, parsed: the one reader of every JSON input. Throws
/// sitfly::Error "<path>: cannot open file" (read_text_file) or parse_json's "<path>: not
/// valid JSON at line L, column C: <what>".
Json read_json_file(const std::filesystem::path& path);

/// 2-space indented text with a trailing newline.
inline std::string dump_json(const Json& j) {
  return j.dump(2) + "\n";
}

}  // namespace sitfly
