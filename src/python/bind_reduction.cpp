// read_campaign(), reduce() and the Reduction they give: the coefficients per point as
// numpy arrays (or a pandas DataFrame, sitfly/__init__.py), the diagnostics as objects,
// the two output files' text and write() (reduction/writer.hpp).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fmt/format.h>

#include <limits>
#include <map>

#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "python/reduction.hpp"
#include "reduction/writer.hpp"

namespace sitfly::python {

using namespace pybind11::literals;

namespace {

using Campaign = campaign::Campaign;
using reduction::ReducedPoint;

/// The columns of the reduced points, names with units as in coefficients.csv; the
/// Type A columns are NaN for single-sample points (empty fields in the file).
py::dict point_columns(const std::vector<ReducedPoint>& points) {
  const std::size_t n = points.size();
  py::dict out;
  std::vector<std::string> text(n);
  const auto strings = [&](const std::function<std::string(const ReducedPoint&)>& f) {
    for (std::size_t i = 0; i < n; ++i) {
      text[i] = f(points[i]);
    }
    return to_str_array(text);
  };
  const auto doubles = [&](const std::function<double(const ReducedPoint&)>& f) {
    return to_array(n, [&](std::size_t i) { return f(points[i]); });
  };
  out["configuration"] = strings([](const ReducedPoint& p) { return p.configuration; });
  out["run"] = strings([](const ReducedPoint& p) { return p.run; });
  out["point"] = to_int_array(n, [&](std::size_t i) { return points[i].point; });
  out["alpha_set_deg"] = doubles([](const ReducedPoint& p) { return p.alpha_set_deg; });
  out["alpha_deg"] = doubles([](const ReducedPoint& p) { return p.alpha_deg; });
  out["beta_deg"] = doubles([](const ReducedPoint& p) { return p.beta_deg; });
  out["q_Pa"] = doubles([](const ReducedPoint& p) { return p.q_Pa; });
  out["q_corr_Pa"] = doubles([](const ReducedPoint& p) { return p.q_corr_Pa; });
  out["V_mps"] = doubles([](const ReducedPoint& p) { return p.V_mps; });
  out["Re"] = doubles([](const ReducedPoint& p) { return p.Re; });
  out["n"] = to_int_array(n, [&](std::size_t i) { return static_cast<long long>(points[i].n); });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Coefficient c : kAllCoefficients) {
    out[py::str(std::string(name(c)))] = doubles([c](const ReducedPoint& p) { return p.C[c]; });
  }
  for (const Coefficient c : kAllCoefficients) {
    out[py::str("u_" + std::string(name(c)))] =
        doubles([c](const ReducedPoint& p) { return p.u[c]; });
  }
  out["eps_sb"] = doubles([](const ReducedPoint& p) { return p.eps_sb; });
  out["eps_wb"] = doubles([](const ReducedPoint& p) { return p.eps_wb; });
  out["dalpha_deg"] = doubles([](const ReducedPoint& p) { return p.dalpha_deg; });
  out["dCx_lift"] = doubles([](const ReducedPoint& p) { return p.dCx_lift; });
  for (const Coefficient c : kAllCoefficients) {
    out[py::str("uA_" + std::string(name(c)))] =
        doubles([c, nan](const ReducedPoint& p) { return p.has_type_a ? p.uA[c] : nan; });
  }
  for (const Coefficient c : kAllCoefficients) {
    out[py::str("uB_" + std::string(name(c)))] =
        doubles([c](const ReducedPoint& p) { return p.uB[c]; });
  }
  out["flags"] = strings([](const ReducedPoint& p) {
    std::string joined;
    for (const auto& f : p.flags) {
      joined += (joined.empty() ? "" : ";") + f;
    }
    return joined;
  });
  out["p_Pa"] = doubles([](const ReducedPoint& p) { return p.p_Pa; });
  out["T_K"] = doubles([](const ReducedPoint& p) { return p.T_K; });
  out["rho_kgm3"] = doubles([](const ReducedPoint& p) { return p.rho_kgm3; });
  return out;
}

py::dict counts_dict(const reduction::Counts& c) {
  return py::dict("runs"_a = c.runs, "runs_reduced"_a = c.runs_reduced,
                  "runs_rejected"_a = c.runs_rejected, "samples_read"_a = c.samples_read,
                  "samples_rejected"_a = c.samples_rejected, "points_reduced"_a = c.points_reduced,
                  "points_rejected"_a = c.points_rejected);
}

py::list run_list(const std::vector<reduction::RunReport>& runs) {
  py::list out;
  for (const auto& r : runs) {
    out.append(
        py::dict("id"_a = r.id, "file"_a = r.file, "configuration"_a = r.configuration,
                 "kind"_a = std::string(campaign::to_string(r.kind)),
                 "reduced"_a = r.status == reduction::RunStatus::kReduced, "reason"_a = r.reason,
                 "samples_read"_a = r.samples_read, "samples_rejected"_a = r.samples_rejected,
                 "points_reduced"_a = r.points_reduced, "points_rejected"_a = r.points_rejected));
  }
  return out;
}

std::shared_ptr<const Campaign> campaign_of(const py::object& source) {
  if (py::isinstance<Campaign>(source)) {
    return std::make_shared<const Campaign>(source.cast<const Campaign&>());
  }
  const auto dir = source.cast<std::filesystem::path>();
  return std::make_shared<const Campaign>(campaign::read_campaign(dir));
}

}  // namespace

