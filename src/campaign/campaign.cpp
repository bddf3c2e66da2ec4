#include "campaign/campaign.hpp"

#include <cmath>
#include <initializer_list>
#include <set>

#include <fmt/format.h>
#include <toml++/toml.h>
#include <Eigen/LU>

#include "campaign/run_reader.hpp"
#include "campaign/run_source.hpp"
#include "common/error.hpp"
#include "common/find_by_id.hpp"
#include "common/toml_read.hpp"
#include "common/units.hpp"

namespace sitfly::campaign {
namespace {

// A table of one file, with the dotted prefix of its keys, for messages.
struct Section {
  const toml::table* table = nullptr;
  std::string file;
  std::string prefix;  // e.g. "facility." or "run[2]."

  std::string key(std::string_view k) const { return prefix + std::string(k); }
  [[noreturn]] void fail(std::string_view k, const std::string& rule) const {
    throw Error(fmt::format("{}: {}: {}", file, key(k), rule));
  }
  const toml::node* node(std::string_view k) const {
    return table != nullptr ? table->get(k) : nullptr;
  }

  /// Unknown keys are fatal: "<file>:<line>: <key>: unknown key (did you mean ...?)".
  void allow(std::span<const std::string_view> keys) const {
    if (table == nullptr) {
      return;
    }
    if (const auto k = toml_read::unknown_key(*table, keys)) {
      throw Error(fmt::format("{}:{}: {}: {}", file, k->line, key(k->key),
                              toml_read::unknown_key_rule(*k)));
    }
  }
  void allow(std::initializer_list<std::string_view> keys) const {
    allow(std::span<const std::string_view>(keys.begin(), keys.size()));
  }
  std::optional<long long> opt_integer(std::string_view k) const {
    const toml::node* n = node(k);
    if (n == nullptr) {
      return std::nullopt;
    }
    if (!n->is_integer()) {
      fail(k, "must be an integer");
    }
    return *n->value<long long>();
  }

  std::optional<double> opt_double(std::string_view k) const {
    const toml::node* n = node(k);
    if (n == nullptr) {
      return std::nullopt;
    }
    const auto v = toml_read::number(*n);
    if (!v) {
      fail(k, "must be a number");
    }
    if (!std::isfinite(*v)) {
      fail(k, "must be a finite number");
    }
    return v;
  }
  double req_double(std::string_view k) const {
    const auto v = opt_double(k);
    if (!v) {
      fail(k, "missing (a number is required)");
    }
    return *v;
  }
  double positive(std::string_view k, std::optional<double> v) const {
    if (v && !(*v > 0.0)) {
      fail(k, fmt::format("must be > 0, found {}", *v));
    }
    return v.value_or(0.0);
  }
  double non_negative(std::string_view k, double v) const {
    if (!(v >= 0.0)) {
      fail(k, fmt::format("must be >= 0, found {}", v));
    }
    return v;
  }
  std::optional<std::string> opt_string(std::string_view k) const {
    const toml::node* n = node(k);
    if (n == nullptr) {
      return std::nullopt;
    }
    auto v = toml_read::string(*n);
    if (!v) {
      fail(k, "must be a string");
    }
    return v;
  }
  std::string req_string(std::string_view k) const {
    auto v = opt_string(k);
    if (!v) {
      fail(k, "missing (a string is required)");
    }
    return *v;
  }
  std::vector<double> numbers(std::string_view k, const toml::node& n, std::size_t size,
                              std::string_view what) const {
    const toml::array* a = toml_read::array_of_size(&n, size);
    if (a == nullptr) {
      fail(k, fmt::format("must be {} of {} numbers", what, size));
    }
    std::vector<double> out;
    for (const auto& e : *a) {
      const auto v = toml_read::number(e);
      if (!v || !std::isfinite(*v)) {
        fail(k, fmt::format("must be {} of {} finite numbers", what, size));
      }
      out.push_back(*v);
    }
    return out;
  }
  std::optional<Eigen::Vector3d> opt_vec3(std::string_view k) const {
    const toml::node* n = node(k);
    if (n == nullptr) {
      return std::nullopt;
    }
    const auto v = numbers(k, *n, 3, "an array");
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }
  template <int Rows, int Cols>
  std::optional<Eigen::Matrix<double, Rows, Cols>> opt_matrix(std::string_view k) const {
    const toml::node* n = node(k);
    if (n == nullptr) {
      return std::nullopt;
    }
    const toml::array* rows = toml_read::array_of_size(n, static_cast<std::size_t>(Rows));
    if (rows == nullptr) {
      fail(k, fmt::format("must be {} rows of {} numbers ({}x{})", Rows, Cols, Rows, Cols));
    }
    Eigen::Matrix<double, Rows, Cols> m;
    for (int i = 0; i < Rows; ++i) {
      const auto row = numbers(k, *rows->get(static_cast<std::size_t>(i)), Cols,
                               fmt::format("{} rows ({}x{}), each a row", Rows, Rows, Cols));
      for (int j = 0; j < Cols; ++j) {
        m(i, j) = row[static_cast<std::size_t>(j)];
      }
    }
    return m;
  }
  Section sub(std::string_view k, bool required) const {
    const toml::node* n = node(k);
    if (n == nullptr) {
      if (required) {
        fail(k, "missing table");
      }
      return Section{nullptr, file, key(k) + "."};
    }
    if (!n->is_table()) {
      fail(k, "must be a table");
    }
    return Section{n->as_table(), file, key(k) + "."};
  }
};

toml::table parse_toml_file(const std::filesystem::path& path, const std::string& display) {
  if (!std::filesystem::exists(path)) {
    throw Error(fmt::format("{}: file not found", display));
  }
  try {
    return toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}:{}:{}: malformed TOML: {}", display, e.source().begin.line,
                            e.source().begin.column, e.description()));
  }
}

