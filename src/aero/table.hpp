// A model tabulated on a regular alpha grid: the `<configuration>.csv` of `sitfly
// identify` and the tables of `sitfly export`.
//
// The grid is every multiple of `step_deg` inside the model's identified range
// (Model::alpha_range_rad(), the intersection over coefficients) and both ends of the
// range, so a table always spans the whole range; a multiple closer than half a step to
// an end gives way to the end (no breakpoints a hair apart, e.g. 40 and 40.017 deg).
// Each identified coefficient gets its value (Model::value) and its 1-sigma band of the
// fitted mean (Model::standard_uncertainty) at every grid angle; a coefficient fixed at
// zero by its structure (`zero`) has no band: it was not measured to be zero.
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
  std::map<Coefficient, std::vector<double>> u;  ///< 1-sigma band of the fitted mean; NaN
                                                 ///< for a coefficient in fixed_zero
  std::vector<Coefficient> fixed_zero;           ///< structure `zero`: 0 by choice, not measured
  Reference reference;                           ///< S, h, MRC of the coefficients
};

/// Tabulate `model` every `step_deg` (> 0) over its identified range. Throws
/// sitfly::Error when the step is not positive or the model has no coefficient.
ModelTable tabulate(const Model& model, double step_deg);

/// CSV text: `# key: value` lines with the reference quantities (reference_area_m2,
/// reference_length_m, mrc_in_body_m, full_scale_length_m) and fixed_zero (the
/// coefficients fixed at zero, when any), then the header `alpha_deg,<C...>,u_<C...>`,
/// one line per grid angle, numbers in shortest round-trip form (format_double); the u
/// column of a fixed-zero coefficient is empty.
std::string table_csv(const ModelTable& table);

}  // namespace sitfly::aero
