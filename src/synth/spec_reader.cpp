// read_spec(): the synth spec TOML -> Spec, with every rule checked up front.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <set>
#include <string>

#include <fmt/format.h>
#include <toml++/toml.h>
#include <Eigen/LU>

#include "common/csv_table.hpp"
#include "common/error.hpp"
#include "common/find_by_id.hpp"
#include "common/sha256.hpp"
#include "common/toml_read.hpp"
#include "synth/spec.hpp"

namespace sitfly::synth {

double FacilitySpec::section_area_m2() const {
  if (diameter_m) {
    return 0.25 * 3.14159265358979323846 * *diameter_m * *diameter_m;
  }
  return width_m.value_or(0.0) * height_m.value_or(0.0);
}

const ConfigurationSpec* Spec::find_configuration(std::string_view id) const {
  return find_by_id(configurations, id);
}

const ConfigurationSpec& Spec::configuration(std::string_view id) const {
  const auto* c = find_configuration(id);
  if (c == nullptr) {
    throw Error(fmt::format("{}: no configuration '{}'", source.string(), id));
  }
  return *c;
}

namespace {

bool valid_identifier(std::string_view id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           ch == '-' || ch == '_';
  });
}

/// Typed access to one table of the spec, with "<file>:<line>: <key>: <rule>" errors.
class Section {
 public:
  Section(const toml::table& table, std::string prefix, const std::string& file)
      : table_(table), prefix_(std::move(prefix)), file_(file) {}

  [[noreturn]] void fail(const toml::node* node, std::string_view key,
                         std::string_view rule) const {
    const std::string where =
        node != nullptr ? fmt::format("{}:{}", file_, node->source().begin.line) : file_;
    throw Error(fmt::format("{}: {}{}: {}", where, prefix_, key, rule));
  }

  void allow(std::initializer_list<std::string_view> keys) const {
    if (const auto k = toml_read::unknown_key(table_, {keys.begin(), keys.size()})) {
      throw Error(fmt::format("{}:{}: {}{}: {}", file_, k->line, prefix_, k->key,
                              toml_read::unknown_key_rule(*k)));
    }
  }

  const toml::node* get(std::string_view key) const { return table_.get(key); }