void check_format(const Section& s, std::string_view expected) {
  const std::string f = s.req_string("format");
  if (f != expected) {
    s.fail("format", fmt::format("expected '{}', found '{}'", expected, f));
  }
}

bool valid_id(std::string_view id) {
  if (id.empty()) {
    return false;
  }
  for (const char c : id) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    if (!ok) {
      return false;
    }
  }
  return true;
}

Facility read_facility(const Section& s) {
  s.allow({"name", "test_section", "width_m", "height_m", "diameter_m", "upflow_deg",
           "q_uncertainty_rel", "alpha_uncertainty_deg", "tare_angle_tolerance_deg", "min_q_Pa",
           "corrections"});
  Facility f;
  f.name = s.opt_string("name").value_or("");
  const std::string section = s.req_string("test_section");
  if (section == "closed") {
    f.test_section = TestSection::kClosed;
  } else if (section == "open") {
    f.test_section = TestSection::kOpen;
  } else {
    s.fail("test_section", fmt::format("must be \"closed\" or \"open\", found \"{}\"", section));
  }
  f.width_m = s.opt_double("width_m");
  f.height_m = s.opt_double("height_m");
  f.diameter_m = s.opt_double("diameter_m");
  s.positive("width_m", f.width_m);
  s.positive("height_m", f.height_m);
  s.positive("diameter_m", f.diameter_m);
  const bool rect = f.width_m && f.height_m;
  if (f.width_m.has_value() != f.height_m.has_value()) {
    s.fail(f.width_m ? "height_m" : "width_m", "a rectangular section needs width_m and height_m");
  }
  if (rect == f.diameter_m.has_value()) {
    s.fail("diameter_m", "give either width_m + height_m (rectangular) or diameter_m (circular)");
  }
  f.upflow_deg = s.opt_double("upflow_deg").value_or(0.0);
  f.q_uncertainty_rel =
      s.non_negative("q_uncertainty_rel", s.opt_double("q_uncertainty_rel").value_or(0.0));
  f.alpha_uncertainty_deg =
      s.non_negative("alpha_uncertainty_deg", s.opt_double("alpha_uncertainty_deg").value_or(0.0));
  f.tare_angle_tolerance_deg = s.non_negative(
      "tare_angle_tolerance_deg", s.opt_double("tare_angle_tolerance_deg").value_or(0.05));
  f.min_q_Pa = s.non_negative("min_q_Pa", s.opt_double("min_q_Pa").value_or(20.0));
  const Section c = s.sub("corrections", false);
  c.allow({"solid_blockage_factor", "maskell_theta", "lift_interference_delta"});
  if (c.table != nullptr) {
    f.corrections.solid_blockage_factor = c.non_negative(
        "solid_blockage_factor", c.opt_double("solid_blockage_factor").value_or(0.90));
    f.corrections.maskell_theta =
        c.non_negative("maskell_theta", c.opt_double("maskell_theta").value_or(2.5));
    f.corrections.lift_interference_delta = c.opt_double("lift_interference_delta").value_or(0.125);
  }
  return f;
}

