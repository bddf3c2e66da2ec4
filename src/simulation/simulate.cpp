#include "simulation/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "common/bisection.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "simulation/earth.hpp"

namespace sitfly::simulation {

std::string_view name(Integrator integrator) {
  return integrator == Integrator::kRk4 ? "rk4" : "dormand-prince";
}
std::string_view name(Mode mode) {
  return mode == Mode::kFull6Dof ? "6dof" : "longitudinal";
}
std::optional<Integrator> integrator_from_name(std::string_view name) {
  if (name == "dopri5") {
    return Integrator::kDormandPrince;
  }
  for (const auto i : {Integrator::kRk4, Integrator::kDormandPrince}) {
    if (simulation::name(i) == name) {
      return i;
    }
  }
  return std::nullopt;
}
std::optional<Mode> mode_from_name(std::string_view name) {
  for (const auto m : {Mode::kFull6Dof, Mode::kLongitudinal}) {
    if (simulation::name(m) == name) {
      return m;
    }
  }
  return std::nullopt;
}
std::string_view name(Status status) {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kMaxTime:
      return "max_time";
    case Status::kFailed:
      return "failed";
  }
  return "failed";
}

std::string_view name(Divergence::Cause cause) {
  switch (cause) {
    case Divergence::Cause::kInitialCondition:
      return "initial_condition";
    case Divergence::Cause::kWindChange:
      return "wind_change";
    case Divergence::Cause::kGrowth:
      return "growth";
    case Divergence::Cause::kNone:
      break;
  }
  return "none";
}

namespace {


// ---- Integrators --------------------------------------------------------------------

// Dormand-Prince 5(4) tableau (Dormand & Prince 1980; Hairer I, Table II.5.2).
constexpr double kC2 = 1.0 / 5, kC3 = 3.0 / 10, kC4 = 4.0 / 5, kC5 = 8.0 / 9;
constexpr double kA21 = 1.0 / 5;
constexpr double kA31 = 3.0 / 40, kA32 = 9.0 / 40;
constexpr double kA41 = 44.0 / 45, kA42 = -56.0 / 15, kA43 = 32.0 / 9;
constexpr double kA51 = 19372.0 / 6561, kA52 = -25360.0 / 2187, kA53 = 64448.0 / 6561,
                 kA54 = -212.0 / 729;
constexpr double kA61 = 9017.0 / 3168, kA62 = -355.0 / 33, kA63 = 46732.0 / 5247, kA64 = 49.0 / 176,
                 kA65 = -5103.0 / 18656;
constexpr double kB1 = 35.0 / 384, kB3 = 500.0 / 1113, kB4 = 125.0 / 192, kB5 = -2187.0 / 6784,
                 kB6 = 11.0 / 84;
// e = b(5th) - b(4th): b4th = (5179/57600, 0, 7571/16695, 393/640, -92097/339200,
// 187/2100, 1/40).
constexpr double kE1 = kB1 - 5179.0 / 57600, kE3 = kB3 - 7571.0 / 16695, kE4 = kB4 - 393.0 / 640,
                 kE5 = kB5 + 92097.0 / 339200, kE6 = kB6 - 187.0 / 2100, kE7 = -1.0 / 40;

StateVector rk4(const Dynamics& d, double t, const StateVector& x, double h,
                const StateVector& k1) {
  const StateVector k2 = d.derivative(t + 0.5 * h, x + 0.5 * h * k1);
  const StateVector k3 = d.derivative(t + 0.5 * h, x + 0.5 * h * k2);
  const StateVector k4 = d.derivative(t + h, x + h * k3);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// One Dormand-Prince step from (t, x) with k1 = f(t, x). Returns the 5th-order solution,
// its error estimate and k7 = f(t + h, x_new) (FSAL), with the sample at x_new if asked.
StateVector dopri(const Dynamics& d, double t, const StateVector& x, double h,
                  const StateVector& k1, StateVector* error, StateVector* k7_out,
                  Sample* end_sample) {
  const StateVector k2 = d.derivative(t + kC2 * h, x + h * (kA21 * k1));
  const StateVector k3 = d.derivative(t + kC3 * h, x + h * (kA31 * k1 + kA32 * k2));
  const StateVector k4 = d.derivative(t + kC4 * h, x + h * (kA41 * k1 + kA42 * k2 + kA43 * k3));
  const StateVector k5 =
      d.derivative(t + kC5 * h, x + h * (kA51 * k1 + kA52 * k2 + kA53 * k3 + kA54 * k4));
  const StateVector k6 =
      d.derivative(t + h, x + h * (kA61 * k1 + kA62 * k2 + kA63 * k3 + kA64 * k4 + kA65 * k5));
  StateVector x_new = x + h * (kB1 * k1 + kB3 * k3 + kB4 * k4 + kB5 * k5 + kB6 * k6);
  if (error != nullptr || k7_out != nullptr) {
    const StateVector k7 = d.derivative(t + h, x_new, end_sample);
    if (error != nullptr) {
      *error = h * (kE1 * k1 + kE3 * k3 + kE4 * k4 + kE5 * k5 + kE6 * k6 + kE7 * k7);
    }
    if (k7_out != nullptr) {
      *k7_out = k7;
    }
  }
  return x_new;
}

void normalise_quaternion(StateVector& x) {
  packed::q_WB_wxyz(x).normalize();
}

void check_options(const Options& o) {
  auto positive = [](double v, const char* key) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw Error(fmt::format("simulation options: '{}' must be a positive number (got {})", key,
                              format_double(v)));
    }
  };
  positive(o.step_s, "step_s");
  positive(o.max_time_s, "max_time_s");
  positive(o.event_time_tolerance_s, "event_time_tolerance_s");
  positive(o.speed_report_interval_m, "speed_report_interval_m");
  positive(o.max_mach, "max_mach");
  positive(o.max_rotation_per_step_rad, "max_rotation_per_step_rad");
  if (o.integrator == Integrator::kDormandPrince) {
    positive(o.relative_tolerance, "relative_tolerance");
    positive(o.absolute_tolerance, "absolute_tolerance");
    positive(o.max_step_s, "max_step_s");
    positive(o.min_step_s, "min_step_s");
  }
}

