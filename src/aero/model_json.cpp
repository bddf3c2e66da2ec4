// `<configuration>.json`: to_json / model_from_json and the file edges (model.hpp).
// docs/formats.md documents every key. Radians are authoritative in the file; the
// `_deg` keys are written for readers and ignored on input.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "aero/model.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/units.hpp"

namespace sitfly::aero {
namespace {

Json matrix_rows(const Eigen::MatrixXd& m) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      row.push_back(m(i, j));
    }
    out.push_back(std::move(row));
  }
  return out;
}

/// Reads keys of one JSON document, naming the file and the key path in every error.
class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& key, const std::string& rule) const {
    throw Error(fmt::format("{}: key '{}': {}", source_, key, rule));
  }
  const Json& member(const Json& j, const std::string& path, const char* key) const {
    if (!j.is_object()) {
      fail(path, "expected an object");
    }
    const auto it = j.find(key);
    if (it == j.end()) {
      fail(join(path, key), "missing");
    }
    return *it;
  }
  double number(const Json& j, const std::string& path) const {
    if (!j.is_number()) {
      fail(path, "expected a number");
    }
    const double v = j.get<double>();
    if (!std::isfinite(v)) {
      fail(path, "expected a finite number");
    }
    return v;
  }
  double number(const Json& j, const std::string& path, const char* key) const {
    return number(member(j, path, key), join(path, key));
  }
  std::string text(const Json& j, const std::string& path, const char* key) const {
    const Json& v = member(j, path, key);
    if (!v.is_string()) {
      fail(join(path, key), "expected a string");
    }
    return v.get<std::string>();
  }
  Eigen::VectorXd vector(const Json& j, const std::string& path, Eigen::Index size) const {
    if (!j.is_array() || (size >= 0 && static_cast<Eigen::Index>(j.size()) != size)) {
      fail(path, size >= 0 ? fmt::format("expected an array of {} numbers", size)
                           : std::string("expected an array of numbers"));
    }
    Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
    for (std::size_t i = 0; i < j.size(); ++i) {
      v[static_cast<Eigen::Index>(i)] = number(j[i], fmt::format("{}[{}]", path, i));
    }
    return v;
  }
  static std::string join(const std::string& path, const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
  }

 private:
  const std::string& source_;
};

Json coefficient_to_json(const CoefficientModel& m) {
  Json j;
  j["structure"] = m.structure.label();
  j["parameter_names"] = m.parameter_names;
  j["parameters"] = to_json_array(m.parameters);
  j["covariance"] = matrix_rows(m.covariance);
  if (!m.members.empty()) {
    Json members = Json::array();
    for (const auto& mem : m.members) {
      Json e;
      e["structure"] = mem.structure.label();
      e["weight"] = mem.weight;
      e["offset"] = mem.offset;
      e["count"] = mem.count;
      members.push_back(std::move(e));
    }
    j["average"] = members;
  }
  j["alpha_min_rad"] = m.alpha_min_rad;
  j["alpha_max_rad"] = m.alpha_max_rad;
  j["alpha_range_deg"] = Json::array({rad_to_deg(m.alpha_min_rad), rad_to_deg(m.alpha_max_rad)});
  j["fit"] = m.fit.is_null() ? Json::object() : m.fit;
  return j;
}