ModelInfo read_model(const Section& s, TestSection section) {
  s.allow({"name", "reference_area_m2", "reference_length_m", "volume_m3", "mrc_from_bmc_m",
           "full_scale_length_m", "mrc_in_body_m", "mass_kg", "cg_from_bmc_m"});
  ModelInfo m;
  m.name = s.opt_string("name").value_or("");
  m.reference_area_m2 = s.positive("reference_area_m2", s.req_double("reference_area_m2"));
  m.reference_length_m = s.positive("reference_length_m", s.req_double("reference_length_m"));
  const auto volume = section == TestSection::kClosed
                          ? std::optional<double>(s.req_double("volume_m3"))
                          : s.opt_double("volume_m3");
  m.volume_m3 = s.non_negative("volume_m3", volume.value_or(0.0));
  m.mrc_from_bmc_m = s.opt_vec3("mrc_from_bmc_m").value_or(Eigen::Vector3d::Zero());
  m.p_RoMrc_B_m = s.opt_vec3("mrc_in_body_m").value_or(Eigen::Vector3d::Zero());
  m.full_scale_length_m =
      s.positive("full_scale_length_m", s.opt_double("full_scale_length_m").value_or(1.7));
  m.mass_kg = s.opt_double("mass_kg");
  s.positive("mass_kg", m.mass_kg);
  m.cg_from_bmc_m = s.opt_vec3("cg_from_bmc_m");
  return m;
}

// The names of the layout quantities in Quantity order (the channels by calibration).
std::array<std::string, kQuantityCount> quantity_names(const std::array<std::string, 6>& channels) {
  std::array<std::string, kQuantityCount> names;
  for (std::size_t q = 0; q < kChannel0Q; ++q) {
    names[q] = std::string(kStandardColumns[q]);
  }
  for (std::size_t c = 0; c < 6; ++c) {
    names[kChannel0Q + c] = channels[c];
  }
  return names;
}

UnitKind unit_kind_of(std::size_t quantity) {
  switch (quantity) {
    case kTimeQ:
      return UnitKind::kTime;
    case kAlphaQ:
    case kBetaQ:
      return UnitKind::kAngle;
    case kQQ:
    case kPQ:
      return UnitKind::kPressure;
    case kTQ:
      return UnitKind::kTemperature;
    default:
      return UnitKind::kNone;
  }
}

// One entry of [layout.columns]: "Name" or { column | index, unit | scale/offset, file_unit }.
ColumnMap read_column(const Section& columns, const std::string& quantity, std::size_t q) {
  ColumnMap m;
  const toml::node* n = columns.node(quantity);
  if (n->is_string()) {
    m.name = *n->value<std::string>();
    if (m.name.empty()) {
      columns.fail(quantity, "must name a column (a non-empty string)");
    }
    return m;
  }
  if (!n->is_table()) {
    columns.fail(quantity, "must be a column name or a table { column = \"...\" } / { index = N }");
  }
  const Section t = columns.sub(quantity, true);
  t.allow({"column", "index", "unit", "file_unit", "scale", "offset"});
  const auto name = t.opt_string("column");
  const auto index = t.opt_integer("index");
  if (name.has_value() == index.has_value()) {
    t.fail("column",
           "give the column by name (column = \"...\") or by position (index = N), "
           "one of the two");
  }
  if (name) {
    if (name->empty()) {
      t.fail("column", "must not be empty");
    }
    m.name = *name;
  } else {
    if (*index < 1) {
      t.fail("index", fmt::format("must be >= 1 (positions count from 1), found {}", *index));
    }
    m.index = static_cast<std::size_t>(*index);
  }
  m.file_unit = t.opt_string("file_unit");
  const auto unit = t.opt_string("unit");
  const auto scale = t.opt_double("scale");
  const auto offset = t.opt_double("offset");
  const UnitKind kind = unit_kind_of(q);
  if (unit) {
    if (q == kPointQ || q == kPhaseQ || q >= kChannel0Q) {
      t.fail("unit",
             q >= kChannel0Q
                 ? "a channel is read in the calibration's own units: give scale, not a unit"
                 : fmt::format("{} takes no unit", quantity));
    }
    if (scale || offset) {
      t.fail("unit", "give a unit or scale/offset, not both");
    }
    const UnitDef* u = find_unit(*unit);
    if (u == nullptr || u->kind != kind) {
      t.fail("unit",
             fmt::format("'{}' is not {} unit ({}: {})", *unit,
                         u == nullptr ? "a known" : to_string(kind), quantity, unit_names(kind)));
    }
    m.unit = *unit;
    m.unit_def = u;
    m.scale = u->scale;
    m.offset = u->offset;
    m.clock = u->name == "clock";
    return m;
  }
  if ((scale || offset) && (q == kPointQ || q == kPhaseQ)) {
    t.fail(scale ? "scale" : "offset", fmt::format("{} takes no scale or offset", quantity));
  }
  if (scale && !(*scale != 0.0)) {
    t.fail("scale", "must not be 0");
  }
  m.scale = scale.value_or(1.0);
  m.offset = offset.value_or(0.0);
  return m;
}

