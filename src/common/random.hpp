// Portable, seeded random numbers: the virtual tunnel's noise (synth) and the jump-log round
// trip's GNSS and sensor noise (jumplog) draw from these.
//
// std:: distributions differ between standard libraries, so sitfly draws its own
// Gaussians from std::mt19937_64 (whose output sequence is fixed by the standard):
// uniform u = (53 high bits) * 2^-53 in (0, 1], Box-Muller (Box & Muller 1958)
// z = sqrt(-2 ln u1) cos(2 pi u2), the sine partner kept for the next call.
//
// Ar1 is a first-order autoregressive (Gauss-Markov) process sampled every dt with
// correlation time tau: x_{n+1} = phi x_n + sqrt(1 - phi^2) sigma w_n, phi = exp(-dt/tau),
// stationary std sigma and autocorrelation phi^lag (e.g. Box & Jenkins, Time Series
// Analysis, ch. 3). reset() draws x from the stationary distribution.
//
// derive_seed() gives independent streams per run: SplitMix64 (Steele et al. 2014) of
// the campaign seed and the stream number.
#pragma once

#include <cstdint>
#include <random>

namespace sitfly {

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in (0, 1].
  double uniform();
  /// Standard normal (Box-Muller).
  double normal();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

class Ar1 {
 public:
  Ar1(double sigma, double tau_s, double dt_s);
  void reset(Rng& rng);
  double value() const { return x_; }
  /// Advance one sample and return the new value.
  double next(Rng& rng);

 private:
  double sigma_ = 0.0;
  double phi_ = 0.0;
  double x_ = 0.0;
};

}  // namespace sitfly
