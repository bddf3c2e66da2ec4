#include "identification/trim.hpp"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "common/bisection.hpp"
#include "common/units.hpp"

namespace sitfly::identification {

using aero::Coefficient;

aero::Trim find_trim(const aero::Model& model, double scan_step_deg) {
  aero::Trim trim;
  if (!model.has(Coefficient::Cm)) {
    trim.statement = "no trim: Cm not identified";
    return trim;
  }
  const auto& cm = model.coefficients.at(Coefficient::Cm);
  const double lo = cm.alpha_min_rad;
  const double hi = cm.alpha_max_rad;
  const auto f = [&](double a) { return model.value(Coefficient::Cm, a); };
  const auto slope = [&](double a) {
    const double h = 1e-6;
    const double a0 = std::max(lo, a - h);
    const double a1 = std::min(hi, a + h);
    return (f(a1) - f(a0)) / (a1 - a0);
  };
  const int steps = std::max(1, static_cast<int>(std::ceil((hi - lo) / deg_to_rad(scan_step_deg))));
  std::vector<double> stable;
  std::vector<double> unstable;
  double a_prev = lo;
  double f_prev = f(lo);
  for (int k = 1; k <= steps; ++k) {
    const double a = k == steps ? hi : lo + (hi - lo) * k / steps;
    const double fa = f(a);
    if ((f_prev > 0.0 && fa <= 0.0) || (f_prev < 0.0 && fa >= 0.0)) {
      const bool down = f_prev > 0.0;
      (down ? stable : unstable).push_back(bisect_sign_change(f, a_prev, a, 1e-13, 80));
    }
    a_prev = a;
    f_prev = fa;
  }
  const std::string range = fmt::format("[{:.1f}, {:.1f}] deg", rad_to_deg(lo), rad_to_deg(hi));
  std::string unstable_text;
  for (const double a : unstable) {
    unstable_text += fmt::format("{}{:.2f}", unstable_text.empty() ? "" : ", ", rad_to_deg(a));
  }
  if (stable.empty()) {
    trim.statement = unstable.empty() ? fmt::format("no stable trim in {}: Cm {} throughout", range,
                                                    f(lo) > 0.0 ? "> 0" : "< 0")
                                      : fmt::format(
                                            "no stable trim in {}: Cm crosses zero "
                                            "only upward",
                                            range);
    if (!unstable.empty()) {
      trim.statement += fmt::format(" (unstable equilibrium at {} deg)", unstable_text);
    }
    return trim;
  }
  double best = stable.front();
  for (const double a : stable) {
    if (slope(a) < slope(best)) {
      best = a;
    }
  }
  trim.found = true;
  trim.alpha_rad = best;
  trim.dCm_dalpha_per_rad = slope(best);
  const double u_cm = model.standard_uncertainty(Coefficient::Cm, best);
  trim.u_alpha_rad = trim.dCm_dalpha_per_rad < 0.0 ? u_cm / std::abs(trim.dCm_dalpha_per_rad) : 0.0;
  trim.statement =
      fmt::format("stable trim at {:.2f} deg (u = {:.2f} deg), dCm/dalpha = {:.4g} /rad",
                  rad_to_deg(best), rad_to_deg(trim.u_alpha_rad), trim.dCm_dalpha_per_rad);
  if (stable.size() > 1) {
    std::string all;
    for (const double a : stable) {
      all += fmt::format("{}{:.2f}", all.empty() ? "" : ", ", rad_to_deg(a));
    }
    trim.statement +=
        fmt::format("; stable trims in {} at {} deg, the steepest reported", range, all);
  }
  if (!unstable.empty()) {
    trim.statement += fmt::format("; unstable equilibrium at {} deg", unstable_text);
  }
  return trim;
}

}  // namespace sitfly::identification
