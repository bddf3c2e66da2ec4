// Reading a scenario file (check_case.hpp): every key checked, every error one line
// "<file>: <key>: <rule>".
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "atmosphere/atmosphere.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "simulation/check_case.hpp"

namespace sitfly::simulation {
namespace {

constexpr const char* kFormat = "sitfly-check-case/1";

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& rule) const {
    throw Error(fmt::format("{}: {}: {}", source_, key, rule));
  }

  const Json& object(const Json& parent, const std::string& prefix, const char* key,
                     std::initializer_list<const char*> allowed) const {
    const std::string k = prefix + key;
    const auto it = parent.find(key);
    if (it == parent.end()) {
      fail(k, "missing (required)");
    }
    if (!it->is_object()) {
      fail(k, "must be an object");
    }
    only(*it, k + ".", allowed);
    return *it;
  }

  /// Unknown keys are refused (a misspelt key would otherwise be silently ignored).
  void only(const Json& obj, const std::string& prefix,
            std::initializer_list<const char*> allowed) const {
    for (const auto& [key, value] : obj.items()) {
      bool known = false;
      for (const char* a : allowed) {
        known = known || key == a;
      }
      if (!known) {
        fail(prefix + key, "unknown key");
      }
    }
  }

  std::string text(const Json& parent, const std::string& prefix, const char* key,
                   bool required) const {
    const auto it = parent.find(key);
    if (it == parent.end()) {
      if (required) {
        fail(prefix + key, "missing (required)");
      }
      return {};
    }
    if (!it->is_string()) {
      fail(prefix + key, "must be a string");
    }
    return it->get<std::string>();
  }

  /// A finite number in [lo, hi] (the rule's text names the range).
  double number(const Json& parent, const std::string& prefix, const char* key,
                double lo = -HUGE_VAL, double hi = HUGE_VAL, const char* rule = nullptr) const {
    const std::string k = prefix + key;
    const auto it = parent.find(key);
    if (it == parent.end()) {
      fail(k, "missing (required)");
    }
    if (!it->is_number()) {
      fail(k, "must be a number");
    }
    const double v = it->get<double>();
    if (!std::isfinite(v) || v < lo || v > hi) {
      fail(k, fmt::format("{} (got {})", rule != nullptr ? rule : "must be a finite number",
                          format_double(v)));
    }
    return v;
  }

 private:
  std::string source_;
};

void read_initial(const Reader& r, const Json& j, CheckCase& c) {
  const Json& in =
      r.object(j, "", "initial",
               {"latitude_deg", "longitude_deg", "altitude_m", "v_north_mps", "v_east_mps",
                "v_down_mps", "psi_deg", "theta_deg", "phi_deg", "P_radps", "Q_radps", "R_radps"});
  const std::string pi = "initial.";
  c.latitude_rad =
      deg_to_rad(r.number(in, pi, "latitude_deg", -90.0, 90.0, "must be in [-90, 90] deg"));
  c.longitude_rad =
      deg_to_rad(r.number(in, pi, "longitude_deg", -360.0, 360.0, "must be in [-360, 360] deg"));
  c.altitude_m = r.number(in, pi, "altitude_m", 0.0, atmosphere::Us1976::kMaxAltitude_m,
                          "must be at or above the ground (0 m) and within the US 1976 "
                          "atmosphere (86 km)");
  c.v_NED_mps = {r.number(in, pi, "v_north_mps"), r.number(in, pi, "v_east_mps"),
                 r.number(in, pi, "v_down_mps")};
  // A body at the ground flies only when it climbs (a shot fired from sea level); at rest
  // or descending there it has already landed.
  if (c.altitude_m == 0.0 && !(c.v_NED_mps.z() < 0.0)) {
    r.fail("initial.altitude_m",
           fmt::format("0 m (the ground) needs a climbing start, initial.v_down_mps < 0 (got {})",
                       format_double(c.v_NED_mps.z())));
  }
  c.psi_rad = deg_to_rad(r.number(in, pi, "psi_deg"));
  c.theta_rad = deg_to_rad(r.number(in, pi, "theta_deg"));
  c.phi_rad = deg_to_rad(r.number(in, pi, "phi_deg"));
  c.w_EB_B_radps = {r.number(in, pi, "P_radps"), r.number(in, pi, "Q_radps"),
                    r.number(in, pi, "R_radps")};
}

