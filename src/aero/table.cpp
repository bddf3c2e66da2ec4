#include "aero/table.hpp"

#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"

namespace sitfly::aero {

ModelTable tabulate(const Model& model, double step_deg) {
  if (!(step_deg > 0.0) || !std::isfinite(step_deg)) {
    throw Error(fmt::format("model {}: grid step must be a positive number of degrees, got {}",
                            model.configuration, format_double(step_deg)));
  }
  if (model.coefficients.empty()) {
    throw Error(
        fmt::format("model {}: no identified coefficient to tabulate", model.configuration));
  }
  ModelTable t;
  const auto [lo_rad, hi_rad] = model.alpha_range_rad();
  const double lo = rad_to_deg(lo_rad);
  const double hi = rad_to_deg(hi_rad);
  const double first = std::ceil(lo / step_deg - 1e-9);
  const double last = std::floor(hi / step_deg + 1e-9);
  if (std::abs(first * step_deg - lo) > 1e-9) {
    t.alpha_deg.push_back(lo);
  }
  for (double k = first; k <= last; k += 1.0) {
    t.alpha_deg.push_back(k * step_deg);
  }
  if (t.alpha_deg.empty() || std::abs(t.alpha_deg.back() - hi) > 1e-9) {
    t.alpha_deg.push_back(hi);
  }
  for (const auto c : kAllCoefficients) {
    if (!model.has(c)) {
      continue;
    }
    t.coefficients.push_back(c);
    auto& v = t.value[c];
    auto& u = t.u[c];
    for (const double a_deg : t.alpha_deg) {
      // Grid angles may round a hair outside the range; value() clamps them back.
      v.push_back(model.value(c, deg_to_rad(a_deg)));
      u.push_back(model.standard_uncertainty(c, deg_to_rad(a_deg)));
    }
  }
  return t;
}

std::string table_csv(const ModelTable& table) {
  std::string out = "alpha_deg";
  for (const auto c : table.coefficients) {
    out += fmt::format(",{}", name(c));
  }
  for (const auto c : table.coefficients) {
    out += fmt::format(",u_{}", name(c));
  }
  out += "\n";
  for (std::size_t i = 0; i < table.alpha_deg.size(); ++i) {
    out += format_double(table.alpha_deg[i]);
    for (const auto c : table.coefficients) {
      out += "," + format_double(table.value.at(c)[i]);
    }
    for (const auto c : table.coefficients) {
      out += "," + format_double(table.u.at(c)[i]);
    }
    out += "\n";
  }
  return out;
}

}  // namespace sitfly::aero
