// sitfly.Model: an identified model (`<configuration>.json`, aero/model.hpp) and its
// coefficients, bands and tables at any alpha, vectorised over numpy arrays. Angles in
// degrees at this edge (alpha_deg), radians inside.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <limits>

#include <fmt/format.h>

#include "aero/model.hpp"
#include "aero/table.hpp"
#include "common/units.hpp"
#include "python/bindings.hpp"
#include "python/convert.hpp"

namespace sitfly::python {

using namespace pybind11::literals;

namespace {

using aero::Model;

/// The coefficient named `text` that `model` identifies; sitfly.Error otherwise.
Coefficient identified(const Model& model, const std::string& text) {
  const auto c = coefficient_from_name(text);
  if (!c) {
    throw Error(fmt::format("coefficient: '{}' is not Cx, Cy, Cz, Cl, Cm or Cn", text));
  }
  if (!model.has(*c)) {
    throw Error(fmt::format("configuration {}: {} is not identified", model.configuration, text));
  }
  return *c;
}

py::dict band_arrays(const Model& model, Coefficient c, const py::object& alpha_deg) {
  bool scalar = false;
  const auto in = as_double_array(alpha_deg, &scalar);
  std::vector<py::ssize_t> shape(in.shape(), in.shape() + in.ndim());
  py::array_t<double> value(shape), u(shape), within(shape), spread(shape);
  const auto n = static_cast<std::size_t>(in.size());
  // A coefficient fixed at zero by its structure is 0 by choice, not measured: no band
  // (NaN), as the model table's empty u column (aero/table.hpp).
  const bool fixed_zero = model.coefficients.at(c).structure.kind == aero::StructureKind::kZero;
  {
    const py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const aero::Band b = model.band(c, deg_to_rad(in.data()[i]));
      value.mutable_data()[i] = b.value;
      u.mutable_data()[i] = fixed_zero ? std::numeric_limits<double>::quiet_NaN() : b.u;
      within.mutable_data()[i] = b.u_within;
      spread.mutable_data()[i] = b.spread;
    }
  }
  if (scalar) {
    return py::dict("value"_a = value.data()[0], "u"_a = u.data()[0],
                    "u_within"_a = within.data()[0], "spread"_a = spread.data()[0]);
  }
  return py::dict("value"_a = value, "u"_a = u, "u_within"_a = within, "spread"_a = spread);
}

std::string repr(const Model& model) {
  std::string structures;
  for (const auto& [c, cm] : model.coefficients) {
    structures +=
        fmt::format("{}{}={}", structures.empty() ? "" : ", ", name(c), cm.structure.label());
  }
  const auto [lo, hi] = model.alpha_range_rad();
  return fmt::format("Model('{}/{}', pose '{}': {}; alpha {} to {} deg; {})", model.campaign,
                     model.configuration, model.pose, structures, num(rad_to_deg(lo), 4),
                     num(rad_to_deg(hi), 4), model.trim.statement);
}

void bind_trim(py::module_& m) {
  py::class_<aero::Trim>(m, "Trim", "Trim of a configuration: Cm(alpha) = 0, dCm/dalpha < 0.")
      .def_readonly("found", &aero::Trim::found)
      .def_property_readonly("alpha_deg",
                             [](const aero::Trim& t) { return rad_to_deg(t.alpha_rad); })
      .def_property_readonly(
          "u_alpha_deg", [](const aero::Trim& t) { return rad_to_deg(t.u_alpha_rad); },
          "standard uncertainty of alpha_deg")
      .def_readonly("dCm_dalpha_per_rad", &aero::Trim::dCm_dalpha_per_rad)
      .def_readonly("statement", &aero::Trim::statement)
      .def("__repr__", [](const aero::Trim& t) { return "Trim(" + t.statement + ")"; });
}

/// What the model is: its names, references, coefficients and structures, range.
void bind_model_attributes(py::class_<Model>& model) {
  model.def_readonly("campaign", &Model::campaign)
      .def_readonly("configuration", &Model::configuration)
      .def_readonly("pose", &Model::pose, "body pose of the configuration (may be empty)")
      .def_readonly("trim", &Model::trim)
      .def_property_readonly(
          "reference",
          [](const Model& mo) {
            return py::dict("area_m2"_a = mo.reference.area_m2,
                            "length_m"_a = mo.reference.length_m,
                            "mrc_in_body_m"_a = Eigen::Vector3d(mo.reference.p_RoMrc_B_m),
                            "full_scale_length_m"_a = mo.reference.full_scale_length_m);
          },
          "model-scale S (m^2) and h (m), the MRC from Ro in body axes (m), the default "
          "jumper stature (m)")
      .def_property_readonly(
          "coefficients",
          [](const Model& mo) {
            std::vector<std::string> out;
            for (const auto& [c, cm] : mo.coefficients) {
              out.emplace_back(name(c));
            }
            return out;
          },
          "names of the identified coefficients, in the spec's order")
      .def_property_readonly(
          "structures",
          [](const Model& mo) {
            py::dict out;
            for (const auto& [c, cm] : mo.coefficients) {
              out[py::str(std::string(name(c)))] = cm.structure.label();
            }
            return out;
          },
          "coefficient -> selected structure, e.g. 'fourier-2'")
      .def_property_readonly(
          "alpha_range_deg",
          [](const Model& mo) {
            const auto [lo, hi] = mo.alpha_range_rad();
            return py::make_tuple(rad_to_deg(lo), rad_to_deg(hi));
          },
          "intersection of the identified alpha ranges, deg");
}

/// The model at any alpha: values, bands, parameters, tables, its JSON.
void bind_model_evaluation(py::class_<Model>& model) {
  model
      .def(
          "value",
          [](const Model& mo, const std::string& coefficient, const py::object& alpha_deg) {
            const Coefficient c = identified(mo, coefficient);
            return map_array(alpha_deg, [&mo, c](double a) { return mo.value(c, deg_to_rad(a)); });
          },
          "coefficient"_a, "alpha_deg"_a,
          "Value of one coefficient at alpha_deg (number or array, deg), as the simulator "
          "flies it: clamped to the end values outside the identified range.")
      .def(
          "evaluate",
          [](const Model& mo, const py::object& alpha_deg) {
            py::dict out;
            for (const Coefficient c : kAllCoefficients) {
              out[py::str(std::string(name(c)))] =
                  map_array(alpha_deg, [&mo, c](double a) { return mo.value(c, deg_to_rad(a)); });
            }
            return out;
          },
          "alpha_deg"_a,
          "All six coefficients at alpha_deg (deg): {name: array}; a coefficient not "
          "identified is 0, as the simulator flies it.")
      .def(
          "band",
          [](const Model& mo, const std::string& coefficient, const py::object& alpha_deg) {
            return band_arrays(mo, identified(mo, coefficient), alpha_deg);
          },
          "coefficient"_a, "alpha_deg"_a,
          "Value and 1-sigma band of the fitted mean at alpha_deg (deg): {'value', 'u', "
          "'u_within' (the members' own bands), 'spread' (between structures)}.")
      .def(
          "parameters",
          [](const Model& mo, const std::string& coefficient) {
            const auto& cm = mo.coefficients.at(identified(mo, coefficient));
            return py::dict("structure"_a = cm.structure.label(), "names"_a = cm.parameter_names,
                            "values"_a = cm.parameters, "covariance"_a = cm.covariance);
          },
          "coefficient"_a, "The fitted parameters of one coefficient with their covariance.")
      .def(
          "table",
          [](const Model& mo, double step_deg) {
            const aero::ModelTable t = aero::tabulate(mo, step_deg);
            py::dict out;
            out["alpha_deg"] = to_array(t.alpha_deg);
            for (const Coefficient c : t.coefficients) {
              out[py::str(std::string(name(c)))] = to_array(t.value.at(c));
            }
            for (const Coefficient c : t.coefficients) {
              out[py::str("u_" + std::string(name(c)))] = to_array(t.u.at(c));
            }
            return out;
          },
          "step_deg"_a = 1.0,
          "The model tabulated every step_deg over its range: the columns of "
          "`<configuration>.csv` as numpy arrays.")
      .def(
          "to_json", [](const Model& mo) { return to_python(aero::to_json(mo)); },
          "The `<configuration>.json` document as Python objects.")
      .def(
          "save",
          [](const Model& mo, const std::filesystem::path& path) {
            aero::write_model_json(mo, path);
          },
          "path"_a, "Write `<configuration>.json` (atomically).")
      .def("__repr__", &repr);
}

}  // namespace

void bind_aero(py::module_& m) {
  bind_trim(m);
  py::class_<Model> model(m, "Model",
                          "An identified model of one configuration (`<configuration>.json`, "
                          "docs/formats.md): coefficients, 1-sigma bands and trim at any alpha.");
  bind_model_attributes(model);
  bind_model_evaluation(model);

  m.def(
      "load_model", [](const std::filesystem::path& path) { return aero::read_model_json(path); },
      "path"_a, "Read an identified model `<configuration>.json` (sitfly.Error when invalid).");
}

}  // namespace sitfly::python
