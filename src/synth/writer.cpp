#include "synth/writer.hpp"

#include <fmt/format.h>

#include "common/json.hpp"
#include "common/number_format.hpp"
#include "common/version.hpp"

namespace sitfly::synth {

std::string fixed(double x, int decimals) {
  std::string s = fmt::format("{:.{}f}", x, decimals);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) {
    s.erase(0, 1);  // "-0.000000" -> "0.000000"
  }
  return s;
}

std::string toml_float(double x) {
  std::string s = format_double(x);
  if (s.find_first_of(".eE") == std::string::npos) {
    s += ".0";
  }
  return s;
}

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(ch));
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

namespace {

template <typename Derived>
std::string toml_row(const Eigen::MatrixBase<Derived>& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    s += (i == 0 ? "" : ", ") + toml_float(v(i));
  }
  return s + "]";
}

template <typename Derived>
std::string toml_matrix(const Eigen::MatrixBase<Derived>& m) {
  std::string s = "[\n";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    s += "  " + toml_row(m.row(i)) + ",\n";
  }
  return s + "]";
}

std::string kind_name(RunKind k) {
  switch (k) {
    case RunKind::kTare:
      return "tare";
    case RunKind::kSupport:
      return "support";
    case RunKind::kWind:
      break;
  }
  return "wind";
}

}  // namespace

namespace {

// The [[layout]] tables of the facility forms (docs/synth.md, "Layouts").
std::string layout_toml(const Spec& spec, FileForm form) {
  std::string s;
  const auto& channels = spec.balance.channels;
  if (form == FileForm::kExport) {
    s += "\n[[layout]]\n";
    s += "id = \"export\"\n";
    s += "format = \"delimited\"\n";
    s += "delimiter = \"semicolon\"\n";
    s += "decimal = \",\"\n";
    s += "header_line = 6\n";
    s += "units_line = 7\n";
    s += "comment_prefix = \"#\"\n";
    s += "rows = \"sample\"\n\n";
    s += "[layout.columns]\n";
    s += "time_s = { column = \"Time\", unit = \"clock\", file_unit = \"hh:mm:ss\" }\n";
    s += "point = \"Pt\"\n";
    s += "phase = \"Phase\"\n";
    s += "alpha_deg = { column = \"Alpha\", unit = \"deg\", file_unit = \"deg\" }\n";
    s += "beta_deg = { column = \"Beta\", unit = \"deg\", file_unit = \"deg\" }\n";
    s += "q_Pa = { column = \"Q\", unit = \"Pa\", file_unit = \"Pa\" }\n";
    s += "p_Pa = { column = \"P_bar\", unit = \"hPa\", file_unit = \"hPa\" }\n";
    s += "T_K = { column = \"T\", unit = \"degC\", file_unit = \"degC\" }\n";
    for (const auto& c : channels) {
      s += fmt::format("{} = {{ column = {}, file_unit = \"mV/V\" }}\n", c, toml_string(c));
    }
    s += "\n[layout.phase_values]\nzero = [\"Z\"]\ndata = [\"D\"]\n";
  } else if (form == FileForm::kLvm) {
    s += "\n[[layout]]\n";
    s += "id = \"lvm\"\n";
    s += "format = \"labview-lvm\"\n";
    s += "rows = \"sample\"\n\n";
    s += "[layout.columns]\n";
    s += "phase = \"Phase\"\n";
    s += "alpha_deg = \"Alpha\"\n";
    s += "beta_deg = \"Beta\"\n";
    s += "q_Pa = \"Q\"\n";
    s += "p_Pa = { column = \"P\", unit = \"kPa\" }\n";
    s += "T_K = { index = 7, unit = \"K\" }\n";
    for (const auto& c : channels) {
      s += fmt::format("{} = {}\n", c, toml_string(c));
    }
    s += "\n[layout.phase_values]\nzero = [\"0\"]\ndata = [\"1\"]\n";
  }
  return s;
}

}  // namespace