  double number(std::string_view key, double fallback) const {
    return optional_number(key).value_or(fallback);
  }
  std::optional<double> optional_number(std::string_view key) const {
    const auto* n = get(key);
    if (n == nullptr) {
      return std::nullopt;
    }
    return as_number(n, key);
  }
  double positive(std::string_view key, double fallback) const {
    const double v = number(key, fallback);
    if (!(v > 0.0)) {
      fail(get(key), key, "must be > 0");
    }
    return v;
  }
  double non_negative(std::string_view key, double fallback) const {
    const double v = number(key, fallback);
    if (!(v >= 0.0)) {
      fail(get(key), key, "must be >= 0");
    }
    return v;
  }
  std::string string(std::string_view key, const std::string& fallback) const {
    const auto* n = get(key);
    if (n == nullptr) {
      return fallback;
    }
    auto v = toml_read::string(*n);
    if (!v) {
      fail(n, key, "must be a string");
    }
    return *v;
  }
  bool boolean(std::string_view key, bool fallback) const {
    const auto* n = get(key);
    if (n == nullptr) {
      return fallback;
    }
    if (!n->is_boolean()) {
      fail(n, key, "must be true or false");
    }
    return *n->value<bool>();
  }
  std::optional<long long> integer(std::string_view key) const {
    const auto* n = get(key);
    if (n == nullptr) {
      return std::nullopt;
    }
    if (!n->is_integer()) {
      fail(n, key, "must be an integer");
    }
    return *n->value<long long>();
  }
  std::vector<double> numbers(std::string_view key) const {
    const auto* n = get(key);
    std::vector<double> out;
    if (n == nullptr) {
      return out;
    }
    const auto* arr = n->as_array();
    if (arr == nullptr) {
      fail(n, key, "must be an array of numbers");
    }
    for (const auto& e : *arr) {
      out.push_back(as_number(&e, key));
    }
    return out;
  }
  template <int N>
  Eigen::Matrix<double, N, 1> vector(std::string_view key,
                                     const Eigen::Matrix<double, N, 1>& fallback,
                                     bool scalar_allowed = false) const {
    const auto* n = get(key);
    if (n == nullptr) {
      return fallback;
    }
    if (scalar_allowed && n->is_number()) {
      return Eigen::Matrix<double, N, 1>::Constant(*n->value<double>());
    }
    const auto v = numbers(key);
    if (static_cast<int>(v.size()) != N) {
      fail(n, key,
           fmt::format("must have {} numbers{}", N, scalar_allowed ? " (or be one number)" : ""));
    }
    return Eigen::Map<const Eigen::Matrix<double, N, 1>>(v.data());
  }
  template <int R, int C>
  Eigen::Matrix<double, R, C> matrix(std::string_view key) const {
    const auto* n = get(key);
    const auto* rows = toml_read::array_of_size(n, static_cast<std::size_t>(R));
    if (rows == nullptr) {
      fail(n, key, fmt::format("must be {} rows of {} numbers", R, C));
    }
    Eigen::Matrix<double, R, C> m;
    for (int i = 0; i < R; ++i) {
      const auto* row = toml_read::array_of_size(rows->get(static_cast<std::size_t>(i)),
                                                 static_cast<std::size_t>(C));
      if (row == nullptr) {
        fail(n, key, fmt::format("row {} must have {} numbers", i + 1, C));
      }
      for (int j = 0; j < C; ++j) {
        m(i, j) = as_number(&(*row)[static_cast<std::size_t>(j)], key);
      }
    }
    return m;
  }
  const toml::table* subtable(std::string_view key) const {
    const auto* n = get(key);
    if (n == nullptr) {
      return nullptr;
    }
    if (!n->is_table()) {
      fail(n, key, "must be a table");
    }
    return n->as_table();
  }
  Section child(const toml::table& t, std::string_view key) const {
    return {t, prefix_ + std::string(key) + ".", file_};
  }

 private:
  double as_number(const toml::node* n, std::string_view key) const {
    const auto number = toml_read::number(*n);
    if (!number) {
      fail(n, key, "must be a number");
    }
    const double v = *number;
    if (!std::isfinite(v)) {
      fail(n, key, "must be finite");
    }
    return v;
  }

  const toml::table& table_;
  std::string prefix_;
  const std::string& file_;
};

const toml::table empty_table;

Section section_of(const Section& parent, std::string_view key) {
  const auto* t = parent.subtable(key);
  return parent.child(t != nullptr ? *t : empty_table, key);
}

void read_facility(const Section& s, FacilitySpec& f) {
  s.allow({"name", "test_section", "width_m", "height_m", "diameter_m", "upflow_deg", "q_Pa",
           "p_Pa", "T_K", "q_uncertainty_rel", "alpha_uncertainty_deg", "tare_angle_tolerance_deg",
           "min_q_Pa", "corrections"});
  f.name = s.string("name", f.name);
  const std::string section = s.string("test_section", "closed");
  if (section != "closed" && section != "open") {
    s.fail(s.get("test_section"), "test_section", "must be \"closed\" or \"open\"");
  }
  f.closed = section == "closed";
  f.width_m = s.optional_number("width_m");
  f.height_m = s.optional_number("height_m");
  f.diameter_m = s.optional_number("diameter_m");
  const bool rectangular = f.width_m.has_value() && f.height_m.has_value();
  const bool circular = f.diameter_m.has_value();
  if (rectangular == circular || (!rectangular && (f.width_m || f.height_m))) {
    s.fail(s.get("diameter_m"), "width_m",
           "give either width_m and height_m or diameter_m (one shape)");
  }
  for (const char* key : {"width_m", "height_m", "diameter_m"}) {
    if (s.get(key) != nullptr) {
      s.positive(key, 1.0);
    }
  }
  f.upflow_deg = s.number("upflow_deg", f.upflow_deg);
  f.q_Pa = s.positive("q_Pa", f.q_Pa);
  f.p_Pa = s.positive("p_Pa", f.p_Pa);
  f.T_K = s.positive("T_K", f.T_K);
  f.q_uncertainty_rel = s.non_negative("q_uncertainty_rel", f.q_uncertainty_rel);
  f.alpha_uncertainty_deg = s.non_negative("alpha_uncertainty_deg", f.alpha_uncertainty_deg);
  f.tare_angle_tolerance_deg =
      s.non_negative("tare_angle_tolerance_deg", f.tare_angle_tolerance_deg);
  f.min_q_Pa = s.non_negative("min_q_Pa", f.min_q_Pa);
  const Section c = section_of(s, "corrections");
  c.allow({"solid_blockage_factor", "maskell_theta", "lift_interference_delta"});
  f.solid_blockage_factor = c.non_negative("solid_blockage_factor", f.solid_blockage_factor);
  f.maskell_theta = c.non_negative("maskell_theta", f.maskell_theta);
  f.lift_interference_delta = c.number("lift_interference_delta", f.closed ? 0.125 : -0.25);
}

