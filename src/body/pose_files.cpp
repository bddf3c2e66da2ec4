// Pose and pose-schedule files (TOML), joint names, and the pose directory.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <system_error>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "body/body.hpp"
#include "common/csv_table.hpp"
#include "common/data_directory.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"

namespace sitfly::body {

namespace {

constexpr std::array<std::string_view, kJointsPerSide> kSideJointNames = {
    "shoulder_flexion", "shoulder_abduction", "shoulder_rotation",
    "elbow_flexion",    "hip_flexion",        "hip_abduction",
    "hip_rotation",     "knee_flexion",       "ankle_plantarflexion"};

const std::array<std::string, kJointCount>& joint_names() {
  static const std::array<std::string, kJointCount> kNames = [] {
    std::array<std::string, kJointCount> n;
    n[0] = "neck_flexion";
    for (int k = 0; k < kJointsPerSide; ++k) {
      n[1 + k] = fmt::format("right_{}", kSideJointNames[k]);
      n[1 + kJointsPerSide + k] = fmt::format("left_{}", kSideJointNames[k]);
    }
    return n;
  }();
  return kNames;
}

/// A joint angle is limited to [-180, 180] degrees.
constexpr double kMaxJointAngle_deg = 180.0;

std::string known_keys() {
  std::string out = "neck_flexion";
  for (auto n : kSideJointNames) {
    out += fmt::format(", [right_|left_]{}", n);
  }
  return out;
}

long line_of(const toml::node& n) {
  return static_cast<long>(n.source().begin.line);
}

toml::table parse_toml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw Error(
        fmt::format("{}:{}: invalid TOML: {}", source, e.source().begin.line, e.description()));
  }
}

/// Apply a `joints_deg` table to `angles`: symmetric names set both sides, then
/// right_/left_ names override one side (order in the file does not matter).
void apply_joints(const toml::table& joints, JointVector& angles, const std::string& source,
                  const std::string& context) {
  std::vector<std::pair<int, double>> one_side;
  for (auto&& [key, node] : joints) {
    const std::string k(key.str());
    const std::string where = fmt::format("{}:{}: {}.{}", source, line_of(node), context, k);
    const std::optional<double> v = node.value<double>();
    if (!node.is_number() || !v) {
      throw Error(fmt::format("{}: must be a number (degrees)", where));
    }
    if (!std::isfinite(*v) || std::abs(*v) > kMaxJointAngle_deg) {
      throw Error(fmt::format("{}: {} deg is outside [-180, 180]", where, format_double(*v)));
    }
    const double rad = deg_to_rad(*v);
    if (const auto j = joint_from_name(k)) {
      one_side.emplace_back(static_cast<int>(*j), rad);
      continue;
    }
    const auto it = std::find(kSideJointNames.begin(), kSideJointNames.end(), k);
    if (it == kSideJointNames.end()) {
      throw Error(fmt::format("{}: unknown joint '{}' (known: {})", where, k, known_keys()));
    }
    const int offset = static_cast<int>(it - kSideJointNames.begin());
    angles(1 + offset) = rad;
    angles(1 + kJointsPerSide + offset) = rad;
  }
  for (const auto& [j, rad] : one_side) {
    angles(j) = rad;
  }
}

void require_known_keys(const toml::table& t, std::initializer_list<std::string_view> allowed,
                        const std::string& source, const std::string& context) {
  for (auto&& [key, node] : t) {
    if (std::find(allowed.begin(), allowed.end(), key.str()) == allowed.end()) {
      std::string list;
      for (auto a : allowed) {
        list += list.empty() ? std::string(a) : fmt::format(", {}", a);
      }
      throw Error(fmt::format("{}:{}: unknown key '{}{}' (allowed: {})", source, line_of(node),
                              context, key.str(), list));
    }
  }
}

