#include "simulation/flight_summary.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "simulation/euler_angles.hpp"

namespace sitfly::simulation {

namespace {

/// A roll or yaw rate at t = 0 above this makes the start a motion of its own (Divergence,
/// simulate.hpp): 1e-3 rad/s, 14 times the Earth's rate, far below a jumper thrown
/// spinning (0.1 rad/s and more).
constexpr double kQuietStartLateralRate_radps = 1e-3;

}  // namespace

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

double speed_of(const Sample& s) {
  return s.v_Bcm_W.norm();
}

void SummaryAccumulator::monitor(const Sample& s, double dt) {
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

void SummaryAccumulator::finish(const Scenario& scenario, const Stepper& stepper, const Sample& end,
                                Result* res) {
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

void SummaryAccumulator::monitor_sideslip(const Sample& s) {
  Divergence& d = sum_.lateral;
  const double thr = o_.divergence_beta_deg;
  const double b = std::abs(rad_to_deg(s.air.beta_rad));
  d.max_abs_beta_deg = std::max(d.max_abs_beta_deg, b);
  // The wind at Ro in the local NED: ground-relative minus air-relative velocity.
  const Eigen::Matrix3d R_NB = rotation_from_euler_zyx(s.euler_rad);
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

void SummaryAccumulator::sideslip_statement(Result* res) {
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

}  // namespace sitfly::simulation