void read_model(const Section& s, ModelSpec& m) {
  s.allow({"name", "reference_area_m2", "reference_length_m", "volume_m3", "mrc_from_bmc_m",
           "mrc_in_body_m", "full_scale_length_m", "mass_kg", "cg_from_bmc_m", "declare_mass"});
  m.name = s.string("name", m.name);
  m.reference_area_m2 = s.positive("reference_area_m2", m.reference_area_m2);
  m.reference_length_m = s.positive("reference_length_m", m.reference_length_m);
  m.volume_m3 = s.non_negative("volume_m3", m.volume_m3);
  m.mrc_from_bmc_m = s.vector<3>("mrc_from_bmc_m", m.mrc_from_bmc_m);
  m.p_RoMrc_B_m = s.vector<3>("mrc_in_body_m", m.p_RoMrc_B_m);
  m.full_scale_length_m = s.positive("full_scale_length_m", m.full_scale_length_m);
  m.mass_kg = s.non_negative("mass_kg", m.mass_kg);
  m.cg_from_bmc_m = s.vector<3>("cg_from_bmc_m", m.cg_from_bmc_m);
  m.declare_mass = s.boolean("declare_mass", m.declare_mass);
}

void read_balance(const Section& s, BalanceSpec& b) {
  s.allow({"name", "axes", "form", "channels", "linear", "quadratic", "capacity",
           "load_uncertainty", "calibration_error_rel", "support_loads_per_Pa",
           "support_loads_per_Pa_per_rad"});
  b.name = s.string("name", b.name);
  const std::string axes = s.string("axes", "body");
  if (axes != "body" && axes != "tunnel") {
    s.fail(s.get("axes"), "axes", "must be \"body\" or \"tunnel\"");
  }
  b.axes = axes == "body" ? BalanceAxes::kBody : BalanceAxes::kTunnel;
  const std::string form = s.string("form", "direct");
  if (form != "direct" && form != "iterative") {
    s.fail(s.get("form"), "form", "must be \"direct\" or \"iterative\"");
  }
  b.form = form == "direct" ? CalibrationForm::kDirect : CalibrationForm::kIterative;
  if (const auto* n = s.get("channels"); n != nullptr) {
    const auto* arr = n->as_array();
    if (arr == nullptr || arr->size() != 6) {
      s.fail(n, "channels", "must be 6 strings");
    }
    std::set<std::string> seen;
    static const std::set<std::string> kStandard = {"time_s",   "point", "phase", "alpha_deg",
                                                    "beta_deg", "q_Pa",  "p_Pa",  "T_K"};
    for (std::size_t i = 0; i < 6; ++i) {
      const auto name = (*arr)[i].value<std::string>();
      if (!name || !valid_identifier(*name) || kStandard.count(*name) != 0U ||
          !seen.insert(*name).second) {
        s.fail(n, "channels",
               "must be 6 distinct names (letters, digits, '-', '_') that are "
               "not standard run-file columns");
      }
      b.channels[i] = *name;
    }
  }
  b.linear = s.matrix<6, 6>("linear");
  const Eigen::FullPivLU<Matrix6d> lu(b.linear);
  if (!lu.isInvertible() || lu.rcond() < 1e-10) {
    s.fail(s.get("linear"), "linear", "must be an invertible, well-conditioned 6x6 matrix");
  }
  if (s.get("quadratic") != nullptr) {
    b.quadratic = s.matrix<6, 21>("quadratic");
  }
  b.capacity = s.vector<6>("capacity", b.capacity);
  if ((b.capacity.array() <= 0.0).any()) {
    s.fail(s.get("capacity"), "capacity", "must be > 0");
  }
  b.load_uncertainty = s.vector<6>("load_uncertainty", b.load_uncertainty);
  if ((b.load_uncertainty.array() < 0.0).any()) {
    s.fail(s.get("load_uncertainty"), "load_uncertainty", "must be >= 0");
  }
  b.calibration_error_rel = s.vector<6>("calibration_error_rel", b.calibration_error_rel, true);
  if ((b.calibration_error_rel.array().abs() >= 0.1).any()) {
    s.fail(s.get("calibration_error_rel"), "calibration_error_rel", "must be below 0.1 in size");
  }
  b.support_loads_per_Pa = s.vector<6>("support_loads_per_Pa", b.support_loads_per_Pa);
  b.support_loads_per_Pa_per_rad =
      s.vector<6>("support_loads_per_Pa_per_rad", b.support_loads_per_Pa_per_rad);
}

