#include "export/jsbsim_aircraft.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "aero/full_scale.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/text.hpp"
#include "common/units.hpp"
#include "common/version.hpp"

namespace sitfly::exporting {
namespace {

namespace fs = std::filesystem;
using aero::Coefficient;

/// XML comments must not contain "--".
std::string comment_safe(std::string s) {
  for (std::size_t k = s.find("--"); k != std::string::npos; k = s.find("--")) {
    s.replace(k, 2, "- ");
  }
  return s;
}

std::string fd(double x) {
  return format_double(x);
}

/// <location name=".." unit="M"> with x, y, z in the structural frame.
std::string location(const std::string& indent, const std::string& name,
                     const Eigen::Vector3d& p_S_m) {
  std::string x = fmt::format("{}<location name=\"{}\" unit=\"M\">\n", indent, name);
  x += fmt::format("{}  <x> {} </x>\n", indent, fd(p_S_m.x()));
  x += fmt::format("{}  <y> {} </y>\n", indent, fd(p_S_m.y()));
  x += fmt::format("{}  <z> {} </z>\n", indent, fd(p_S_m.z()));
  x += indent + "</location>\n";
  return x;
}

bool valid_name(const std::string& name) {
  if (name.empty()) {
    return false;
  }
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    if (!ok) {
      return false;
    }
  }
  return true;
}

struct Contact {
  std::string name;
  body::Segment segment;
};

}  // namespace

Eigen::Vector3d structural_from_body(const Eigen::Vector3d& p_B) {
  // 180 deg about y (FGMassBalance::StructuralToBody): x and z change sign.
  return {-p_B.x(), p_B.y(), -p_B.z()};
}

JsbsimInertia jsbsim_inertia(const Eigen::Matrix3d& J_B) {
  // J_S = R J_B R^T with R = diag(-1, 1, -1); negated products = the elements of J_S.
  const Eigen::Matrix3d R = Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();
  const Eigen::Matrix3d J_S = R * J_B * R.transpose();
  return {J_S(0, 0), J_S(1, 1), J_S(2, 2), J_S(0, 1), J_S(0, 2), J_S(1, 2)};
}

std::string default_aircraft_name(const aero::Model& model) {
  std::string n = model.campaign + "-" + model.configuration;
  for (char& c : n) {
    if (!valid_name(std::string(1, c))) {
      c = '_';
    }
  }
  return n;
}