void bind_reduction(py::module_& m) {
  py::class_<Campaign, std::shared_ptr<Campaign>>(
      m, "Campaign", "A tunnel campaign read and validated (tunnel-campaign/1, docs/reduction.md).")
      .def_property_readonly("directory", [](const Campaign& c) { return c.directory; })
      .def_readonly("name", &Campaign::name)
      .def_readonly("description", &Campaign::description)
      .def_property_readonly(
          "configurations",
          [](const Campaign& c) {
            py::dict out;
            for (const auto& k : c.configurations) {
              out[py::str(k.id)] = k.pose;
            }
            return out;
          },
          "configuration id -> body pose name")
      .def_property_readonly(
          "runs",
          [](const Campaign& c) {
            std::vector<std::string> ids;
            for (const auto& r : c.runs) {
              ids.push_back(r.id);
            }
            return ids;
          },
          "run ids in manifest order")
      .def_property_readonly(
          "reference_area_m2", [](const Campaign& c) { return c.model.reference_area_m2; },
          "S, model scale, m^2")
      .def_property_readonly(
          "reference_length_m", [](const Campaign& c) { return c.model.reference_length_m; },
          "h, model scale, m")
      .def("__repr__", [](const Campaign& c) {
        std::string confs;
        for (const auto& k : c.configurations) {
          confs += (confs.empty() ? "" : ", ") + k.id;
        }
        return fmt::format("Campaign('{}': {} runs, configurations {}; {})", c.name, c.runs.size(),
                           confs, c.directory.string());
      });
  m.def(
      "read_campaign",
      [](const std::filesystem::path& dir) { return campaign::read_campaign(dir); }, "directory"_a,
      "Read and validate the campaign in `directory` (holds campaign.toml). Raises "
      "sitfly.Error with the one-line message of `sitfly reduce` for a fatal problem.");

  py::class_<Reduction>(m, "Reduction",
                        "A reduced campaign: what `sitfly reduce` computes (spec steps 1-10).")
      .def_property_readonly(
          "ok", [](const Reduction& r) { return r.result.ok; },
          "False when no point at all could be reduced")
      .def_property_readonly("message", [](const Reduction& r) { return r.result.message; })
      .def_property_readonly("campaign", [](const Reduction& r) { return *r.campaign; })
      .def_property_readonly("counts",
                             [](const Reduction& r) { return counts_dict(r.result.counts); })
      .def_property_readonly(
          "runs", [](const Reduction& r) { return run_list(r.result.runs); },
          "per-run reports (dicts), manifest order")
      .def_property_readonly(
          "diagnostics", [](const Reduction& r) { return to_list(r.result.diagnostics); },
          "every rejected sample, point and run (sitfly.Diagnostic)")
      .def(
          "arrays", [](const Reduction& r) { return point_columns(r.result.points); },
          "The reduced points as {column: numpy array}: the columns of coefficients.csv "
          "(alpha_deg, q_Pa, V_mps, Cx ... Cn, u_Cx ... u_Cn, uA_*, uB_*, flags, ...) plus "
          "p_Pa, T_K, rho_kgm3. uA_* is NaN for single-sample points.")
      .def(
          "coefficients_csv",
          [](const Reduction& r) { return reduction::coefficients_csv(r.result); },
          "The text of coefficients.csv, byte for byte as `sitfly reduce` writes it.")
      .def(
          "reduction_json",
          [](const Reduction& r) {
            return to_python(reduction::reduction_json(*r.campaign, r.result, r.options));
          },
          "The reduction.json document as Python objects.")
      .def(
          "write",
          [](const Reduction& r, const std::filesystem::path& out_dir) {
            reduction::write_outputs(*r.campaign, r.result, r.options, out_dir);
          },
          "output_dir"_a,
          "Write coefficients.csv and reduction.json into `output_dir`, together or not at "
          "all (as `sitfly reduce -o`).")
      .def("__len__", [](const Reduction& r) { return r.result.points.size(); })
      .def("__repr__", [](const Reduction& r) {
        return fmt::format("Reduction('{}': {} points reduced, {} diagnostics; {})",
                           r.campaign->name, r.result.points.size(), r.result.diagnostics.size(),
                           r.result.message);
      });
  m.def(
      "reduce",
      [](const py::object& campaign, int newton_max_iterations) {
        Reduction r;
        r.campaign = campaign_of(campaign);
        r.options.newton.max_iterations = newton_max_iterations;
        if (newton_max_iterations < 1) {
          throw Error(fmt::format("newton_max_iterations: '{}' is not an integer >= 1",
                                  newton_max_iterations));
        }
        const py::gil_scoped_release release;
        r.result = reduction::reduce_campaign(*r.campaign, r.options);
        return r;
      },
      "campaign"_a, "newton_max_iterations"_a = 50,
      "Reduce a campaign (a sitfly.Campaign or its directory) as `sitfly reduce` does: "
      "returns a sitfly.Reduction. A fatal input problem raises sitfly.Error; a rejected "
      "sample, point or run is a Diagnostic in the result.");
}

}  // namespace sitfly::python
