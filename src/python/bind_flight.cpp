// The flights: simulate(), validate(), montecarlo(), sweep() and compare_log(), each a
// simulation::FlightRequest built from the flight keywords (flight_args.hpp) and flown
// through the one builder, simulation::build_flight (simulation/flight_request.hpp).
// The long-running ones release the GIL while they fly and honour `threads`; their
// progress(done, total) callback is called with the GIL held, from the worker threads.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>
#include <mutex>

#include <fmt/format.h>

#include "common/version.hpp"
#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "python/flight_args.hpp"
#include "python/log_analysis.hpp"
#include "python/options.hpp"
#include "simulation/output.hpp"
#include "uncertainty/montecarlo.hpp"
#include "uncertainty/montecarlo_flight.hpp"
#include "uncertainty/sobol.hpp"
#include "uncertainty/sweep.hpp"
#include "validation/log_comparison.hpp"
#include "validation/validate.hpp"

namespace sitfly::python {

using namespace pybind11::literals;

namespace {

/// The columns of trajectory.csv named with their units.
const std::map<std::string, std::string> kTrajectoryNames = {{"U", "U_mps"},   {"V", "V_mps"},
                                                             {"W", "W_mps"},   {"P", "P_radps"},
                                                             {"Q", "Q_radps"}, {"R", "R_radps"}};

Json provenance(const char* function) {
  return Json{{"tool", std::string(kToolName)},
              {"version", std::string(kToolVersion)},
              {"python", std::string("sitfly.") + function}};
}

/// One flight flown: what `sitfly simulate` writes.
struct Flight {
  simulation::FlightRequest request;
  simulation::Options options;
  simulation::Scenario scenario;
  simulation::Result result;
  body::MassProperties mass;
  double stature_m = 0.0;
  std::string pose;

  Json summary() const {
    return simulation::summary_json(result, scenario, options, simulation::request_json(request),
                                    provenance("simulate"));
  }
};

/// The models argument: one sitfly.Model or a list of them (a configuration schedule).
std::vector<aero::Model> models_of(const py::object& models) {
  if (py::isinstance<aero::Model>(models)) {
    return {models.cast<aero::Model>()};
  }
  return models.cast<std::vector<aero::Model>>();
}

Flight fly(simulation::FlightRequest request, const simulation::Options& options) {
  Flight f;
  f.request = std::move(request);
  f.options = options;
  const simulation::JumperFlight built = simulation::build_flight(f.request);
  f.scenario = built.scenario;
  f.mass = built.mass;
  f.stature_m = built.stature_m;
  f.pose = built.pose ? built.pose->name : f.request.jumper.pose_schedule.string();
  f.result = simulation::simulate(f.scenario, f.options);
  f.result.diagnostics.insert(f.result.diagnostics.begin(), built.diagnostics.begin(),
                              built.diagnostics.end());
  return f;
}

/// A Python progress(done, total) callable called from C++ worker threads: with the GIL
/// taken, serialised, and the first exception it raises kept for the caller (the
/// remaining calls are skipped; the work itself goes on to its end).
class Progress {
 public:
  explicit Progress(py::object callback) : callback_(std::move(callback)) {}
  std::function<void(long, long)> function() {
    if (callback_.is_none()) {
      return {};
    }
    return [this](long done, long total) {
      const py::gil_scoped_acquire gil;
      if (error_) {
        return;
      }
      try {
        callback_(done, total);
      } catch (py::error_already_set& e) {
        error_ = std::make_unique<py::error_already_set>(std::move(e));
      }
    };
  }
  /// Raise what the callback raised (with the GIL held).
  void rethrow() {
    if (error_) {
      py::error_already_set e = std::move(*error_);
      error_.reset();
      throw e;
    }
  }

