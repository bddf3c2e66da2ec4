// Reading the report's inputs (the files the other stages write) and writing the page.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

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

/// Record an input and its SHA-256 in the provenance, named relative to `base`; returns
/// the SHA-256.
std::string note_input(Json& inputs, const fs::path& path, const fs::path& base) {
  const fs::path name = base.empty() ? path.lexically_normal() : fs::relative(path, base);
  std::string sha = sha256_hex_of_file(path);
  inputs[name.generic_string()] = sha;
  return sha;
}

/// The entries {name: SHA-256} of a provenance's `inputs` (none when it has no such key).
std::vector<std::pair<std::string, std::string>> provenance_inputs(const Json& provenance) {
  std::vector<std::pair<std::string, std::string>> out;
  if (provenance.is_object() && provenance.contains("inputs") &&
      provenance.at("inputs").is_object()) {
    for (const auto& [name, sha] : provenance.at("inputs").items()) {
      if (sha.is_string()) {
        out.emplace_back(name, sha.get<std::string>());
      }
    }
  }
  return out;
}

/// The first 12 hex digits of a SHA-256, as messages show it.
std::string short_sha(const std::string& sha) {
  return sha.substr(0, 12);
}

/// Refuses `file` (SHA-256 `sha`) when the model at `model_path` was identified from
/// another file of its kind: reduction.json for reduction.json, the table otherwise.
void check_identified_from(const fs::path& file, const std::string& sha, const aero::Model& model,
                           const fs::path& model_path) {
  const bool is_reduction = file.filename() == "reduction.json";
  for (const auto& [name, expected] : provenance_inputs(model.provenance)) {
    if ((fs::path(name).filename() == "reduction.json") != is_reduction || expected == sha) {
      continue;
    }
    throw Error(fmt::format(
        "{}: not the file {} was identified from ({}, SHA-256 {}; this file {}): the inputs "
        "are of different runs",
        file.string(), model_path.string(), name, short_sha(expected), short_sha(sha)));
  }
}

/// Refuses an output of validate (`file`, parsed as `j`) that names no input with the
/// SHA-256 of the configuration's model.
void check_validated_model(const fs::path& file, const Json& j, const std::string& model_sha,
                           const fs::path& model_path) {
  const Json provenance = j.is_object() && j.contains("provenance") ? j.at("provenance") : Json();
  const auto in = provenance_inputs(provenance);
  if (std::any_of(in.begin(), in.end(), [&](const auto& e) { return e.second == model_sha; })) {
    return;
  }
  std::string named = "no input";
  if (!in.empty()) {
    named = fmt::format("{} (SHA-256 {})", in.front().first, short_sha(in.front().second));
  }
  throw Error(
      fmt::format("{}: made from {}, not from {} (SHA-256 {}): the inputs are of "
                  "different runs",
                  file.string(), named, model_path.string(), short_sha(model_sha)));
}

/// Where each configuration's validation outputs are: a folder holding validation.json
/// is one `sitfly validate` output (its configuration named inside; one the report does
/// not hold is refused), another one holds a <configuration>/ folder per configuration.
std::map<std::string, fs::path> validation_folders(const std::vector<fs::path>& dirs,
                                                   const std::vector<ConfigurationReport>& held) {
  std::map<std::string, fs::path> out;
  const auto add = [&](const std::string& id, const fs::path& folder) {
    if (const auto it = out.find(id); it != out.end()) {
      throw Error(fmt::format("{}: a second validation of configuration {} (the first: {})",
                              folder.string(), id, it->second.string()));
    }
    out[id] = folder;
  };
  for (const auto& d : dirs) {
    if (const fs::path file = d / "validation.json"; fs::is_regular_file(file)) {
      const Json j = read_json_file(file.string());
      const std::string id = JsonField(j, file.string()).at("configuration").string();
      if (std::none_of(held.begin(), held.end(),
                       [&](const ConfigurationReport& c) { return c.id == id; })) {
        throw Error(fmt::format(
            "{}: validates configuration {}, which the report's identification does not hold",
            file.string(), id));
      }
      add(id, d);
      continue;
    }
    for (const auto& c : held) {
      if (fs::is_directory(d / c.id)) {
        add(c.id, d / c.id);
      }
    }
  }
  return out;
}

