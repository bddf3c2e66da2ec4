#include "python/convert.hpp"

#include <pybind11/stl.h>

#include <limits>
#include <optional>

#include "common/csv_table.hpp"
#include "common/number_format.hpp"

namespace sitfly::python {

using namespace pybind11::literals;

py::array_t<double> to_array(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<double> to_array(std::size_t n, const std::function<double(std::size_t)>& at) {
  py::array_t<double> out(static_cast<py::ssize_t>(n));
  double* data = out.mutable_data();
  for (std::size_t i = 0; i < n; ++i) {
    data[i] = at(i);
  }
  return out;
}

py::array_t<long long> to_int_array(std::size_t n,
                                    const std::function<long long(std::size_t)>& at) {
  py::array_t<long long> out(static_cast<py::ssize_t>(n));
  long long* data = out.mutable_data();
  for (std::size_t i = 0; i < n; ++i) {
    data[i] = at(i);
  }
  return out;
}

py::array to_str_array(const std::vector<std::string>& values) {
  py::list items;
  for (const auto& v : values) {
    items.append(py::str(v));
  }
  return py::module_::import("numpy").attr("array")(items, "dtype"_a = "object");
}

py::list to_list(const std::vector<Diagnostic>& diagnostics) {
  py::list out;
  for (const auto& d : diagnostics) {
    out.append(py::cast(d));
  }
  return out;
}

py::object to_python(const Json& j) {
  return py::module_::import("json").attr("loads")(dump_json(j));
}

py::array_t<double, py::array::c_style | py::array::forcecast> as_double_array(const py::object& x,
                                                                               bool* scalar) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  Array a = Array::ensure(x);
  if (!a) {
    throw py::type_error("expected a number or an array of numbers");
  }
  *scalar = a.ndim() == 0;
  return a;
}

py::object map_array(const py::object& x, const std::function<double(double)>& f) {
  bool scalar = false;
  const auto in = as_double_array(x, &scalar);
  std::vector<py::ssize_t> shape(in.shape(), in.shape() + in.ndim());
  py::array_t<double> out(shape);
  const double* src = in.data();
  double* dst = out.mutable_data();
  const auto n = static_cast<std::size_t>(in.size());
  {
    const py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      dst[i] = f(src[i]);
    }
  }
  if (scalar) {
    return py::float_(dst[0]);
  }
  return out;
}

py::dict csv_columns(std::string_view text, const std::string& source,
                     const std::map<std::string, std::string>& rename) {
  const CsvTable table = parse_csv(text, source);
  const std::size_t n = table.rows.size();
  py::dict out;
  for (std::size_t k = 0; k < table.header.size(); ++k) {
    py::array_t<double> values(static_cast<py::ssize_t>(n));
    double* data = values.mutable_data();
    bool numeric = true;
    for (std::size_t i = 0; i < n && numeric; ++i) {
      const std::string& field = table.rows[i].fields[k];
      const auto v = field.empty() ? std::optional(std::numeric_limits<double>::quiet_NaN())
                                   : parse_double(field);
      numeric = v.has_value();
      data[i] = numeric ? *v : 0.0;
    }
    const auto it = rename.find(table.header[k]);
    const std::string& name = it == rename.end() ? table.header[k] : it->second;
    if (numeric) {
      out[py::str(name)] = values;
    } else {
      std::vector<std::string> fields(n);
      for (std::size_t i = 0; i < n; ++i) {
        fields[i] = table.rows[i].fields[k];
      }
      out[py::str(name)] = to_str_array(fields);
    }
  }
  return out;
}

std::string num(double x, int digits) {
  return format_double(x, digits);
}

}  // namespace sitfly::python
