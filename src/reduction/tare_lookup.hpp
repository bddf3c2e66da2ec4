// The tares of a wind run, looked up per sample (spec
// ../shared/spec/tunnel-campaign-format.md, "Reduction, in order", steps 3 and 4): the
// weight tare from the run's tare table or, without a tare run, the analytic weight tare;
// the support tare per unit q from its support run, if any (tables: tares.hpp). The
// loads net of both go on to the per-sample work (sample.hpp).
#pragma once

#include <map>
#include <optional>
#include <string>

#include "campaign/campaign.hpp"
#include "reduction/tares.hpp"

namespace sitfly::reduction {

using campaign::Vector6d;

/// The tare tables of a campaign's tare and support runs, by run id.
using TareTables = std::map<std::string, TareTable>;

/// Why a sample's tare could not be looked up (a point-level Diagnostic).
struct TareMiss {
  std::string rule;  ///< "outside_tare_sweep" or "outside_support_sweep"
  std::string message;
};

class TareLookup {
 public:
  /// `weight`/`support`: the wind run's tare and support tables (nullptr: none; no weight
  /// table means the analytic tare from the campaign's model.mass_kg and cg_from_bmc_m).
  /// The tables outlive the lookup.
  TareLookup(const campaign::Campaign& c, const campaign::RunSpec& run, const TareTable* weight,
             const TareTable* support);

  /// The tares at a sample's set angles (worked out again only when they change), or the
  /// reason they cannot be.
  std::optional<TareMiss> at(double alpha_deg, double beta_deg);

  /// Loads net of the tares of the last at(): F - W(a, b) - S(a, b) q (steps 3, 4).
  Vector6d net(const Vector6d& loads, double q_Pa) const {
    return loads - weight_tare_ - support_per_q_ * q_Pa;
  }

 private:
  const campaign::Campaign& c_;
  const campaign::RunSpec& run_;
  const TareTable* weight_;
  const TareTable* support_;
  double cached_alpha_deg_;
  double cached_beta_deg_;
  Vector6d weight_tare_ = Vector6d::Zero();
  Vector6d support_per_q_ = Vector6d::Zero();  ///< N/Pa
  std::string why_;
};

}  // namespace sitfly::reduction
