// Synthetic reduced points for the identification tests: a known truth per
// coefficient, known Gaussian noise (Box-Muller on std::mt19937_64, portable), a sweep
// of runs over an alpha range.
#pragma once

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "aero/model.hpp"
#include "common/units.hpp"
#include "identification/identify.hpp"

namespace sitfly::identification::testing {

/// Standard normal deviates, Box-Muller (Box & Muller 1958), deterministic per seed.
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = 0.0;
    do {
      u1 = uniform();
    } while (u1 <= 0.0);
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * kPi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * kPi * u2);
  }

 private:
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  std::mt19937_64 rng_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

/// alpha grid of one run: n points evenly from lo to hi (degrees), in radians.
inline std::vector<double> sweep_rad(double lo_deg, double hi_deg, int n) {
  std::vector<double> a;
  for (int i = 0; i < n; ++i) {
    a.push_back(deg_to_rad(lo_deg + (hi_deg - lo_deg) * i / (n - 1)));
  }
  return a;
}

using Truth = std::function<double(aero::Coefficient, double)>;

/// Points of `configuration`: `runs` runs over the same sweep, each coefficient
/// truth(c, alpha) + u * N(0, 1) with stated uncertainty u[c].
inline std::vector<Point> make_points(const std::string& configuration, const Truth& truth,
                                      const std::array<double, 6>& u,
                                      const std::vector<double>& alpha_rad, int runs, Normal& noise,
                                      const std::array<bool, 6>& has = {true, true, true, true,
                                                                        true, true}) {
  std::vector<Point> pts;
  for (int r = 0; r < runs; ++r) {
    for (std::size_t i = 0; i < alpha_rad.size(); ++i) {
      Point p;
      p.configuration = configuration;
      p.run = configuration + "-" + std::to_string(r + 1);
      p.point = std::to_string(i + 1);
      p.alpha_rad = alpha_rad[i];
      for (const auto c : aero::kAllCoefficients) {
        const auto k = static_cast<std::size_t>(c);
        p.has[c] = has[k];
        p.u[c] = u[k];
        p.value[c] = truth(c, alpha_rad[i]) + u[k] * noise();
      }
      pts.push_back(p);
    }
  }
  return pts;
}

}  // namespace sitfly::identification::testing