std::vector<std::string> phase_texts(const Section& s, std::string_view k) {
  const toml::node* n = s.node(k);
  const toml::array* a = n != nullptr ? n->as_array() : nullptr;
  if (a == nullptr || a->empty()) {
    s.fail(k, "must be a non-empty array of strings");
  }
  std::vector<std::string> out;
  for (const auto& e : *a) {
    const auto v = toml_read::string(e);
    if (!v || v->empty()) {
      s.fail(k, "must be a non-empty array of non-empty strings");
    }
    out.push_back(*v);
  }
  return out;
}

Layout read_layout(const Section& s, const std::array<std::string, 6>& channels) {
  s.allow({"id", "format", "delimiter", "decimal", "header_line", "units_line", "comment_prefix",
           "rows", "columns", "phase_values"});
  Layout l;
  l.id = s.req_string("id");
  if (!valid_id(l.id)) {
    s.fail("id", fmt::format("'{}' must be letters, digits, '-' and '_'", l.id));
  }
  const std::string format = s.req_string("format");
  if (format == "delimited") {
    l.format = LayoutFormat::kDelimited;
  } else if (format == "labview-lvm") {
    l.format = LayoutFormat::kLabviewLvm;
  } else {
    s.fail("format", fmt::format("must be \"delimited\" or \"labview-lvm\", found \"{}\"", format));
  }
  if (l.format == LayoutFormat::kLabviewLvm) {
    // The file's own header says its separator, decimal and names line.
    for (const char* k : {"delimiter", "decimal", "header_line", "units_line", "comment_prefix"}) {
      if (s.node(k) != nullptr) {
        s.fail(k, "is not used by a labview-lvm layout (the file's header says it)");
      }
    }
  } else {
    const std::string delimiter = s.req_string("delimiter");
    if (delimiter == "comma") {
      l.delimiter = Delimiter::kComma;
    } else if (delimiter == "semicolon") {
      l.delimiter = Delimiter::kSemicolon;
    } else if (delimiter == "tab") {
      l.delimiter = Delimiter::kTab;
    } else if (delimiter == "whitespace") {
      l.delimiter = Delimiter::kWhitespace;
    } else {
      s.fail("delimiter", fmt::format("must be \"comma\", \"semicolon\", \"tab\" or "
                                      "\"whitespace\", found \"{}\"",
                                      delimiter));
    }
    const std::string decimal = s.opt_string("decimal").value_or(".");
    if (decimal != "." && decimal != ",") {
      s.fail("decimal", fmt::format("must be \".\" or \",\", found \"{}\"", decimal));
    }
    l.decimal = decimal[0];
    if (l.decimal == ',' && l.delimiter == Delimiter::kComma) {
      s.fail("decimal", "a decimal comma needs a delimiter other than \"comma\"");
    }
    l.header_line = s.opt_integer("header_line").value_or(1);
    if (l.header_line < 1) {
      s.fail("header_line",
             fmt::format("must be >= 1 (lines count from 1), found {}", l.header_line));
    }
    l.units_line = s.opt_integer("units_line").value_or(0);
    if (s.node("units_line") != nullptr && (l.units_line < 1 || l.units_line == l.header_line)) {
      s.fail("units_line",
             fmt::format("must be a line >= 1 other than header_line, found {}", l.units_line));
    }
    l.comment_prefix = s.opt_string("comment_prefix").value_or("");
    if (s.node("comment_prefix") != nullptr && l.comment_prefix.empty()) {
      s.fail("comment_prefix", "must not be empty");
    }
  }
  const std::string rows = s.opt_string("rows").value_or("sample");
  if (rows == "sample") {
    l.rows = RowForm::kSample;
  } else if (rows == "point") {
    l.rows = RowForm::kPoint;
  } else {
    s.fail("rows", fmt::format("must be \"sample\" or \"point\", found \"{}\"", rows));
  }
  const Section columns = s.sub("columns", true);
  const auto names = quantity_names(channels);
  const std::vector<std::string_view> known(names.begin(), names.end());
  columns.allow(known);
  for (std::size_t q = 0; q < kQuantityCount; ++q) {
    if (columns.node(names[q]) == nullptr) {
      if (q >= kChannel0Q) {
        columns.fail(names[q], "missing: every balance channel of the calibration must be mapped");
      }
      continue;
    }
    l.columns[q] = read_column(columns, names[q], q);
    if (l.columns[q]->file_unit && l.format == LayoutFormat::kDelimited && l.units_line == 0) {
      columns.fail(names[q], "file_unit needs the layout's units_line");
    }
    if (l.columns[q]->file_unit && l.format == LayoutFormat::kLabviewLvm) {
      columns.fail(names[q], "file_unit: a labview-lvm file has no units line");
    }
  }
  const Section phase_values = s.sub("phase_values", false);
  if (phase_values.table != nullptr) {
    phase_values.allow({"zero", "data"});
    if (!l.maps(kPhaseQ)) {
      s.fail("phase_values", "given, but the layout maps no phase column");
    }
    l.zero_values = phase_texts(phase_values, "zero");
    l.data_values = phase_texts(phase_values, "data");
    for (const auto& z : l.zero_values) {
      for (const auto& d : l.data_values) {
        if (z == d) {
          phase_values.fail("data", fmt::format("'{}' is also a zero value", d));
        }
      }
    }
  }
  return l;
}

