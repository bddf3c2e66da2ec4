#include "uncertainty/sobol.hpp"

#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/units.hpp"
#include "uncertainty/draws.hpp"
#include "uncertainty/metrics.hpp"

namespace sitfly::uncertainty {

long SobolDesign::total_runs() const {
  return draws + (base > 0 ? base * (1 + static_cast<long>(inputs.size())) : 0);
}

void SobolDesign::check() const {
  if (draws < 0 || base < 0 || base > draws) {
    throw Error(fmt::format(
        "Sobol base {} must be between 0 and the number of Monte Carlo draws {} (its A sample "
        "is the first draws)",
        base, draws));
  }
}

SobolDesign::Run SobolDesign::run(long index) const {
  if (index < draws) {
    return {Matrix::kA, index, -1};
  }
  const long q = index - draws;
  if (q < base) {
    return {Matrix::kB, q, -1};
  }
  const long p = (q - base) / base;
  return {Matrix::kAB, (q - base) % base, static_cast<int>(p)};
}

InputSeeds SobolDesign::seeds(std::uint64_t seed, long index) const {
  const Run r = run(index);
  const InputSeeds a = input_seeds(draw_seed(seed, r.row));
  if (r.matrix == Matrix::kA) {
    return a;
  }
  const InputSeeds b = input_seeds(draw_seed(draw_seed(seed, -1), r.row));
  if (r.matrix == Matrix::kB) {
    return b;
  }
  InputSeeds mixed = a;
  const auto i = static_cast<std::size_t>(inputs[static_cast<std::size_t>(r.input_position)]);
  mixed[i] = b[i];
  return mixed;
}

std::vector<MetricShares> variance_shares(const SobolDesign& design,
                                          const std::vector<DrawResult>& runs,
                                          const std::vector<double>& altitudes_m) {
  const long m = design.base;
  const auto k = static_cast<long>(design.inputs.size());
  if (m <= 0 || static_cast<long>(runs.size()) != design.total_runs()) {
    throw Error(fmt::format("Sobol indices need the {} runs of the design, got {}",
                            design.total_runs(), runs.size()));
  }
  const auto at = [&](long index) -> const DrawResult& {
    return runs[static_cast<std::size_t>(index)];
  };
  const long b0 = design.draws;
  const auto ab = [&](long p, long j) { return b0 + m * (1 + p) + j; };
  std::vector<MetricShares> out;
  for (const auto& def : metric_definitions(altitudes_m)) {
    MetricShares ms;
    ms.name = def.name;
    ms.column = def.column;
    // Rows where A, B and every A_B^(i) flew and gave a finite value.
    std::vector<long> rows;
    for (long j = 0; j < m; ++j) {
      bool ok = at(j).metrics.ok && at(b0 + j).metrics.ok &&
                std::isfinite(def.get(at(j).metrics)) && std::isfinite(def.get(at(b0 + j).metrics));
      for (long p = 0; ok && p < k; ++p) {
        ok = at(ab(p, j)).metrics.ok && std::isfinite(def.get(at(ab(p, j)).metrics));
      }
      if (ok) {
        rows.push_back(j);
      }
    }
    ms.rows = static_cast<long>(rows.size());
    const auto n = static_cast<double>(rows.size());
    double mean = 0.0;
    for (const long j : rows) {
      mean += def.get(at(j).metrics) + def.get(at(b0 + j).metrics);
    }
    mean /= 2.0 * n;
    double var = 0.0;
    for (const long j : rows) {
      const double fa = def.get(at(j).metrics) - mean;
      const double fb = def.get(at(b0 + j).metrics) - mean;
      var += fa * fa + fb * fb;
    }
    var /= 2.0 * n - 1.0;
    ms.variance = var;
    for (long p = 0; p < k; ++p) {
      VarianceShare share;
      share.input = design.inputs[static_cast<std::size_t>(p)];
      // First order (header): Janon et al.'s estimator on the pairs (f(B), f(A_B^(i))),
      // which share input i, about their own mean: S = (<y y'> - m^2) / (<(y^2 +
      // y'^2)/2> - m^2), m = <(y + y')/2>.
      double pair_mean = 0.0;
      for (const long j : rows) {
        pair_mean += def.get(at(b0 + j).metrics) + def.get(at(ab(p, j)).metrics);
      }
      pair_mean /= 2.0 * n;
      double cross = 0.0;
      double square = 0.0;
      double total = 0.0;
      double total_sq = 0.0;
      for (const long j : rows) {
        const double fa = def.get(at(j).metrics) - mean;
        const double fab = def.get(at(ab(p, j)).metrics) - mean;
        const double yb = def.get(at(b0 + j).metrics) - pair_mean;
        const double yab = def.get(at(ab(p, j)).metrics) - pair_mean;
        cross += yb * yab;
        square += 0.5 * (yb * yb + yab * yab);
        const double jansen = 0.5 * (fa - fab) * (fa - fab);  // Jansen 1999 (Saltelli 2010,
        total += jansen;                                      // Table 2 (f))
        total_sq += jansen * jansen;
      }
      const auto sd = [n](double sum, double sum_sq) {
        const double mean_term = sum / n;
        return n > 1 ? std::sqrt(std::max(0.0, (sum_sq - n * mean_term * mean_term) / (n - 1.0)))
                     : kNaN;
      };
      const double first = square > 0.0 ? cross / square : std::nan("");
      // Its standard error by the delta method (Janon et al. 2014, Prop. 2.2): the sd of
      // psi_j = yb yab - S (yb^2 + yab^2) / 2 over sqrt(n), divided by the pairs' variance.
      double psi = 0.0;
      double psi_sq = 0.0;
      for (const long j : rows) {
        const double yb = def.get(at(b0 + j).metrics) - pair_mean;
        const double yab = def.get(at(ab(p, j)).metrics) - pair_mean;
        const double t = yb * yab - first * 0.5 * (yb * yb + yab * yab);
        psi += t;
        psi_sq += t * t;
      }
      // V = 0 (an output that does not vary): no share can be stated.
      const bool varies = var > 0.0 && square > 0.0 && rows.size() > 1;
      share.first_order = varies ? first : kNaN;
      share.first_order_se = varies ? sd(psi, psi_sq) / std::sqrt(n) / (square / n) : kNaN;
      share.total = varies ? total / n / var : kNaN;
      share.total_se = varies ? sd(total, total_sq) / std::sqrt(n) / var : kNaN;
      ms.shares.push_back(share);
    }
    out.push_back(std::move(ms));
  }
  return out;
}

}  // namespace sitfly::uncertainty
