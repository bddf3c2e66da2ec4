// Reading the report's inputs (the files the other stages write) and writing the page.
#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/sha256.hpp"
#include "common/version.hpp"
#include "report/report.hpp"

namespace sitfly::report {
namespace fs = std::filesystem;
namespace {

/// `path` parsed and read by `from_json` (inputs.hpp), which names `path` in its errors.
template <class From>
auto read_typed(const fs::path& path, From from_json) {
  const Json j = read_json_file(path.string());
  return from_json(JsonField(j, path.string()));
}
/// The same from `parsed` when it is set (the file at `path` already parsed).
template <class From>
auto read_typed(const fs::path& path, const std::optional<Json>& parsed, From from_json) {
  return parsed ? from_json(JsonField(*parsed, path.string())) : read_typed(path, from_json);
}

double field(const CsvTable& t, const CsvRow& row, std::size_t col) {
  const auto v = parse_double(row.fields[col]);
  if (!v) {
    throw Error(fmt::format("{}:{}: column '{}' is not a number: '{}'", t.source, row.line,
                            t.header[col], row.fields[col]));
  }
  return *v;
}

/// Column `name` or, failing that, `name` + suffix (trajectory.csv writes U or U_mps).
std::size_t column(const CsvTable& t, const std::string& name, const std::string& suffix) {
  if (const auto c = t.column(name)) {
    return *c;
  }
  return t.require_column(name + suffix);
}

Trajectory read_trajectory(const fs::path& path) {
  const CsvTable t = read_csv_file(path);
  const std::size_t ct = t.require_column("t_s");
  const std::size_t cn = t.require_column("north_m");
  const std::size_t ce = t.require_column("east_m");
  const std::size_t ch = t.require_column("altitude_m");
  const std::size_t cu = column(t, "U", "_mps");
  const std::size_t cw = column(t, "W", "_mps");
  const std::size_t cth = t.require_column("theta_deg");
  const std::size_t ca = t.require_column("alpha_deg");
  const std::size_t cv = t.require_column("airspeed_mps");
  Trajectory tr;
  for (const auto& row : t.rows) {
    tr.t_s.push_back(field(t, row, ct));
    tr.north_m.push_back(field(t, row, cn));
    tr.east_m.push_back(field(t, row, ce));
    tr.altitude_m.push_back(field(t, row, ch));
    tr.U_mps.push_back(field(t, row, cu));
    tr.W_mps.push_back(field(t, row, cw));
    tr.theta_deg.push_back(field(t, row, cth));
    tr.alpha_deg.push_back(field(t, row, ca));
    tr.airspeed_mps.push_back(field(t, row, cv));
  }
  return tr;
}

/// Record an input and its SHA-256 in the provenance, named relative to `base`.
void note_input(Json& inputs, const fs::path& path, const fs::path& base) {
  const fs::path name = base.empty() ? path.lexically_normal() : fs::relative(path, base);
  inputs[name.generic_string()] = sha256_hex_of_file(path);
}

/// A number, or NaN for an empty field (jump.csv and comparison.csv: not defined).
double field_or_nan(const CsvTable& t, const CsvRow& row, std::size_t col) {
  return row.fields[col].empty() ? std::nan("") : field(t, row, col);
}

/// The outputs of `sitfly log` in `dir` (docs/jumplog.md, "Outputs").
LogReport read_log(const fs::path& dir, Json& inputs, const fs::path& base) {
  LogReport r;
  r.dir = dir.string();
  const fs::path json = dir / "jump.json";
  if (!fs::is_regular_file(json)) {
    throw Error(fmt::format("{}: not a `sitfly log` output directory: no jump.json", dir.string()));
  }
  const Json j = read_json_file(json.string());
  if (!j.is_object() || !j.contains("format") || j.at("format") != "sitfly-jump/1") {
    throw Error(fmt::format("{}: not a sitfly-jump/1 file (key 'format')", json.string()));
  }
  note_input(inputs, json, base);
  const CsvTable t = read_csv_file(dir / "jump.csv");  // a directory without it: said first
  note_input(inputs, dir / "jump.csv", base);
  r.jump = jump_from_json(JsonField(j, json.string()));
  r.per_kg = r.jump.per_kg;
  const std::size_t cols[6] = {
      t.require_column("t_s"),
      t.require_column("altitude_m"),
      t.require_column("v_down_mps"),
      t.require_column(r.per_kg ? "drag_area_per_kg_m2pkg" : "drag_area_m2"),
      t.require_column("north_m"),
      t.require_column("east_m")};
  const std::size_t flags = t.require_column("flags");
  std::vector<double>* out[6] = {&r.t_s,          &r.altitude_m, &r.v_down_mps,
                                 &r.drag_area_m2, &r.north_m,    &r.east_m};
  for (const auto& row : t.rows) {
    for (int k = 0; k < 6; ++k) {
      out[k]->push_back(field_or_nan(t, row, cols[k]));
    }
    r.usable.push_back(row.fields[flags].empty() || row.fields[flags] == "after_gap");
  }
  if (fs::exists(dir / "comparison.csv")) {
    const CsvTable c = read_csv_file(dir / "comparison.csv");
    note_input(inputs, dir / "comparison.csv", base);
    const std::size_t cc[5] = {c.require_column("altitude_m"),
                               c.require_column("log_vertical_speed_mps"),
                               c.require_column("simulated_vertical_speed_mps"),
                               c.require_column("quasi_steady_vertical_speed_mps"),
                               c.require_column("matched_mass_vertical_speed_mps")};
    for (const auto& row : c.rows) {
      std::vector<double> v;
      for (const std::size_t col : cc) {
        v.push_back(field_or_nan(c, row, col));
      }
      r.comparison.push_back(std::move(v));
    }
  }
  return r;
}

std::vector<ReducedPoint> read_points(const CsvTable& t, const std::string& configuration) {
  const std::size_t cc = t.require_column("configuration");
  const std::size_t ca = t.require_column("alpha_deg");
  aero::PerCoefficient<std::size_t> value_col;
  aero::PerCoefficient<std::size_t> u_col;
  for (const aero::Coefficient c : kReportedCoefficients) {
    value_col[c] = t.require_column(aero::name(c));
  }
  for (const aero::Coefficient c : kReportedCoefficients) {
    u_col[c] = t.require_column("u_" + std::string(aero::name(c)));
  }
  std::vector<ReducedPoint> out;
  for (const auto& row : t.rows) {
    if (row.fields[cc] != configuration) {
      continue;
    }
    ReducedPoint p;
    p.alpha_deg = field(t, row, ca);
    for (const aero::Coefficient c : kReportedCoefficients) {
      p.C[c] = field(t, row, value_col[c]);
    }
    for (const aero::Coefficient c : kReportedCoefficients) {
      p.u[c] = field(t, row, u_col[c]);
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace

ReportData load_report_data(const ReportInputs& in) {
  ReportData data;
  Json inputs = Json::object();
  std::vector<ConfigurationReport> configurations;
  if (!in.reduction_json.empty()) {
    const CampaignBlock c = read_typed(in.reduction_json, in.reduction, campaign_block_from_json);
    note_input(inputs, in.reduction_json, in.provenance_base);
    data.campaign = c.name;
    data.description = c.description;
    for (const auto& cfg : c.configurations) {
      ConfigurationReport cr;
      cr.id = cfg.id;
      cr.description = cfg.description;
      cr.pose = cfg.pose;
      configurations.push_back(std::move(cr));
    }
  }
  if (configurations.empty() && !in.models_dir.empty() && fs::is_directory(in.models_dir)) {
    std::vector<std::string> ids;
    for (const auto& e : fs::directory_iterator(in.models_dir)) {
      const std::string stem = e.path().stem().string();
      // identify and reduce write their logs beside the models.
      if (e.path().extension() == ".json" && fs::is_regular_file(e.path()) &&
          stem != "identification" && stem != "reduction") {
        ids.push_back(e.path().stem().string());
      }
    }
    std::sort(ids.begin(), ids.end());
    for (auto& id : ids) {
      ConfigurationReport cr;
      cr.id = std::move(id);
      configurations.push_back(std::move(cr));
    }
  }
  std::optional<CsvTable> coefficients;
  if (!in.coefficients_csv.empty()) {
    coefficients = in.coefficients ? *in.coefficients : read_csv_file(in.coefficients_csv);
    note_input(inputs, in.coefficients_csv, in.provenance_base);
  }
  for (auto& cfg : configurations) {
    if (coefficients) {
      cfg.points = read_points(*coefficients, cfg.id);
    }
    const fs::path model_path = in.models_dir / (cfg.id + ".json");
    if (!in.models_dir.empty() && fs::exists(model_path)) {
      cfg.model = aero::read_model_json(model_path);
      note_input(inputs, model_path, in.provenance_base);
      if (data.campaign.empty()) {
        data.campaign = cfg.model->campaign;
      }
      if (cfg.pose.empty()) {
        cfg.pose = cfg.model->pose;
      }
    }
    if (in.validation_dir.empty()) {
      continue;
    }
    const fs::path dir = in.validation_dir / cfg.id;
    if (fs::exists(dir / "validation.json")) {
      cfg.validation = read_typed(dir / "validation.json", validation_from_json);
      note_input(inputs, dir / "validation.json", in.provenance_base);
    }
    if (fs::exists(dir / "trajectory.csv")) {
      cfg.trajectory = read_trajectory(dir / "trajectory.csv");
      note_input(inputs, dir / "trajectory.csv", in.provenance_base);
    }
    if (fs::exists(dir / "montecarlo.json")) {
      cfg.montecarlo = read_typed(dir / "montecarlo.json", montecarlo_from_json);
      note_input(inputs, dir / "montecarlo.json", in.provenance_base);
    }
    if (fs::exists(dir / "montecarlo.csv")) {
      cfg.montecarlo_draws = read_csv_file(dir / "montecarlo.csv");
      note_input(inputs, dir / "montecarlo.csv", in.provenance_base);
    }
    if (fs::exists(dir / "montecarlo-fit.json")) {
      cfg.montecarlo_fit = read_typed(dir / "montecarlo-fit.json", montecarlo_from_json);
      note_input(inputs, dir / "montecarlo-fit.json", in.provenance_base);
    }
  }
  data.configurations = std::move(configurations);
  for (const auto& dir : in.log_dirs) {
    data.logs.push_back(read_log(dir, inputs, in.provenance_base));
  }
  data.provenance = {
      {"tool", std::string(kToolName)}, {"version", std::string(kToolVersion)}, {"inputs", inputs}};
  return data;
}

fs::path write_report(const ReportInputs& inputs, const fs::path& out_dir) {
  const RenderedReport r = render_report(load_report_data(inputs));
  OutputSet out;
  for (const auto& [id, svg] : r.figures) {
    out.stage(out_dir / "figures" / (id + ".svg"), svg);
  }
  out.stage(out_dir / "report.html", r.html);
  out.commit();
  return out_dir / "report.html";
}

}  // namespace sitfly::report