double speed_of(const Sample& s) {
  return s.v_Bcm_W.norm();
}

/// A step refused by a rule of the integration; `rule` names the flight's Diagnostic.
class StepRefused : public Error {
 public:
  StepRefused(std::string rule, const std::string& message)
      : Error(message), rule_(std::move(rule)) {}
  const std::string& rule() const { return rule_; }

 private:
  std::string rule_;
};

// Two times closer than this are the same output instant (step ends vs k * interval).
constexpr double kSameTime_s = 1e-9;

// ---- Stepper: the integrator with its step control ----------------------------------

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
  Stepper(const Dynamics& dynamics, const Options& options, double t0, const StateVector& x0)
      : d_(dynamics), o_(options), dp_(options.integrator == Integrator::kDormandPrince) {
    t_ = t0;
    x_ = x0;
    k1_ = d_.derivative(t_, x_, &here_);
    evals_ = 1;
    h_ = dp_ ? std::min(o_.step_s, o_.max_step_s) : o_.step_s;
  }

  double t() const { return t_; }
  const StateVector& x() const { return x_; }
  /// Everything the equations know at the current point.
  const Sample& here() const { return here_; }

  /// Take one accepted step of at most the current step size, ending no later than
  /// t_limit. Throws sitfly::Error when the step size underflows or the state becomes
  /// non-finite. The stepper stays at the start until advance().
  const Step& propose(double t_limit) {
    step_.t0 = t_;
    step_.x0 = x_;
    double hs = std::min(h_, t_limit - t_);
    StateVector x_new;
    if (!dp_) {
      x_new = rk4(d_, t_, x_, hs, k1_);
      evals_ += 3;
    } else {
      while (true) {
        StateVector err;
        x_new = dopri(d_, t_, x_, hs, k1_, &err, &k_next_, &end_sample_);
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

  /// Move to the end of the proposed step.
  void advance() {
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

  /// The one-step solution of length tau from the start of the proposed step,
  /// renormalised: event states and output samples are as accurate as a step.
  StateVector partial(double tau) const {
    StateVector x = integrator_step(d_, o_.integrator, step_.t0, step_.x0, tau);
    normalise_quaternion(x);
    return x;
  }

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

// ---- Event locator ----------------------------------------------------------------------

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
  double locate(const Step& step, double level, StateVector* x_at) const {
    double a = 0.0, fa = altitude_m(step.t0, step.x0) - level;
    double b = step.h, fb = altitude_m(step.t1, step.x1) - level;
    StateVector xb = StateVector::Zero();
    bool have_xb = false;
    for (int iter = 0; iter < 200 && fb != 0.0 && std::abs(b - a) > tol_; ++iter) {
      double c = (a * fb - b * fa) / (fb - fa);
      if (!(c > std::min(a, b) && c < std::max(a, b))) {
        c = 0.5 * (a + b);
      }
      StateVector xc = stepper_.partial(c);
      const double fc = altitude_m(step.t0 + c, xc) - level;
      if ((fc > 0.0) == (fb > 0.0)) {
        fa *= 0.5;  // Illinois: the retained end is halved
      } else {
        a = b;
        fa = fb;
      }
      b = c;
      fb = fc;
      xb = xc;
      have_xb = true;
      if (fc == 0.0) {
        break;
      }
    }
    *x_at = have_xb ? xb : stepper_.partial(b);
    return b;
  }

 private:
  const Dynamics& d_;
  const Stepper& stepper_;
  double tol_;
};

// ---- Output sampler ---------------------------------------------------------------------

/// The trajectory: the start, every output instant k * interval (inside a step by a
/// partial step from its start; at a step end the step-end sample), and the end.
class OutputSampler {
 public:
  OutputSampler(const Options& options, std::vector<Sample>* trajectory)
      : o_(options), out_(options.record_trajectory ? trajectory : nullptr) {
    every_step_ = o_.output_interval_s <= 0.0;
    // Output instants k * interval; when the interval is 1/n s they are computed as k / n,
    // which is the correctly rounded decimal (0.3, not 0.30000000000000004).
    const double per_second = every_step_ ? 0.0 : 1.0 / o_.output_interval_s;
    whole_per_second_ =
        !every_step_ && std::abs(per_second - std::round(per_second)) < 1e-9 && per_second >= 1.0;
    per_second_ = std::round(per_second);
  }

  void start(const Sample& s) {
    if (out_ != nullptr) {
      out_->push_back(s);
    }
  }

  /// Samples strictly inside (step.t0, t_end).
  void inside(const Dynamics& d, const Stepper& stepper, const Step& step, double t_end) {
    if (out_ == nullptr || every_step_) {
      return;
    }
    while (time(index_) < t_end - kSameTime_s) {
      const double to = time(index_);
      out_->push_back(d.sample(to, stepper.partial(to - step.t0)));
      ++index_;
    }
  }

  /// At a step end: every step, or when it is (within kSameTime_s) an output instant.
  void at_step_end(const Sample& s) {
    if (out_ == nullptr) {
      return;
    }
    if (every_step_) {
      out_->push_back(s);
    } else if (std::abs(time(index_) - s.t_s) <= kSameTime_s) {
      out_->push_back(s);
      out_->back().t_s = time(index_);
      ++index_;
    }
  }

  /// The final sample (an event ends the flight).
  void end(const Sample& s) {
    if (out_ != nullptr) {
      out_->push_back(s);
    }
  }

 private:
  double time(long k) const {
    return whole_per_second_ ? static_cast<double>(k) / per_second_
                             : static_cast<double>(k) * o_.output_interval_s;
  }

  const Options& o_;
  std::vector<Sample>* out_;
  bool every_step_ = false;
  bool whole_per_second_ = false;
  double per_second_ = 0.0;
  long index_ = 1;
};

// ---- Summary accumulator ----------------------------------------------------------------

/// A roll or yaw rate at t = 0 above this makes the start a motion of its own (Divergence,
/// simulate.hpp): 1e-3 rad/s, 14 times the Earth's rate, far below a jumper thrown
/// spinning (0.1 rad/s and more).
constexpr double kQuietStartLateralRate_radps = 1e-3;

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
  void monitor(const Sample& s, double dt) {
    if (!seen_start_) {
      // The start's lateral motion (Divergence, simulate.hpp): a roll or yaw rate.
      seen_start_ = true;
      start_rotates_laterally_ =
          std::hypot(s.air.w_WB_B.x(), s.air.w_WB_B.z()) > kQuietStartLateralRate_radps;
    }
    const double speed = speed_of(s);
    if (speed > sum_.max_speed_mps) {
      sum_.max_speed_mps = speed;
      sum_.max_speed_time_s = s.t_s;
      sum_.max_speed_altitude_m = s.altitude_m;
    }
    sum_.max_airspeed_mps = std::max(sum_.max_airspeed_mps, s.air.airspeed_mps);
    sum_.max_mach = std::max(sum_.max_mach, s.mach);
    if (!s.aero.in_alpha_range) {
      sum_.time_outside_alpha_range_s += dt;
    }
    if (s.air.beta_rad < beta_range_rad_.first || s.air.beta_rad > beta_range_rad_.second) {
      sum_.time_outside_beta_range_s += dt;
    }
    if (s.mach > o_.max_mach) {
      sum_.time_above_max_mach_s += dt;
    }
    if (s.air.airspeed_mps > o_.divergence_min_airspeed_mps) {
      monitor_sideslip(s);
    }
  }

  void speed_at(double level_m, const Sample& s) {
    sum_.speed_at.push_back({level_m, s.t_s, speed_of(s), s.v_Bcm_W.z(), s.air.airspeed_mps,
                             rad_to_deg(s.air.alpha_rad)});
  }

  void finish(const Scenario& scenario, const Stepper& stepper, const Sample& end, Result* res) {
    const double t = end.t_s;
    sum_.fall_time_s = t;
    sum_.drift_north_m = end.north_m - scenario.initial.north_m;
    sum_.drift_east_m = end.east_m - scenario.initial.east_m;
    sum_.drift_m = std::hypot(sum_.drift_north_m, sum_.drift_east_m);
    sum_.end_speed_mps = speed_of(end);
    sum_.end_airspeed_mps = end.air.airspeed_mps;
    monitor(end, 0.0);
    sum_.steps = stepper.steps();
    sum_.rejected_steps = stepper.rejected();
    sum_.derivative_evaluations = stepper.evaluations();
    sum_.max_quaternion_norm_error = stepper.max_quaternion_norm_error();
    if (!res->trajectory.empty()) {
      double acc = 0.0;
      int n = 0;
      for (const Sample& s : res->trajectory) {
        if (s.t_s >= t - 5.0) {
          acc += s.air.alpha_rad;
          ++n;
        }
      }
      if (n > 0) {
        sum_.mean_alpha_last_5s_deg = rad_to_deg(acc / n);
      }
    }
    sideslip_statement(res);
    if (sum_.time_outside_alpha_range_s > 0.0) {
      const auto [lo, hi] = scenario.dynamics->aero().alpha_range_rad();
      res->diagnostics.push_back(
          {"", 0, "", "outside_alpha_range",
           fmt::format("{} s of the flight outside the identified alpha range [{}, {}] deg "
                       "(coefficients held at the range ends)",
                       format_double(sum_.time_outside_alpha_range_s, 6),
                       format_double(rad_to_deg(lo), 6), format_double(rad_to_deg(hi), 6))});
    }
    if (sum_.time_outside_beta_range_s > 0.0) {
      res->diagnostics.push_back(
          {"", 0, "", "outside_beta_range",
           fmt::format("{} s of the flight outside the identified sideslip range [{}, {}] deg "
                       "(every sideslip load there is an estimate, not a measurement)",
                       format_double(sum_.time_outside_beta_range_s, 6),
                       format_double(rad_to_deg(beta_range_rad_.first), 6),
                       format_double(rad_to_deg(beta_range_rad_.second), 6))});
    }
    if (sum_.time_above_max_mach_s > 0.0) {
      res->diagnostics.push_back(
          {"", 0, "", "above_max_mach",
           fmt::format("{} s of the flight above Mach {} (max Mach {}): the identified "
                       "coefficients are low-speed data",
                       format_double(sum_.time_above_max_mach_s, 6), format_double(o_.max_mach),
                       format_double(sum_.max_mach, 4))});
    }
  }

 private:
  // Sideslip excursions and their causes (simulate.hpp, Divergence).
  void monitor_sideslip(const Sample& s) {
    Divergence& d = sum_.lateral;
    const double thr = o_.divergence_beta_deg;
    const double b = std::abs(rad_to_deg(s.air.beta_rad));
    d.max_abs_beta_deg = std::max(d.max_abs_beta_deg, b);
    // The wind at Ro in the local NED: ground-relative minus air-relative velocity.
    const Eigen::Vector3d& e = s.euler_rad;
    const Eigen::Matrix3d R_NB = (Eigen::AngleAxisd(e.z(), Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(e.y(), Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(e.x(), Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
    const Eigen::Vector3d wind_N = s.v_WRo_N_mps - R_NB * s.air.v_air_B;
    if (!monitored_) {
      // A start without sideslip or lateral rotation (a release in calm air, in trim or
      // not) is quiet: what comes later grew, or came with the wind (simulate.hpp).
      monitored_ = true;
      if (!start_rotates_laterally_ && b <= 0.5 * thr) {
        chain_ = Divergence::Cause::kNone;
        wind_ref_N_ = wind_N;
      }
    }
    if (b <= 0.5 * thr) {
      quiet_start_s_ = std::isnan(quiet_start_s_) ? s.t_s : quiet_start_s_;
      if (s.t_s - quiet_start_s_ >= o_.divergence_quiet_s) {
        // Quiet: the wind of a quiet flight is the reference; the motion that made the
        // excursions before, if any, is over.
        wind_ref_N_ = wind_N;
        if (chain_ != Divergence::Cause::kNone && d.detected && std::isnan(d.settled_t_s) &&
            d.cause != Divergence::Cause::kGrowth) {
          d.settled_t_s = quiet_start_s_;
        }
        chain_ = Divergence::Cause::kNone;
      }
    } else {
      quiet_start_s_ = kNaN;
    }
    if (b <= thr) {
      above_ = false;
      return;
    }
    if (above_) {
      return;
    }
    above_ = true;                     // an excursion begins: its cause
    Divergence::Cause cause = chain_;  // not quiet since the last cause: still its motion
    if (cause == Divergence::Cause::kNone) {
      // How far the wind alone turned the flow since the quiet reference: the angle
      // between the air-relative velocities with the quiet wind and with today's, at the
      // present ground velocity. A turn of half the threshold takes a quiet sideslip
      // (below half) past the threshold without any growth.
      const Eigen::Vector3d then_N = s.v_WRo_N_mps - wind_ref_N_;
      const Eigen::Vector3d now_N = s.v_WRo_N_mps - wind_N;
      const double turn_deg = rad_to_deg(std::atan2(then_N.cross(now_N).norm(), then_N.dot(now_N)));
      cause = turn_deg >= 0.5 * thr ? Divergence::Cause::kWindChange : Divergence::Cause::kGrowth;
      wind_turn_deg_ = turn_deg;
      chain_ = cause;
    }
    if (!d.detected) {
      d.detected = true;
      d.t_s = s.t_s;
      d.cause = cause;
      first_beta_deg_ = b;
    }
    if (cause == Divergence::Cause::kGrowth && !d.growth_detected) {
      d.growth_detected = true;
      d.growth_t_s = s.t_s;
    }
  }

  void sideslip_statement(Result* res) {
    Divergence& d = sum_.lateral;
    const std::string thr = format_double(o_.divergence_beta_deg);
    const std::string max = format_double(d.max_abs_beta_deg, 4);
    if (!d.detected) {
      d.statement = fmt::format("no lateral divergence: max |beta| = {} deg", max);
      return;
    }
    const std::string t = format_double(d.t_s, 6);
    std::string first;
    std::string kind;
    switch (d.cause) {
      case Divergence::Cause::kInitialCondition:
        kind = "initial_sideslip";
        first = fmt::format(
            "sideslip from the initial condition: |beta| = {} deg (above {} deg) at t = {} s, "
            "before the flight had ever been quiet (released across the wind, thrown sideways or "
            "started off trim); it did not grow from a small sideslip",
            format_double(first_beta_deg_, 4), thr, t);
        break;
      case Divergence::Cause::kWindChange:
        kind = "wind_sideslip";
        first = fmt::format(
            "sideslip from a change of the wind (gust or shear): |beta| exceeded {} deg at t "
            "= {} s, the wind having turned the flow by {} deg since the flight was last quiet",
            thr, t, format_double(wind_turn_deg_, 4));
        break;
      default:
        break;
    }
    std::string growth;
    if (d.growth_detected) {
      growth = fmt::format(
          "lateral divergence: |beta| exceeded {} deg at t = {} s (max |beta| = {} deg); the "
          "sideslip grew in flight with the wind unchanged (round-off, an asymmetry or an "
          "unstable lateral mode), see `sitfly validate` for the modes",
          thr, format_double(d.growth_t_s, 6), max);
    }
    if (!first.empty()) {
      first += std::isnan(d.settled_t_s)
                   ? fmt::format(", and stayed above it (max |beta| = {} deg)", max)
                   : fmt::format(", quiet (|beta| below {} deg) from t = {} s",
                                 format_double(0.5 * o_.divergence_beta_deg),
                                 format_double(d.settled_t_s, 6));
      res->diagnostics.push_back({"", 0, "t=" + t, kind, first});
    }
    if (!growth.empty()) {
      res->diagnostics.push_back(
          {"", 0, "t=" + format_double(d.growth_t_s, 6), "lateral_divergence", growth});
    }
    d.statement = first.empty() ? growth : growth.empty() ? first : first + "; then " + growth;
  }

  const Options& o_;
  std::pair<double, double> beta_range_rad_;
  Summary& sum_;
  bool above_ = false;
  bool seen_start_ = false, start_rotates_laterally_ = false, monitored_ = false;
  // The cause of the present motion: the initial condition until the sideslip has been
  // quiet (below half the threshold) for divergence_quiet_s, or from a quiet start;
  // kNone once it has.
  Divergence::Cause chain_ = Divergence::Cause::kInitialCondition;
  double quiet_start_s_ = kNaN;
  Eigen::Vector3d wind_ref_N_ = Eigen::Vector3d::Zero();
  double first_beta_deg_ = 0.0;
  double wind_turn_deg_ = 0.0;
};

/// Speed-report levels: multiples of the interval strictly between the stop level and
/// the drop altitude, highest first.
std::vector<double> speed_report_levels(double drop_altitude_m, double stop_level_m,
                                        double interval_m) {
  std::vector<double> levels;
  for (double z = std::ceil(drop_altitude_m / interval_m - 1.0) * interval_m; z > stop_level_m;
       z -= interval_m) {
    if (z < drop_altitude_m) {
      levels.push_back(z);
    }
  }
  return levels;
}

}  // namespace

StateVector integrator_step(const Dynamics& dynamics, Integrator integrator, double t_s,
                            const StateVector& x, double h_s, StateVector* error) {
  const StateVector k1 = dynamics.derivative(t_s, x);
  if (integrator == Integrator::kRk4) {
    if (error != nullptr) {
      error->setZero();
    }
    return rk4(dynamics, t_s, x, h_s, k1);
  }
  return dopri(dynamics, t_s, x, h_s, k1, error, nullptr, nullptr);
}

// ---- Trim and initial state ---------------------------------------------------------------

double static_trim_alpha_rad(const AeroModel& aero, const body::MassState& mass) {
  const Eigen::Vector3d c = mass.properties.com_m;
  if (const std::optional<double> known = aero.known_static_trim_alpha_rad(c)) {
    return *known;  // this search, made when the model was built
  }
  // Pitching moment about the CoM at beta = 0, no rotation; its sign does not depend on
  // V or rho (loads scale with q), so any representative air will do.
  auto moment = [&](double alpha) {
    const double V = 50.0;
    const AirData air = make_air_data(V * Eigen::Vector3d(std::cos(alpha), 0.0, std::sin(alpha)),
                                      Eigen::Vector3d::Zero(), 1.225, 340.0, 0.0);
    const AeroLoads l = aero.loads(air);
    return (l.M_Ro_B - c.cross(l.F_B)).y();  // M_cm = M_Ro + (Ro - cm) x F
  };
  auto search = [&](double lo, double hi) {
    const int n = 720;
    double best = std::numeric_limits<double>::quiet_NaN();
    const double mid = 0.5 * (lo + hi);
    double a = lo, fa = moment(lo);
    for (int i = 1; i <= n; ++i) {
      const double b = lo + (hi - lo) * i / n;
      const double fb = moment(b);
      if (fa > 0.0 && fb <= 0.0) {                                      // restoring: dM/dalpha < 0
        const double root = bisect_sign_change(moment, a, b, 0.0, 80);  // 80 halvings
        if (std::isnan(best) || std::abs(root - mid) < std::abs(best - mid)) {
          best = root;
        }
      }
      a = b;
      fa = fb;
    }
    return best;
  };
  const auto [lo, hi] = aero.alpha_range_rad();
  const double in_range = search(lo, hi);
  return std::isnan(in_range) ? search(-kPi, kPi) : in_range;
}

namespace {

// initial_state() given the static trim at t = 0 (simulate() needs it for the summary too:
// one search, not two).
State initial_state_at_trim(const Scenario& scenario, double trim_alpha_rad,
                            double* theta_used_rad) {
  const Dynamics& d = *scenario.dynamics;
  const InitialConditions& ic = scenario.initial;
  const body::MassState mass = d.mass_state(0.0);
  double theta = ic.theta_rad;
  if (std::isnan(theta)) {
    // Vertical fall at trim: v_air_W = (0, 0, V) gives alpha = theta + 90 deg (phi = 0).
    theta = (std::isnan(trim_alpha_rad) ? 0.0 : trim_alpha_rad) - 0.5 * kPi;
  }
  if (theta_used_rad != nullptr) {
    *theta_used_rad = theta;
  }
  const bool lon = d.mode() == Mode::kLongitudinal;
  const Eigen::Quaterniond q = quaternion_from_euler_zyx(lon ? 0.0 : ic.phi_rad, theta, ic.psi_rad);
  Eigen::Vector3d v_W = ic.v_WRo_W_mps;
  Eigen::Vector3d w_B = ic.w_WB_B_radps;
  if (lon) {
    const Eigen::Vector3d across(-std::sin(ic.psi_rad), std::cos(ic.psi_rad), 0.0);
    v_W -= across * across.dot(v_W);
    w_B.x() = 0.0;
    w_B.z() = 0.0;
  }
  const Environment& env = d.environment();
  if (env.earth == EarthModel::kFlat) {
    const Eigen::Matrix3d R = q.toRotationMatrix();
    const Eigen::Vector3d p(ic.north_m, ic.east_m, -ic.altitude_m);
    return state_from_velocities(p, q, Velocities{R.transpose() * v_W, w_B}, mass);
  }
  // Round Earth: W = ECI = ECEF at t = 0. The attitude and the velocities are given
  // relative to the local NED and the Earth; the state is inertial (dynamics.hpp):
  //   R_IB = R_EN R_NB,  v_I = R_EN v_N + Omega x p,  w_IB_B = w_EB_B + R_IB^T Omega.
  if (ic.north_m != 0.0 || ic.east_m != 0.0) {
    throw Error(
        "simulation scenario: on the round Earth the start is the latitude and longitude "
        "(north_m and east_m offsets are for the flat Earth)");
  }
  const Eigen::Vector3d p_E =
      wgs84::ecef_from_geodetic(env.latitude_rad, env.longitude_rad, ic.altitude_m);
  const Eigen::Matrix3d R_EN = wgs84::R_EN(env.latitude_rad, env.longitude_rad);
  const Eigen::Matrix3d R_IB = R_EN * q.toRotationMatrix();
  const Eigen::Vector3d omega_I(0.0, 0.0, wgs84::kOmega_radps);
  const Eigen::Vector3d v_I = R_EN * v_W + omega_I.cross(p_E);
  return state_from_velocities(p_E, Eigen::Quaterniond(R_IB),
                               Velocities{R_IB.transpose() * v_I, w_B + R_IB.transpose() * omega_I},
                               mass);
}

}  // namespace

State initial_state(const Scenario& scenario, double* theta_used_rad) {
  const double trim =
      std::isnan(scenario.initial.theta_rad)
          ? static_trim_alpha_rad(scenario.dynamics->aero(), scenario.dynamics->mass_state(0.0))
          : std::numeric_limits<double>::quiet_NaN();
  return initial_state_at_trim(scenario, trim, theta_used_rad);
}

// ---- The flight ----------------------------------------------------------------------------

Result simulate(const Scenario& scenario, const Options& options) {
  check_options(options);
  if (!scenario.dynamics) {
    throw Error("simulation scenario: no dynamics given");
  }
  const Dynamics& dyn = *scenario.dynamics;
  const double stop_level = std::max(scenario.open_altitude_m, scenario.ground_altitude_m);
  const std::string stop_name =
      scenario.open_altitude_m > scenario.ground_altitude_m ? "open" : "ground";
  // A start at the stop level flies when it climbs (a shot fired from the ground): the
  // stop event is a fall through the level, and the first step ends above it.
  const bool climbs_from_level =
      scenario.initial.altitude_m == stop_level && scenario.initial.v_WRo_W_mps.z() < 0.0;
  if (!(scenario.initial.altitude_m > stop_level) && !climbs_from_level) {
    throw Error(fmt::format(
        "simulation scenario: initial altitude {} m must be above the {} altitude {} m, or at "
        "it and climbing (v_down < 0)",
        format_double(scenario.initial.altitude_m), stop_name, format_double(stop_level)));
  }

  Result res;
  res.geodetic_trajectory =
      options.geodetic_trajectory || dyn.environment().earth != EarthModel::kFlat;
  Summary& sum = res.summary;
  SummaryAccumulator summary(options, dyn.aero().beta_range_rad(), &sum);
  double theta0 = 0.0;
  const double trim_rad = static_trim_alpha_rad(dyn.aero(), dyn.mass_state(0.0));
  const StateVector x0 = initial_state_at_trim(scenario, trim_rad, &theta0).to_vector();
  sum.initial_pitch_deg = rad_to_deg(theta0);
  sum.trim_alpha_deg = rad_to_deg(trim_rad);

  const std::vector<double> levels =
      speed_report_levels(scenario.initial.altitude_m, stop_level, options.speed_report_interval_m);
  std::size_t next_level = 0;

  Stepper stepper(dyn, options, 0.0, x0);
  const EventLocator events(dyn, stepper, options.event_time_tolerance_s);
  OutputSampler output(options, &res.trajectory);
  output.start(stepper.here());
  auto event_record = [&](const std::string& name, const Sample& s) {
    res.events.push_back({name, s.t_s, s.altitude_m, speed_of(s), s.air.airspeed_mps});
  };

  try {
    while (true) {
      if (stepper.t() >= options.max_time_s && options.end_at_max_time) {
        res.status = Status::kOk;
        res.end_event = "duration";
        res.message = fmt::format("flew the duration {} s", format_double(options.max_time_s));
        event_record("duration", stepper.here());
        break;
      }
      if (stepper.t() >= options.max_time_s) {
        res.status = Status::kMaxTime;
        res.end_event = "max_time";
        res.message = fmt::format("stopped at max_time_s = {} s above the {} altitude",
                                  format_double(options.max_time_s), stop_name);
        break;
      }
      const Step& step = stepper.propose(options.max_time_s);
      // --- the stop event inside the step ---
      double t_end = step.t1;
      StateVector x_end = step.x1;
      const bool stop = events.altitude_m(step.t1, step.x1) <= stop_level;
      if (stop) {
        t_end = step.t0 + events.locate(step, stop_level, &x_end);
      }
      summary.monitor(stepper.here(), t_end - step.t0);
      // --- speed-report altitudes inside the step ---
      while (next_level < levels.size() &&
             events.altitude_m(step.t1, step.x1) <= levels[next_level]) {
        const double lv = levels[next_level];
        if (events.crosses(step, lv)) {
          StateVector xl;
          const double tau = events.locate(step, lv, &xl);
          const Sample s = dyn.sample(step.t0 + tau, xl);
          summary.speed_at(lv, s);
          event_record("altitude", s);
        }
        ++next_level;
      }
      // --- output samples inside (t0, t_end) ---
      output.inside(dyn, stepper, step, t_end);
      if (stop) {
        const Sample s = dyn.sample(t_end, x_end);
        output.end(s);
        event_record(stop_name, s);
        res.status = Status::kOk;
        res.end_event = stop_name;
        stepper.stop_at(t_end, x_end);
        break;
      }
      stepper.advance();
      output.at_step_end(stepper.here());
    }
  } catch (const Error& e) {
    // The step that failed: its number, its start, the rule (the state stays at its start).
    const auto* refused = dynamic_cast<const StepRefused*>(&e);
    res.status = Status::kFailed;
    res.end_event = "failed";
    res.message = fmt::format("flight failed: step {} from t = {} s at altitude {} m: {}",
                              stepper.steps() + 1, format_double(stepper.t()),
                              format_double(stepper.here().altitude_m, 8), e.what());
    res.diagnostics.push_back({"", 0, fmt::format("t={}", format_double(stepper.t())),
                               refused != nullptr ? refused->rule() : "flight_failed",
                               res.message});
  }

  // --- summary ---
  const double t = stepper.t();
  res.final_time_s = t;
  res.final_state = State::from_vector(stepper.x());
  const Sample end = dyn.sample(t, stepper.x());
  summary.finish(scenario, stepper, end, &res);
  if (res.status == Status::kOk && res.end_event != "duration") {
    res.message = fmt::format("reached the {} altitude {} m at t = {} s", stop_name,
                              format_double(stop_level), format_double(t, 8));
  }
  return res;
}

}  // namespace sitfly::simulation
