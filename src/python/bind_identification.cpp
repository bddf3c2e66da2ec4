// identify(): the Ceres fits per configuration of `sitfly identify` (identification/io.hpp),
// from a sitfly.Reduction in memory (the coefficients.csv and reduction.json text the CLI
// would write, read back as the CLI reads them) or from a coefficients.csv file, with
// the files written when `output_dir` is given.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fmt/format.h>

#include "common/json.hpp"
#include "identification/io.hpp"
#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "python/options.hpp"
#include "python/reduction.hpp"
#include "reduction/writer.hpp"

namespace sitfly::python {

using namespace pybind11::literals;

namespace {

struct Identification {
  std::vector<aero::Model> models;
  std::vector<Diagnostic> diagnostics;
  std::vector<std::filesystem::path> written;
};

struct IdentifyArgs {
  std::vector<std::string> candidates;
  long max_fourier_order = 4;
  long max_polynomial_order = 5;
  std::string criterion;
  double parsimony = 1.0;
  std::string averaging;
  double min_weight = 1e-3;
  bool zero = true;
  bool joint_crossflow = true;
  std::string loss;
  double loss_scale = 2.0;
  std::map<std::string, std::string> structures;
  double grid_step_deg = 1.0;
  std::optional<double> reference_area_m2;   ///< nullopt: reduction.json's (or 0.25 m^2)
  std::optional<double> reference_length_m;  ///< nullopt: reduction.json's (or 0.5 m)
  std::string campaign_name;
};

/// The options of `sitfly identify` from the keywords (the same checks and messages,
/// under the keyword names).
identification::IdentifyFilesOptions files_options(const IdentifyArgs& a) {
  identification::IdentifyFilesOptions o;
  auto& sel = o.identify.selection;
  sel.families.clear();
  for (const auto& f : a.candidates) {
    sel.families.push_back(by_name(identification::family_from_name, f, "candidates",
                                   "fourier, polynomial, crossflow, polar"));
  }
  if (sel.families.empty()) {
    throw Error("candidates: give at least one family");
  }
  sel.max_fourier_order = static_cast<int>(at_least(a.max_fourier_order, 0, "max_fourier_order"));
  sel.max_polynomial_order =
      static_cast<int>(at_least(a.max_polynomial_order, 0, "max_polynomial_order"));
  sel.criterion =
      by_name(identification::criterion_from_name, a.criterion, "criterion", "bic, aicc, cv, pse");
  sel.parsimony = non_negative(a.parsimony, "parsimony");
  o.identify.averaging =
      by_name(identification::averaging_from_name, a.averaging, "averaging", "bic, aicc, none");
  require(a.min_weight >= 0.0 && a.min_weight < 1.0, "min_weight", a.min_weight,
          "a number in [0, 1)");
  o.identify.min_weight = a.min_weight;
  sel.include_zero = a.zero;
  o.identify.joint_crossflow = a.joint_crossflow;
  sel.fit.loss = by_name(identification::loss_from_name, a.loss, "loss", "none, huber, cauchy");
  sel.fit.loss_scale = positive(a.loss_scale, "loss_scale");
  for (const auto& [coefficient, structure] : a.structures) {
    const auto c = aero::coefficient_from_name(coefficient);
    const auto s = aero::parse_structure(structure);
    if (!c || !s) {
      throw Error(fmt::format(
          "structures {{'{}': '{}'}}: expected COEFFICIENT: STRUCTURE, e.g. {{'Cm': 'fourier-2'}}",
          coefficient, structure));
    }
    o.identify.fixed[*c] = *s;
  }
  o.grid_step_deg = positive(a.grid_step_deg, "grid_step_deg");
  if (a.reference_area_m2) {
    o.reference_area_m2 = positive(*a.reference_area_m2, "reference_area_m2");
  }
  if (a.reference_length_m) {
    o.reference_length_m = positive(*a.reference_length_m, "reference_length_m");
  }
  o.campaign_name = a.campaign_name;
  return o;
}

/// Identify a reduction in memory: the points, the campaign block and the provenance
/// exactly as `sitfly identify` reads and writes them for the files `sitfly reduce` writes,
/// identified into the reduction's own folder (as `sitfly pipeline` does): the inputs
/// named coefficients.csv and reduction.json with the SHA-256 of that text.
Identification identify_reduction(const Reduction& r,
                                  const identification::IdentifyFilesOptions& o) {
  const auto in = identification::identify_inputs_of_text(
      reduction::coefficients_csv(r.result),
      dump_json(reduction::reduction_json(*r.campaign, r.result, r.options)), "coefficients.csv");
  auto res = identification::identify_inputs(in, "", o);
  Identification out;
  out.diagnostics = std::move(res.diagnostics);
  for (auto& c : res.configurations) {
    out.models.push_back(std::move(c.model));
  }
  return out;
}

}  // namespace

void bind_identification(py::module_& m) {
  py::class_<Identification>(m, "Identification",
                             "The identified models of every configuration, with the "
                             "diagnostics of the points left out.")
      .def_property_readonly(
          "models",
          [](const Identification& i) {
            py::dict out;
            for (const auto& mo : i.models) {
              out[py::str(mo.configuration)] = py::cast(mo);
            }
            return out;
          },
          "configuration -> sitfly.Model, in order of first appearance")
      .def_property_readonly("diagnostics",
                             [](const Identification& i) { return to_list(i.diagnostics); })
      .def_readonly("written", &Identification::written, "files written (with output_dir)")
      .def("__getitem__",
           [](const Identification& i, const std::string& configuration) {
             for (const auto& mo : i.models) {
               if (mo.configuration == configuration) {
                 return mo;
               }
             }
             throw py::key_error(configuration);
           })
      .def("__len__", [](const Identification& i) { return i.models.size(); })
      .def("__repr__", [](const Identification& i) {
        std::string confs;
        for (const auto& mo : i.models) {
          confs += (confs.empty() ? "" : ", ") + mo.configuration;
        }
        return fmt::format("Identification(configurations {}; {} diagnostics)", confs,
                           i.diagnostics.size());
      });

  m.def(
      "identify",
      [](const py::object& source, const std::optional<std::filesystem::path>& output_dir,
         std::vector<std::string> candidates, long max_fourier_order, long max_polynomial_order,
         std::string criterion, double parsimony, std::string averaging, double min_weight,
         bool zero, bool joint_crossflow, std::string loss, double loss_scale,
         std::map<std::string, std::string> structures, double grid_step_deg,
         std::optional<double> reference_area_m2, std::optional<double> reference_length_m,
         std::string campaign_name) {
        const auto o = files_options(
            {std::move(candidates), max_fourier_order, max_polynomial_order, std::move(criterion),
             parsimony, std::move(averaging), min_weight, zero, joint_crossflow, std::move(loss),
             loss_scale, std::move(structures), grid_step_deg, reference_area_m2,
             reference_length_m, std::move(campaign_name)});
        if (py::isinstance<Reduction>(source)) {
          if (output_dir) {
            throw Error(
                "output_dir: write the reduction first (Reduction.write) and identify its "
                "coefficients.csv, so that the files name the inputs they were made from");
          }
          const Reduction& r = source.cast<const Reduction&>();
          const py::gil_scoped_release release;
          return identify_reduction(r, o);
        }
        const auto csv = source.cast<std::filesystem::path>();
        if (!output_dir) {
          throw Error(fmt::format(
              "{}: identify a coefficients.csv file with output_dir (the files of `sitfly "
              "identify`), or a sitfly.Reduction in memory",
              csv.string()));
        }
        const py::gil_scoped_release release;
        auto res = identification::identify_files(csv, *output_dir, o);  // `sitfly identify`
        Identification out;
        out.diagnostics = std::move(res.diagnostics);
        out.written = std::move(res.written);
        for (auto& c : res.configurations) {
          out.models.push_back(std::move(c.model));
        }
        return out;
      },
      "source"_a, "output_dir"_a = py::none(), py::kw_only(),
      "candidates"_a = std::vector<std::string>{"fourier", "polynomial", "crossflow", "polar"},
      "max_fourier_order"_a = 4, "max_polynomial_order"_a = 5, "criterion"_a = "bic",
      "parsimony"_a = 1.0, "averaging"_a = "bic", "min_weight"_a = 1e-3, "zero"_a = true,
      "joint_crossflow"_a = true, "loss"_a = "none", "loss_scale"_a = 2.0,
      "structures"_a = std::map<std::string, std::string>{}, "grid_step_deg"_a = 1.0,
      "reference_area_m2"_a = py::none(), "reference_length_m"_a = py::none(),
      "campaign_name"_a = "",
      R"(Identify every configuration as `sitfly identify` does (docs/identification.md).

source: a sitfly.Reduction (identified in memory, from the same coefficients.csv and
    reduction.json text `sitfly reduce` writes), or the path of a coefficients.csv with
    output_dir (then exactly `sitfly identify CSV -o output_dir`: <configuration>.json,
    <configuration>.csv, identification.json).
The keywords are the CLI's options: candidates (families tried), max_fourier_order,
max_polynomial_order, criterion ('bic', 'aicc', 'cv', 'pse'), parsimony, averaging
('bic', 'aicc', 'none'), min_weight, zero (offer the zero structure), joint_crossflow,
loss ('none', 'huber', 'cauchy'), loss_scale (in units of each point's u), structures
(fixed, e.g. {'Cm': 'fourier-2'}), grid_step_deg (deg, of the written tables),
reference_area_m2 and reference_length_m (m^2, m; default reduction.json's, without it
0.25 and 0.5; given with it, they must equal its values),
campaign_name. Returns a sitfly.Identification; sitfly.Error when a coefficient cannot be
identified.)");
}

}  // namespace sitfly::python