// A run's layout, `set` and `zero` against each other (spec, layouts section).
void check_layout_run(const Campaign& c, const RunSpec& r, const Section& s) {
  const Layout* l = nullptr;
  if (!r.layout.empty()) {
    l = c.find_layout(r.layout);
    if (l == nullptr) {
      s.fail("layout", fmt::format("run '{}' references unknown layout '{}'", r.id, r.layout));
    }
  }
  for (std::size_t k = 0; k < kSetQuantities.size(); ++k) {
    const std::size_t q = kAlphaQ + k;
    const std::string key = fmt::format("set.{}", kSetQuantities[k]);
    if (l == nullptr) {
      if (r.set[k]) {
        s.fail(key, fmt::format("run '{}': set is for runs with a layout (a run file holds "
                                "every quantity)",
                                r.id));
      }
      continue;
    }
    if (r.set[k] && l->maps(q)) {
      s.fail(key, fmt::format("run '{}': {} is both set here and mapped by layout '{}' (column {})",
                              r.id, kSetQuantities[k], l->id, l->columns[q]->describe()));
    }
    if (!r.set[k] && !l->maps(q)) {
      s.fail("set", fmt::format("run '{}': {} is neither mapped by layout '{}' nor set by the run",
                                r.id, kSetQuantities[k], l->id));
    }
  }
  if (r.zero) {
    const RunSpec* z = c.find_run(r.zero->run);
    if (z == nullptr) {
      s.fail("zero.run",
             fmt::format("run '{}' takes its zero from unknown run '{}'", r.id, r.zero->run));
    }
  } else if (l != nullptr && !l->maps(kPhaseQ)) {
    s.fail("zero", fmt::format("run '{}': layout '{}' maps no phase column, so the file holds no "
                               "zero point, and the run has no zero = {{ run = ... }}",
                               r.id, l->id));
  }
}
}  // namespace

double Facility::section_area_m2() const {
  if (diameter_m) {
    return kPi * *diameter_m * *diameter_m / 4.0;
  }
  return width_m.value_or(0.0) * height_m.value_or(0.0);
}

const RunSpec* Campaign::find_run(std::string_view id) const {
  return find_by_id(runs, id);
}

const Configuration* Campaign::find_configuration(std::string_view id) const {
  return find_by_id(configurations, id);
}

const Layout* Campaign::find_layout(std::string_view id) const {
  return find_by_id(layouts, id);
}

std::string_view to_string(TestSection s) {
  return s == TestSection::kClosed ? "closed" : "open";
}
std::string_view to_string(RunKind k) {
  switch (k) {
    case RunKind::kWind:
      return "wind";
    case RunKind::kTare:
      return "tare";
    case RunKind::kSupport:
      return "support";
  }
  return "wind";
}
std::string_view to_string(BalanceAxes a) {
  return a == BalanceAxes::kBody ? "body" : "tunnel";
}
std::string_view to_string(CalibrationForm f) {
  return f == CalibrationForm::kDirect ? "direct" : "iterative";
}

