#include "simulation/simulate.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/bisection.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"

namespace sitfly::simulation {

std::string_view name(Integrator integrator) {
  return integrator == Integrator::kRk4 ? "rk4" : "dormand-prince";
}
std::string_view name(Mode mode) {
  return mode == Mode::kFull6Dof ? "6dof" : "longitudinal";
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
  x.segment<4>(3).normalize();
}

// ---- Events ---------------------------------------------------------------------------

// Crossing of altitude == level inside the step (t, x) -> (t + h): g(tau) = altitude of
// the one-step solution of length tau minus level, g(0) > 0 >= g(h). Illinois variant of
// regula falsi (Dahlquist & Bjorck, "Numerical Methods", sec. 6.2.3).
double find_crossing(const Dynamics& d, Integrator integ, double t, const StateVector& x, double h,
                     double level, double g0, double gh, double tol, StateVector* x_at) {
  double a = 0.0, fa = g0, b = h, fb = gh;
  StateVector xb = StateVector::Zero();
  bool have_xb = false;
  for (int iter = 0; iter < 200 && fb != 0.0 && std::abs(b - a) > tol; ++iter) {
    double c = (a * fb - b * fa) / (fb - fa);
    if (!(c > std::min(a, b) && c < std::max(a, b))) {
      c = 0.5 * (a + b);
    }
    StateVector xc = integrator_step(d, integ, t, x, c);
    const double fc = -xc(2) - level;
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
  if (!have_xb) {
    xb = integrator_step(d, integ, t, x, b);
  }
  normalise_quaternion(xb);
  *x_at = xb;
  return b;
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

// Two times closer than this are the same output instant (step ends vs k * interval).
constexpr double kSameTime_s = 1e-9;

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

State initial_state(const Scenario& scenario, double* theta_used_rad) {
  const Dynamics& d = *scenario.dynamics;
  const InitialConditions& ic = scenario.initial;
  const body::MassState mass = d.mass_state(0.0);
  double theta = ic.theta_rad;
  if (std::isnan(theta)) {
    // Vertical fall at trim: v_air_W = (0, 0, V) gives alpha = theta + 90 deg (phi = 0).
    const double trim = static_trim_alpha_rad(d.aero(), mass);
    theta = (std::isnan(trim) ? 0.0 : trim) - 0.5 * kPi;
  }
  if (theta_used_rad != nullptr) {
    *theta_used_rad = theta;
  }
  const bool lon = d.mode() == Mode::kLongitudinal;
  const Eigen::Quaterniond q = quaternion_from_euler_zyx(lon ? 0.0 : ic.phi_rad, theta, ic.psi_rad);
  Eigen::Vector3d v_W = ic.v_WRo_W_mps;
  Eigen::Vector3d w_B = ic.w_WB_B_rps;
  if (lon) {
    const Eigen::Vector3d across(-std::sin(ic.psi_rad), std::cos(ic.psi_rad), 0.0);
    v_W -= across * across.dot(v_W);
    w_B.x() = 0.0;
    w_B.z() = 0.0;
  }
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d p(ic.north_m, ic.east_m, -ic.altitude_m);
  return state_from_velocities(p, q, Velocities{R.transpose() * v_W, w_B}, mass);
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
  if (!(scenario.initial.altitude_m > stop_level)) {
    throw Error(fmt::format(
        "simulation scenario: initial altitude {} m must be above the {} altitude {} m",
        format_double(scenario.initial.altitude_m), stop_name, format_double(stop_level)));
  }

  Result res;
  Summary& sum = res.summary;
  sum.lateral.threshold_deg = options.divergence_beta_deg;
  double theta0 = 0.0;
  StateVector x = initial_state(scenario, &theta0).to_vector();
  sum.initial_pitch_deg = rad_to_deg(theta0);
  sum.trim_alpha_deg = rad_to_deg(static_trim_alpha_rad(dyn.aero(), dyn.mass_state(0.0)));

  // Speed-report levels: multiples of the interval strictly between the stop level and the
  // drop altitude, highest first.
  std::vector<double> levels;
  {
    const double dz = options.speed_report_interval_m;
    for (double z = std::ceil(scenario.initial.altitude_m / dz - 1.0) * dz; z > stop_level;
         z -= dz) {
      if (z < scenario.initial.altitude_m) {
        levels.push_back(z);
      }
    }
  }
  std::size_t next_level = 0;

  const bool dp = options.integrator == Integrator::kDormandPrince;
  const double tol = options.event_time_tolerance_s;
  double t = 0.0;
  long output_index = 1;
  const bool every_step = options.output_interval_s <= 0.0;
  // Output instants k * interval; when the interval is 1/n s they are computed as k / n,
  // which is the correctly rounded decimal (0.3, not 0.30000000000000004).
  const double per_second = every_step ? 0.0 : 1.0 / options.output_interval_s;
  const bool whole_per_second =
      !every_step && std::abs(per_second - std::round(per_second)) < 1e-9 && per_second >= 1.0;
  auto output_time = [&](long k) {
    return whole_per_second ? static_cast<double>(k) / std::round(per_second)
                            : static_cast<double>(k) * options.output_interval_s;
  };

  Sample start;  // sample at (t, x), filled by the derivative evaluation at the step start
  StateVector k1 = dyn.derivative(t, x, &start);
  long evals = 1;
  if (options.record_trajectory) {
    res.trajectory.push_back(start);
  }
  double h = dp ? std::min(options.step_s, options.max_step_s) : options.step_s;

  auto monitor = [&](const Sample& s, double dt) {
    const double speed = speed_of(s);
    if (speed > sum.max_speed_mps) {
      sum.max_speed_mps = speed;
      sum.max_speed_time_s = s.t_s;
      sum.max_speed_altitude_m = s.altitude_m;
    }
    sum.max_airspeed_mps = std::max(sum.max_airspeed_mps, s.air.airspeed_mps);
    sum.max_mach = std::max(sum.max_mach, s.mach);
    if (!s.aero.in_alpha_range) {
      sum.time_outside_alpha_range_s += dt;
    }
    if (s.air.airspeed_mps > options.divergence_min_airspeed_mps) {
      const double b = std::abs(rad_to_deg(s.air.beta_rad));
      sum.lateral.max_abs_beta_deg = std::max(sum.lateral.max_abs_beta_deg, b);
      if (!sum.lateral.detected && b > options.divergence_beta_deg) {
        sum.lateral.detected = true;
        sum.lateral.t_s = s.t_s;
      }
    }
  };
  auto event_record = [&](const std::string& name, const Sample& s) {
    res.events.push_back({name, s.t_s, s.altitude_m, speed_of(s), s.air.airspeed_mps});
  };

  bool done = false;
  try {
    while (!done) {
      if (t >= options.max_time_s) {
        res.status = Status::kMaxTime;
        res.end_event = "max_time";
        res.message = fmt::format("stopped at max_time_s = {} s above the {} altitude",
                                  format_double(options.max_time_s), stop_name);
        break;
      }
      // --- one accepted step (t, x) -> (t + hs, x_new) ---
      double hs = std::min(h, options.max_time_s - t);
      StateVector x_new;
      StateVector k_next;
      Sample end_sample;
      if (!dp) {
        x_new = rk4(dyn, t, x, hs, k1);
        evals += 3;
      } else {
        while (true) {
          StateVector err;
          x_new = dopri(dyn, t, x, hs, k1, &err, &k_next, &end_sample);
          evals += 6;
          // Hairer I, eq. (4.11): RMS of err_i / (atol + rtol max(|x_i|, |x_new_i|)).
          double acc = 0.0;
          for (int i = 0; i < 13; ++i) {
            const double sc =
                options.absolute_tolerance +
                options.relative_tolerance * std::max(std::abs(x(i)), std::abs(x_new(i)));
            acc += (err(i) / sc) * (err(i) / sc);
          }
          const double en = std::sqrt(acc / 13.0);
          const double factor = std::clamp(0.9 * std::pow(std::max(en, 1e-10), -0.2), 0.2, 5.0);
          if (en <= 1.0 && x_new.allFinite()) {
            h = std::min(hs * factor, options.max_step_s);
            break;
          }
          ++sum.rejected_steps;
          hs *= std::isfinite(en) ? std::max(factor, 0.2) : 0.2;
          if (hs < options.min_step_s) {
            throw Error(fmt::format("step size fell below min_step_s = {} s at t = {} s",
                                    format_double(options.min_step_s), format_double(t)));
          }
        }
      }
      ++sum.steps;
      sum.max_quaternion_norm_error =
          std::max(sum.max_quaternion_norm_error, std::abs(x_new.segment<4>(3).norm() - 1.0));
      normalise_quaternion(x_new);
      if (!x_new.allFinite()) {
        throw Error(fmt::format("the state became non-finite at t = {} s", format_double(t)));
      }
      // --- events inside the step ---
      const double g0 = -x(2) - stop_level;
      const double gh = -x_new(2) - stop_level;
      // RK4 time is counted in whole steps (t = n h) so that it does not drift.
      double t_end =
          (!dp && hs == options.step_s) ? static_cast<double>(sum.steps) * options.step_s : t + hs;
      StateVector x_end = x_new;
      bool stop = false;
      if (gh <= 0.0) {
        const double tau =
            find_crossing(dyn, options.integrator, t, x, hs, stop_level, g0, gh, tol, &x_end);
        t_end = t + tau;
        stop = true;
      }
      monitor(start, t_end - t);
      while (next_level < levels.size() && -x_new(2) <= levels[next_level]) {
        const double lv = levels[next_level];
        if (-x(2) > lv) {
          StateVector xl;
          const double tau = find_crossing(dyn, options.integrator, t, x, hs, lv, -x(2) - lv,
                                           -x_new(2) - lv, tol, &xl);
          const Sample s = dyn.sample(t + tau, xl);
          sum.speed_at.push_back({lv, s.t_s, speed_of(s), s.v_Bcm_W.z(), s.air.airspeed_mps,
                                  rad_to_deg(s.air.alpha_rad)});
          event_record("altitude", s);
        }
        ++next_level;
      }
      // --- output samples inside (t, t_end) ---
      if (options.record_trajectory && !every_step) {
        while (output_time(output_index) < t_end - kSameTime_s) {
          const double to = output_time(output_index);
          StateVector xo = integrator_step(dyn, options.integrator, t, x, to - t);
          normalise_quaternion(xo);
          res.trajectory.push_back(dyn.sample(to, xo));
          ++output_index;
        }
      }
      if (stop) {
        const Sample s = dyn.sample(t_end, x_end);
        if (options.record_trajectory) {
          res.trajectory.push_back(s);
        }
        event_record(stop_name, s);
        res.status = Status::kOk;
        res.end_event = stop_name;
        t = t_end;
        x = x_end;
        done = true;
        break;
      }
      // --- advance ---
      t = t_end;
      x = x_new;
      if (dp) {
        k1 = k_next;
        start = end_sample;
        start.state = State::from_vector(x);
      } else {
        k1 = dyn.derivative(t, x, &start);
        ++evals;
      }
      if (options.record_trajectory &&
          (every_step || std::abs(output_time(output_index) - t) <= kSameTime_s)) {
        res.trajectory.push_back(start);
        if (!every_step) {
          res.trajectory.back().t_s = output_time(output_index);
          ++output_index;
        }
      }
    }
  } catch (const Error& e) {
    res.status = Status::kFailed;
    res.end_event = "failed";
    res.message = fmt::format("flight failed: {}", e.what());
    res.diagnostics.push_back(
        {"", 0, fmt::format("t={}", format_double(t)), "flight_failed", res.message});
  }

  // --- summary ---
  res.final_time_s = t;
  res.final_state = State::from_vector(x);
  const Sample end = dyn.sample(t, x);
  sum.fall_time_s = t;
  sum.drift_north_m = end.state.p_WRo_W.x() - scenario.initial.north_m;
  sum.drift_east_m = end.state.p_WRo_W.y() - scenario.initial.east_m;
  sum.drift_m = std::hypot(sum.drift_north_m, sum.drift_east_m);
  sum.end_speed_mps = speed_of(end);
  sum.end_airspeed_mps = end.air.airspeed_mps;
  monitor(end, 0.0);
  sum.derivative_evaluations = evals;
  if (res.status == Status::kOk) {
    res.message = fmt::format("reached the {} altitude {} m at t = {} s", stop_name,
                              format_double(stop_level), format_double(t, 8));
  }
  if (!res.trajectory.empty()) {
    double acc = 0.0;
    int n = 0;
    for (const Sample& s : res.trajectory) {
      if (s.t_s >= t - 5.0) {
        acc += s.air.alpha_rad;
        ++n;
      }
    }
    if (n > 0) {
      sum.mean_alpha_last_5s_deg = rad_to_deg(acc / n);
    }
  }
  if (sum.lateral.detected) {
    sum.lateral.statement = fmt::format(
        "lateral divergence: |beta| exceeded {} deg at t = {} s (max |beta| = {} deg); the "
        "sideslip grew from round-off or an asymmetry, see `sitfly validate` for the modes",
        format_double(options.divergence_beta_deg), format_double(sum.lateral.t_s, 6),
        format_double(sum.lateral.max_abs_beta_deg, 4));
    res.diagnostics.push_back({"", 0, fmt::format("t={}", format_double(sum.lateral.t_s, 6)),
                               "lateral_divergence", sum.lateral.statement});
  } else {
    sum.lateral.statement = fmt::format("no lateral divergence: max |beta| = {} deg",
                                        format_double(sum.lateral.max_abs_beta_deg, 4));
  }
  if (sum.time_outside_alpha_range_s > 0.0) {
    const auto [lo, hi] = dyn.aero().alpha_range_rad();
    res.diagnostics.push_back(
        {"", 0, "", "outside_alpha_range",
         fmt::format("{} s of the flight outside the identified alpha range [{}, {}] deg "
                     "(coefficients held at the range ends)",
                     format_double(sum.time_outside_alpha_range_s, 6),
                     format_double(rad_to_deg(lo), 6), format_double(rad_to_deg(hi), 6))});
  }
  return res;
}

}  // namespace sitfly::simulation
