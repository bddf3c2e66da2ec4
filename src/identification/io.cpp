#include "identification/io.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

#include <fmt/format.h>

#include "aero/table.hpp"
#include "common/atomic_write.hpp"
#include "common/csv_table.hpp"
#include "common/number_format.hpp"
#include "common/sha256.hpp"
#include "common/units.hpp"
#include "common/version.hpp"

namespace sitfly::identification {
namespace {

using aero::Coefficient;

[[noreturn]] void key_error(const std::filesystem::path& path, const std::string& key,
                            const std::string& rule) {
  throw Error(fmt::format("{}: key '{}': {}", path.string(), key, rule));
}

double positive_number(const Json& j, const std::filesystem::path& path, const std::string& key) {
  if (!j.is_number() || !std::isfinite(j.get<double>()) || j.get<double>() <= 0.0) {
    key_error(path, key, "expected a positive number");
  }
  return j.get<double>();
}

}  // namespace

PointTable coefficients_from_csv(const CsvTable& t) {
  const std::string& source = t.source;
  PointTable out;
  out.source = source;
  const std::size_t c_conf = t.require_column("configuration");
  const std::size_t c_run = t.require_column("run");
  const std::size_t c_alpha = t.require_column("alpha_deg");
  const auto c_point = t.column("point");
  PerCoefficient<std::optional<std::size_t>> value_col;
  PerCoefficient<std::optional<std::size_t>> u_col;
  for (const auto c : aero::kAllCoefficients) {
    const std::string nm(aero::name(c));
    const bool required = c == Coefficient::Cx || c == Coefficient::Cz || c == Coefficient::Cm;
    if (required) {
      value_col[c] = t.require_column(nm);
      u_col[c] = t.require_column("u_" + nm);
    } else {
      value_col[c] = t.column(nm);
      u_col[c] = t.column("u_" + nm);
      if (value_col[c].has_value() != u_col[c].has_value()) {
        throw Error(fmt::format("{}: column '{}' needs its uncertainty column 'u_{}'", source,
                                value_col[c] ? nm : "u_" + nm, nm));
      }
    }
  }
  for (const auto& row : t.rows) {
    Point p;
    p.line = row.line;
    p.configuration = row.fields[c_conf];
    p.run = row.fields[c_run];
    if (c_point) {
      p.point = row.fields[*c_point];
    }
    if (p.configuration.empty()) {
      throw Error(fmt::format("{}:{}: empty configuration field", source, row.line));
    }
    const std::string id = p.point.empty() ? p.run : fmt::format("{}/{}", p.run, p.point);
    const auto alpha = parse_double(row.fields[c_alpha]);
    if (!alpha) {
      out.diagnostics.push_back(
          {source, row.line, id, "not_a_number",
           fmt::format("alpha_deg '{}' is not a number; point left out", row.fields[c_alpha])});
      continue;
    }
    p.alpha_rad = deg_to_rad(*alpha);
    for (const auto c : aero::kAllCoefficients) {
      if (!value_col[c]) {
        continue;
      }
      const auto v = parse_double(row.fields[*value_col[c]]);
      const auto u = parse_double(row.fields[*u_col[c]]);
      if (!v || !u) {
        out.diagnostics.push_back(
            {source, row.line, id, "not_a_number",
             fmt::format("{} '{}' / u_{} '{}' is not a number; point left out of the {} fit",
                         aero::name(c), row.fields[*value_col[c]], aero::name(c),
                         row.fields[*u_col[c]], aero::name(c))});
        continue;
      }
      p.value[c] = *v;
      p.u[c] = *u;
      p.has[c] = true;
    }
    if (std::find(out.configurations.begin(), out.configurations.end(), p.configuration) ==
        out.configurations.end()) {
      out.configurations.push_back(p.configuration);
    }
    out.points.push_back(std::move(p));
  }
  if (out.points.empty()) {
    throw Error(fmt::format("{}: no reduced point", source));
  }
  return out;
}

PointTable parse_coefficients_csv(std::string_view text, const std::string& source) {
  return coefficients_from_csv(parse_csv(text, source));
}

PointTable read_coefficients_csv(const std::filesystem::path& path) {
  return parse_coefficients_csv(read_text_file(path), path.string());
}

Json read_reduction_json(const std::filesystem::path& path) {
  return read_json_file(path);
}

CampaignInfo read_campaign_block(const std::filesystem::path& path) {
  return campaign_block_from_json(read_reduction_json(path), path);
}

CampaignInfo campaign_block_from_json(const Json& j, const std::filesystem::path& path) {
  if (!j.is_object() || !j.contains("campaign") || !j.at("campaign").is_object()) {
    key_error(path, "campaign", "missing (reduction.json must carry the campaign block)");
  }
  const Json& c = j.at("campaign");
  CampaignInfo info;
  if (!c.contains("name") || !c["name"].is_string()) {
    key_error(path, "campaign.name", "expected a string");
  }
  info.name = c["name"].get<std::string>();
  if (c.contains("description") && c["description"].is_string()) {
    info.description = c["description"].get<std::string>();
  }
  if (!c.contains("model") || !c["model"].is_object()) {
    key_error(path, "campaign.model", "missing");
  }
  const Json& m = c["model"];
  const auto need = [&](const char* key) -> const Json& {
    if (!m.contains(key)) {
      key_error(path, fmt::format("campaign.model.{}", key), "missing");
    }
    return m[key];
  };
  info.reference.area_m2 =
      positive_number(need("reference_area_m2"), path, "campaign.model.reference_area_m2");
  info.reference.length_m =
      positive_number(need("reference_length_m"), path, "campaign.model.reference_length_m");
  info.reference.full_scale_length_m =
      positive_number(need("full_scale_length_m"), path, "campaign.model.full_scale_length_m");
  const Json& mrc = need("mrc_in_body_m");
  if (!mrc.is_array() || mrc.size() != 3) {
    key_error(path, "campaign.model.mrc_in_body_m", "expected an array of 3 numbers");
  }
  for (std::size_t i = 0; i < 3; ++i) {
    if (!mrc[i].is_number()) {
      key_error(path, fmt::format("campaign.model.mrc_in_body_m[{}]", i), "expected a number");
    }
    info.reference.p_RoMrc_B_m[static_cast<Eigen::Index>(i)] = mrc[i].get<double>();
  }
  if (c.contains("configurations")) {
    const Json& confs = c["configurations"];
    if (!confs.is_array()) {
      key_error(path, "campaign.configurations", "expected an array");
    }
    for (std::size_t i = 0; i < confs.size(); ++i) {
      const Json& e = confs[i];
      if (!e.is_object() || !e.contains("id") || !e["id"].is_string()) {
        key_error(path, fmt::format("campaign.configurations[{}].id", i), "expected a string");
      }
      std::string pose;
      if (e.contains("pose") && e["pose"].is_string()) {
        pose = e["pose"].get<std::string>();
      }
      info.pose_of[e["id"].get<std::string>()] = pose;
    }
  }
  info.reference_source = "reduction.json campaign block";
  return info;
}

IdentifyInputs read_identify_inputs(const std::filesystem::path& given) {
  IdentifyInputs in;
  std::filesystem::path csv = given;
  if (std::filesystem::is_directory(given)) {  // reduce's output folder: its table
    csv = given / "coefficients.csv";
    if (!std::filesystem::is_regular_file(csv)) {
      throw Error(fmt::format(
          "{}: a directory without coefficients.csv: identify reads the coefficients.csv "
          "that sitfly reduce writes",
          given.string()));
    }
  }
  in.csv = csv;
  in.coefficients = read_csv_file(csv);
  in.coefficients_sha256 = sha256_hex_of_file(csv);
  const auto reduction = csv.parent_path() / "reduction.json";
  if (std::filesystem::exists(reduction)) {
    in.reduction = read_reduction_json(reduction);
    in.reduction_sha256 = sha256_hex_of_file(reduction);
  }
  return in;
}

IdentifyInputs identify_inputs_of_text(std::string_view coefficients_csv,
                                       const std::optional<std::string>& reduction_json,
                                       const std::filesystem::path& csv) {
  IdentifyInputs in;
  in.csv = csv;
  in.coefficients = parse_csv(coefficients_csv, csv.string());
  in.coefficients_sha256 = sha256_hex(coefficients_csv);
  if (reduction_json) {
    const auto reduction = csv.parent_path() / "reduction.json";
    in.reduction = parse_json(*reduction_json, reduction.string());
    in.reduction_sha256 = sha256_hex(*reduction_json);
  }
  return in;
}

namespace {

void check_options(const IdentifyFilesOptions& options) {
  if (!(options.grid_step_deg > 0.0)) {
    throw Error(
        fmt::format("--grid-step must be positive, got {}", format_double(options.grid_step_deg)));
  }
}

}  // namespace

IdentifyFilesResult identify_table(const PointTable& table, const CampaignInfo& campaign,
                                   const IdentifyOptions& options, const Json& provenance) {
  IdentifyFilesResult res;
  for (const auto& conf : table.configurations) {
    // A configuration that cannot be fitted (too few points, one alpha, ...) is confined
    // to itself: listed, and the others identified.
    std::optional<ConfigurationResult> tried;
    try {
      tried = identify_configuration(conf, table.points, campaign, options);
    } catch (const Error& e) {
      res.not_identified.push_back({conf, e.what()});
      res.diagnostics.push_back({table.source, 0, "", "configuration_not_identified",
                                 std::string(e.what()) + "; the other configurations go on"});
      continue;
    }
    ConfigurationResult& r = *tried;
    for (auto& d : r.diagnostics) {
      if (d.file.empty() && d.line > 0) {
        d.file = table.source;
      }
      res.diagnostics.push_back(d);
    }
    r.model.provenance = provenance;
    res.configurations.push_back(std::move(r));
  }
  return res;
}

IdentifyFilesResult identify_files(const std::filesystem::path& csv,
                                   const std::filesystem::path& out_dir,
                                   const IdentifyFilesOptions& options) {
  check_options(options);  // before any file is read
  return identify_files(read_identify_inputs(csv), out_dir, options);
}

namespace {

/// The campaign block the models are identified with: reduction.json's (the options'
/// references must agree with it), or the options' references without it.
CampaignInfo campaign_of(const IdentifyInputs& in, const IdentifyFilesOptions& options) {
  const std::filesystem::path& csv = in.csv;
  const auto reduction = csv.parent_path() / "reduction.json";
  CampaignInfo campaign;
  if (in.reduction) {
    campaign = campaign_block_from_json(*in.reduction, reduction);
    for (const auto& [given, held, option, key] :
         {std::tuple{options.reference_area_m2, campaign.reference.area_m2, "--reference-area",
                     "reference_area_m2"},
          std::tuple{options.reference_length_m, campaign.reference.length_m, "--reference-length",
                     "reference_length_m"}}) {
      if (given && *given != held) {
        throw Error(fmt::format(
            "{} {} disagrees with {}: campaign.model.{} = {}, the value the coefficients were "
            "reduced with (leave the option out, or reduce again)",
            option, format_double(*given), reduction.string(), key, format_double(held)));
      }
    }
  } else {
    const double area_m2 = options.reference_area_m2.value_or(0.25);
    const double length_m = options.reference_length_m.value_or(0.5);
    if (!(area_m2 > 0.0) || !(length_m > 0.0)) {
      throw Error("--reference-area and --reference-length must be positive");
    }
    campaign.reference.area_m2 = area_m2;
    campaign.reference.length_m = length_m;
    campaign.reference_source = fmt::format(
        "defaulted: no reduction.json beside {}; S = {} m^2, h = {} m from the options, "
        "mrc_in_body_m = [0, 0, 0], full_scale_length_m = 1.7, no poses",
        csv.filename().string(), format_double(area_m2), format_double(length_m));
  }
  if (!options.campaign_name.empty()) {
    campaign.name = options.campaign_name;
  }
  if (campaign.name.empty()) {
    campaign.name = csv.parent_path().filename().string();
  }
  return campaign;
}

}  // namespace

Json identify_provenance(const IdentifyInputs& in, const std::filesystem::path& out_dir,
                         const std::string& reference_source, const IdentifyFilesOptions& options) {
  Json inputs = Json::object();
  // Inputs are named relative to the output folder, so that a reader of the outputs
  // (sitfly report) finds them again from there.
  // An empty out_dir (nothing written): the names as given.
  const auto input_name = [&](const std::filesystem::path& file) {
    return (out_dir.empty() ? file : std::filesystem::relative(file, out_dir)).generic_string();
  };
  inputs[input_name(in.csv)] = in.coefficients_sha256;
  if (in.reduction) {
    inputs[input_name(in.csv.parent_path() / "reduction.json")] = in.reduction_sha256;
  }
  Json provenance;
  provenance["tool"] = kToolName;
  provenance["version"] = kToolVersion;
  provenance["command"] = "identify";
  provenance["inputs"] = inputs;
  provenance["reference_source"] = reference_source;
  provenance["options"] = options_to_json(options.identify);
  provenance["options"]["grid_step_deg"] = options.grid_step_deg;
  if (in.reduction && in.reduction->contains("provenance")) {
    provenance["reduction"] = in.reduction->at("provenance");
  }
  return provenance;
}

IdentifyFilesResult identify_inputs(const IdentifyInputs& in, const std::filesystem::path& out_dir,
                                    const IdentifyFilesOptions& options) {
  check_options(options);
  const PointTable table = coefficients_from_csv(in.coefficients);
  const CampaignInfo campaign = campaign_of(in, options);
  const Json provenance = identify_provenance(in, out_dir, campaign.reference_source, options);
  IdentifyFilesResult res = identify_table(table, campaign, options.identify, provenance);
  res.diagnostics.insert(res.diagnostics.begin(), table.diagnostics.begin(),
                         table.diagnostics.end());
  res.campaign = campaign.name;
  res.provenance = provenance;
  if (res.configurations.empty()) {
    std::string why;
    for (const auto& f : res.not_identified) {
      why += (why.empty() ? "" : "; ") + f.reason;
    }
    throw Error(fmt::format("{}: no configuration could be identified: {}", table.source, why));
  }
  return res;
}

IdentifyFilesResult identify_files(const IdentifyInputs& in, const std::filesystem::path& out_dir,
                                   const IdentifyFilesOptions& options) {
  IdentifyFilesResult res = identify_inputs(in, out_dir, options);
  OutputSet out(out_dir, "identify");
  Json summary = Json::array();
  Json not_identified = Json::array();
  for (const NotIdentified& f : res.not_identified) {
    not_identified.push_back({{"configuration", f.configuration}, {"reason", f.reason}});
  }
  for (const ConfigurationResult& r : res.configurations) {
    const std::string& conf = r.model.configuration;
    const auto json_path = out_dir / (conf + ".json");
    const auto csv_path = out_dir / (conf + ".csv");
    out.stage(json_path, dump_json(aero::to_json(r.model)));
    out.stage(csv_path, aero::table_csv(aero::tabulate(r.model, options.grid_step_deg)));
    res.written.push_back(json_path);
    res.written.push_back(csv_path);
    Json s;
    s["configuration"] = conf;
    s["pose"] = r.model.pose;
    s["model"] = json_path.filename().string();
    s["table"] = csv_path.filename().string();
    Json coefs = Json::object();
    for (const auto& [c, cm] : r.model.coefficients) {
      coefs[std::string(aero::name(c))] = cm.structure.label();
    }
    s["structures"] = coefs;
    s["trim"] = r.model.trim.statement;
    summary.push_back(s);
  }
  Json log;
  log["format"] = "sitfly-identification-log/1";
  log["campaign"] = res.campaign;
  log["provenance"] = res.provenance;
  log["configurations"] = summary;
  log["not_identified"] = not_identified;
  Json diags = Json::array();
  for (const auto& d : res.diagnostics) {
    diags.push_back(diagnostic_json(d));
  }
  log["diagnostics"] = diags;
  const auto log_path = out_dir / "identification.json";
  out.stage(log_path, dump_json(log));
  res.written.push_back(log_path);
  out.commit();
  return res;
}

}  // namespace sitfly::identification
