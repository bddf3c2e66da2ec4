// The event locator of a flight: where inside a step the altitude falls through a level
// (the ground, the opening altitude, the speed-report altitudes), and those levels.
//
// Events are zero crossings of altitude(t) - level. Inside the step where the sign
// changes, the crossing time is found by a safeguarded secant (Illinois) iteration on
// tau -> altitude after ONE step of the same method of length tau from the step start
// (Stepper::partial: the event state is as accurate as a step, not interpolated), to
// Options::event_time_tolerance_s.
#pragma once

#include <vector>

#include "simulation/stepper.hpp"

namespace sitfly::simulation {

/// Zero crossings of altitude(t) - level inside a step. g(tau) = altitude of the
/// one-step solution of length tau minus level, g(0) > 0 >= g(h); Illinois variant of
/// regula falsi (Dahlquist & Bjorck, "Numerical Methods", sec. 6.2.3), to the event
/// time tolerance.
class EventLocator {
 public:
  EventLocator(const Dynamics& dynamics, const Stepper& stepper, double time_tolerance_s)
      : d_(dynamics), stepper_(stepper), tol_(time_tolerance_s) {}

  double altitude_m(double t, const StateVector& x) const { return d_.altitude_m(t, x); }

  /// Did the step fall through `level` (from above at its start)?
  bool crosses(const Step& step, double level) const {
    return altitude_m(step.t0, step.x0) > level && altitude_m(step.t1, step.x1) <= level;
  }

  /// The crossing time tau in (0, h] and the state there.
  double locate(const Step& step, double level, StateVector* x_at) const;

 private:
  const Dynamics& d_;
  const Stepper& stepper_;
  double tol_;
};

/// Speed-report levels: multiples of the interval strictly between the stop level and
/// the drop altitude, highest first.
std::vector<double> speed_report_levels(double drop_altitude_m, double stop_level_m,
                                        double interval_m);

}  // namespace sitfly::simulation
