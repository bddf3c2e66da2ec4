// The compiled core of the Python package `sitfly` (src/python/sitfly/__init__.py
// re-exports it): the pipeline's stages, not the CLI. Values in SI with units in the
// names, degrees at the edges (alpha_deg), as everywhere in sitfly (docs/NOTATION.md).
#include <pybind11/pybind11.h>

#include "common/version.hpp"
#include "python/bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "sitfly: wind-tunnel reduction, identification and 6-DOF simulation of a sit-fly "
      "skydiver (the C++ stages; see README.md, 'Python')";
  m.attr("__version__") = std::string(sitfly::kToolVersion);
  sitfly::python::bind_common(m);
  sitfly::python::bind_reduction(m);
  sitfly::python::bind_aero(m);
  sitfly::python::bind_identification(m);
  sitfly::python::bind_body(m);
  sitfly::python::bind_jumplog(m);
  sitfly::python::bind_export(m);
  sitfly::python::bind_flight(m);
}
