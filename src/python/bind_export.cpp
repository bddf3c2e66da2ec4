// export_model(): an identified model for other tools (export/export.hpp): the text of
// `sitfly export --format csv|json|jsbsim`, or the file; with format "jsbsim-aircraft"
// the JSBSim aircraft directory of `sitfly export --format jsbsim-aircraft`
// (export/jsbsim_flight.hpp), flown as its flight keywords say.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>
#include <string_view>

#include <fmt/format.h>

#include "common/atomic_write.hpp"
#include "export/export.hpp"
#include "export/jsbsim_flight.hpp"
#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "python/flight_args.hpp"
#include "python/options.hpp"

namespace sitfly::python {

using namespace pybind11::literals;

namespace {

/// The flight keywords a JSBSim aircraft carries: those of the options `sitfly export`
/// takes (the jumper, its body, the aerodynamic choices and the drop).
constexpr std::array<std::string_view, 13> kAircraftFlightKeywords = {
    "mass_kg",           "stature_m",  "rig_mass_kg",       "table",       "pose",
    "pose_dir",          "rate_model", "lateral_zero_beta", "derivatives", "altitude_m",
    "ground_altitude_m", "pitch_deg",  "heading_deg"};

/// The files of `sitfly export MODEL --format jsbsim-aircraft -o output [options]`.
std::vector<std::filesystem::path> export_aircraft(const aero::Model& model,
                                                   const std::filesystem::path& output,
                                                   double step_deg, const py::kwargs& kwargs) {
  Keywords own(kwargs, "export_model");
  exporting::JsbsimAircraftOptions ac;
  ac.name = own.text("name", "");
  ac.dt_s = positive(own.number("dt_s", ac.dt_s), "dt_s");
  ac.tables.step_deg = step_deg;
  py::kwargs flight_kwargs;
  for (const auto key : kAircraftFlightKeywords) {
    const std::string k(key);
    if (kwargs.contains(k.c_str())) {
      flight_kwargs[k.c_str()] = kwargs[k.c_str()];
      (void)own.take<py::object>(k.c_str());
    }
  }
  own.finish();  // a keyword the aircraft does not carry (e.g. wind): TypeError
  Keywords kw(flight_kwargs, "export_model");
  const simulation::FlightRequest request = flight_request({model}, kw);
  kw.finish();
  const py::gil_scoped_release release;
  return exporting::write_jsbsim_aircraft(exporting::jsbsim_aircraft_of_flight(request, ac),
                                          output);
}

}  // namespace

void bind_export(py::module_& m) {
  m.def(
      "export_model",
      [](const aero::Model& model, const std::string& format,
         const std::optional<std::filesystem::path>& output, double step_deg,
         const py::kwargs& kwargs) -> py::object {
        const auto f = by_name(exporting::format_from_name, format, "format",
                               "csv, json, jsbsim, jsbsim-aircraft");
        exporting::ExportOptions o;
        o.step_deg = positive(step_deg, "step_deg");
        if (f == exporting::Format::kJsbsimAircraft) {
          if (!output) {
            throw Error("format: 'jsbsim-aircraft' writes a directory: give output");
          }
          return py::cast(export_aircraft(model, *output, o.step_deg, kwargs));
        }
        Keywords(kwargs, "export_model").finish();  // the keywords are the aircraft's
        std::string text;
        if (f == exporting::Format::kCsv) {
          text = exporting::export_csv(model, o);
        } else if (f == exporting::Format::kJson) {
          text = exporting::export_json(model, o);
        } else {
          text = exporting::export_jsbsim(model, o);
        }
        if (output) {
          write_file_atomic(*output, text);
          return py::none();
        }
        return py::str(text);
      },
      "model"_a, "format"_a, "output"_a = py::none(), "step_deg"_a = 1.0,
      R"(The files of `sitfly export` of a sitfly.Model (docs/formats.md, docs/jsbsim.md).

format 'csv', 'json' or 'jsbsim': the tables every step_deg (deg), returned as text, or
    written to `output` (atomically) when given.
format 'jsbsim-aircraft': the JSBSim aircraft directory `output` (aircraft/<name>/...,
    scripts/<name>_drop.xml; all or nothing) of the flight `sitfly simulate` would fly;
    returns the paths written. Keywords: name (default <campaign>-<configuration>), dt_s
    (JSBSim script step, s, 0.002), and the flight keywords of the options
    `sitfly export` takes: mass_kg, stature_m, rig_mass_kg, table, pose, pose_dir,
    rate_model, lateral_zero_beta, derivatives, altitude_m, ground_altitude_m, pitch_deg,
    heading_deg (units as in sitfly.simulate).)");
}

}  // namespace sitfly::python