std::optional<std::string> optional_string(const toml::table& t, std::string_view key,
                                           const std::string& source) {
  const toml::node* n = t.get(key);
  if (n == nullptr) {
    return std::nullopt;
  }
  if (!n->is_string()) {
    throw Error(fmt::format("{}:{}: '{}' must be a string", source, line_of(*n), key));
  }
  return n->value<std::string>();
}

}  // namespace

std::string_view name(Joint j) {
  return joint_names()[static_cast<std::size_t>(j)];
}

std::optional<Joint> joint_from_name(std::string_view name) {
  const auto& names = joint_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    return std::nullopt;
  }
  return static_cast<Joint>(it - names.begin());
}

Pose parse_pose(std::string_view toml_text, const std::string& source) {
  const toml::table t = parse_toml(toml_text, source);
  require_known_keys(t, {"name", "description", "joints_deg"}, source, "");
  Pose pose;
  pose.name = optional_string(t, "name", source).value_or("");
  pose.description = optional_string(t, "description", source).value_or("");
  if (const toml::node* j = t.get("joints_deg")) {
    if (!j->is_table()) {
      throw Error(fmt::format("{}:{}: 'joints_deg' must be a table", source, line_of(*j)));
    }
    apply_joints(*j->as_table(), pose.angles_rad, source, "joints_deg");
  }
  return pose;
}

Pose read_pose(const std::filesystem::path& path) {
  Pose pose = parse_pose(read_text_file(path), path.string());
  const std::string stem = path.stem().string();
  if (pose.name.empty()) {
    pose.name = stem;
  } else if (pose.name != stem) {
    throw Error(fmt::format("{}: name '{}' differs from the file name '{}'", path.string(),
                            pose.name, stem));
  }
  return pose;
}

std::vector<std::string> list_poses(const std::filesystem::path& directory) {
  return names_in(directory, ".toml");
}

