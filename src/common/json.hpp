// JSON for sitfly's outputs and models (nlohmann::json, ordered keys so files read in
// the order they were written), with Eigen vector/matrix conversions.
//
// Matrices are written as arrays of rows. dump_json() gives the byte-stable text every
// output uses: 2-space indent, trailing newline.
#pragma once

#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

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

/// 2-space indented text with a trailing newline.
inline std::string dump_json(const Json& j) {
  return j.dump(2) + "\n";
}

}  // namespace sitfly