 private:
  py::object callback_;
  std::unique_ptr<py::error_already_set> error_;
};

py::list checks_list(const std::vector<validation::Check>& checks) {
  py::list out;
  for (const auto& c : checks) {
    out.append(py::dict("name"_a = c.name, "unit"_a = c.unit, "identified"_a = c.identified,
                        "simulated"_a = c.simulated, "deviation"_a = c.deviation,
                        "tolerance"_a = c.tolerance, "tolerance_kind"_a = c.tolerance_kind,
                        "pass"_a = c.pass, "note"_a = c.note));
  }
  return out;
}

py::list summaries_list(const std::vector<uncertainty::MetricSummary>& summaries) {
  py::list out;
  for (const auto& m : summaries) {
    out.append(py::dict("name"_a = m.name, "column"_a = m.column, "unit"_a = m.unit,
                        "count"_a = m.count, "mean"_a = m.mean, "std"_a = m.std, "p2_5"_a = m.p2_5,
                        "p97_5"_a = m.p97_5));
  }
  return out;
}

struct Validation {
  aero::Model model;
  validation::ValidateOptions options;
  validation::ValidationResult result;
  Json json() const {
    return validation::validation_json(model, result, options, provenance("validate"));
  }
};

struct MonteCarlo {
  uncertainty::MonteCarloOptions options;
  std::vector<uncertainty::DrawResult> draws;
  Json provenance_json;
};

/// The Monte Carlo keywords into `mc` (draws, seed, inputs, spreads, sobol, threads).
void montecarlo_options(Keywords& kw, uncertainty::MonteCarloOptions* mc,
                        const atmosphere::WindProfile& wind) {
  mc->draws = at_least(kw.take<long>("draws").value_or(mc->draws), 0, "draws");
  mc->seed =
      static_cast<std::uint64_t>(at_least(kw.take<long>("seed").value_or(20100101), 0, "seed"));
  mc->threads = static_cast<int>(at_least(kw.take<long>("threads").value_or(2), 1, "threads"));
  for (const auto& [name, value] : kw.take<std::map<std::string, double>>("spreads").value_or(
           std::map<std::string, double>{})) {
    uncertainty::apply_spread_override(&mc->spreads,
                                       fmt::format("{}={}", name, format_double(value)));
  }
  mc->inputs =
      uncertainty::drawable_inputs(uncertainty::parse_input_set(kw.text("inputs", "all")), wind);
  mc->sobol_base = at_least(kw.take<long>("sobol").value_or(0), 0, "sobol");
  if (mc->sobol_base > mc->draws) {
    throw Error(fmt::format("sobol {}: must be <= draws {} (its A sample is the first draws)",
                            mc->sobol_base, mc->draws));
  }
}

uncertainty::MonteCarloNumerics montecarlo_numerics(Keywords& kw, double step_s) {
  uncertainty::MonteCarloNumerics n;
  n.integrator =
      by_name(simulation::integrator_from_name, kw.text("mc_integrator", "dormand-prince"),
              "mc_integrator", "dormand-prince, rk4");
  n.tolerance = positive(kw.number("mc_tolerance", n.tolerance), "mc_tolerance");
  n.step_s = step_s;
  return n;
}

/// One flight: sitfly.Flight and simulate().
void bind_simulate(py::module_& m) {
  py::class_<Flight>(m, "Flight",
                     "One flight of the 6-DOF simulator: what `sitfly simulate` writes.")
      .def_property_readonly(
          "status", [](const Flight& f) { return std::string(simulation::name(f.result.status)); },
          "'ok', 'warning' or 'failed'")
      .def_property_readonly("message", [](const Flight& f) { return f.result.message; })
      .def_property_readonly("end_event", [](const Flight& f) { return f.result.end_event; })
      .def_property_readonly("stature_m", [](const Flight& f) { return f.stature_m; })
      .def_property_readonly("pose", [](const Flight& f) { return f.pose; })
      .def_property_readonly("mass_kg", [](const Flight& f) { return f.mass.mass_kg; })
      .def_property_readonly(
          "trajectory",
          [](const Flight& f) {
            return csv_columns(simulation::trajectory_csv(f.result), "trajectory",
                               kTrajectoryNames);
          },
          "The trajectory as numpy arrays, the columns of trajectory.csv named with their "
          "units: t_s, north_m, east_m, altitude_m (of Ro), U_mps V_mps W_mps (velocity of Ro, "
          "body axes), P_radps Q_radps R_radps, phi_deg theta_deg psi_deg, alpha_deg, "
          "beta_deg, airspeed_mps, q_Pa, rho_kgm3, mach (docs/simulation.md).")
      .def_property_readonly(
          "summary", [](const Flight& f) { return to_python(f.summary()); },
          "summary.json as Python objects: fall_time_s, drift_m, max_speed_mps, speed_at, "
          "trim_alpha_deg, events, diagnostics, ... (docs/simulation.md)")
      .def_property_readonly("diagnostics",
                             [](const Flight& f) { return to_list(f.result.diagnostics); })
      .def(
          "trajectory_csv", [](const Flight& f) { return simulation::trajectory_csv(f.result); },
          "The text of trajectory.csv, as `sitfly simulate` writes it.")
      .def("__repr__", [](const Flight& f) {
        const auto& s = f.result.summary;
        return fmt::format(
            "Flight({}: {}; {} kg, {} m, pose '{}': fall time {} s, drift {} m, max speed {} m/s, "
            "end speed {} m/s, trim alpha {} deg)",
            simulation::name(f.result.status), f.result.end_event, num(f.mass.mass_kg),
            num(f.stature_m), f.pose, num(s.fall_time_s, 5), num(s.drift_m, 5),
            num(s.max_speed_mps, 5), num(s.end_speed_mps, 5), num(s.trim_alpha_deg, 4));
      });

  static const std::string kSimulateDoc =
      std::string(
          "Fly a jumper as `sitfly simulate --model ...` does: `models` is a "
          "sitfly.Model or a list of them (with schedule=). Returns a sitfly.Flight.\n\n") +
      kFlightKeywords + "\n" + kNumericsKeywords;
  m.def(
      "simulate",
      [](const py::object& models, py::kwargs kwargs) {
        Keywords kw(kwargs, "simulate");
        simulation::FlightRequest request = flight_request(models_of(models), kw);
        simulation::Options defaults;  // `sitfly simulate`'s: RK4 at validate's 2 ms step
        defaults.step_s = validation::validation_numerics().step_s;
        const simulation::Options options = flight_numerics(kw, defaults);
        kw.finish();
        const py::gil_scoped_release release;
        return fly(std::move(request), options);
      },
      "models"_a, kSimulateDoc.c_str());
}

/// sitfly.Validation and validate().
void bind_validate(py::module_& m) {
  py::class_<Validation>(m, "Validation",
                         "`sitfly validate`: the model's consistency, the agreement of the 6-DOF "
                         "with the quasi-steady prediction, stability (docs/validation.md).")
      .def_property_readonly("passed", [](const Validation& v) { return v.result.pass; })
      .def_property_readonly(
          "checks", [](const Validation& v) { return checks_list(v.result.checks); },
          "the agreement table: name, unit, identified, simulated, deviation, "
          "tolerance, tolerance_kind, pass")
      .def_property_readonly("stability",
                             [](const Validation& v) { return v.result.stability.statement; })
      .def_property_readonly("diagnostics",
                             [](const Validation& v) { return to_list(v.result.diagnostics); })
      .def(
          "to_json", [](const Validation& v) { return to_python(v.json()); },
          "validation.json as Python objects")
      .def("__repr__", [](const Validation& v) {
        long failed = 0;
        for (const auto& c : v.result.checks) {
          failed += c.pass ? 0 : 1;
        }
        return fmt::format("Validation('{}': {}; {} checks, {} failed; {})", v.model.configuration,
                           v.result.pass ? "pass" : "FAIL", v.result.checks.size(), failed,
                           v.result.stability.statement);
      });

  static const std::string kValidateDoc =
      std::string(
          "Validate a sitfly.Model as `sitfly validate` does, flown as the flight "
          "keywords say (tolerances: tol_speed, tol_fall_time, tol_drift relative, "
          "tol_alpha_deg absolute; stability_altitude_m; integrator and step_s of the "
          "flights, default RK4 at 2 ms). Returns a sitfly.Validation.\n\n") +
      kFlightKeywords;
  m.def(
      "validate",
      [](const aero::Model& model, py::kwargs kwargs) {
        Keywords kw(kwargs, "validate");
        Validation v;
        v.model = model;
        v.options.flight.request = flight_request({model}, kw);
        v.options.flight.numerics = flight_numerics(kw, validation::validation_numerics());
        auto& t = v.options.tolerances;
        t.speed_rel = positive(kw.number("tol_speed", t.speed_rel), "tol_speed");
        t.fall_time_rel = positive(kw.number("tol_fall_time", t.fall_time_rel), "tol_fall_time");
        t.drift_rel = positive(kw.number("tol_drift", t.drift_rel), "tol_drift");
        t.trim_alpha_deg = positive(kw.number("tol_alpha_deg", t.trim_alpha_deg), "tol_alpha_deg");
        v.options.stability.altitude_m =
            finite(kw.number("stability_altitude_m", v.options.stability.altitude_m),
                   "stability_altitude_m");
        kw.finish();
        const py::gil_scoped_release release;
        v.result = validation::validate(v.model, v.options);
        return v;
      },
      "model"_a, kValidateDoc.c_str());
}

/// sitfly.MonteCarlo and montecarlo().
void bind_montecarlo(py::module_& m) {
  py::class_<MonteCarlo>(m, "MonteCarlo", "The runs of a Monte Carlo (docs/validation.md).")
      .def_property_readonly("draws", [](const MonteCarlo& mc) { return mc.options.draws; })
      .def(
          "arrays",
          [](const MonteCarlo& mc) {
            return csv_columns(uncertainty::montecarlo_csv(mc.draws, mc.options.altitudes_m,
                                                           mc.options.inputs, mc.options.draws),
                               "montecarlo");
          },
          "The runs as numpy arrays: the columns of montecarlo.csv (run, status, the drawn "
          "inputs, speed_<h>m_mps, fall_time_s, drift_m, ...).")
      .def_property_readonly(
          "summary",
          [](const MonteCarlo& mc) {
            return summaries_list(
                uncertainty::summarise(mc.draws, mc.options.altitudes_m, mc.options.draws));
          },
          "per metric: mean, std, p2_5, p97_5 (its unit), count")
      .def(
          "to_json",
          [](const MonteCarlo& mc) {
            return to_python(
                uncertainty::montecarlo_json(mc.draws, mc.options, mc.provenance_json));
          },
          "montecarlo.json as Python objects (with the variance shares when sobol > 0)")
      .def("__repr__", [](const MonteCarlo& mc) {
        std::string metrics;
        for (const auto& s :
             uncertainty::summarise(mc.draws, mc.options.altitudes_m, mc.options.draws)) {
          if (s.column == "fall_time_s" || s.column == "drift_m") {
            metrics += fmt::format("; {} {} {} [{}, {}]", s.name, num(s.mean, 5), s.unit,
                                   num(s.p2_5, 5), num(s.p97_5, 5));
          }
        }
        return fmt::format("MonteCarlo({} draws, seed {}{})", mc.options.draws, mc.options.seed,
                           metrics);
      });

  static const std::string kMonteCarloDoc =
      std::string(
          "Monte Carlo of a sitfly.Model as `sitfly validate --montecarlo N`: draws, "
          "seed, inputs ('all', 'fit' or a list 'fit,mass,...'), spreads "
          "({'mass': 3, ...}: 1 sigma in the inputs' units), sobol (base sample of the "
          "variance shares), threads, progress (a callable(done, total), called from "
          "the workers with the GIL held), mc_integrator, mc_tolerance, step_s (RK4). "
          "The GIL is released while the draws fly. Returns a sitfly.MonteCarlo.\n\n") +
      kFlightKeywords;
  m.def(
      "montecarlo",
      [](const aero::Model& model, py::kwargs kwargs) {
        Keywords kw(kwargs, "montecarlo");
        Progress progress(kw.take<py::object>("progress").value_or(py::none()));
        validation::FlightSetup setup;
        setup.request = flight_request({model}, kw);
        setup.numerics.step_s = positive(kw.number("step_s", setup.numerics.step_s), "step_s");
        MonteCarlo mc;
        montecarlo_options(kw, &mc.options, setup.request.environment.wind);
        const uncertainty::MonteCarloNumerics numerics =
            montecarlo_numerics(kw, setup.numerics.step_s);
        kw.finish();
        mc.options.progress = progress.function();
        mc.provenance_json = provenance("montecarlo");
        mc.provenance_json["montecarlo"] =
            uncertainty::montecarlo_flight_json(setup.request, numerics);
        {
          const py::gil_scoped_release release;
          mc.draws = uncertainty::run_montecarlo(model, setup, mc.options, numerics);
        }
        progress.rethrow();
        mc.options.progress = {};
        return mc;
      },
      "model"_a, kMonteCarloDoc.c_str());
}

/// sweep(): the columns of sweep.csv.
void bind_sweep(py::module_& m) {
  static const std::string kSweepDoc =
      std::string(
          "A grid of jumpers flown as `sitfly sweep`: masses_kg, statures_m (lists), "
          "poses (names or files; default the model's), draws (> 0: a Monte Carlo per "
          "point), seed, inputs, spreads, threads, progress, mc_integrator, "
          "mc_tolerance. Returns the columns of sweep.csv as numpy arrays.\n\n") +
      kFlightKeywords;
  m.def(
      "sweep",
      [](const aero::Model& model, const std::vector<double>& masses_kg,
         const std::vector<double>& statures_m, py::kwargs kwargs) {
        Keywords kw(kwargs, "sweep");
        Progress progress(kw.take<py::object>("progress").value_or(py::none()));
        uncertainty::SweepOptions so;
        so.masses_kg = masses_kg;
        so.statures_m = statures_m;
        for (const double v : masses_kg) {
          positive(v, "masses_kg");
        }
        for (const double v : statures_m) {
          positive(v, "statures_m");
        }
        so.poses = kw.take<std::vector<std::string>>("poses").value_or(
            std::vector<std::string>{model.pose});
        validation::FlightSetup setup;
        setup.request = flight_request({model}, kw);
        setup.numerics.step_s = positive(kw.number("step_s", setup.numerics.step_s), "step_s");
        so.montecarlo.draws = 0;
        montecarlo_options(kw, &so.montecarlo, setup.request.environment.wind);
        so.montecarlo.sobol_base = 0;
        so.threads = so.montecarlo.threads;
        so.numerics = montecarlo_numerics(kw, setup.numerics.step_s);
        kw.finish();
        so.progress = progress.function();
        Json provenance_json = provenance("sweep");
        provenance_json["montecarlo"] =
            uncertainty::montecarlo_flight_json(setup.request, so.numerics);
        std::vector<uncertainty::SweepPoint> points;
        {
          const py::gil_scoped_release release;
          points = uncertainty::run_sweep(model, setup, so);
        }
        progress.rethrow();
        so.progress = {};
        return csv_columns(
            uncertainty::sweep_csv(points, uncertainty::sweep_key(so, provenance_json)), "sweep");
      },
      "model"_a, "masses_kg"_a, "statures_m"_a, kSweepDoc.c_str());
}

/// compare_log(): the tunnel model against an analysed log.
void bind_compare_log(py::module_& m) {
  static const std::string kCompareDoc =
      std::string(
          "Fly a sitfly.Model from an analysed log's exit and hold it against the log, "
          "as `sitfly log --model`: calm_air (fly in calm air instead of the identified "
          "wind), mass_kg (exit mass; default the log's, else 70 kg), step_s (RK4), and "
          "the jumper and aerodynamics keywords (stature_m, table, rig_mass_kg, pose, "
          "rate_model, ...). Returns jump.json's 'comparison' block as Python objects, "
          "with 'columns': the columns of comparison.csv as numpy arrays.\n\n") +
      kFlightKeywords;
  m.def(
      "compare_log",
      [](const aero::Model& model, const LogAnalysis& log, py::kwargs kwargs) {
        Keywords kw(kwargs, "compare_log");
        validation::LogComparisonSetup setup;
        setup.calm_air = kw.take<bool>("calm_air").value_or(false);
        if (const auto mass = kw.take<double>("mass_kg")) {
          setup.mass_kg = positive(*mass, "mass_kg");
        }
        setup.step_s = positive(kw.number("step_s", setup.step_s), "step_s");
        setup.flight = flight_request({model}, kw);
        kw.finish();
        validation::LogComparison c;
        {
          const py::gil_scoped_release release;
          c = validation::compare_with_log(model, log.analysis, setup);
        }
        py::dict out = to_python(validation::comparison_json(c));
        out["columns"] = csv_columns(validation::comparison_csv(c), "comparison");
        return out;
      },
      "model"_a, "log"_a, kCompareDoc.c_str());
}

}  // namespace

void bind_flight(py::module_& m) {
  bind_simulate(m);
  bind_validate(m);
  bind_montecarlo(m);
  bind_sweep(m);
  bind_compare_log(m);
}

}  // namespace sitfly::python
