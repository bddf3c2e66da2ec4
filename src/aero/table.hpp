// A model tabulated on a regular alpha grid: the `<configuration>.csv` of `sitfly
// identify` and the tables of `sitfly export`.
//
// The grid is every multiple of `step_deg` inside the model's identified range
// (Model::alpha_range_rad(), the intersection over coefficients), plus both ends of the
// range when they are not multiples, so a table always spans the whole range. Each
// identified coefficient gets its value (Model::value) and its 1-sigma band of the
// fitted mean (Model::standard_uncertainty) at every grid angle.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "aero/model.hpp"

namespace sitfly::aero {

struct ModelTable {
  std::vector<double> alpha_deg;
  std::vector<Coefficient> coefficients;  ///< identified ones, in kAllCoefficients order
  std::map<Coefficient, std::vector<double>> value;
  std::map<Coefficient, std::vector<double>> u;  ///< 1-sigma band of the fitted mean
};

/// Tabulate `model` every `step_deg` (> 0) over its identified range. Throws
/// sitfly::Error when the step is not positive or the model has no coefficient.
ModelTable tabulate(const Model& model, double step_deg);

/// CSV text: header `alpha_deg,<C...>,u_<C...>`, one line per grid angle, numbers in
/// shortest round-trip form (format_double).
std::string table_csv(const ModelTable& table);

}  // namespace sitfly::aero
