// mass_properties(): the jumper's mass, centre of mass and inertia in a pose, or at a
// time of a pose schedule with the rates (body/body.hpp), as `sitfly body` gives them.
// Frames: body axes B from Ro, the mid-hip point (x head -> hips, y right, z out of the
// back; docs/NOTATION.md).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fmt/format.h>

#include "body/body.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "python/options.hpp"

namespace sitfly::python {

using namespace pybind11::literals;

namespace {

/// What `sitfly body` prints, as values.
struct BodyMass {
  body::Jumper jumper;
  body::Pose pose;
  body::MassState state;
  bool with_rates = false;
  double time_s = 0.0;
};

Json body_json(const BodyMass& b) {
  Json j = body::to_json(b.jumper, b.pose, b.state.properties);
  if (b.with_rates) {
    j["time_s"] = b.time_s;
    j["rates"] = body::to_json(b.state);
  }
  return j;
}

}  // namespace

void bind_body(py::module_& m) {
  using MP = body::MassProperties;
  py::class_<BodyMass>(m, "MassProperties",
                       "The jumper in a pose: mass (kg), centre of mass from Ro (m), static "
                       "moments (kg m), inertia about the CoM and about Ro (kg m^2), in body "
                       "axes B (docs/body.md).")
      .def_property_readonly("pose", [](const BodyMass& b) { return b.pose.name; })
      .def_property_readonly("table", [](const BodyMass& b) { return b.jumper.table.name; })
      .def_property_readonly("stature_m", [](const BodyMass& b) { return b.jumper.stature_m; })
      .def_property_readonly(
          "mass_kg", [](const BodyMass& b) { return b.state.properties.mass_kg; }, "body + rig, kg")
      .def_property_readonly("body_mass_kg",
                             [](const BodyMass& b) { return b.jumper.body_mass_kg; })
      .def_property_readonly("rig_mass_kg",
                             [](const BodyMass& b) { return b.jumper.options.rig_mass_kg; })
      .def_property_readonly(
          "com_m", [](const BodyMass& b) -> Eigen::Vector3d { return b.state.properties.com_m; },
          "centre of mass from Ro in B, m")
      .def_property_readonly("static_moments_kgm",
                             [](const BodyMass& b) -> Eigen::Vector3d {
                               return b.state.properties.static_moments_kgm;
                             })
      .def_property_readonly("inertia_about_com_kgm2",
                             [](const BodyMass& b) -> Eigen::Matrix3d {
                               return b.state.properties.inertia_about_com_kgm2;
                             })
      .def_property_readonly(
          "inertia_about_ref_kgm2",
          [](const BodyMass& b) -> Eigen::Matrix3d {
            return b.state.properties.inertia_about_ref_kgm2;
          },
          "about Ro, kg m^2")
      .def_property_readonly(
          "principal_moments_kgm2",
          [](const BodyMass& b) -> Eigen::Vector3d {
            return body::principal_axes(b.state.properties.inertia_about_com_kgm2).moments_kgm2;
          },
          "about the CoM, ascending, kg m^2")
      .def_property_readonly(
          "principal_axes",
          [](const BodyMass& b) -> Eigen::Matrix3d {
            return body::principal_axes(b.state.properties.inertia_about_com_kgm2).axes;
          },
          "column k: the axis of principal_moments_kgm2[k], in B")
      .def_property_readonly(
          "joint_angles_deg",
          [](const BodyMass& b) {
            py::dict out;
            for (int k = 0; k < body::kJointCount; ++k) {
              out[py::str(std::string(body::name(static_cast<body::Joint>(k))))] =
                  rad_to_deg(b.pose.angles_rad(k));
            }
            return out;
          })
      .def(
          "to_json", [](const BodyMass& b) { return to_python(body_json(b)); },
          "The document of `sitfly body --json` (with the rates for a schedule).")
      .def("__repr__", [](const BodyMass& b) {
        const MP& mp = b.state.properties;
        return fmt::format(
            "MassProperties(pose '{}', table {}: mass {} kg, stature {} m, CoM from Ro [{}, {}, "
            "{}] m, Jx Jy Jz about the CoM {} {} {} kg m^2)",
            b.pose.name, b.jumper.table.name, num(mp.mass_kg), num(b.jumper.stature_m),
            num(mp.com_m.x(), 4), num(mp.com_m.y(), 4), num(mp.com_m.z(), 4),
            num(mp.inertia_about_com_kgm2(0, 0), 4), num(mp.inertia_about_com_kgm2(1, 1), 4),
            num(mp.inertia_about_com_kgm2(2, 2), 4));
      });

  m.def(
      "mass_properties",
      [](const std::string& pose, double mass_kg, double stature_m, double rig_mass_kg,
         const std::string& table, const std::optional<std::filesystem::path>& pose_dir,
         const std::optional<std::filesystem::path>& schedule, double time_s) {
        body::Jumper::Options jo;
        jo.table = by_name(body::table_source_from_name, table, "table", "paper, de-leva");
        jo.rig_mass_kg = non_negative(rig_mass_kg, "rig_mass_kg");
        BodyMass b;
        b.jumper =
            body::make_jumper(positive(mass_kg, "mass_kg"), positive(stature_m, "stature_m"), jo);
        const std::filesystem::path dir = pose_dir ? *pose_dir : body::default_pose_directory();
        if (schedule) {
          const body::PoseSchedule s = body::read_pose_schedule(*schedule, dir);
          b.with_rates = true;
          b.time_s = finite(time_s, "time_s");
          b.pose.name = fmt::format("{}@{}s", s.name, format_double(time_s));
          b.pose.angles_rad = s.angles_rad(time_s);
          b.state = body::mass_state(b.jumper, s, time_s);
        } else {
          b.pose = body::resolve_pose(pose, dir);
          b.state.properties = body::mass_properties(b.jumper, b.pose);
        }
        return b;
      },
      "pose"_a = "standing", "mass_kg"_a = 70.0, "stature_m"_a = 1.7, "rig_mass_kg"_a = 8.0,
      "table"_a = "paper", "pose_dir"_a = py::none(), "schedule"_a = py::none(), "time_s"_a = 0.0,
      "The jumper's mass properties, as `sitfly body`: pose (a name in pose_dir, default "
      "data/poses, or a .toml file), mass_kg (exit mass, body + rig), stature_m, "
      "rig_mass_kg, table ('paper' or 'de-leva'); with schedule (a pose schedule .toml) "
      "at time_s (s), with the rates.");
  m.def(
      "poses",
      [](const std::optional<std::filesystem::path>& pose_dir) {
        return body::list_poses(pose_dir ? *pose_dir : body::default_pose_directory());
      },
      "pose_dir"_a = py::none(), "Names of the poses in pose_dir (default data/poses).");
}

}  // namespace sitfly::python
