#include "simulation/stepper.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/number_format.hpp"

namespace sitfly::simulation {

void normalise_quaternion(StateVector& x) {
  packed::q_WB_wxyz(x).normalize();
}

double step_turn_rad(const StateVector& x0, const StateVector& x1) {
  const Eigen::Quaterniond dq =
      packed::q_WB(x0).normalized().conjugate() * packed::q_WB(x1).normalized();
  return 2.0 * std::atan2(dq.vec().norm(), std::abs(dq.w()));
}

Stepper::Stepper(const Dynamics& dynamics, const Options& options, double t0, const StateVector& x0)
    : d_(dynamics), o_(options), dp_(options.integrator == Integrator::kDormandPrince) {
  t_ = t0;
  x_ = x0;
  k1_ = d_.derivative(t_, x_, &here_);
  evals_ = 1;
  h_ = dp_ ? std::min(o_.step_s, o_.max_step_s) : o_.step_s;
}

const Step& Stepper::propose(double t_limit) {
  step_.t0 = t_;
  step_.x0 = x_;
  double hs = std::min(h_, t_limit - t_);
  StateVector x_new;
  if (!dp_) {
    x_new = rk4_step(d_, t_, x_, hs, k1_);
    evals_ += 3;
  } else {
    while (true) {
      StateVector err;
      x_new = dormand_prince_step(d_, t_, x_, hs, k1_, &err, &k_next_, &end_sample_);
      evals_ += 6;
      // Hairer I, eq. (4.11): RMS of err_i / (atol + rtol max(|x_i|, |x_new_i|)).
      constexpr int kN = StateVector::RowsAtCompileTime;
      double acc = 0.0;
      for (int i = 0; i < kN; ++i) {
        const double sc = o_.absolute_tolerance +
                          o_.relative_tolerance * std::max(std::abs(x_(i)), std::abs(x_new(i)));
        acc += (err(i) / sc) * (err(i) / sc);
      }
      const double en = std::sqrt(acc / static_cast<double>(kN));
      const double factor = std::clamp(0.9 * std::pow(std::max(en, 1e-10), -0.2), 0.2, 5.0);
      if (en <= 1.0 && x_new.allFinite()) {
        h_ = std::min(hs * factor, o_.max_step_s);
        break;
      }
      ++rejected_;
      hs *= std::isfinite(en) ? std::max(factor, 0.2) : 0.2;
      if (hs < o_.min_step_s) {
        throw Error(fmt::format("step size fell below min_step_s = {} s at t = {} s",
                                format_double(o_.min_step_s), format_double(t_)));
      }
    }
  }
  // The step must resolve the body's rotation (Options::max_rotation_per_step_rad): the
  // rate at its start times its length (Dormand-Prince: the accepted length).
  const double w_radps = here_.vel.w_WB_B.norm();
  if (w_radps * hs > o_.max_rotation_per_step_rad) {
    throw StepRefused(
        "rotation_unresolved",
        fmt::format("the body would turn {} rad in one step (|w| = {} rad/s, h = {} s), above "
                    "max_rotation_per_step_rad = {} rad: the step no longer resolves the "
                    "rotation (RK4 amplifies it beyond 2 sqrt(2) rad per step); the jumper "
                    "spun up, stopped here",
                    format_double(w_radps * hs, 4), format_double(w_radps, 5), format_double(hs),
                    format_double(o_.max_rotation_per_step_rad)));
  }
  // ... and so must the turn the step made, the angle between the attitudes at its ends
  // (2 atan2(|vec(dq)|, |dq_w|) of dq = q0* q1): a rate that grows inside the step (an
  // unstable model) turns the body further than the start's rate says.
  const double turn_rad = step_turn_rad(x_, x_new);
  if (turn_rad > o_.max_rotation_per_step_rad) {
    throw StepRefused(
        "rotation_unresolved",
        fmt::format("the body turned {} rad in one step (|w| = {} rad/s at its start, h = {} s), "
                    "above max_rotation_per_step_rad = {} rad: the rate grew inside the step "
                    "faster than the integrator resolves (an unstable model), stopped here",
                    format_double(turn_rad, 4), format_double(w_radps, 5), format_double(hs),
                    format_double(o_.max_rotation_per_step_rad)));
  }
  ++steps_;
  max_q_error_ = std::max(max_q_error_, std::abs(packed::q_WB_wxyz(x_new).norm() - 1.0));
  normalise_quaternion(x_new);
  if (!x_new.allFinite()) {
    throw Error(fmt::format("the state became non-finite at t = {} s", format_double(t_)));
  }
  step_.h = hs;
  // RK4 time is counted in whole steps (t = n h) so that it does not drift.
  step_.t1 = (!dp_ && hs == o_.step_s) ? static_cast<double>(steps_) * o_.step_s : t_ + hs;
  step_.x1 = x_new;
  return step_;
}

void Stepper::advance() {
  t_ = step_.t1;
  x_ = step_.x1;
  if (dp_) {
    k1_ = k_next_;
    here_ = end_sample_;
    here_.state = State::from_vector(x_);
  } else {
    k1_ = d_.derivative(t_, x_, &here_);
    ++evals_;
  }
}

StateVector Stepper::partial(double tau) const {
  StateVector x = integrator_step(d_, o_.integrator, step_.t0, step_.x0, tau);
  normalise_quaternion(x);
  return x;
}

}  // namespace sitfly::simulation