BalanceCalibration read_balance_calibration(const std::filesystem::path& path,
                                            const std::string& display) {
  const toml::table tbl = parse_toml_file(path, display);
  const Section s{&tbl, display, ""};
  s.allow({"format", "name", "axes", "form", "channels", "linear", "quadratic", "capacity",
           "load_uncertainty"});
  check_format(s, kBalanceFormat);
  BalanceCalibration b;
  b.name = s.opt_string("name").value_or("");
  const std::string axes = s.req_string("axes");
  if (axes == "body") {
    b.axes = BalanceAxes::kBody;
  } else if (axes == "tunnel") {
    b.axes = BalanceAxes::kTunnel;
  } else {
    s.fail("axes", fmt::format("must be \"body\" or \"tunnel\", found \"{}\"", axes));
  }
  const std::string form = s.req_string("form");
  if (form == "direct") {
    b.form = CalibrationForm::kDirect;
  } else if (form == "iterative") {
    b.form = CalibrationForm::kIterative;
  } else {
    s.fail("form", fmt::format("must be \"direct\" or \"iterative\", found \"{}\"", form));
  }
  const toml::node* ch = s.node("channels");
  const toml::array* cha = ch != nullptr ? ch->as_array() : nullptr;
  if (cha == nullptr || cha->size() != 6) {
    s.fail("channels", "must be an array of 6 column names");
  }
  std::set<std::string> seen;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto name = cha->get(i)->value<std::string_view>();
    if (!cha->get(i)->is_string() || !name || name->empty()) {
      s.fail("channels", "must be an array of 6 non-empty strings");
    }
    b.channels[i] = std::string(*name);
    for (const auto standard : kStandardColumns) {
      if (b.channels[i] == standard) {
        s.fail("channels", fmt::format("'{}' is a standard run-file column", standard));
      }
    }
    if (!seen.insert(b.channels[i]).second) {
      s.fail("channels", fmt::format("'{}' appears twice", b.channels[i]));
    }
  }
  const auto linear = s.opt_matrix<6, 6>("linear");
  if (!linear) {
    s.fail("linear", "missing (a 6x6 matrix is required)");
  }
  b.linear = *linear;
  b.quadratic = s.opt_matrix<6, 21>("quadratic").value_or(Matrix6x21d::Zero());
  const toml::node* cap = s.node("capacity");
  if (cap == nullptr) {
    s.fail("capacity", "missing (6 load limits are required)");
  }
  const auto capv = s.numbers("capacity", *cap, 6, "an array");
  for (std::size_t i = 0; i < 6; ++i) {
    if (!(capv[i] > 0.0)) {
      s.fail("capacity", fmt::format("entry {} must be > 0, found {}", i + 1, capv[i]));
    }
    b.capacity[static_cast<Eigen::Index>(i)] = capv[i];
  }
  if (const toml::node* lu = s.node("load_uncertainty")) {
    const auto luv = s.numbers("load_uncertainty", *lu, 6, "an array");
    for (std::size_t i = 0; i < 6; ++i) {
      if (!(luv[i] >= 0.0)) {
        s.fail("load_uncertainty", fmt::format("entry {} must be >= 0, found {}", i + 1, luv[i]));
      }
      b.load_uncertainty[static_cast<Eigen::Index>(i)] = luv[i];
    }
  }
  if (b.form == CalibrationForm::kIterative) {
    Eigen::FullPivLU<Matrix6d> lu(b.linear);
    if (lu.rank() < 6) {
      s.fail("linear", "is singular: an iterative calibration needs an invertible linear matrix");
    }
  }
  return b;
}

BalanceCalibration read_balance_calibration(const std::filesystem::path& path) {
  return read_balance_calibration(path, path.filename().string());
}

