// The stepper of a flight: the integrator (integrators.hpp) with its step control, the
// rules every step must satisfy, and the quaternion's renormalisation; simulate()'s
// building block, with the event locator (events.hpp) and the output sampler
// (output_sampling.hpp).
//
// Dormand-Prince steps are adapted (Hairer I, sec. II.4: error norm with atol + rtol |x|,
// step factor 0.9 err^(-1/5) limited to [0.2, 5]); RK4 steps are Options::step_s, the
// clock counted in whole steps. After every accepted step the quaternion is renormalised
// (projection onto |q| = 1; the drift per step is O(h^5), the projection keeps it at
// round-off).
#pragma once

#include <string>
#include <utility>

#include "common/error.hpp"
#include "simulation/integrators.hpp"
#include "simulation/simulate.hpp"

namespace sitfly::simulation {

/// A step refused by a rule of the integration; `rule` names the flight's Diagnostic.
class StepRefused : public Error {
 public:
  StepRefused(std::string rule, const std::string& message)
      : Error(message), rule_(std::move(rule)) {}
  const std::string& rule() const { return rule_; }

 private:
  std::string rule_;
};

void normalise_quaternion(StateVector& x);

/// The angle the body turned from state x0 to x1, rad in [0, pi]: that of the rotation
/// q0* q1 (the quaternions normalised), 2 atan2(|vec|, |w|).
double step_turn_rad(const StateVector& x0, const StateVector& x1);

/// One accepted step (t0, x0) -> (t1, x1), x1 renormalised. The stepper keeps the
/// current point with its derivative k1 and the Sample there (both free by-products
/// of the last evaluation), so that a step costs 4 evaluations (RK4) or 6 (FSAL).
struct Step {
  double t0 = 0.0;
  double h = 0.0;   ///< length actually integrated
  double t1 = 0.0;  ///< t0 + h; for full RK4 steps n * step_s (no drift of the clock)
  StateVector x0 = StateVector::Zero();
  StateVector x1 = StateVector::Zero();
};

class Stepper {
 public:
  Stepper(const Dynamics& dynamics, const Options& options, double t0, const StateVector& x0);

  double t() const { return t_; }
  const StateVector& x() const { return x_; }
  /// Everything the equations know at the current point.
  const Sample& here() const { return here_; }

  /// Take one accepted step of at most the current step size, ending no later than
  /// t_limit. Throws sitfly::Error when the step size underflows or the state becomes
  /// non-finite, StepRefused when the step breaks a rule of the integration. The stepper
  /// stays at the start until advance().
  const Step& propose(double t_limit);

  /// Move to the end of the proposed step.
  void advance();

  /// The one-step solution of length tau from the start of the proposed step,
  /// renormalised: event states and output samples are as accurate as a step.
  StateVector partial(double tau) const;

  /// Stop at (t, x) (an event inside the proposed step).
  void stop_at(double t, const StateVector& x) {
    t_ = t;
    x_ = x;
  }

  long steps() const { return steps_; }
  long rejected() const { return rejected_; }
  long evaluations() const { return evals_; }
  double max_quaternion_norm_error() const { return max_q_error_; }

 private:
  const Dynamics& d_;
  const Options& o_;
  bool dp_;
  double t_ = 0.0;
  StateVector x_;
  StateVector k1_;
  Sample here_;
  double h_ = 0.0;
  Step step_;
  StateVector k_next_;  // Dormand-Prince FSAL: f at the end of the proposed step
  Sample end_sample_;   // and the Sample there
  long steps_ = 0;
  long rejected_ = 0;
  long evals_ = 0;
  double max_q_error_ = 0.0;
};

}  // namespace sitfly::simulation