CoefficientModel coefficient_from_json(const Reader& r, const Json& j, const std::string& path,
                                       Coefficient c) {
  CoefficientModel m;
  const std::string label = r.text(j, path, "structure");
  const auto s = parse_structure(label);
  if (!s) {
    r.fail(path + ".structure", fmt::format("unknown structure '{}'", label));
  }
  m.structure = *s;
  if (!s->applies_to(c)) {
    r.fail(path + ".structure",
           fmt::format("structure '{}' is not defined for {}", label, name(c)));
  }
  // Single structure: its names. Averaged: each member's names prefixed "<structure>:".
  int n = s->parameter_count(c);
  m.parameter_names = structure_parameter_names(*s, c);
  if (const auto avg = j.find("average"); avg != j.end()) {
    if (!avg->is_array() || avg->empty()) {
      r.fail(path + ".average", "expected a non-empty array of members");
    }
    m.parameter_names.clear();
    double total = 0.0;
    bool has_selected = false;
    for (std::size_t i = 0; i < avg->size(); ++i) {
      const std::string mp = fmt::format("{}.average[{}]", path, i);
      const Json& e = (*avg)[i];
      const std::string ml = r.text(e, mp, "structure");
      const auto ms = parse_structure(ml);
      if (!ms || !ms->applies_to(c) || ms->kind == StructureKind::kZero) {
        r.fail(mp + ".structure", fmt::format("'{}' is not a structure of {}", ml, name(c)));
      }
      AverageMember mem;
      mem.structure = *ms;
      mem.weight = r.number(e, mp, "weight");
      if (!(mem.weight > 0.0 && mem.weight <= 1.0)) {
        r.fail(mp + ".weight", "must be in (0, 1]");
      }
      total += mem.weight;
      mem.offset = static_cast<Eigen::Index>(r.number(e, mp, "offset"));
      mem.count = static_cast<Eigen::Index>(r.number(e, mp, "count"));
      if (mem.offset != static_cast<Eigen::Index>(m.parameter_names.size()) ||
          mem.count != ms->parameter_count(c)) {
        r.fail(mp, fmt::format("expected offset {} and count {} for '{}'", m.parameter_names.size(),
                               ms->parameter_count(c), ml));
      }
      for (const auto& nm : structure_parameter_names(*ms, c)) {
        m.parameter_names.push_back(ml + ":" + nm);
      }
      has_selected = has_selected || ms->label() == label;
      m.members.push_back(mem);
    }
    if (std::abs(total - 1.0) > 1e-9) {
      r.fail(path + ".average", "member weights must sum to 1");
    }
    if (!has_selected) {
      r.fail(path + ".average", fmt::format("the selected structure '{}' is not a member", label));
    }
    n = static_cast<int>(m.parameter_names.size());
  }
  const Json& names = r.member(j, path, "parameter_names");
  if (!names.is_array() || names.size() != static_cast<std::size_t>(n)) {
    r.fail(path + ".parameter_names", fmt::format("expected {} names", n));
  }
  for (int i = 0; i < n; ++i) {
    if (!names[static_cast<std::size_t>(i)].is_string() ||
        names[static_cast<std::size_t>(i)].get<std::string>() !=
            m.parameter_names[static_cast<std::size_t>(i)]) {
      r.fail(fmt::format("{}.parameter_names[{}]", path, i),
             fmt::format("expected '{}' for structure '{}'",
                         m.parameter_names[static_cast<std::size_t>(i)], label));
    }
  }
  m.parameters = r.vector(r.member(j, path, "parameters"), path + ".parameters", n);
  const Json& cov = r.member(j, path, "covariance");
  if (!cov.is_array() || cov.size() != static_cast<std::size_t>(n)) {
    r.fail(path + ".covariance", fmt::format("expected {} rows of {} numbers", n, n));
  }
  m.covariance.resize(n, n);
  for (int i = 0; i < n; ++i) {
    m.covariance.row(i) =
        r.vector(cov[static_cast<std::size_t>(i)], fmt::format("{}.covariance[{}]", path, i), n)
            .transpose();
  }
  for (int i = 0; i < n; ++i) {
    if (m.covariance(i, i) < 0.0) {
      r.fail(fmt::format("{}.covariance[{}][{}]", path, i, i), "negative variance");
    }
    for (int k = 0; k < i; ++k) {
      const double a = m.covariance(i, k);
      const double b = m.covariance(k, i);
      if (std::abs(a - b) > 1e-9 * (std::abs(a) + std::abs(b)) + 1e-300) {
        r.fail(fmt::format("{}.covariance", path), "matrix is not symmetric");
      }
    }
  }
  m.alpha_min_rad = r.number(j, path, "alpha_min_rad");
  m.alpha_max_rad = r.number(j, path, "alpha_max_rad");
  if (m.alpha_min_rad > m.alpha_max_rad) {
    r.fail(path + ".alpha_max_rad", "smaller than alpha_min_rad");
  }
  if (const auto it = j.find("fit"); it != j.end()) {
    m.fit = *it;
  }
  return m;
}

}  // namespace

Json to_json(const Reference& reference) {
  Json ref;
  ref["area_m2"] = reference.area_m2;
  ref["length_m"] = reference.length_m;
  ref["mrc_in_body_m"] = to_json_array(reference.p_RoMrc_B_m);
  ref["full_scale_length_m"] = reference.full_scale_length_m;
  return ref;
}

Json to_json(const Model& model) {
  Json j;
  j["format"] = kModelFormat;
  j["campaign"] = model.campaign;
  j["configuration"] = model.configuration;
  j["pose"] = model.pose;
  j["reference"] = to_json(model.reference);
  Json trim;
  trim["found"] = model.trim.found;
  trim["alpha_rad"] = model.trim.alpha_rad;
  trim["u_alpha_rad"] = model.trim.u_alpha_rad;
  trim["alpha_deg"] = rad_to_deg(model.trim.alpha_rad);
  trim["u_alpha_deg"] = rad_to_deg(model.trim.u_alpha_rad);
  trim["dCm_dalpha_per_rad"] = model.trim.dCm_dalpha_per_rad;
  trim["statement"] = model.trim.statement;
  j["trim"] = trim;
  Json coefs = Json::object();
  for (const auto c : kAllCoefficients) {
    if (const auto it = model.coefficients.find(c); it != model.coefficients.end()) {
      coefs[std::string(name(c))] = coefficient_to_json(it->second);
    }
  }
  j["coefficients"] = coefs;
  j["provenance"] = model.provenance.is_null() ? Json::object() : model.provenance;
  return j;
}

