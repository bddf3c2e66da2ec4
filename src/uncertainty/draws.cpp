#include "uncertainty/draws.hpp"

#include <cmath>

#include "common/units.hpp"

namespace sitfly::uncertainty {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  // SplitMix64 finaliser (Steele, Lea & Flood 2014).
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27U)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31U);
}

}  // namespace

std::uint64_t draw_seed(std::uint64_t seed, long index) {
  return splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(index));
}

double GaussianSource::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Uniforms in (0, 1) from the 53 high bits; u1 > 0 keeps the log finite.
  const auto uniform = [this] { return (static_cast<double>(engine_() >> 11U) + 0.5) * 0x1.0p-53; };
  const double u1 = uniform();
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  spare_ = radius * std::sin(2.0 * kPi * u2);
  has_spare_ = true;
  return radius * std::cos(2.0 * kPi * u2);
}

aero::Model perturbed_model(const aero::Model& model, std::uint64_t seed) {
  // One draw from the identification uncertainty: structure member and parameters
  // (aero::draw_parameters, model.hpp), so averaged and joint Cx+Cz models spread as
  // their unconditional bands.
  GaussianSource gauss(seed);
  return aero::draw_parameters(model, [&gauss] { return gauss.next(); });
}

}  // namespace sitfly::uncertainty