void read_noise(const Section& s, NoiseSpec& n) {
  s.allow({"wake_std", "wake_time_s", "q_fluctuation_rel", "q_fluctuation_time_s", "q_wander_rel",
           "q_wander_time_s", "q_pitot_noise_rel", "q_bias_rel", "wind_off_q_noise_Pa",
           "electrical_mV_per_V", "zero_offset_mV_per_V", "zero_drift_mV_per_V_per_s",
           "point_offset_std"});
  for (const auto& [key, target] :
       {std::pair{"wake_std", &n.wake_std}, std::pair{"point_offset_std", &n.point_offset_std}}) {
    if (const auto* t = s.subtable(key); t != nullptr) {
      const Section w = s.child(*t, key);
      w.allow({"Cx", "Cy", "Cz", "Cl", "Cm", "Cn"});
      for (const Coefficient k : kAllCoefficients) {
        (*target)[k] = w.non_negative(name(k), 0.0);
      }
    }
  }
  n.wake_time_s = s.positive("wake_time_s", n.wake_time_s);
  n.q_fluctuation_rel = s.non_negative("q_fluctuation_rel", n.q_fluctuation_rel);
  n.q_fluctuation_time_s = s.positive("q_fluctuation_time_s", n.q_fluctuation_time_s);
  n.q_wander_rel = s.non_negative("q_wander_rel", n.q_wander_rel);
  n.q_wander_time_s = s.positive("q_wander_time_s", n.q_wander_time_s);
  n.q_pitot_noise_rel = s.non_negative("q_pitot_noise_rel", n.q_pitot_noise_rel);
  n.q_bias_rel = s.number("q_bias_rel", n.q_bias_rel);
  if (std::abs(n.q_bias_rel) >= 0.1) {
    s.fail(s.get("q_bias_rel"), "q_bias_rel", "must be below 0.1 in size");
  }
  n.wind_off_q_noise_Pa = s.non_negative("wind_off_q_noise_Pa", n.wind_off_q_noise_Pa);
  n.electrical_mV_per_V = s.vector<6>("electrical_mV_per_V", n.electrical_mV_per_V, true);
  if ((n.electrical_mV_per_V.array() < 0.0).any()) {
    s.fail(s.get("electrical_mV_per_V"), "electrical_mV_per_V", "must be >= 0");
  }
  n.zero_offset_mV_per_V = s.vector<6>("zero_offset_mV_per_V", n.zero_offset_mV_per_V, true);
  n.zero_drift_mV_per_V_per_s =
      s.vector<6>("zero_drift_mV_per_V_per_s", n.zero_drift_mV_per_V_per_s, true);
}