Model model_from_json(const Json& j, const std::string& source) {
  const Reader r(source);
  Model m;
  const std::string format = r.text(j, "", "format");
  if (format != kModelFormat) {
    r.fail("format", fmt::format("expected '{}', found '{}'", kModelFormat, format));
  }
  m.campaign = r.text(j, "", "campaign");
  m.configuration = r.text(j, "", "configuration");
  if (m.configuration.empty()) {
    r.fail("configuration", "must not be empty");
  }
  m.pose = r.text(j, "", "pose");
  const Json& ref = r.member(j, "", "reference");
  m.reference.area_m2 = r.number(ref, "reference", "area_m2");
  m.reference.length_m = r.number(ref, "reference", "length_m");
  if (m.reference.area_m2 <= 0.0) {
    r.fail("reference.area_m2", "must be positive");
  }
  if (m.reference.length_m <= 0.0) {
    r.fail("reference.length_m", "must be positive");
  }
  m.reference.p_RoMrc_B_m =
      r.vector(r.member(ref, "reference", "mrc_in_body_m"), "reference.mrc_in_body_m", 3);
  m.reference.full_scale_length_m = r.number(ref, "reference", "full_scale_length_m");
  if (m.reference.full_scale_length_m <= 0.0) {
    r.fail("reference.full_scale_length_m", "must be positive");
  }
  const Json& trim = r.member(j, "", "trim");
  const Json& found = r.member(trim, "trim", "found");
  if (!found.is_boolean()) {
    r.fail("trim.found", "expected true or false");
  }
  m.trim.found = found.get<bool>();
  m.trim.alpha_rad = r.number(trim, "trim", "alpha_rad");
  m.trim.u_alpha_rad = r.number(trim, "trim", "u_alpha_rad");
  m.trim.dCm_dalpha_per_rad = r.number(trim, "trim", "dCm_dalpha_per_rad");
  m.trim.statement = r.text(trim, "trim", "statement");
  const Json& coefs = r.member(j, "", "coefficients");
  if (!coefs.is_object()) {
    r.fail("coefficients", "expected an object");
  }
  for (const auto& [key, value] : coefs.items()) {
    const auto c = coefficient_from_name(key);
    if (!c) {
      r.fail("coefficients." + key, "unknown coefficient (expected Cx, Cy, Cz, Cl, Cm, Cn)");
    }
    m.coefficients[*c] = coefficient_from_json(r, value, "coefficients." + key, *c);
  }
  const auto uses = [&](Coefficient c, StructureKind kind) {
    if (!m.has(c)) {
      return false;
    }
    const auto& cm = m.coefficients.at(c);
    bool found = cm.structure.kind == kind;
    for (const auto& mem : cm.members) {
      found = found || mem.structure.kind == kind;
    }
    return found;
  };
  if (uses(Coefficient::Cx, StructureKind::kPolar) && !m.has(Coefficient::Cz)) {
    r.fail("coefficients.Cx.structure", "the polar form needs Cz in the same model");
  }
  if (uses(Coefficient::Cx, StructureKind::kCrossFlowJoint) !=
      uses(Coefficient::Cz, StructureKind::kCrossFlowJoint)) {
    r.fail("coefficients", "crossflow-joint must be a structure of both Cx and Cz");
  }
  if (const auto it = j.find("provenance"); it != j.end()) {
    m.provenance = *it;
  }
  return m;
}

void write_model_json(const Model& model, const std::filesystem::path& path) {
  write_file_atomic(path, dump_json(to_json(model)));
}

std::vector<std::filesystem::path> model_files_in(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string stem = e.path().stem().string();
    // identify and reduce write their logs beside the models; hidden files (the list of
    // the outputs written there, common/atomic_write.hpp) are no models.
    if (e.path().extension() == ".json" && e.is_regular_file() && stem != "identification" &&
        stem != "reduction" && stem.rfind('.', 0) != 0) {
      out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

Model read_model_json(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path)) {
    std::string models;
    for (const auto& f : model_files_in(path)) {
      models += (models.empty() ? "" : ", ") + f.filename().string();
    }
    throw Error(fmt::format("{}: a directory, not a model: give one <configuration>.json of it{}",
                            path.string(), models.empty() ? "" : " (" + models + ")"));
  }
  const Json j = read_json_file(path);
  try {
    return model_from_json(j, path.string());
  } catch (const Json::exception& e) {
    throw Error(fmt::format("{}: malformed model: {}", path.string(), e.what()));
  }
}

}  // namespace sitfly::aero