namespace {

/// Where the contact points and the eyepoint are: the segments' centres of mass.
using Placements = std::array<body::SegmentPlacement, body::kSegmentCount>;

Eigen::Vector3d at(const Placements& placed, body::Segment s) {
  return placed[static_cast<std::size_t>(s)].p_RoScm_B_m;
}

void check_request(const aero::Model& model, const JsbsimAircraftOptions& o,
                   const std::string& name) {
  if (!valid_name(name)) {
    throw Error(fmt::format("--name '{}': use letters, digits, '-' and '_' only", name));
  }
  if (!model.has(Coefficient::Cx) || !model.has(Coefficient::Cz) || !model.has(Coefficient::Cm)) {
    throw Error(fmt::format("configuration {}: a JSBSim aircraft needs identified Cx, Cz and Cm",
                            model.configuration));
  }
  const auto& ref = model.reference;
  if (!(ref.area_m2 > 0.0) || !(ref.length_m > 0.0)) {
    throw Error(fmt::format("configuration {}: reference area and length must be positive",
                            model.configuration));
  }
  if (!(o.drop_altitude_m > o.ground_altitude_m)) {
    throw Error(fmt::format("--altitude {} m must be above the ground altitude {} m",
                            fd(o.drop_altitude_m), fd(o.ground_altitude_m)));
  }
}

/// The aircraft file's opening comment: what it is, its frames, what it leaves out.
std::string aircraft_comment(const aero::Model& model, const body::Pose& pose,
                             const JsbsimAircraft& a, double L) {
  const auto [lo, hi] = model.alpha_range_rad();
  std::string x = "<?xml version=\"1.0\"?>\n<!--\n";
  x += comment_safe(fmt::format(
      "  {name}: JSBSim aircraft of the identified sit-fly jumper, written by {tool} {ver}\n"
      "  (sitfly export, format jsbsim-aircraft; docs/jsbsim.md). Campaign '{campaign}',\n"
      "  configuration '{conf}', body pose '{pose}', {mass} kg, stature {L} m.\n"
      "\n"
      "  Frames. JSBSim body axes = sitfly body axes B: x from the head toward the hips\n"
      "  (JSBSim's 'forward': the jumper falls feet first into the wind), y to the right,\n"
      "  z out of the back. Structural frame (x aft, y right, z up): origin at the mid-hip\n"
      "  point Ro, x_S = -x_B (toward the head), y_S = y_B, z_S = -z_B (out of the belly).\n"
      "  Mass balance: inertia about the CG from sitfly's body model, as the elements of the\n"
      "  tensor in the structural frame (negated_crossproduct_inertia=\"true\": ixy = -sum m\n"
      "  x y ...): ixy = Jxy, ixz = -Jxz, iyz = Jyz with the paper's positive products in B.\n"
      "  Aerodynamics about AERORP = the tunnel's moment reference centre at full scale;\n"
      "  JSBSim transfers the moments to the CG. Reference: wingarea S (L/h)^2, chord =\n"
      "  wingspan = L. Tables over alpha {lo} to {hi} deg (identified range); JSBSim clamps\n"
      "  a lookup outside a table to its end value, as sitfly's model does.\n"
      "\n"
      "  Not modelled here (sitfly does): moving limbs (pose schedules: the mass balance is\n"
      "  frozen in this pose); loads taken at the air data of the moment reference centre\n"
      "  (JSBSim uses the CG's); sitfly's flat, non-rotating Earth with inverse-square\n"
      "  gravity (JSBSim: rotating WGS-84 Earth). JSBSim integrates about the CG, sitfly\n"
      "  about Ro with the static moments S = m p_RoBcm_B: the same motion for a rigid body.\n",
      fmt::arg("name", a.name), fmt::arg("tool", kToolName), fmt::arg("ver", kToolVersion),
      fmt::arg("campaign", model.campaign), fmt::arg("conf", model.configuration),
      fmt::arg("pose", pose.name), fmt::arg("mass", fd(a.mass.mass_kg)), fmt::arg("L", fd(L)),
      fmt::arg("lo", format_double(rad_to_deg(lo), 6)),
      fmt::arg("hi", format_double(rad_to_deg(hi), 6))));
  x += "-->\n";
  return x;
}

std::string fileheader(const aero::Model& model, const body::Jumper& jumper, const body::Pose& pose,
                       const JsbsimAircraftOptions& o, const JsbsimAircraft& a) {
  std::string x = "  <fileheader>\n";
  x += fmt::format("    <author>{} {} (generated)</author>\n", kToolName, kToolVersion);
  x += fmt::format(
      "    <description>Sit-fly skydiver, configuration {} of campaign {}, identified in the "
      "wind tunnel</description>\n",
      xml_escape(model.configuration), xml_escape(model.campaign));
  x += fmt::format("    <version>{}</version>\n", kToolVersion);
  x += fmt::format("    <note>Body pose {}{}; exit mass {} kg (body + rig {} kg)</note>\n",
                   xml_escape(pose.name),
                   o.pose_source.empty() ? "" : " (" + xml_escape(o.pose_source) + ")",
                   fd(a.mass.mass_kg), fd(jumper.options.rig_mass_kg));
  if (!o.derivatives_source.empty()) {
    x += fmt::format("    <note>Damping and sideslip derivatives: {}</note>\n",
                     xml_escape(o.derivatives_source));
  }
  x += "    <note>No engine, no controls: a falling body</note>\n";
  x += "  </fileheader>\n\n";

  return x;
}

std::string metrics_and_mass_balance(const aero::Model& model, const JsbsimAircraft& a,
                                     const Placements& placed, double L) {
  // Full scale (aero/full_scale.hpp): lengths scale by L/h, S_full = S (L/h)^2.
  const aero::FullScale full = aero::full_scale(model.reference, L);
  const double S_full_m2 = full.area_m2;
  const Eigen::Vector3d& p_RoMrc_B_m = full.p_RoMrc_B_m;
  const JsbsimInertia I = jsbsim_inertia(a.mass.inertia_about_com_kgm2);
  std::string x = "  <metrics>\n";
  x += fmt::format("    <wingarea unit=\"M2\"> {} </wingarea>\n", fd(S_full_m2));
  x += fmt::format("    <wingspan unit=\"M\"> {} </wingspan>\n", fd(L));
  x += fmt::format("    <chord unit=\"M\"> {} </chord>\n", fd(L));
  x += location("    ", "AERORP", structural_from_body(p_RoMrc_B_m));
  x += location("    ", "EYEPOINT", structural_from_body(at(placed, body::Segment::kHead)));
  x += location("    ", "VRP", Eigen::Vector3d::Zero());
  x += "  </metrics>\n\n";

  x += "  <mass_balance negated_crossproduct_inertia=\"true\">\n";
  x += fmt::format("    <ixx unit=\"KG*M2\"> {} </ixx>\n", fd(I.ixx));
  x += fmt::format("    <iyy unit=\"KG*M2\"> {} </iyy>\n", fd(I.iyy));
  x += fmt::format("    <izz unit=\"KG*M2\"> {} </izz>\n", fd(I.izz));
  x += fmt::format("    <ixy unit=\"KG*M2\"> {} </ixy>\n", fd(I.ixy));
  x += fmt::format("    <ixz unit=\"KG*M2\"> {} </ixz>\n", fd(I.ixz));
  x += fmt::format("    <iyz unit=\"KG*M2\"> {} </iyz>\n", fd(I.iyz));
  x += fmt::format("    <emptywt unit=\"KG\"> {} </emptywt>\n", fd(a.mass.mass_kg));
  x += location("    ", "CG", structural_from_body(a.mass.com_m));
  x += "  </mass_balance>\n\n";

  return x;
}

std::string ground_reactions(const JsbsimAircraft& a, const Placements& placed,
                             const JsbsimAircraftOptions& o) {
  const std::vector<Contact> contacts = {
      {"head", body::Segment::kHead},          {"right_hand", body::Segment::kRightHand},
      {"left_hand", body::Segment::kLeftHand}, {"right_foot", body::Segment::kRightFoot},
      {"left_foot", body::Segment::kLeftFoot}, {"back", body::Segment::kRig}};
  // Spring: the weight on two points deflects them by the static deflection; damping
  // c = 2 zeta sqrt(k m/2) (one point, half the mass; a linear oscillator).
  const double k_N_per_m =
      a.mass.mass_kg * kStandardGravity_mps2 / (2.0 * o.contact_static_deflection_m);
  const double c_Ns_per_m =
      2.0 * o.contact_damping_ratio * std::sqrt(k_N_per_m * 0.5 * a.mass.mass_kg);
  std::string x = "  <ground_reactions>\n";
  for (const auto& c : contacts) {
    x += fmt::format("    <contact type=\"STRUCTURE\" name=\"{}\">\n", c.name);
    const Eigen::Vector3d p = structural_from_body(at(placed, c.segment));
    x += "      <location unit=\"M\">\n";
    x += fmt::format("        <x> {} </x>\n        <y> {} </y>\n        <z> {} </z>\n", fd(p.x()),
                     fd(p.y()), fd(p.z()));
    x += "      </location>\n";
    x += fmt::format("      <static_friction> {} </static_friction>\n", fd(o.static_friction));
    x += fmt::format("      <dynamic_friction> {} </dynamic_friction>\n", fd(o.dynamic_friction));
    x += fmt::format("      <spring_coeff unit=\"N/M\"> {} </spring_coeff>\n", fd(k_N_per_m));
    x +=
        fmt::format("      <damping_coeff unit=\"N/M/SEC\"> {} </damping_coeff>\n", fd(c_Ns_per_m));
    x += "    </contact>\n";
  }
  x += "  </ground_reactions>\n\n";
  return x;
}

/// reset00: the paper's drop.
std::string reset_file(const JsbsimAircraftOptions& o, double theta_rad) {
  std::string r = "<?xml version=\"1.0\"?>\n<!--\n";
  r += comment_safe(fmt::format(
      "  The paper's case: dropped at rest from {} m above sea level over ground at {} m,\n"
      "  pitch theta = {} deg (sitfly's default: trim alpha about the CoM - 90 deg, the\n"
      "  body x axis near the vertical, pointing down). Velocities relative to the ground.\n",
      fd(o.drop_altitude_m), fd(o.ground_altitude_m), fd(rad_to_deg(theta_rad))));
  r += "-->\n<initialize name=\"reset00\">\n";
  r += fmt::format("  <latitude unit=\"DEG\"> {} </latitude>\n", fd(o.latitude_deg));
  r += fmt::format("  <longitude unit=\"DEG\"> {} </longitude>\n", fd(o.longitude_deg));
  r += fmt::format("  <elevation unit=\"M\"> {} </elevation>\n", fd(o.ground_altitude_m));
  r += fmt::format("  <altitudeAGL unit=\"M\"> {} </altitudeAGL>\n",
                   fd(o.drop_altitude_m - o.ground_altitude_m));
  r += "  <ubody unit=\"FT/SEC\"> 0 </ubody>\n";
  r += "  <vbody unit=\"FT/SEC\"> 0 </vbody>\n";
  r += "  <wbody unit=\"FT/SEC\"> 0 </wbody>\n";
  r += "  <phi unit=\"DEG\"> 0 </phi>\n";
  r += fmt::format("  <theta unit=\"DEG\"> {} </theta>\n", fd(rad_to_deg(theta_rad)));
  // 12 digits: a heading in degrees through radians and back reads as given.
  r += fmt::format("  <psi unit=\"DEG\"> {} </psi>\n", format_double(o.heading_deg, 12));
  r += "</initialize>\n";
  return r;
}

/// FlightGear's entry.
std::string set_file(const std::string& name) {
  std::string g = "<?xml version=\"1.0\"?>\n<!--\n";
  g += comment_safe(
      fmt::format("  FlightGear entry of {0}: flight model jsb, aircraft directory\n"
                  "  <DIR>/aircraft/{0} (the fgfs command line is in sitfly's docs/jsbsim.md).\n"
                  "  No 3D model is exported (sitfly has none): FlightGear shows no body.\n",
                  name));
  g += "-->\n<PropertyList>\n  <sim>\n";
  g += fmt::format("    <description>{} (sit-fly skydiver, sitfly)</description>\n", name);
  g += fmt::format("    <author>{} {}</author>\n", kToolName, kToolVersion);
  g += "    <status>alpha</status>\n";
  g += "    <flight-model>jsb</flight-model>\n";
  g += fmt::format("    <aero>{}</aero>\n", name);
  g += "  </sim>\n</PropertyList>\n";
  return g;
}

/// The drop script.
std::string script_file(const std::string& name, const JsbsimAircraftOptions& o) {
  const double stop_ft = o.stop_height_agl_m / 0.3048;  // international foot
  std::string s = "<?xml version=\"1.0\"?>\n<!--\n";
  s += comment_safe(fmt::format(
      "  Run JSBSim with root <DIR> and script scripts/{0}_drop.xml (docs/jsbsim.md).\n"
      "  The paper's drop (aircraft/{0}/reset00.xml) until the CG is {1} m above the ground.\n"
      "  Output {0}_drop.csv every {2} s: altitude of the CG above sea level (m), true\n"
      "  airspeed and NED velocities (ft/s; x 0.3048 for m/s), horizontal drift from the\n"
      "  drop point (m), angle of attack and Euler angles (deg).\n",
      name, fd(o.stop_height_agl_m), fd(1.0 / o.output_rate_hz)));
  s += fmt::format("-->\n<runscript name=\"{} drop from {} m at rest\">\n", name,
                   fd(o.drop_altitude_m));
  s += fmt::format("  <use aircraft=\"{}\" initialize=\"reset00\"/>\n", name);
  s += fmt::format("  <output name=\"{}_drop.csv\" type=\"CSV\" rate=\"{}\">\n", name,
                   fd(o.output_rate_hz));
  for (const char* p : {"position/h-sl-meters", "position/h-agl-ft", "velocities/vt-fps",
                        "velocities/v-north-fps", "velocities/v-east-fps", "velocities/v-down-fps",
                        "position/distance-from-start-mag-mt", "aero/alpha-deg", "aero/beta-deg",
                        "attitude/phi-deg", "attitude/theta-deg", "attitude/psi-deg"}) {
    s += fmt::format("    <property>{}</property>\n", p);
  }
  s += "  </output>\n";
  s += fmt::format("  <run start=\"0\" end=\"{}\" dt=\"{}\">\n", fd(o.end_time_s), fd(o.dt_s));
  s += "    <event name=\"ground\">\n";
  s += "      <description>The jumper reaches the ground: stop</description>\n";
  s += fmt::format("      <condition> position/h-agl-ft le {} </condition>\n", fd(stop_ft));
  s += "      <set name=\"simulation/terminate\" value=\"1\"/>\n";
  s += "      <notify>\n";
  for (const char* p : {"velocities/vt-fps", "position/distance-from-start-mag-mt"}) {
    s += fmt::format("        <property>{}</property>\n", p);
  }
  s += "      </notify>\n";
  s += "    </event>\n";
  s += "  </run>\n</runscript>\n";
  return s;
}

}  // namespace

