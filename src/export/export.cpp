#include "export/export.hpp"

#include <fmt/format.h>

#include "aero/full_scale.hpp"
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
  if (name == "jsbsim-aircraft") {
    return Format::kJsbsimAircraft;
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
  Json zero = Json::array();
  for (const auto c : t.coefficients) {
    v[std::string(aero::name(c))] = t.value.at(c);
    Json band = Json::array();
    for (const double x : t.u.at(c)) {
      band.push_back(number_or_null(x));
    }
    u[std::string(aero::name(c))] = band;
  }
  for (const auto c : t.fixed_zero) {
    zero.push_back(std::string(aero::name(c)));
  }
  j["coefficients"] = v;
  j["u"] = u;
  j["fixed_zero"] = zero;
  j["note"] =
      "u is the 1-sigma band of the fitted mean (null for the coefficients in fixed_zero, "
      "0 by the structure chosen, not measured); outside the alpha range the model holds "
      "its end values";
  return dump_json(j);
}

JsbsimAeroOptions simulator_aero_options(const aero::Model& model, aero::LateralAtZeroBeta rule) {
  const double alpha_rad = aero::default_derivative_alpha_rad(model);
  JsbsimAeroOptions o;
  o.derivatives = aero::default_derivatives(model, alpha_rad);
  o.table_Cy = aero::lateral_decision(model, Coefficient::Cy, alpha_rad, rule).use;
  o.table_Cl = aero::lateral_decision(model, Coefficient::Cl, alpha_rad, rule).use;
  o.table_Cn = aero::lateral_decision(model, Coefficient::Cn, alpha_rad, rule).use;
  return o;
}

