// analyse_log(): a real FlySight 1/2 jump log read, cut into events, its drag and lift
// areas and the wind identified (jumplog/jumplog.hpp), as `sitfly log` does: the samples
// as numpy arrays (the columns of jump.csv), the events and the fit as Python objects
// (the blocks of jump.json), the diagnostics returned.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fmt/format.h>

#include "common/version.hpp"
#include "jumplog/jumplog.hpp"
#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "python/log_analysis.hpp"
#include "python/options.hpp"

namespace sitfly::python {

using namespace pybind11::literals;

Json LogAnalysis::jump() const {
  const Json provenance{{"tool", std::string(kToolName)},
                        {"version", std::string(kToolVersion)},
                        {"python", "sitfly.analyse_log"}};
  return jumplog::jump_json(analysis, provenance);
}

void bind_jumplog(py::module_& m) {
  py::class_<LogAnalysis>(m, "LogAnalysis",
                          "A jump log analysed (docs/jumplog.md): events, air data, the drag "
                          "and lift areas and the wind identified.")
      .def_property_readonly("source", [](const LogAnalysis& l) { return l.analysis.track.source; })
      .def_property_readonly(
          "format",
          [](const LogAnalysis& l) { return std::string(jumplog::name(l.analysis.track.format)); })
      .def_property_readonly(
          "jump", [](const LogAnalysis& l) { return l.analysis.events.jump; },
          "False: no freefall in the log (`sitfly log` exits 3)")
      .def_property_readonly("statement",
                             [](const LogAnalysis& l) { return l.analysis.events.statement; })
      .def_property_readonly(
          "events",
          [](const LogAnalysis& l) {
            const Json j = l.jump();
            py::dict out;
            for (const char* key : {"exit", "exit_observed", "deployment", "landing",
                                    "freefall_time_s", "hop_and_pop", "steady"}) {
              out[key] = to_python(j.at(key));
            }
            return out;
          },
          "exit, deployment, landing (t_s, altitude_m: hMSL), freefall_time_s, the steady "
          "stretch: the blocks of jump.json")
      .def_property_readonly(
          "fit", [](const LogAnalysis& l) { return to_python(l.jump().at("identified")); },
          "the identified drag and lift areas (m^2/kg; m^2 with mass_kg), their u, the wind "
          "(jump.json's 'identified'); None without a fit")
      .def_property_readonly(
          "attitude", [](const LogAnalysis& l) { return to_python(l.jump().at("attitude")); })
      .def_property_readonly("diagnostics",
                             [](const LogAnalysis& l) { return to_list(l.analysis.diagnostics); })
      .def(
          "arrays",
          [](const LogAnalysis& l) {
            return csv_columns(jumplog::jump_csv(l.analysis), l.analysis.track.source);
          },
          "One numpy array per column of jump.csv: t_s, altitude_m, v_north_mps, "
          "v_east_mps, v_down_mps, rho_kgm3, q_Pa, airspeed_mps, drag_area_per_kg_m2pkg, ... "
          "(NaN where the file has an empty field), line, flags.")
      .def(
          "to_json", [](const LogAnalysis& l) { return to_python(l.jump()); },
          "The jump.json document (its provenance names this module).")
      .def(
          "jump_csv", [](const LogAnalysis& l) { return jumplog::jump_csv(l.analysis); },
          "The text of jump.csv, as `sitfly log` writes it.")
      .def("__repr__", [](const LogAnalysis& l) {
        const auto& a = l.analysis;
        std::string fit = "no fit";
        if (a.fit && a.fit->ok) {
          fit =
              fmt::format("drag area per kg {} +- {} m^2/kg", num(a.fit->drag_area_per_kg_m2pkg, 4),
                          num(a.fit->u_drag_area_per_kg_m2pkg, 2));
        }
        return fmt::format("LogAnalysis('{}', {}: {} rows, {}; {}; {} diagnostics)", a.track.source,
                           jumplog::name(a.track.format), a.track.samples.size(),
                           a.events.statement, fit, a.diagnostics.size());
      });

  m.def(
      "analyse_log",
      [](const std::filesystem::path& log, std::optional<double> mass_kg, bool use_baro,
         const std::string& drag, double wind_knot_spacing_m, double smoothing_s) {
        jumplog::AnalysisOptions o;
        if (mass_kg) {
          o.mass_kg = positive(*mass_kg, "mass_kg");
        }
        if (drag != "per-band" && drag != "constant") {
          throw Error(fmt::format("drag: unknown '{}' (per-band, constant)", drag));
        }
        o.fit.drag_per_band = drag == "per-band";
        o.use_baro = use_baro;
        o.fit.wind_knot_spacing_m = positive(wind_knot_spacing_m, "wind_knot_spacing_m");
        o.events.smoothing_half_window_s = positive(smoothing_s, "smoothing_s");
        const py::gil_scoped_release release;
        LogAnalysis out;
        out.analysis = jumplog::analyse(jumplog::read_track(log), o);
        return out;
      },
      "log"_a, "mass_kg"_a = py::none(), "use_baro"_a = true, "drag"_a = "per-band",
      "wind_knot_spacing_m"_a = 500.0, "smoothing_s"_a = 1.0,
      "Analyse a FlySight 1 CSV or FlySight 2 TRACK.CSV (SENSOR.CSV beside it is used) as "
      "`sitfly log`: mass_kg (exit mass, kg: areas in m^2, else per kg), use_baro (density "
      "from the barometer when present), drag ('per-band' or 'constant'), "
      "wind_knot_spacing_m (m), smoothing_s (half window of the acceleration smoother, s).");
}

}  // namespace sitfly::python
