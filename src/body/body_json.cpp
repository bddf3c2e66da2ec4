// JSON forms of the mass properties (`sitfly body --json`, keys in docs/body.md).
#include "body/body.hpp"
#include "common/units.hpp"

namespace sitfly::body {

namespace {

Json components_json(const Eigen::Matrix3d& J) {
  const InertiaComponents c = components(J);
  Json j;
  j["Jx"] = c.Jx;
  j["Jy"] = c.Jy;
  j["Jz"] = c.Jz;
  j["Jxy"] = c.Jxy;
  j["Jyz"] = c.Jyz;
  j["Jxz"] = c.Jxz;
  return j;
}

}  // namespace

Json to_json(const Jumper& jumper, const Pose& pose, const MassProperties& mp) {
  Json j;
  j["pose"] = pose.name;
  j["table"] = jumper.table.name;
  j["stature_m"] = jumper.stature_m;
  j["body_mass_kg"] = jumper.body_mass_kg;
  j["rig_mass_kg"] = jumper.options.rig_mass_kg;
  j["reference_point"] = "Ro, mid-hip point (between the hip joint centres)";
  j["frame"] =
      "B: x along the trunk from head toward hips, y to the jumper's right, z = x cross y "
      "(out of the back)";
  j["sign_convention"] =
      "J = [[Jx, -Jxy, -Jxz], [-Jxy, Jy, -Jyz], [-Jxz, -Jyz, Jz]], Jxy = sum m x y";
  j["mass_kg"] = mp.mass_kg;
  j["com_m"] = to_json_array(mp.com_m);
  j["inertia_about_com_kgm2"] = to_json_array(mp.inertia_about_com_kgm2);
  j["inertia_about_ref_kgm2"] = to_json_array(mp.inertia_about_ref_kgm2);
  j["static_moments_kgm"] = to_json_array(mp.static_moments_kgm);
  const PrincipalAxes pa = principal_axes(mp.inertia_about_com_kgm2);
  j["principal_moments_kgm2"] = to_json_array(pa.moments_kgm2);
  j["principal_axes"] = to_json_array(pa.axes.transpose().eval());  // rows = axes
  j["components_about_com_kgm2"] = components_json(mp.inertia_about_com_kgm2);
  j["components_about_ref_kgm2"] = components_json(mp.inertia_about_ref_kgm2);
  Json joints = Json::object();
  for (int i = 0; i < kJointCount; ++i) {
    joints[std::string(name(static_cast<Joint>(i)))] = rad_to_deg(pose.angles_rad(i));
  }
  j["joints_deg"] = joints;
  Json segments = Json::array();
  for (const auto& s : place_segments(jumper, pose.angles_rad)) {
    Json e;
    e["name"] = std::string(name(s.segment));
    e["mass_kg"] = s.mass_kg;
    e["com_m"] = to_json_array(s.p_RoScm_B_m);
    e["joint_m"] = to_json_array(s.p_RoJoint_B_m);
    segments.push_back(e);
  }
  j["segments"] = segments;
  return j;
}

Json to_json(const MassState& ms) {
  Json j;
  j["inertia_about_ref_rate_kgm2ps"] = to_json_array(ms.inertia_about_ref_rate_kgm2ps);
  j["static_moments_rate_kgmps"] = to_json_array(ms.static_moments_rate_kgmps);
  j["relative_angular_momentum_kgm2ps"] = to_json_array(ms.relative_angular_momentum_kgm2ps);
  return j;
}

}  // namespace sitfly::body