namespace {

// [balance]: the calibration file, and the mount rotation when the balance is turned.
void read_balance_section(const Section& root, Campaign& c) {
  const Section balance = root.sub("balance", true);
  balance.allow({"calibration", "mount_rotation"});
  c.balance_file = balance.req_string("calibration");
  c.balance = read_balance_calibration(c.directory / c.balance_file, c.balance_file);
  if (const auto R = balance.opt_matrix<3, 3>("mount_rotation")) {
    // A proper rotation: R^T R = I and det R = +1 (to rounding of the written entries).
    const double orthogonality =
        (R->transpose() * *R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (orthogonality > 1e-9 || R->determinant() < 0.0) {
      balance.fail("mount_rotation",
                   fmt::format("must be a proper rotation (orthonormal rows, det +1); found "
                               "max |R^T R - I| = {:.3g}, det = {:.6g}",
                               orthogonality, R->determinant()));
    }
    c.mount_rotation = *R;
    c.has_mount_rotation = !R->isIdentity(0.0);
  }
}

// The array of tables [[key]] of the manifest; nullptr when absent.
const toml::array* array_of_tables(const Section& root, std::string_view key) {
  const toml::node* n = root.node(key);
  if (n == nullptr) {
    return nullptr;
  }
  if (!n->is_array_of_tables()) {
    root.fail(key, fmt::format("must be an array of tables ([[{}]])", key));
  }
  return n->as_array();
}

void read_configurations(const Section& root, Campaign& c) {
  if (const toml::array* configs = array_of_tables(root, "configuration")) {
    std::size_t i = 0;
    for (const auto& node : *configs) {
      const Section s{node.as_table(), "campaign.toml", fmt::format("configuration[{}].", i++)};
      s.allow({"id", "description", "pose"});
      Configuration cfg;
      cfg.id = s.req_string("id");
      if (!valid_id(cfg.id)) {
        s.fail("id", fmt::format("'{}' must be letters, digits, '-' and '_'", cfg.id));
      }
      if (c.find_configuration(cfg.id) != nullptr) {
        s.fail("id", fmt::format("configuration '{}' is defined twice", cfg.id));
      }
      cfg.description = s.opt_string("description").value_or("");
      cfg.pose = s.opt_string("pose").value_or("");
      c.configurations.push_back(cfg);
    }
  }
  if (c.configurations.empty()) {
    root.fail("configuration", "no [[configuration]] given");
  }
}

void read_layouts(const Section& root, Campaign& c) {
  if (const toml::array* layouts = array_of_tables(root, "layout")) {
    std::size_t k = 0;
    for (const auto& node : *layouts) {
      const Section s{node.as_table(), "campaign.toml", fmt::format("layout[{}].", k)};
      Layout l = read_layout(s, c.balance.channels);
      l.key = fmt::format("layout[{}]", k++);
      if (c.find_layout(l.id) != nullptr) {
        s.fail("id", fmt::format("layout '{}' is defined twice", l.id));
      }
      c.layouts.push_back(std::move(l));
    }
  }
}

// One [[run]] table, its own keys only (references to other runs: check_run).
RunSpec read_run(const Section& s, std::size_t index, const Campaign& c) {
  s.allow({"id", "file", "configuration", "kind", "tare", "support", "layout", "zero", "set"});
  RunSpec r;
  r.key = fmt::format("run[{}]", index);
  r.id = s.req_string("id");
  if (r.id.empty()) {
    s.fail("id", "must not be empty");
  }
  if (c.find_run(r.id) != nullptr) {
    s.fail("id", fmt::format("run '{}' is defined twice", r.id));
  }
  r.file = s.req_string("file");
  const std::string kind = s.req_string("kind");
  if (kind == "wind") {
    r.kind = RunKind::kWind;
  } else if (kind == "tare") {
    r.kind = RunKind::kTare;
  } else if (kind == "support") {
    r.kind = RunKind::kSupport;
  } else {
    s.fail("kind", fmt::format("must be \"wind\", \"tare\" or \"support\", found \"{}\"", kind));
  }
  r.configuration = s.opt_string("configuration").value_or("");
  r.tare = s.opt_string("tare").value_or("");
  r.support = s.opt_string("support").value_or("");
  r.layout = s.opt_string("layout").value_or("");
  if (const Section z = s.sub("zero", false); z.table != nullptr) {
    z.allow({"run", "alpha_deg"});
    r.zero = RunSpec::ZeroFrom{z.req_string("run"), z.opt_double("alpha_deg")};
  }
  if (const Section set = s.sub("set", false); set.table != nullptr) {
    set.allow(kSetQuantities);
    for (std::size_t q = 0; q < kSetQuantities.size(); ++q) {
      r.set[q] = set.opt_double(kSetQuantities[q]);
    }
  }
  return r;
}

// A run's configuration, its tare and support runs (which must exist and be of their
// kind), its layout, and its file, whose header is read here (a bad one throws).
void check_run(const Campaign& c, const RunSpec& r, const Section& s) {
  if (r.kind != RunKind::kSupport || !r.configuration.empty()) {
    if (r.configuration.empty()) {
      s.fail("configuration",
             fmt::format("run '{}': missing (required for {} runs)", r.id, to_string(r.kind)));
    }
    if (c.find_configuration(r.configuration) == nullptr) {
      s.fail("configuration",
             fmt::format("run '{}' references unknown configuration '{}'", r.id, r.configuration));
    }
  }
  if (r.kind != RunKind::kWind && (!r.tare.empty() || !r.support.empty())) {
    s.fail(r.tare.empty() ? "support" : "tare",
           fmt::format("run '{}': only wind runs may reference tare or support runs", r.id));
  }
  if (!r.tare.empty()) {
    const RunSpec* t = c.find_run(r.tare);
    if (t == nullptr) {
      s.fail("tare", fmt::format("run '{}' references unknown tare run '{}'", r.id, r.tare));
    }
    if (t->kind != RunKind::kTare) {
      s.fail("tare", fmt::format("run '{}' references run '{}', which is a {} run, not a tare",
                                 r.id, r.tare, to_string(t->kind)));
    }
    if (t->configuration != r.configuration) {
      s.fail("tare", fmt::format("run '{}' (configuration '{}') references tare run '{}' of "
                                 "configuration '{}'",
                                 r.id, r.configuration, r.tare, t->configuration));
    }
  } else if (r.kind == RunKind::kWind && (!c.model.mass_kg || !c.model.cg_from_bmc_m)) {
    s.fail("tare", fmt::format("wind run '{}' has no tare run and model.mass_kg and "
                               "model.cg_from_bmc_m are not both given (analytic tare)",
                               r.id));
  }
  if (!r.support.empty()) {
    const RunSpec* t = c.find_run(r.support);
    if (t == nullptr) {
      s.fail("support",
             fmt::format("run '{}' references unknown support run '{}'", r.id, r.support));
    }
    if (t->kind != RunKind::kSupport) {
      s.fail("support", fmt::format("run '{}' references run '{}', which is a {} run, not a "
                                    "support run",
                                    r.id, r.support, to_string(t->kind)));
    }
  }
  check_layout_run(c, r, s);
  const std::filesystem::path file = c.run_path(r);
  if (!std::filesystem::is_regular_file(file)) {
    s.fail("file", fmt::format("run '{}': file '{}' not found", r.id, r.file));
  }
  const RunSource header_check(c, r);  // throws on a bad header, names or units line
}

}  // namespace

Campaign read_campaign(const std::filesystem::path& dir) {
  const std::filesystem::path manifest = dir / "campaign.toml";
  if (!std::filesystem::is_directory(dir)) {
    throw Error(fmt::format("{}: not a campaign directory", dir.string()));
  }
  if (!std::filesystem::exists(manifest)) {
    throw Error(fmt::format("{}: no manifest (campaign.toml) in the campaign directory",
                            manifest.string()));
  }
  const toml::table tbl = parse_toml_file(manifest, "campaign.toml");
  const Section root{&tbl, "campaign.toml", ""};
  root.allow({"format", "name", "description", "facility", "model", "balance", "configuration",
              "run", "layout"});
  check_format(root, kCampaignFormat);
  Campaign c;
  c.directory = dir;
  c.name = root.req_string("name");
  c.description = root.opt_string("description").value_or("");
  c.facility = read_facility(root.sub("facility", true));
  c.model = read_model(root.sub("model", true), c.facility.test_section);
  read_balance_section(root, c);
  read_configurations(root, c);
  read_layouts(root, c);
  const toml::array* runs = array_of_tables(root, "run");
  if (runs == nullptr || runs->empty()) {
    root.fail("run", "no [[run]] given");
  }
  std::size_t i = 0;
  for (const auto& node : *runs) {
    const Section s{node.as_table(), "campaign.toml", fmt::format("run[{}].", i)};
    c.runs.push_back(read_run(s, i++, c));
  }
  // References between runs, and the run files' headers.
  for (std::size_t k = 0; k < c.runs.size(); ++k) {
    check_run(c, c.runs[k], Section{nullptr, "campaign.toml", fmt::format("run[{}].", k)});
  }
  return c;
}

}  // namespace sitfly::campaign
