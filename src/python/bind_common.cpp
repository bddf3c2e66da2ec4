// sitfly.Error (a fatal input error: the one-line message of sitfly::Error, as the CLI
// prints it after "sitfly <command>: ") and sitfly.Diagnostic (a sample, point or
// flight problem, returned, never printed).
#include <fmt/format.h>

#include "python/bindings.hpp"
#include "python/convert.hpp"

namespace sitfly::python {

void bind_common(py::module_& m) {
  py::register_exception<Error>(m, "Error", PyExc_ValueError);
  py::class_<Diagnostic>(m, "Diagnostic",
                         "A problem confined to a sample, point, run or flight: the work went "
                         "on without it (README, 'Bad input').")
      .def_readonly("file", &Diagnostic::file, "file the problem was found in (may be empty)")
      .def_readonly("line", &Diagnostic::line, "1-based line in that file, 0 when not applicable")
      .def_readonly("point", &Diagnostic::point,
                    "run/point identifier, e.g. 'A-1/7' (may be empty)")
      .def_readonly("rule", &Diagnostic::rule, "machine-readable rule, e.g. 'over_capacity'")
      .def_readonly("message", &Diagnostic::message, "the sentence with the values involved")
      .def("__str__", [](const Diagnostic& d) { return to_string(d); })
      .def("__repr__", [](const Diagnostic& d) {
        return fmt::format("Diagnostic(rule='{}': {})", d.rule, to_string(d));
      });
}

}  // namespace sitfly::python
