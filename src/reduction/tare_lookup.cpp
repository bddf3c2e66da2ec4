// Spec steps 3 and 4 per sample: tare_lookup.hpp.
#include "reduction/tare_lookup.hpp"

#include <limits>

#include <fmt/format.h>

#include "common/units.hpp"

namespace sitfly::reduction {

TareLookup::TareLookup(const campaign::Campaign& c, const campaign::RunSpec& run,
                       const TareTable* weight, const TareTable* support)
    : c_(c),
      run_(run),
      weight_(weight),
      support_(support),
      cached_alpha_deg_(std::numeric_limits<double>::quiet_NaN()),
      cached_beta_deg_(std::numeric_limits<double>::quiet_NaN()) {}

std::optional<TareMiss> TareLookup::at(double alpha_deg, double beta_deg) {
  if (alpha_deg == cached_alpha_deg_ && beta_deg == cached_beta_deg_) {
    return std::nullopt;
  }
  // Step 3: weight tare; step 4: support tare per unit q.
  if (weight_ != nullptr) {
    const auto t = weight_->at(alpha_deg, beta_deg, why_);
    if (!t) {
      return TareMiss{"outside_tare_sweep", fmt::format("{} (tare run '{}')", why_, run_.tare)};
    }
    weight_tare_ = *t;
  } else {
    weight_tare_ =
        analytic_weight_tare(*c_.model.mass_kg, *c_.model.cg_from_bmc_m, deg_to_rad(alpha_deg),
                             deg_to_rad(beta_deg), c_.balance.axes);
  }
  if (support_ != nullptr) {
    const auto t = support_->at(alpha_deg, beta_deg, why_);
    if (!t) {
      return TareMiss{"outside_support_sweep",
                      fmt::format("{} (support run '{}')", why_, run_.support)};
    }
    support_per_q_ = *t;
  }
  cached_alpha_deg_ = alpha_deg;
  cached_beta_deg_ = beta_deg;
  return std::nullopt;
}

}  // namespace sitfly::reduction