Pose find_pose(std::string_view name, const std::filesystem::path& directory) {
  const std::filesystem::path path = directory / (std::string(name) + ".toml");
  if (!std::filesystem::is_regular_file(path)) {
    const auto names = list_poses(directory);
    throw Error(fmt::format(
        "{}: no pose '{}' (available: {})", directory.string(), name,
        names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "))));
  }
  return read_pose(path);
}

std::filesystem::path default_pose_directory(const std::filesystem::path& executable) {
  return data_directory("poses", executable);
}

Pose resolve_pose(std::string_view name_or_file, const std::filesystem::path& directory) {
  if (names_a_file(name_or_file, ".toml")) {
    return read_pose(std::filesystem::path(name_or_file));
  }
  return find_pose(name_or_file, directory);
}

// ---------------------------------------------------------------------------------------
// Schedules
// ---------------------------------------------------------------------------------------

namespace {

/// Segment of the schedule containing t: index k with t_k <= t < t_{k+1}, and u in [0, 1).
/// Returns false outside [t_0, t_last) (the pose holds there).
bool locate(const PoseSchedule& s, double t_s, std::size_t& k, double& u) {
  const auto& kf = s.keyframes;
  if (kf.size() < 2 || t_s < kf.front().time_s || t_s >= kf.back().time_s) {
    return false;
  }
  const auto it = std::upper_bound(kf.begin(), kf.end(), t_s,
                                   [](double t, const auto& f) { return t < f.time_s; });
  k = static_cast<std::size_t>(it - kf.begin()) - 1;
  u = (t_s - kf[k].time_s) / (kf[k + 1].time_s - kf[k].time_s);
  return true;
}

}  // namespace

JointVector PoseSchedule::angles_rad(double t_s) const {
  if (keyframes.empty()) {
    return JointVector::Zero();
  }
  std::size_t k = 0;
  double u = 0.0;
  if (!locate(*this, t_s, k, u)) {
    return t_s < keyframes.front().time_s ? keyframes.front().pose.angles_rad
                                          : keyframes.back().pose.angles_rad;
  }
  const double w = interpolation == Interpolation::kLinear ? u : u * u * (3.0 - 2.0 * u);
  const JointVector& q0 = keyframes[k].pose.angles_rad;
  const JointVector& q1 = keyframes[k + 1].pose.angles_rad;
  return q0 + w * (q1 - q0);
}

JointVector PoseSchedule::rates_radps(double t_s) const {
  std::size_t k = 0;
  double u = 0.0;
  if (!locate(*this, t_s, k, u)) {
    return JointVector::Zero();
  }
  const double dt = keyframes[k + 1].time_s - keyframes[k].time_s;
  const double dw_du = interpolation == Interpolation::kLinear ? 1.0 : 6.0 * u * (1.0 - u);
  return (dw_du / dt) * (keyframes[k + 1].pose.angles_rad - keyframes[k].pose.angles_rad);
}

PoseSchedule parse_pose_schedule(std::string_view toml_text, const std::string& source,
                                 const std::filesystem::path& pose_directory) {
  const toml::table t = parse_toml(toml_text, source);
  require_known_keys(t, {"name", "description", "interpolation", "keyframe"}, source, "");
  PoseSchedule s;
  s.name = optional_string(t, "name", source).value_or("");
  if (const auto interp = optional_string(t, "interpolation", source)) {
    if (*interp == "linear") {
      s.interpolation = PoseSchedule::Interpolation::kLinear;
    } else if (*interp == "smoothstep") {
      s.interpolation = PoseSchedule::Interpolation::kSmoothstep;
    } else {
      throw Error(fmt::format("{}:{}: interpolation '{}' must be 'linear' or 'smoothstep'", source,
                              line_of(*t.get("interpolation")), *interp));
    }
  }
  const toml::array* frames = t["keyframe"].as_array();
  if (frames == nullptr || frames->empty()) {
    throw Error(fmt::format("{}: needs at least one [[keyframe]]", source));
  }
  for (std::size_t i = 0; i < frames->size(); ++i) {
    const toml::node& n = (*frames)[i];
    const std::string context = fmt::format("keyframe[{}]", i);
    const toml::table* f = n.as_table();
    if (f == nullptr) {
      throw Error(fmt::format("{}:{}: {} must be a table", source, line_of(n), context));
    }
    require_known_keys(*f, {"time_s", "pose", "joints_deg"}, source, context + ".");
    PoseSchedule::Keyframe k;
    const toml::node* time = f->get("time_s");
    if (time == nullptr || !time->is_number() || !std::isfinite(*time->value<double>())) {
      throw Error(fmt::format("{}:{}: {}.time_s is required and must be a number", source,
                              line_of(n), context));
    }
    k.time_s = *time->value<double>();
    if (!s.keyframes.empty() && !(k.time_s > s.keyframes.back().time_s)) {
      throw Error(fmt::format("{}:{}: {}.time_s {} must be greater than the previous {}", source,
                              line_of(*time), context, format_double(k.time_s),
                              format_double(s.keyframes.back().time_s)));
    }
    if (const auto pose_name = optional_string(*f, "pose", source)) {
      k.pose = find_pose(*pose_name, pose_directory);
    } else {
      k.pose.name = "standing";
    }
    if (const toml::node* j = f->get("joints_deg")) {
      if (!j->is_table()) {
        throw Error(
            fmt::format("{}:{}: {}.joints_deg must be a table", source, line_of(*j), context));
      }
      apply_joints(*j->as_table(), k.pose.angles_rad, source, context + ".joints_deg");
    }
    s.keyframes.push_back(std::move(k));
  }
  return s;
}

PoseSchedule read_pose_schedule(const std::filesystem::path& path,
                                const std::filesystem::path& pose_directory) {
  PoseSchedule s = parse_pose_schedule(read_text_file(path), path.string(), pose_directory);
  if (s.name.empty()) {
    s.name = path.stem().string();
  }
  return s;
}

}  // namespace sitfly::body
