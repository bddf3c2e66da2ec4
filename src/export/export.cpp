#include "export/export.hpp"

#include <fmt/format.h>

#include "aero/table.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/json.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"

#include "common/text.hpp"

namespace sitfly::exporting {
namespace {

using aero::Coefficient;

std::string_view jsbsim_axis(Coefficient c) {
  switch (c) {
    case Coefficient::Cx:
      return "DRAG";
    case Coefficient::Cy:
      return "SIDE";
    case Coefficient::Cz:
      return "LIFT";
    case Coefficient::Cl:
      return "ROLL";
    case Coefficient::Cm:
      return "PITCH";
    case Coefficient::Cn:
      return "YAW";
  }
  return "?";
}

bool is_moment(Coefficient c) {
  return c == Coefficient::Cl || c == Coefficient::Cm || c == Coefficient::Cn;
}

/// XML comments must not contain "--".
std::string comment_safe(std::string s) {
  for (std::size_t k = s.find("--"); k != std::string::npos; k = s.find("--")) {
    s.replace(k, 2, "- ");
  }
  return s;
}

}  // namespace

std::optional<Format> format_from_name(std::string_view name) {
  if (name == "csv") {
    return Format::kCsv;
  }
  if (name == "json") {
    return Format::kJson;
  }
  if (name == "jsbsim") {
    return Format::kJsbsim;
  }
  return std::nullopt;
}

std::string export_csv(const aero::Model& model, const ExportOptions& options) {
  return aero::table_csv(aero::tabulate(model, options.step_deg));
}

std::string export_json(const aero::Model& model, const ExportOptions& options) {
  const aero::ModelTable t = aero::tabulate(model, options.step_deg);
  Json j;
  j["format"] = "sitfly-aero-table/1";
  j["campaign"] = model.campaign;
  j["configuration"] = model.configuration;
  j["pose"] = model.pose;
  j["reference"] = aero::to_json(model.reference);
  j["alpha_deg"] = t.alpha_deg;
  Json v = Json::object();
  Json u = Json::object();
  for (const auto c : t.coefficients) {
    v[std::string(aero::name(c))] = t.value.at(c);
    u[std::string(aero::name(c))] = t.u.at(c);
  }
  j["coefficients"] = v;
  j["u"] = u;
  j["note"] =
      "u is the 1-sigma band of the fitted mean; outside the alpha range the model holds "
      "its end values";
  return dump_json(j);
}

std::string export_jsbsim(const aero::Model& model, const ExportOptions& options) {
  const aero::ModelTable t = aero::tabulate(model, options.step_deg);
  const double scale = model.reference.full_scale_length_m / model.reference.length_m;
  const double s_full_m2 = model.reference.area_m2 * scale * scale;
  const double l_full_m = model.reference.full_scale_length_m;
  const Eigen::Vector3d mrc_full_m = model.reference.mrc_in_body_m * scale;
  const auto [lo, hi] = model.alpha_range_rad();
  std::string x = "<?xml version=\"1.0\"?>\n";
  x += "<!--\n";
  x += comment_safe(fmt::format(
      "  sitfly {} aerodynamic tables: campaign '{}', configuration '{}', pose '{}'.\n"
      "  Tables over aero/alpha-rad from {} to {} rad ({:.2f} to {:.2f} deg), the identified\n"
      "  range. JSBSim clamps a table lookup outside its range to the end value, so alpha\n"
      "  outside this range uses the end coefficients (as sitfly's Model::value does).\n"
      "  Beta = 0 model: no beta, rate or control dependence.\n"
      "  Axes: JSBSim body axes = sitfly body axes (x head to hips, y right, z out of the\n"
      "  back). DRAG = Cx, SIDE = Cy, LIFT = Cz (wind axes, spec signs: drag positive\n"
      "  against the motion); ROLL = Cl, PITCH = Cm, YAW = Cn (body axes, about the moment\n"
      "  reference centre). All moments use the single reference length h, so\n"
      "  metrics/cbarw-ft is used for roll and yaw too.\n"
      "  Full-scale metrics for the aircraft file (jumper stature L = {} m, L/h = {}):\n"
      "    <wingarea unit=\"M2\"> {} </wingarea>\n"
      "    <chord unit=\"M\"> {} </chord>\n"
      "    <wingspan unit=\"M\"> {} </wingspan>\n"
      "    <location name=\"AERORP\" unit=\"M\"> MRC = {} {} {} from the mid-hip point, body\n"
      "      axes (convert to your structural frame) </location>\n",
      model.provenance.is_object() && model.provenance.contains("version")
          ? model.provenance["version"].get<std::string>()
          : std::string("model"),
      model.campaign, model.configuration, model.pose, format_double(lo), format_double(hi),
      rad_to_deg(lo), rad_to_deg(hi), format_double(l_full_m), format_double(scale),
      format_double(s_full_m2), format_double(l_full_m), format_double(l_full_m),
      format_double(mrc_full_m.x()), format_double(mrc_full_m.y()), format_double(mrc_full_m.z())));
  x += "-->\n<aerodynamics>\n";
  for (const auto c : t.coefficients) {
    const std::string nm(aero::name(c));
    x += fmt::format("  <axis name=\"{}\">\n", jsbsim_axis(c));
    x += fmt::format("    <function name=\"aero/coefficient/{}\">\n", nm);
    x += fmt::format("      <description>{} ({}) of configuration {}</description>\n", nm,
                     xml_escape(model.coefficients.at(c).structure.label()),
                     xml_escape(model.configuration));
    x += "      <product>\n";
    x += "        <property>aero/qbar-psf</property>\n";
    x += "        <property>metrics/Sw-sqft</property>\n";
    if (is_moment(c)) {
      x += "        <property>metrics/cbarw-ft</property>\n";
    }
    x += "        <table>\n";
    x += "          <independentVar lookup=\"row\">aero/alpha-rad</independentVar>\n";
    x += "          <tableData>\n";
    for (std::size_t i = 0; i < t.alpha_deg.size(); ++i) {
      x += fmt::format("            {} {}\n", format_double(deg_to_rad(t.alpha_deg[i])),
                       format_double(t.value.at(c)[i]));
    }
    x += "          </tableData>\n";
    x += "        </table>\n";
    x += "      </product>\n";
    x += "    </function>\n";
    x += "  </axis>\n";
  }
  x += "</aerodynamics>\n";
  return x;
}

void export_file(const std::filesystem::path& model_json, Format format,
                 const std::filesystem::path& out, const ExportOptions& options) {
  const aero::Model model = aero::read_model_json(model_json);
  std::string text;
  switch (format) {
    case Format::kCsv:
      text = export_csv(model, options);
      break;
    case Format::kJson:
      text = export_json(model, options);
      break;
    case Format::kJsbsim:
      text = export_jsbsim(model, options);
      break;
  }
  write_file_atomic(out, text);
}

}  // namespace sitfly::exporting