void read_acquisition(const Section& s, AcquisitionSpec& a) {
  s.allow(
      {"sample_rate_Hz", "samples_per_point", "zero_samples", "point_gap_s", "reading_decimals"});
  a.sample_rate_Hz = s.positive("sample_rate_Hz", a.sample_rate_Hz);
  const auto count = [&](std::string_view key, int fallback) {
    const long long v = s.integer(key).value_or(fallback);
    if (v < 1 || v > 10000000) {
      s.fail(s.get(key), key, "must be an integer from 1 to 10000000");
    }
    return static_cast<int>(v);
  };
  a.samples_per_point = count("samples_per_point", a.samples_per_point);
  a.zero_samples = count("zero_samples", a.zero_samples);
  a.point_gap_s = s.non_negative("point_gap_s", a.point_gap_s);
  const long long decimals = s.integer("reading_decimals").value_or(a.reading_decimals);
  if (decimals < 1 || decimals > 12) {
    s.fail(s.get("reading_decimals"), "reading_decimals", "must be an integer from 1 to 12");
  }
  a.reading_decimals = static_cast<int>(decimals);
}

void read_configuration(const Section& s, ConfigurationSpec& c) {
  s.allow({"id", "description", "pose", "mass_kg", "cg_from_bmc_m", "truth"});
  c.id = s.string("id", "");
  if (!valid_identifier(c.id)) {
    s.fail(s.get("id"), "id", "must be letters, digits, '-' and '_' (non-empty)");
  }
  c.description = s.string("description", "");
  c.pose = s.string("pose", "");
  if (s.get("mass_kg") != nullptr) {
    c.mass_kg = s.non_negative("mass_kg", 0.0);
  }
  if (s.get("cg_from_bmc_m") != nullptr) {
    c.cg_from_bmc_m = s.vector<3>("cg_from_bmc_m", Eigen::Vector3d::Zero());
  }
  const Section truth = section_of(s, "truth");
  truth.allow({"Cx", "Cy", "Cz", "Cl", "Cm", "Cn"});
  for (const Coefficient k : kAllCoefficients) {
    const Section series = section_of(truth, name(k));
    series.allow({"cos", "sin"});
    c.truth.series[k].cos = series.numbers("cos");
    c.truth.series[k].sin = series.numbers("sin");
  }
}

std::vector<double> read_sweep(const Section& s) {
  const auto* n = s.get("alpha_deg");
  if (n == nullptr) {
    s.fail(nullptr, "alpha_deg", "is required (an array, or {from, to, step})");
  }
  if (n->is_array()) {
    auto v = s.numbers("alpha_deg");
    if (v.empty()) {
      s.fail(n, "alpha_deg", "must not be empty");
    }
    return v;
  }
  const Section sweep = section_of(s, "alpha_deg");
  sweep.allow({"from", "to", "step"});
  const double from = sweep.number("from", 0.0);
  const double to = sweep.number("to", 0.0);
  const double step = sweep.positive("step", 1.0);
  if (sweep.get("from") == nullptr || sweep.get("to") == nullptr || to < from) {
    s.fail(n, "alpha_deg", "needs from <= to and step > 0");
  }
  const auto count = static_cast<long long>(std::floor((to - from) / step + 1e-9)) + 1;
  if (count > 100000) {
    s.fail(n, "alpha_deg", "has more than 100000 points");
  }
  std::vector<double> v;
  for (long long i = 0; i < count; ++i) {
    // Round to 1e-9 deg so that e.g. -30 + 13 * 5 prints as 35, not 35.00000000001.
    v.push_back(std::round((from + static_cast<double>(i) * step) * 1e9) / 1e9);
  }
  return v;
}

