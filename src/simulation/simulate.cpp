#include "simulation/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "simulation/events.hpp"
#include "simulation/flight_summary.hpp"
#include "simulation/output_sampling.hpp"
#include "simulation/stepper.hpp"
#include "simulation/trim.hpp"

namespace sitfly::simulation {

std::string_view name(Mode mode) {
  return mode == Mode::kFull6Dof ? "6dof" : "longitudinal";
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

namespace {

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

// A failed flight: the step that failed, its number, its start and the rule it broke
// (the state stays at its start).
void record_failure(const Error& e, const Stepper& stepper, Result& res) {
  const auto* refused = dynamic_cast<const StepRefused*>(&e);
  const bool left_atmosphere = dynamic_cast<const OutsideAtmosphere*>(&e) != nullptr;
  res.status = Status::kFailed;
  res.end_event = "failed";
  res.message = fmt::format("flight failed: step {} from t = {} s at altitude {} m: {}",
                            stepper.steps() + 1, format_double(stepper.t()),
                            format_double(stepper.here().altitude_m, 8), e.what());
  res.diagnostics.push_back({"", 0, fmt::format("t={}", format_double(stepper.t())),
                             refused != nullptr ? refused->rule()
                             : left_atmosphere  ? "left_atmosphere"
                                                : "flight_failed",
                             res.message});
}

}  // namespace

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
    record_failure(e, stepper, res);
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