std::string joined(const std::vector<fs::path>& dirs) {
  std::string s;
  for (const auto& d : dirs) {
    s += (s.empty() ? "" : ", ") + d.string();
  }
  return s;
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
  const bool compared = j.contains("comparison") && !j.at("comparison").is_null();
  if (!compared && fs::exists(dir / "comparison.csv")) {
    throw Error(fmt::format(
        "{}: jump.json beside it holds no comparison: the file is of another run of sitfly log",
        (dir / "comparison.csv").string()));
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

/// winds.json of a `sitfly log` run over several jumps (docs/jumplog.md, "Several jumps").
WindsReport read_winds(const fs::path& dir, Json& inputs, const fs::path& base) {
  const fs::path json = dir / "winds.json";
  const Json j = read_json_file(json.string());
  if (!j.is_object() || !j.contains("format") || j.at("format") != "sitfly-winds/1") {
    throw Error(fmt::format("{}: not a sitfly-winds/1 file (key 'format')", json.string()));
  }
  note_input(inputs, json, base);
  return {dir.string(), winds_from_json(JsonField(j, json.string()))};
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

void find_reduction_files(ReportInputs& in) {
  if (!in.coefficients_csv.empty() || in.models_dir.empty()) {
    return;
  }
  if (fs::exists(in.models_dir / "coefficients.csv")) {
    in.coefficients_csv = in.models_dir / "coefficients.csv";
  } else if (const fs::path log = in.models_dir / "identification.json"; fs::exists(log)) {
    const Json j = read_json_file(log.string());
    const Json provenance = j.is_object() && j.contains("provenance") ? j.at("provenance") : Json();
    for (const auto& [name, sha] : provenance_inputs(provenance)) {
      const fs::path table = (in.models_dir / name).lexically_normal();
      if (fs::path(name).filename() != "reduction.json" && fs::is_regular_file(table)) {
        in.coefficients_csv = table;
        break;
      }
    }
  }
  if (in.reduction_json.empty() && !in.coefficients_csv.empty() &&
      fs::exists(in.coefficients_csv.parent_path() / "reduction.json")) {
    in.reduction_json = in.coefficients_csv.parent_path() / "reduction.json";
  }
  if (in.reduction_json.empty() && fs::exists(in.models_dir / "reduction.json")) {
    in.reduction_json = in.models_dir / "reduction.json";  // beside the models, without a table
  }
}

ReportData load_report_data(const ReportInputs& in) {
  ReportData data;
  Json inputs = Json::object();
  std::vector<ConfigurationReport> configurations;
  std::string reduction_sha;
  if (!in.reduction_json.empty()) {
    const CampaignBlock c = read_typed(in.reduction_json, in.reduction, campaign_block_from_json);
    reduction_sha = note_input(inputs, in.reduction_json, in.provenance_base);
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
    for (const auto& file : aero::model_files_in(in.models_dir)) {
      ConfigurationReport cr;
      cr.id = file.stem().string();
      configurations.push_back(std::move(cr));
    }
  }
  std::optional<CsvTable> coefficients;
  std::string coefficients_sha;
  if (!in.coefficients_csv.empty()) {
    coefficients = in.coefficients ? *in.coefficients : read_csv_file(in.coefficients_csv);
    coefficients_sha = note_input(inputs, in.coefficients_csv, in.provenance_base);
  } else if (!in.models_dir.empty()) {
    data.missing.push_back(fmt::format(
        "reduced tunnel points: no coefficients.csv in {} nor where its identification.json "
        "says identify read it (give --reduction DIR)",
        in.models_dir.string()));
  }
  const auto validated = validation_folders(in.validation_dirs, configurations);
  for (auto& cfg : configurations) {
    if (coefficients) {
      cfg.points = read_points(*coefficients, cfg.id);
    }
    const fs::path model_path = in.models_dir / (cfg.id + ".json");
    std::string model_sha;
    if (!in.models_dir.empty() && fs::exists(model_path)) {
      cfg.model = aero::read_model_json(model_path);
      model_sha = note_input(inputs, model_path, in.provenance_base);
      if (coefficients) {
        check_identified_from(in.coefficients_csv, coefficients_sha, *cfg.model, model_path);
      }
      if (!reduction_sha.empty()) {
        check_identified_from(in.reduction_json, reduction_sha, *cfg.model, model_path);
      }
      if (data.campaign.empty()) {
        data.campaign = cfg.model->campaign;
      }
      if (cfg.pose.empty()) {
        cfg.pose = cfg.model->pose;
      }
    } else if (!in.models_dir.empty()) {
      data.missing.push_back(
          fmt::format("configuration {}: no identified model {}", cfg.id, model_path.string()));
    }
    const auto found = validated.find(cfg.id);
    if (found == validated.end() || !fs::exists(found->second / "validation.json")) {
      data.missing.push_back(
          in.validation_dirs.empty()
              ? fmt::format("configuration {}: not validated (no --validation folder given)",
                            cfg.id)
              : fmt::format("configuration {}: no validation.json of it in {}", cfg.id,
                            joined(in.validation_dirs)));
    }
    if (found == validated.end()) {
      continue;
    }
    const fs::path& dir = found->second;
    // Each output of validate is checked against the model it says it was made from.
    const auto read_checked = [&](const fs::path& file, auto from_json) {
      const Json j = read_json_file(file.string());
      if (cfg.model) {
        check_validated_model(file, j, model_sha, model_path);
      }
      note_input(inputs, file, in.provenance_base);
      return from_json(JsonField(j, file.string()));
    };
    if (fs::exists(dir / "validation.json")) {
      cfg.validation = read_checked(dir / "validation.json", validation_from_json);
    }
    if (fs::exists(dir / "trajectory.csv")) {
      cfg.trajectory = read_trajectory(dir / "trajectory.csv");
      note_input(inputs, dir / "trajectory.csv", in.provenance_base);
    }
    if (fs::exists(dir / "montecarlo.json")) {
      cfg.montecarlo = read_checked(dir / "montecarlo.json", montecarlo_from_json);
    } else {
      data.missing.push_back(fmt::format("configuration {}: no Monte Carlo (montecarlo.json) in {}",
                                         cfg.id, dir.string()));
    }
    if (fs::exists(dir / "montecarlo.csv")) {
      cfg.montecarlo_draws = read_csv_file(dir / "montecarlo.csv");
      note_input(inputs, dir / "montecarlo.csv", in.provenance_base);
    }
    if (fs::exists(dir / "montecarlo-fit.json")) {
      cfg.montecarlo_fit = read_checked(dir / "montecarlo-fit.json", montecarlo_from_json);
    }
  }
  data.configurations = std::move(configurations);
  for (const auto& dir : in.log_dirs) {
    if (!fs::exists(dir / "jump.json") && fs::exists(dir / "winds.json")) {
      data.winds.push_back(read_winds(dir, inputs, in.provenance_base));
      for (std::size_t k = 1; k <= data.winds.back().winds.jumps.size(); ++k) {
        data.logs.push_back(read_log(dir / fmt::format("jump-{}", k), inputs, in.provenance_base));
      }
    } else {
      data.logs.push_back(read_log(dir, inputs, in.provenance_base));
    }
  }
  data.provenance = {
      {"tool", std::string(kToolName)}, {"version", std::string(kToolVersion)}, {"inputs", inputs}};
  return data;
}

fs::path write_report(const ReportInputs& inputs, const fs::path& out_dir,
                      std::vector<std::string>* missing) {
  const ReportData data = load_report_data(inputs);
  if (missing != nullptr) {
    *missing = data.missing;
  }
  const RenderedReport r = render_report(data);
  OutputSet out(out_dir, "report");
  for (const auto& [id, svg] : r.figures) {
    out.stage(out_dir / "figures" / (id + ".svg"), svg);
  }
  out.stage(out_dir / "report.html", r.html);
  out.commit();
  return out_dir / "report.html";
}

}  // namespace sitfly::report
