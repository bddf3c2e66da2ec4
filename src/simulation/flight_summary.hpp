// The flight summary: the accumulator that watches every step of a flight and writes
// its Summary (simulate.hpp): running maxima, the time outside the identified alpha and
// sideslip ranges and above the Mach limit, the lateral divergence and its cause
// (Divergence), the speed table; at the end the end values, the means and the flight's
// diagnostics.
#pragma once

#include <limits>
#include <utility>

#include "common/units.hpp"
#include "simulation/stepper.hpp"

namespace sitfly::simulation {

/// |v_cm| relative to the ground, m/s.
double speed_of(const Sample& s);

/// Running maxima, time outside the alpha range, lateral divergence, the speed table;
/// finish() writes the end values, the means and the diagnostics.
class SummaryAccumulator {
 public:
  SummaryAccumulator(const Options& options, std::pair<double, double> beta_range_rad,
                     Summary* summary)
      : o_(options), beta_range_rad_(beta_range_rad), sum_(*summary) {
    sum_.lateral.threshold_deg = o_.divergence_beta_deg;
  }

  /// The state at `s` held for dt seconds (the step that starts there).
  void monitor(const Sample& s, double dt);

  void speed_at(double level_m, const Sample& s) {
    sum_.speed_at.push_back({level_m, s.t_s, speed_of(s), s.v_Bcm_W.z(), s.air.airspeed_mps,
                             rad_to_deg(s.air.alpha_rad)});
  }

  /// The end values, the means and the diagnostics, at the flight's end sample.
  void finish(const Scenario& scenario, const Stepper& stepper, const Sample& end, Result* res);

 private:
  // Sideslip excursions and their causes (simulate.hpp, Divergence).
  void monitor_sideslip(const Sample& s);
  void sideslip_statement(Result* res);

  const Options& o_;
  std::pair<double, double> beta_range_rad_;
  Summary& sum_;
  bool above_ = false;
  bool seen_start_ = false, start_rotates_laterally_ = false, monitored_ = false;
  // The cause of the present motion: the initial condition until the sideslip has been
  // quiet (below half the threshold) for divergence_quiet_s, or from a quiet start;
  // kNone once it has.
  Divergence::Cause chain_ = Divergence::Cause::kInitialCondition;
  double quiet_start_s_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d wind_ref_N_ = Eigen::Vector3d::Zero();
  double first_beta_deg_ = 0.0;
  double wind_turn_deg_ = 0.0;
};

}  // namespace sitfly::simulation
