// Identification of a campaign like the bundled one: 3 configurations x 6 coefficients x
// all candidate structures (with cross-validation refits), 15-60 points each.
// Since session 2 each configuration also fits the joint Cx+Cz cross-flow candidate (with
// its CV refits), offers the zero structure and builds the model averages.
// Target: under 0.5 s per campaign on the project machine.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "common/units.hpp"
#include "identification/identify.hpp"

namespace {

using sitfly::aero::Coefficient;
using sitfly::identification::Point;

double normal(std::mt19937_64& rng) {  // Box-Muller
  const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * sitfly::kPi * u2);
}

std::vector<Point> campaign_points() {
  std::mt19937_64 rng(1);
  std::vector<Point> pts;
  const std::array<double, 6> u = {0.008, 0.005, 0.008, 0.002, 0.003, 0.002};
  // A: 2 runs x 15, B: 3 runs x 20, C: 1 run x 16 (15-60 points per configuration).
  const std::vector<std::tuple<std::string, int, int>> confs = {
      {"A", 2, 15}, {"B", 3, 20}, {"C", 1, 16}};
  for (const auto& [id, runs, n] : confs) {
    for (int r = 0; r < runs; ++r) {
      for (int i = 0; i < n; ++i) {
        const double a = sitfly::deg_to_rad(-30.0 + 70.0 * i / (n - 1));
        const double s = std::sin(a);
        const double c = std::cos(a);
        const double ca = 0.3 + 0.45 * c * c;
        const double cn = 0.5 * s * c + 0.9 * s * std::abs(s);
        const std::array<double, 6> truth = {ca * c + cn * s,
                                             0.01 - 0.02 * s,
                                             cn * c - ca * s,
                                             -0.004 + 0.006 * s,
                                             0.02 - 0.09 * std::sin(2 * a),
                                             0.02 * std::sin(2 * a)};
        Point p;
        p.configuration = id;
        p.run = id + "-" + std::to_string(r + 1);
        p.alpha_rad = a;
        for (const auto c : sitfly::kAllCoefficients) {
          const std::size_t k = sitfly::index(c);
          p.has[c] = true;
          p.u[c] = u[k];
          p.value[c] = truth[k] + u[k] * normal(rng);
        }
        pts.push_back(p);
      }
    }
  }
  return pts;
}

void BM_IdentifyCampaign(benchmark::State& state) {
  const auto pts = campaign_points();
  sitfly::identification::CampaignInfo info;
  info.reference.area_m2 = 0.25;
  info.reference.length_m = 0.5;
  const sitfly::identification::IdentifyOptions options;
  int fits = 0;
  for (auto _ : state) {
    fits = 0;
    for (const char* id : {"A", "B", "C"}) {
      const auto r = sitfly::identification::identify_configuration(id, pts, info, options);
      for (const auto& [c, sel] : r.selection) {
        for (const auto& cand : sel.candidates) {
          fits += cand.status == sitfly::identification::Candidate::Status::kAccepted;
        }
      }
      benchmark::DoNotOptimize(r.model.trim.alpha_rad);
    }
  }
  state.counters["accepted_candidates"] = fits;
}
BENCHMARK(BM_IdentifyCampaign)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
