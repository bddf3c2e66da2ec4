// export_model(): an identified model's coefficient tables for other tools
// (export/export.hpp): the text of `sitfly export --format csv|json|jsbsim`, or the file.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fmt/format.h>

#include "common/atomic_write.hpp"
#include "export/export.hpp"
#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "python/options.hpp"

namespace sitfly::python {

using namespace pybind11::literals;

void bind_export(py::module_& m) {
  m.def(
      "export_model",
      [](const aero::Model& model, const std::string& format,
         const std::optional<std::filesystem::path>& output, double step_deg) -> py::object {
        const auto f = by_name(exporting::format_from_name, format, "format", "csv, json, jsbsim");
        exporting::ExportOptions o;
        o.step_deg = positive(step_deg, "step_deg");
        std::string text;
        if (f == exporting::Format::kCsv) {
          text = exporting::export_csv(model, o);
        } else if (f == exporting::Format::kJson) {
          text = exporting::export_json(model, o);
        } else if (f == exporting::Format::kJsbsim) {
          text = exporting::export_jsbsim(model, o);
        } else {
          throw Error(
              "format: 'jsbsim-aircraft' writes a directory: sitfly.export_jsbsim_aircraft()");
        }
        if (output) {
          write_file_atomic(*output, text);
          return py::none();
        }
        return py::str(text);
      },
      "model"_a, "format"_a, "output"_a = py::none(), "step_deg"_a = 1.0,
      "The tables of `sitfly export --format csv|json|jsbsim` (docs/formats.md) of a "
      "sitfly.Model every step_deg (deg): returned as text, or written to `output` "
      "(atomically) when given.");
}

}  // namespace sitfly::python
