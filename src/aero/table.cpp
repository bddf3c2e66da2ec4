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
  auto& g = t.alpha_deg;
  for (double k = first; k <= last; k += 1.0) {
    g.push_back(k * step_deg);
  }
  // The ends, exact; a multiple within half a step of an end gives way to it (the first
  // and last intervals stay between half a step and one and a half).
  const double half = 0.5 * step_deg;
  if (g.empty() || g.front() - lo > 1e-9) {
    if (g.size() > 1 && g.front() - lo < half) {
      g.front() = lo;
    } else {
      g.insert(g.begin(), lo);
    }
  }
  if (hi - g.back() > 1e-9) {
    if (g.size() > 1 && hi - g.back() < half) {
      g.back() = hi;
    } else {
      g.push_back(hi);
    }
  }
  t.reference = model.reference;
  for (const auto c : kAllCoefficients) {
    if (!model.has(c)) {
      continue;
    }
    t.coefficients.push_back(c);
    const bool zero = model.coefficients.at(c).structure.kind == StructureKind::kZero;
    if (zero) {
      t.fixed_zero.push_back(c);
    }
    auto& v = t.value[c];
    auto& u = t.u[c];
    for (const double a_deg : t.alpha_deg) {
      // Grid angles may round a hair outside the range; value() clamps them back.
      v.push_back(model.value(c, deg_to_rad(a_deg)));
      u.push_back(zero ? std::nan("") : model.standard_uncertainty(c, deg_to_rad(a_deg)));
    }
  }
  return t;
}

std::string table_csv(const ModelTable& table) {
  const auto& r = table.reference;
  std::string out = fmt::format(
      "# reference_area_m2: {}\n# reference_length_m: {}\n# mrc_in_body_m: [{}, {}, {}]\n"
      "# full_scale_length_m: {}\n",
      format_double(r.area_m2), format_double(r.length_m), format_double(r.p_RoMrc_B_m.x()),
      format_double(r.p_RoMrc_B_m.y()), format_double(r.p_RoMrc_B_m.z()),
      format_double(r.full_scale_length_m));
  if (!table.fixed_zero.empty()) {
    out += "# fixed_zero:";
    for (const auto c : table.fixed_zero) {
      out += fmt::format(" {}", name(c));
    }
    out += " (structure zero: 0 by choice, not measured; no u)\n";
  }
  out += "alpha_deg";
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
      const double u = table.u.at(c)[i];
      out += "," + (std::isnan(u) ? std::string() : format_double(u));
    }
    out += "\n";
  }
  return out;
}

}  // namespace sitfly::aero