void read_run(const Section& s, RunSpec& r) {
  s.allow({"id", "configuration", "kind", "file", "tare", "support", "alpha_deg", "beta_deg",
           "q_Pa", "samples_per_point", "pre_averaged", "end_zero"});
  r.id = s.string("id", "");
  if (!valid_identifier(r.id)) {
    s.fail(s.get("id"), "id", "must be letters, digits, '-' and '_' (non-empty)");
  }
  r.configuration = s.string("configuration", "");
  const std::string kind = s.string("kind", "wind");
  if (kind == "wind") {
    r.kind = RunKind::kWind;
  } else if (kind == "tare") {
    r.kind = RunKind::kTare;
  } else if (kind == "support") {
    r.kind = RunKind::kSupport;
  } else {
    s.fail(s.get("kind"), "kind", "must be \"wind\", \"tare\" or \"support\"");
  }
  std::string file_default = r.id;
  std::replace(file_default.begin(), file_default.end(), '-', '_');
  r.file = s.string("file", "runs/" + file_default + ".csv");
  const std::filesystem::path p(r.file);
  if (p.is_absolute() || r.file.find("..") != std::string::npos || p.filename().empty()) {
    s.fail(s.get("file"), "file", "must be a relative path inside the campaign directory");
  }
  r.tare = s.string("tare", "");
  r.support = s.string("support", "");
  r.alpha_deg = read_sweep(s);
  r.beta_deg = s.number("beta_deg", 0.0);
  if (s.get("q_Pa") != nullptr) {
    r.q_Pa = s.positive("q_Pa", 1.0);
  }
  if (const auto n = s.integer("samples_per_point"); n) {
    if (*n < 1 || *n > 10000000) {
      s.fail(s.get("samples_per_point"), "samples_per_point", "must be from 1 to 10000000");
    }
    r.samples_per_point = static_cast<int>(*n);
  }
  r.pre_averaged = s.boolean("pre_averaged", false);
  r.end_zero = s.boolean("end_zero", true);
}

void check_references(const Spec& spec, const Section& root) {
  std::set<std::string> ids;
  std::set<std::string> files;
  for (const auto& r : spec.runs) {
    const std::string where = fmt::format("run '{}'", r.id);
    if (!ids.insert(r.id).second) {
      root.fail(nullptr, where, "duplicate run id");
    }
    if (!files.insert(r.file).second) {
      root.fail(nullptr, where, fmt::format("file '{}' is used by another run", r.file));
    }
    if (spec.find_configuration(r.configuration) == nullptr) {
      root.fail(nullptr, where,
                fmt::format("configuration '{}' is not a [[configuration]] id", r.configuration));
    }
    const auto find = [&](const std::string& id) -> const RunSpec* {
      for (const auto& o : spec.runs) {
        if (o.id == id) {
          return &o;
        }
      }
      return nullptr;
    };
    if (r.kind == RunKind::kWind && r.tare.empty() && !spec.model.declare_mass) {
      root.fail(nullptr, where, "a wind run needs a tare run unless model.declare_mass = true");
    }
    if (!r.tare.empty()) {
      const auto* t = find(r.tare);
      if (r.kind != RunKind::kWind || t == nullptr || t->kind != RunKind::kTare ||
          t->configuration != r.configuration) {
        root.fail(nullptr, where,
                  fmt::format("tare '{}' must be a tare run of the same "
                              "configuration, given to a wind run",
                              r.tare));
      }
    }
    if (!r.support.empty()) {
      const auto* t = find(r.support);
      if (r.kind != RunKind::kWind || t == nullptr || t->kind != RunKind::kSupport) {
        root.fail(
            nullptr, where,
            fmt::format("support '{}' must be a support run, given to a wind run", r.support));
      }
    }
  }
}

}  // namespace