std::string campaign_toml(const Spec& spec, FileForm form) {
  const auto& f = spec.facility;
  const auto& m = spec.model;
  std::string s;
  s += fmt::format(
      "# Written by {} {} synth from {} (seed in synth.json). Do not edit: "
      "regenerate.\n",
      kToolName, kToolVersion, spec.source.filename().string());
  s += "format = \"tunnel-campaign/1\"\n";
  s += "name = " + toml_string(spec.name) + "\n";
  s += "description = " + toml_string(spec.description) + "\n\n";
  s += "[facility]\n";
  s += "name = " + toml_string(f.name) + "\n";
  s += fmt::format("test_section = \"{}\"\n", f.closed ? "closed" : "open");
  if (f.diameter_m) {
    s += "diameter_m = " + toml_float(*f.diameter_m) + "\n";
  } else {
    s += "width_m = " + toml_float(f.width_m.value_or(0.0)) + "\n";
    s += "height_m = " + toml_float(f.height_m.value_or(0.0)) + "\n";
  }
  s += "upflow_deg = " + toml_float(f.upflow_deg) + "\n";
  s += "q_uncertainty_rel = " + toml_float(f.q_uncertainty_rel) + "\n";
  s += "alpha_uncertainty_deg = " + toml_float(f.alpha_uncertainty_deg) + "\n";
  s += "tare_angle_tolerance_deg = " + toml_float(f.tare_angle_tolerance_deg) + "\n";
  s += "min_q_Pa = " + toml_float(f.min_q_Pa) + "\n\n";
  s += "[facility.corrections]\n";
  s += "solid_blockage_factor = " + toml_float(f.solid_blockage_factor) + "\n";
  s += "maskell_theta = " + toml_float(f.maskell_theta) + "\n";
  s += "lift_interference_delta = " + toml_float(f.lift_interference_delta) + "\n\n";
  s += "[model]\n";
  s += "name = " + toml_string(m.name) + "\n";
  s += "reference_area_m2 = " + toml_float(m.reference_area_m2) + "\n";
  s += "reference_length_m = " + toml_float(m.reference_length_m) + "\n";
  s += "volume_m3 = " + toml_float(m.volume_m3) + "\n";
  s += "mrc_from_bmc_m = " + toml_row(m.mrc_from_bmc_m) + "\n";
  s += "full_scale_length_m = " + toml_float(m.full_scale_length_m) + "\n";
  s += "mrc_in_body_m = " + toml_row(m.p_RoMrc_B_m) + "\n";
  if (m.declare_mass) {
    s += "mass_kg = " + toml_float(m.mass_kg) + "\n";
    s += "cg_from_bmc_m = " + toml_row(m.cg_from_bmc_m) + "\n";
  }
  s += "\n[balance]\ncalibration = \"balance.toml\"\n";
  s += layout_toml(spec, form);
  for (const auto& c : spec.configurations) {
    s += "\n[[configuration]]\n";
    s += "id = " + toml_string(c.id) + "\n";
    s += "description = " + toml_string(c.description) + "\n";
    if (!c.pose.empty()) {
      s += "pose = " + toml_string(c.pose) + "\n";
    }
  }
  for (const auto& r : spec.runs) {
    s += "\n[[run]]\n";
    s += "id = " + toml_string(r.id) + "\n";
    s += "file = " + toml_string(run_file_path(r, form)) + "\n";
    if (form != FileForm::kRunFile) {
      s += fmt::format("layout = \"{}\"\n", form == FileForm::kExport ? "export" : "lvm");
    }
    s += "configuration = " + toml_string(r.configuration) + "\n";
    s += "kind = \"" + kind_name(r.kind) + "\"\n";
    if (!r.tare.empty()) {
      s += "tare = " + toml_string(r.tare) + "\n";
    }
    if (!r.support.empty()) {
      s += "support = " + toml_string(r.support) + "\n";
    }
  }
  return s;
}

std::string balance_toml(const Spec& spec, const Calibration& declared) {
  const auto& b = spec.balance;
  std::string s;
  s += fmt::format(
      "# Written by {} {} synth: the DECLARED calibration (see synth.json for the "
      "true one).\n",
      kToolName, kToolVersion);
  s += "format = \"balance-calibration/1\"\n";
  s += "name = " + toml_string(b.name) + "\n";
  s += fmt::format("axes = \"{}\"\n", b.axes == BalanceAxes::kBody ? "body" : "tunnel");
  s += fmt::format("form = \"{}\"\n",
                   declared.form == CalibrationForm::kDirect ? "direct" : "iterative");
  s += "channels = [";
  for (std::size_t i = 0; i < 6; ++i) {
    s += (i == 0 ? "" : ", ") + toml_string(b.channels[i]);
  }
  s += "]\n";
  s += "linear = " + toml_matrix(declared.linear) + "\n";
  if (!declared.quadratic.isZero(0.0)) {
    s += "quadratic = " + toml_matrix(declared.quadratic) + "\n";
  }
  s += "capacity = " + toml_row(b.capacity) + "\n";
  s += "load_uncertainty = " + toml_row(b.load_uncertainty) + "\n";
  return s;
}

std::string synth_json(const Spec& spec, std::uint64_t seed, const Calibration& truth,
                       const Calibration& declared, const WallCorrections& wall) {
  Json j;
  j["tool"] = std::string(kToolName);
  j["version"] = std::string(kToolVersion);
  j["command"] = "synth";
  j["spec"] = {{"file", spec.source.filename().string()}, {"sha256", spec.sha256}};
  j["seed"] = seed;
  j["wall_corrections"] = {
      {"eps_sb", wall.eps_sb}, {"eps_wb_per_Cx", wall.wake_per_Cx}, {"k_lift", wall.k_lift}};
  j["calibration_error_rel"] = to_json_array(spec.balance.calibration_error_rel);
  j["q_bias_rel"] = spec.noise.q_bias_rel;
  const auto calibration = [](const Calibration& c) {
    Json out;
    out["form"] = c.form == CalibrationForm::kDirect ? "direct" : "iterative";
    out["linear"] = to_json_array(c.linear);
    out["quadratic"] = to_json_array(c.quadratic);
    return out;
  };
  j["true_calibration"] = calibration(truth);
  j["declared_calibration"] = calibration(declared);
  Json configurations = Json::array();
  for (const auto& c : spec.configurations) {
    Json series;
    for (const Coefficient k : kAllCoefficients) {
      series[std::string(name(k))] = {{"cos", c.truth.series[k].cos},
                                      {"sin", c.truth.series[k].sin}};
    }
    configurations.push_back({{"id", c.id}, {"truth", series}});
  }
  j["configurations"] = configurations;
  return dump_json(j);
}

}  // namespace sitfly::synth
