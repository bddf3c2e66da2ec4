// Conversions shared by the bindings of the Python module (src/python/module.cpp): C++
// values to numpy arrays and Python objects, alpha arrays in, and the `repr` helpers.
// No physics here: every number comes from a stage.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.hpp"
#include "common/json.hpp"

namespace sitfly::python {

namespace py = pybind11;

/// A 1-D float64 array holding `values`.
py::array_t<double> to_array(const std::vector<double>& values);
/// A 1-D float64 array of `n` values, value i = `at(i)`.
py::array_t<double> to_array(std::size_t n, const std::function<double(std::size_t)>& at);
/// A 1-D int64 array of `n` values, value i = `at(i)`.
py::array_t<long long> to_int_array(std::size_t n, const std::function<long long(std::size_t)>& at);
/// A 1-D numpy array of Python str.
py::array to_str_array(const std::vector<std::string>& values);
/// Python list of sitfly.Diagnostic.
py::list to_list(const std::vector<Diagnostic>& diagnostics);
/// The JSON value as Python objects (dict, list, float, ...), through the json module
/// reading dump_json's text (so non-finite numbers take the project's one form).
py::object to_python(const Json& j);
/// A float64 array from any array-like or scalar of numbers (copied, contiguous); the
/// scalar case is returned as a 0-d array, `scalar` set.
py::array_t<double, py::array::c_style | py::array::forcecast> as_double_array(const py::object& x,
                                                                               bool* scalar);
/// A float64 array shaped like `like`, filled by `f` on the flat data (GIL released).
py::object map_array(const py::object& x, const std::function<double(double)>& f);
/// The columns of CSV text written by a stage (jump.csv, trajectory.csv): a column whose
/// every field is a number or empty becomes float64 (empty: NaN; the writers' shortest
/// round-trip text reads back to the same doubles), any other a str array. Names as in
/// the header, renamed by `rename` where it has them.
py::dict csv_columns(std::string_view text, const std::string& source,
                     const std::map<std::string, std::string>& rename = {});
/// "1.2345" with `digits` significant digits (the repr of a number).
std::string num(double x, int digits = 6);

}  // namespace sitfly::python
