// Repeatability from repeated set conditions: repeatability.hpp.
#include "reduction/repeatability.hpp"

#include <cmath>
#include <map>
#include <string>

#include "reduction/uncertainty.hpp"

namespace sitfly::reduction {

std::vector<std::vector<std::size_t>> repeat_groups(const std::vector<ReducedPoint>& points,
                                                    double angle_tolerance_deg) {
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ReducedPoint& p = points[i];
    bool placed = false;
    for (auto& g : groups) {
      const ReducedPoint& first = points[g.front()];
      if (first.configuration == p.configuration &&
          std::abs(first.alpha_set_deg - p.alpha_set_deg) <= angle_tolerance_deg &&
          std::abs(first.beta_deg - p.beta_deg) <= angle_tolerance_deg &&
          std::abs(first.q_Pa - p.q_Pa) <= kRepeatQTolerance * std::abs(first.q_Pa)) {
        g.push_back(i);
        placed = true;
        break;
      }
    }
    if (!placed) {
      groups.push_back({i});
    }
  }
  return groups;
}

void apply_repeatability(std::vector<ReducedPoint>& points, const campaign::Facility& facility) {
  const auto groups = repeat_groups(points, facility.tare_angle_tolerance_deg);
  // GUM 4.2.8: the pooled variance of each configuration's repeat groups.
  struct Pool {
    PerCoefficient<double> sum_squares;
    double dof = 0.0;
  };
  std::map<std::string, Pool> pools;
  for (const auto& g : groups) {
    if (g.size() < 2) {
      continue;
    }
    Pool& pool = pools[points[g.front()].configuration];
    for (const Coefficient c : kAllCoefficients) {
      double mean = 0.0;
      for (const std::size_t i : g) {
        mean += points[i].C[c];
      }
      mean /= static_cast<double>(g.size());
      for (const std::size_t i : g) {
        const double d = points[i].C[c] - mean;
        pool.sum_squares[c] += d * d;
      }
    }
    pool.dof += static_cast<double>(g.size() - 1);
  }
  for (const auto& g : groups) {
    if (g.size() < 2) {
      continue;
    }
    const Pool& pool = pools.at(points[g.front()].configuration);
    for (const std::size_t i : g) {
      ReducedPoint& p = points[i];
      PerCoefficient<double> var_b;
      for (const Coefficient c : kAllCoefficients) {
        const double s_p = std::sqrt(pool.sum_squares[c] / pool.dof);
        // A point whose own within-point Type A exceeds the configuration's pooled
        // repeatability (a noisier condition the pooling averages away) keeps its own.
        if (!p.has_type_a || !(p.uA[c] > s_p)) {
          p.uA[c] = s_p;
          p.nu_A[c] = pool.dof;
          p.tau[c] = 1.0;
        }
        var_b[c] = p.uB[c] * p.uB[c];
      }
      p.u = combined_uncertainty(p.uA, var_b);
      p.has_type_a = true;
      p.repeats = g.size();
      p.flags.emplace_back("repeatability");
    }
  }
}

}  // namespace sitfly::reduction