void read_body(const Reader& r, const Json& j, CheckCase& c) {
  const Json& body =
      r.object(j, "", "body", {"mass_kg", "inertia_about_com_kgm2", "origin_wrt_com_m"});
  c.mass_kg = r.number(body, "body.", "mass_kg", 1e-300, HUGE_VAL, "must be a positive number");
  const Json& I =
      r.object(body, "body.", "inertia_about_com_kgm2", {"Ixx", "Iyy", "Izz", "Ixy", "Iyz", "Ixz"});
  const std::string pI = "body.inertia_about_com_kgm2.";
  const double Ixx = r.number(I, pI, "Ixx"), Iyy = r.number(I, pI, "Iyy"),
               Izz = r.number(I, pI, "Izz"), Ixy = r.number(I, pI, "Ixy"),
               Iyz = r.number(I, pI, "Iyz"), Ixz = r.number(I, pI, "Ixz");
  // Positive product integrals enter the tensor with a minus sign (spec, NOTATION.md).
  c.inertia_about_com_kgm2 << Ixx, -Ixy, -Ixz, -Ixy, Iyy, -Iyz, -Ixz, -Iyz, Izz;
  {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c.inertia_about_com_kgm2,
                                                      Eigen::EigenvaluesOnly);
    const Eigen::Vector3d& l = es.eigenvalues();  // ascending
    if (!(l(0) > 0.0) || l(0) + l(1) < l(2) * (1.0 - 1e-12)) {
      r.fail("body.inertia_about_com_kgm2",
             "must be a physical inertia: positive definite, each principal moment at most "
             "the sum of the other two");
    }
  }
  const auto o = body.find("origin_wrt_com_m");
  if (o == body.end()) {
    r.fail("body.origin_wrt_com_m", "missing (required)");
  }
  if (!o->is_array() || o->size() != 3) {
    r.fail("body.origin_wrt_com_m", "must be an array of 3 numbers (x, y, z), m");
  }
  for (int i = 0; i < 3; ++i) {
    const Json& v = (*o)[static_cast<std::size_t>(i)];
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      r.fail("body.origin_wrt_com_m", "must be an array of 3 finite numbers (x, y, z), m");
    }
    c.p_BcmRo_B_m(i) = v.get<double>();
  }
}

void read_aero(const Reader& r, const Json& j, CheckCase& c) {
  const Json& a = r.object(j, "", "aero",
                           {"reference_area_m2", "span_m", "chord_m", "CD", "CY", "CL", "Cl", "Cm",
                            "Cn", "Clp", "Clr", "Cmq", "Cnp", "Cnr"});
  const std::string pa = "aero.";
  ConstantCoefficients& k = c.aero;
  k.reference_area_m2 =
      r.number(a, pa, "reference_area_m2", 0.0, HUGE_VAL, "must be a number >= 0");
  k.span_m = r.number(a, pa, "span_m", 0.0, HUGE_VAL, "must be a number >= 0");
  k.chord_m = r.number(a, pa, "chord_m", 0.0, HUGE_VAL, "must be a number >= 0");
  k.CD = r.number(a, pa, "CD");
  k.CY = r.number(a, pa, "CY");
  k.CL = r.number(a, pa, "CL");
  k.Cl = r.number(a, pa, "Cl");
  k.Cm = r.number(a, pa, "Cm");
  k.Cn = r.number(a, pa, "Cn");
  k.Clp = r.number(a, pa, "Clp");
  k.Clr = r.number(a, pa, "Clr");
  k.Cmq = r.number(a, pa, "Cmq");
  k.Cnp = r.number(a, pa, "Cnp");
  k.Cnr = r.number(a, pa, "Cnr");
}

