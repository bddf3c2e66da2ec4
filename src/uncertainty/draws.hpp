// The random draws of the Monte Carlo: the seed of each run and each input, standard
// normal deviates that are the same on every platform, and the model of one draw of the
// tunnel fit's uncertainty.
//
// Draws. The fit input is aero::draw_parameters (aero/model.hpp): for each coefficient (in
// the model's order Cx, Cy, ... Cn) a structure member is picked with its averaging
// weight (a joint Cx+Cz cross-flow member for both at once), and its parameters are
// drawn as p = p_hat + L z, with L L^T = Cov(p_hat) (L = V sqrt(D) from the symmetric
// eigen-decomposition, so a semi-definite covariance is fine), z standard normal by the
// Box-Muller transform (Box & Muller, Ann. Math. Stat. 29 (1958) 610) of uniforms taken
// from std::mt19937_64's 53 high bits. Coefficients other than a joint Cx+Cz block are
// drawn independently (the model file holds no other cross-coefficient covariance).
// Draw k uses the seed draw_seed(seed, k) (SplitMix64 of seed and k; Steele, Lea & Flood,
// OOPSLA 2014) and each input its own generator derived from it (input_seeds), so a
// draw does not depend on the thread that flies it, on the thread count, or on how the
// run is split into shards. The fit and jumper inputs are drawn jointly: independent of
// each other, all in the same draw.
#pragma once

#include <cstdint>
#include <random>

#include "aero/model.hpp"

namespace sitfly::uncertainty {

/// The seed of run `index` under the master seed `seed` (SplitMix64, header).
std::uint64_t draw_seed(std::uint64_t seed, long index);
/// The model of draw `seed` (parameters perturbed as in the header).
aero::Model perturbed_model(const aero::Model& model, std::uint64_t seed);
/// Standard normal deviates by Box-Muller from std::mt19937_64 (the engine's output is
/// fixed by the C++ standard; std::normal_distribution's is not).
class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : engine_(seed) {}
  double next();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace sitfly::uncertainty
