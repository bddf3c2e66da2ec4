// `sitfly body`: mass, centre of mass and inertia of the jumper in a pose (or at a time
// of a pose schedule, with the rates). Parses options and calls body/; no physics here.
#include <iostream>
#include <string>

#include <fmt/format.h>

#include "body/body.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"

namespace sitfly::cli {

namespace {

std::string row(const Eigen::Vector3d& v) {
  return fmt::format("{:>12} {:>12} {:>12}", format_double(v.x(), 6), format_double(v.y(), 6),
                     format_double(v.z(), 6));
}

std::string components_line(const Eigen::Matrix3d& J) {
  const auto c = body::components(J);
  return fmt::format("Jx {}  Jy {}  Jz {}  Jxy {}  Jyz {}  Jxz {}", format_double(c.Jx, 6),
                     format_double(c.Jy, 6), format_double(c.Jz, 6), format_double(c.Jxy, 6),
                     format_double(c.Jyz, 6), format_double(c.Jxz, 6));
}

std::string text_report(const body::Jumper& jumper, const body::Pose& pose,
                        const body::MassState& ms, bool with_rates) {
  const auto& mp = ms.properties;
  const auto pa = body::principal_axes(mp.inertia_about_com_kgm2);
  std::string out;
  out += fmt::format("pose {} | table {} | stature {} m | mass {} kg (body {} + rig {})\n",
                     pose.name, jumper.table.name, format_double(jumper.stature_m),
                     format_double(mp.mass_kg, 6), format_double(jumper.body_mass_kg, 6),
                     format_double(jumper.options.rig_mass_kg, 6));
  out += "reference point Ro = mid-hip point; axes B: x head->hips, y right, z out of the back\n";
  out += "J = [[Jx, -Jxy, -Jxz], [-Jxy, Jy, -Jyz], [-Jxz, -Jyz, Jz]], Jxy = sum m x y (paper)\n\n";
  out += fmt::format("centre of mass from Ro (m)      {}\n", row(mp.com_m));
  out += fmt::format("static moments S (kg m)         {}\n", row(mp.static_moments_kgm));
  out += fmt::format("inertia about CoM (kg m^2)      {}\n",
                     components_line(mp.inertia_about_com_kgm2));
  out += fmt::format("inertia about Ro (kg m^2)       {}\n",
                     components_line(mp.inertia_about_ref_kgm2));
  out += fmt::format("principal moments (kg m^2)      {}\n", row(pa.moments_kgm2));
  for (int k = 0; k < 3; ++k) {
    out += fmt::format("principal axis {} (in B)         {}\n", k + 1, row(pa.axes.col(k).eval()));
  }
  if (with_rates) {
    out += fmt::format("dS/dt (kg m/s)                  {}\n", row(ms.static_moments_rate_kgmps));
    out += fmt::format("dJ_Ro/dt (kg m^2/s)             {}\n",
                       components_line(ms.inertia_about_ref_rate_kgm2ps));
    out += fmt::format("h_rel of the limbs (kg m^2/s)   {}\n",
                       row(ms.relative_angular_momentum_kgm2ps));
  }
  return out;
}

}  // namespace

int run_body(const Args& args) {
  po::options_description options("sitfly body options");
  std::string pose_arg;
  std::string table_name;
  std::string pose_dir_arg;
  std::string schedule_arg;
  std::string output_arg;
  double mass_kg = 70.0;
  double height_m = 1.7;
  double rig_mass_kg = 8.0;
  double time_s = 0.0;
  options.add_options()("pose,p", po::value(&pose_arg)->default_value("standing"),
                        "pose name (in the pose directory) or pose file (.toml)")(
      "mass,m", checked(&mass_kg, positive())->default_value(70.0, "70"),
      "total mass, body + rig, kg")(
      "height", checked(&height_m, positive())->default_value(1.7, "1.7"), "stature, m")(
      "rig-mass", checked(&rig_mass_kg, non_negative())->default_value(8.0, "8"),
      "parachute container mass, kg (0: no rig)")(
      "table", po::value(&table_name)->default_value("paper"), "segment table: paper | de-leva")(
      "pose-dir", po::value(&pose_dir_arg),
      "pose directory (default: $SITFLY_DATA_DIR/poses or data/poses near the binary)")(
      "schedule", po::value(&schedule_arg), "pose schedule file (.toml): pose and rates at --time")(
      "time", checked(&time_s, finite())->default_value(0.0, "0"), "time in the schedule, s")(
      "json", "print JSON instead of text")("output,o", po::value(&output_arg),
                                            "also write the JSON to this file");
  po::variables_map vm;
  if (!parse_options(args, "sitfly body [--pose P] [--mass KG] [--height M] [--json]", options, {},
                     vm)) {
    return 0;
  }
  const auto table = body::table_source_from_name(table_name);
  if (!table) {
    throw Error(fmt::format("--table '{}' must be 'paper' or 'de-leva'", table_name));
  }
  body::Jumper::Options jo;
  jo.table = *table;
  jo.rig_mass_kg = rig_mass_kg;
  const body::Jumper jumper = body::make_jumper(mass_kg, height_m, jo);
  const std::filesystem::path pose_dir = vm.count("pose-dir") != 0U
                                             ? std::filesystem::path(pose_dir_arg)
                                             : body::default_pose_directory();

  body::Pose pose;
  body::MassState ms;
  const bool with_rates = vm.count("schedule") != 0U;
  if (with_rates) {
    const body::PoseSchedule schedule = body::read_pose_schedule(schedule_arg, pose_dir);
    pose.name = fmt::format("{}@{}s", schedule.name, format_double(time_s));
    pose.angles_rad = schedule.angles_rad(time_s);
    ms = body::mass_state(jumper, schedule, time_s);
  } else {
    pose = body::resolve_pose(pose_arg, pose_dir);
    ms.properties = body::mass_properties(jumper, pose);
  }
  Json j = body::to_json(jumper, pose, ms.properties);
  if (with_rates) {
    j["time_s"] = time_s;
    j["rates"] = body::to_json(ms);
  }
  if (!output_arg.empty()) {
    write_file_atomic(output_arg, dump_json(j));
  }
  if (vm.count("json") != 0U) {
    std::cout << dump_json(j);
  } else {
    std::cout << text_report(jumper, pose, ms, with_rates);
  }
  return 0;
}

}  // namespace sitfly::cli