void read_wind(const Reader& r, const Json& j, const std::string& source, CheckCase& c) {
  c.wind_description = nullptr;
  if (const auto w = j.find("wind"); w != j.end()) {
    if (!w->is_object()) {
      r.fail("wind", "must be an object");
    }
    c.wind_description = *w;
    const std::string type = r.text(*w, "wind.", "type", true);
    if (type == "steady") {
      r.only(*w, "wind.", {"type", "north_mps", "east_mps", "down_mps"});
      const Eigen::Vector3d v(r.number(*w, "wind.", "north_mps"), r.number(*w, "wind.", "east_mps"),
                              r.number(*w, "wind.", "down_mps"));
      c.wind = atmosphere::WindProfile({{0.0, v}}, source);
    } else if (type == "linear-in-altitude") {
      r.only(*w, "wind.",
             {"type", "north_at_0m_mps", "north_per_m_of_altitude", "east_at_0m_mps",
              "east_per_m_of_altitude"});
      const Eigen::Vector3d w0(r.number(*w, "wind.", "north_at_0m_mps"),
                               r.number(*w, "wind.", "east_at_0m_mps"), 0.0);
      const Eigen::Vector3d k_per_m(r.number(*w, "wind.", "north_per_m_of_altitude"),
                                    r.number(*w, "wind.", "east_per_m_of_altitude"), 0.0);
      // w(h) = w0 + k h: knots at the ends of the atmosphere, linear between (wind.hpp).
      const double lo = atmosphere::Us1976::kMinAltitude_m;
      const double hi = atmosphere::Us1976::kMaxAltitude_m;
      c.wind = atmosphere::WindProfile({{lo, w0 + k_per_m * lo}, {hi, w0 + k_per_m * hi}}, source);
    } else {
      r.fail("wind.type", fmt::format("must be steady or linear-in-altitude (got \"{}\")", type));
    }
  }
}

}  // namespace

CheckCase check_case_from_json(const Json& j, const std::string& source) {
  const Reader r(source);
  if (!j.is_object()) {
    r.fail("(top level)", "must be a JSON object");
  }
  r.only(j, "",
         {"format", "name", "source", "earth", "gravity", "atmosphere", "duration_s",
          "output_interval_s", "initial", "body", "aero", "wind"});
  CheckCase c;
  c.source = source;
  if (r.text(j, "", "format", true) != kFormat) {
    r.fail("format", fmt::format("must be \"{}\"", kFormat));
  }
  c.name = r.text(j, "", "name", false);
  c.reference = r.text(j, "", "source", false);
  const std::string earth = r.text(j, "", "earth", true);
  const std::optional<EarthModel> earth_model = earth_model_from_name(earth);
  if (!earth_model) {
    r.fail("earth", fmt::format("must be wgs84-rotating or flat (got \"{}\")", earth));
  }
  c.earth = *earth_model;
  const std::string gravity = r.text(j, "", "gravity", true);
  const std::optional<GravityModel> gravity_model = gravity_model_from_name(gravity);
  if (!gravity_model) {
    r.fail("gravity", fmt::format("must be j2, inverse-square or constant (got \"{}\")", gravity));
  }
  c.gravity = *gravity_model;
  if (c.gravity == GravityModel::kJ2 && c.earth == EarthModel::kFlat) {
    r.fail("gravity", "j2 needs \"earth\": \"wgs84-rotating\"");
  }
  if (const std::string atm = r.text(j, "", "atmosphere", true); atm != "us1976") {
    r.fail("atmosphere", fmt::format("must be us1976 (got \"{}\")", atm));
  }
  c.duration_s = r.number(j, "", "duration_s", 1e-9, HUGE_VAL, "must be a positive number");
  c.output_interval_s =
      r.number(j, "", "output_interval_s", 1e-9, HUGE_VAL, "must be a positive number");

  read_initial(r, j, c);
  read_body(r, j, c);
  read_aero(r, j, c);
  read_wind(r, j, source, c);
  return c;
}

CheckCase read_check_case(const std::filesystem::path& path) {
  return check_case_from_json(read_json_file(path), path.string());
}

}  // namespace sitfly::simulation
