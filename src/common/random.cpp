#include "common/random.hpp"

#include <cmath>

#include "common/units.hpp"

namespace sitfly {

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  // SplitMix64 finaliser applied to seed + golden-ratio multiple of the stream.
  std::uint64_t z = seed + (stream + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

double Rng::uniform() {
  // 53 random bits -> (0, 1]; never 0, so log() below is finite.
  return (static_cast<double>(engine_() >> 11U) + 1.0) * 0x1.0p-53;
}

double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double r = std::sqrt(-2.0 * std::log(uniform()));
  const double theta = 2.0 * kPi * uniform();
  spare_ = r * std::sin(theta);
  has_spare_ = true;
  return r * std::cos(theta);
}

Ar1::Ar1(double sigma, double tau_s, double dt_s)
    : sigma_(sigma), phi_(tau_s > 0.0 ? std::exp(-dt_s / tau_s) : 0.0) {}

void Ar1::reset(Rng& rng) {
  x_ = sigma_ == 0.0 ? 0.0 : sigma_ * rng.normal();
}

double Ar1::next(Rng& rng) {
  if (sigma_ == 0.0) {
    return 0.0;
  }
  x_ = phi_ * x_ + std::sqrt(1.0 - phi_ * phi_) * sigma_ * rng.normal();
  return x_;
}

}  // namespace sitfly