std::string jsbsim_aerodynamics_element(const aero::Model& model, const ExportOptions& options,
                                        const JsbsimAeroOptions& extra, const std::string& indent) {
  const aero::ModelTable t = aero::tabulate(model, options.step_deg);
  const JsbsimDerivatives& d = extra.derivatives;
  // One term of an axis: qbar S [L] [factors...] (table | value).
  struct Term {
    std::string name;
    std::vector<std::string> factors;  // properties after qbar and S (and L for moments)
    double value = 0.0;                // constant derivative (when no table)
    const aero::Coefficient* table = nullptr;
    std::string description;
  };
  struct Axis {
    std::string_view name;
    bool moment = false;
    std::vector<Term> terms;
  };
  std::vector<Axis> axes;
  const auto include_table = [&](Coefficient c) {
    return (c != Coefficient::Cy || extra.table_Cy) && (c != Coefficient::Cl || extra.table_Cl) &&
           (c != Coefficient::Cn || extra.table_Cn);
  };
  for (const auto c : aero::kAllCoefficients) {
    Axis a{jsbsim_axis(c), is_moment(c), {}};
    for (const auto& tc : t.coefficients) {
      if (tc == c && include_table(c)) {
        const std::string nm(aero::name(c));
        a.terms.push_back({"aero/coefficient/" + nm,
                           {},
                           0.0,
                           &tc,
                           fmt::format("{} ({}) of configuration {}", nm,
                                       xml_escape(model.coefficients.at(c).structure.label()),
                                       xml_escape(model.configuration))});
      }
    }
    // Sideslip and rate derivatives (aero/lateral.hpp): beta in rad, rates
    // made dimensionless by L/(2V) = aero/ci2vel (chord = L).
    const auto derivative = [&](const char* nm, double v, std::vector<std::string> f,
                                const char* what) {
      if (v != 0.0) {
        a.terms.push_back({std::string("aero/coefficient/") + nm, std::move(f), v, nullptr,
                           fmt::format("{} = {} per rad, {}", nm, format_double(v), what)});
      }
    };
    const std::string beta = "aero/beta-rad";
    const std::string ci2vel = "aero/ci2vel";
    switch (c) {
      case Coefficient::Cy:
        derivative("Cy_beta", d.Cy_beta, {beta}, "side force due to sideslip");
        break;
      case Coefficient::Cl:
        derivative("Cl_beta", d.Cl_beta, {beta}, "roll due to sideslip");
        derivative("Clp", d.Clp, {ci2vel, "velocities/p-aero-rad_sec"}, "roll damping");
        derivative("Clr", d.Clr, {ci2vel, "velocities/r-aero-rad_sec"}, "roll due to yaw rate");
        break;
      case Coefficient::Cm:
        derivative("Cmq", d.Cmq, {ci2vel, "velocities/q-aero-rad_sec"}, "pitch damping");
        break;
      case Coefficient::Cn:
        derivative("Cn_beta", d.Cn_beta, {beta}, "yaw due to sideslip");
        derivative("Cnp", d.Cnp, {ci2vel, "velocities/p-aero-rad_sec"}, "yaw due to roll rate");
        derivative("Cnr", d.Cnr, {ci2vel, "velocities/r-aero-rad_sec"}, "yaw damping");
        break;
      default:
        break;
    }
    if (!a.terms.empty()) {
      axes.push_back(std::move(a));
    }
  }

  const std::string& i0 = indent;
  std::string x = i0 + "<aerodynamics>\n";
  for (const auto& a : axes) {
    x += fmt::format("{}  <axis name=\"{}\">\n", i0, a.name);
    for (const auto& term : a.terms) {
      x += fmt::format("{}    <function name=\"{}\">\n", i0, term.name);
      x += fmt::format("{}      <description>{}</description>\n", i0, term.description);
      x += i0 + "      <product>\n";
      x += i0 + "        <property>aero/qbar-psf</property>\n";
      x += i0 + "        <property>metrics/Sw-sqft</property>\n";
      if (a.moment) {
        x += i0 + "        <property>metrics/cbarw-ft</property>\n";
      }
      for (const auto& f : term.factors) {
        x += fmt::format("{}        <property>{}</property>\n", i0, f);
      }
      if (term.table == nullptr) {
        x += fmt::format("{}        <value>{}</value>\n", i0, format_double(term.value));
      } else {
        const auto& values = t.value.at(*term.table);
        x += i0 + "        <table>\n";
        x += i0 + "          <independentVar lookup=\"row\">aero/alpha-rad</independentVar>\n";
        x += i0 + "          <tableData>\n";
        for (std::size_t i = 0; i < t.alpha_deg.size(); ++i) {
          x += fmt::format("{}            {} {}\n", i0, format_double(deg_to_rad(t.alpha_deg[i])),
                           format_double(values[i]));
        }
        x += i0 + "          </tableData>\n";
        x += i0 + "        </table>\n";
      }
      x += i0 + "      </product>\n";
      x += i0 + "    </function>\n";
    }
    x += i0 + "  </axis>\n";
  }
  x += i0 + "</aerodynamics>\n";
  return x;
}

std::string export_jsbsim(const aero::Model& model, const ExportOptions& options) {
  const aero::FullScale full =
      aero::full_scale(model.reference, model.reference.full_scale_length_m);
  const double scale = full.L_over_h;
  const double s_full_m2 = full.area_m2;
  const double l_full_m = full.length_m;
  const Eigen::Vector3d& mrc_full_m = full.p_RoMrc_B_m;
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
      "      axes (convert to your structural frame) </location>\n"
      "  (The jsbsim-aircraft format of sitfly export writes the whole aircraft.)\n",
      model.provenance.is_object() && model.provenance.contains("version")
          ? model.provenance["version"].get<std::string>()
          : std::string("model"),
      model.campaign, model.configuration, model.pose, format_double(lo), format_double(hi),
      rad_to_deg(lo), rad_to_deg(hi), format_double(l_full_m), format_double(scale),
      format_double(s_full_m2), format_double(l_full_m), format_double(l_full_m),
      format_double(mrc_full_m.x()), format_double(mrc_full_m.y()), format_double(mrc_full_m.z())));
  x += "-->\n";
  x += jsbsim_aerodynamics_element(model, options, JsbsimAeroOptions{}, "");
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
    case Format::kJsbsimAircraft:
      throw Error(
          fmt::format("{}: the jsbsim-aircraft format writes a directory "
                      "(export_jsbsim_aircraft in export/jsbsim_aircraft.hpp)",
                      model_json.string()));
  }
  write_file_atomic(out, text);
}

}  // namespace sitfly::exporting