JsbsimAircraft jsbsim_aircraft(const aero::Model& model, const body::Jumper& jumper,
                               const body::Pose& pose, const JsbsimAircraftOptions& o) {
  JsbsimAircraft a;
  a.name = o.name.empty() ? default_aircraft_name(model) : o.name;
  check_request(model, o, a.name);
  const double L = jumper.stature_m;
  a.mass = body::mass_properties(jumper, pose);  // paper eqs. 2-4
  const Placements placed = body::place_segments(jumper, pose.angles_rad);
  const std::string aircraft_dir = "aircraft/" + a.name;
  a.theta_rad = std::isnan(o.theta_rad) ? -0.5 * kPi : o.theta_rad;

  std::string x = aircraft_comment(model, pose, a, L);
  x += fmt::format("<fdm_config name=\"{}\" version=\"2.0\" release=\"BETA\">\n", a.name);
  x += fileheader(model, jumper, pose, o, a);
  x += metrics_and_mass_balance(model, a, placed, L);
  x += ground_reactions(a, placed, o);
  x += "  <propulsion/>\n\n";
  x += "  <flight_control name=\"FGFCS\"/>\n\n";  // no controls, as JSBSim's own ball
  x += jsbsim_aerodynamics_element(model, o.tables, o.aero, "  ");
  x += "</fdm_config>\n";
  a.files.push_back({fs::path(aircraft_dir) / (a.name + ".xml"), std::move(x)});
  a.files.push_back({fs::path(aircraft_dir) / "reset00.xml", reset_file(o, a.theta_rad)});
  a.files.push_back({fs::path(aircraft_dir) / (a.name + "-set.xml"), set_file(a.name)});
  a.files.push_back({fs::path("scripts") / (a.name + "_drop.xml"), script_file(a.name, o)});
  return a;
}

std::vector<fs::path> write_jsbsim_aircraft(const JsbsimAircraft& aircraft, const fs::path& dir) {
  OutputSet set(dir, "export");
  std::vector<fs::path> paths;
  for (const auto& f : aircraft.files) {
    paths.push_back(dir / f.relative_path);
    set.stage(paths.back(), f.text);
  }
  set.commit();
  return paths;
}

}  // namespace sitfly::exporting