Spec parse_spec(std::string_view toml_text, const std::filesystem::path& source) {
  const std::string file = source.string();
  toml::table root_table;
  try {
    root_table = toml::parse(toml_text, file);
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}:{}:{}: {}", file, e.source().begin.line, e.source().begin.column,
                            e.description()));
  }
  Spec spec;
  spec.source = source;
  spec.sha256 = sha256_hex(toml_text);
  const Section root(root_table, "", file);
  root.allow({"format", "name", "description", "seed", "facility", "model", "balance", "noise",
              "acquisition", "configuration", "run", "truth_table"});
  if (root.string("format", "") != "sitfly-synth/1") {
    root.fail(root.get("format"), "format", "must be \"sitfly-synth/1\"");
  }
  spec.name = root.string("name", spec.name);
  spec.description = root.string("description", spec.description);
  if (const auto seed = root.integer("seed"); seed) {
    if (*seed < 0) {
      root.fail(root.get("seed"), "seed", "must be >= 0");
    }
    spec.seed = static_cast<std::uint64_t>(*seed);
  }
  read_facility(section_of(root, "facility"), spec.facility);
  read_model(section_of(root, "model"), spec.model);
  if (root.subtable("balance") == nullptr) {
    root.fail(nullptr, "balance", "is required");
  }
  read_balance(section_of(root, "balance"), spec.balance);
  read_noise(section_of(root, "noise"), spec.noise);
  read_acquisition(section_of(root, "acquisition"), spec.acquisition);

  const auto array_of_tables = [&](std::string_view key) {
    std::vector<const toml::table*> out;
    const auto* n = root.get(key);
    if (n == nullptr) {
      return out;
    }
    const auto* arr = n->as_array();
    if (arr == nullptr) {
      root.fail(n, key, fmt::format("must be an array of tables ([[{}]])", key));
    }
    for (const auto& e : *arr) {
      if (!e.is_table()) {
        root.fail(&e, key, fmt::format("must be an array of tables ([[{}]])", key));
      }
      out.push_back(e.as_table());
    }
    return out;
  };
  std::set<std::string> configuration_ids;
  const auto configurations = array_of_tables("configuration");
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    ConfigurationSpec c;
    read_configuration(Section(*configurations[i], fmt::format("configuration[{}].", i), file), c);
    if (!configuration_ids.insert(c.id).second) {
      root.fail(nullptr, fmt::format("configuration[{}].id", i), "duplicate id '" + c.id + "'");
    }
    spec.configurations.push_back(std::move(c));
  }
  if (spec.configurations.empty()) {
    root.fail(nullptr, "configuration", "at least one [[configuration]] is required");
  }
  const auto runs = array_of_tables("run");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    RunSpec r;
    read_run(Section(*runs[i], fmt::format("run[{}].", i), file), r);
    spec.runs.push_back(std::move(r));
  }
  if (spec.runs.empty()) {
    root.fail(nullptr, "run", "at least one [[run]] is required");
  }
  check_references(spec, root);

  const Section table = section_of(root, "truth_table");
  table.allow({"alpha_min_deg", "alpha_max_deg", "alpha_step_deg"});
  spec.truth_table.alpha_min_deg = table.number("alpha_min_deg", spec.truth_table.alpha_min_deg);
  spec.truth_table.alpha_max_deg = table.number("alpha_max_deg", spec.truth_table.alpha_max_deg);
  spec.truth_table.alpha_step_deg =
      table.positive("alpha_step_deg", spec.truth_table.alpha_step_deg);
  if (spec.truth_table.alpha_max_deg < spec.truth_table.alpha_min_deg ||
      (spec.truth_table.alpha_max_deg - spec.truth_table.alpha_min_deg) /
              spec.truth_table.alpha_step_deg >
          1e6) {
    table.fail(table.get("alpha_max_deg"), "alpha_max_deg",
               "must be >= alpha_min_deg with at most 1e6 steps");
  }
  return spec;
}

Spec read_spec(const std::filesystem::path& path) {
  return parse_spec(read_text_file(path), path);
}

}  // namespace sitfly::synth
