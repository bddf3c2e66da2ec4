// The jumper as a chain of rigid segments: mass, centre of mass and inertia in a pose.
//
// The paper models the jumper as 14 body segments (head, trunk, and per side upper arm,
// forearm, hand, thigh, shank, foot) plus the parachute container (rig) as the 15th
// element. The body mass is fixed; the pose (joint angles) moves the segments relative to
// the trunk and so sets the centre of mass (paper eq. 2), the moments of inertia (eq. 3)
// and the products of inertia (eq. 4):
//
//   S   = sum_i m_i p_i                        (static moments, p_i = p_RoPi_B)
//   J   = sum_i [ R_i I_i R_i^T + m_i (|p_i|^2 1 - p_i p_i^T) ]     about Ro
//   Jx  = J(0,0) = sum m (y^2 + z^2) + own,   Jxy = -J(0,1) = sum m x y + own ...
//
// (parallel-axis theorem, Goldstein 3rd ed. sec. 5.3; the sign convention of the
// products is the paper's, see mass_properties.hpp and docs/NOTATION.md).
//
// Frames (docs/NOTATION.md): body frame B fixed to the trunk, origin Ro = mid-hip point
// (between the hip joint centres), x_B along the trunk from the head toward the hips,
// y_B to the jumper's right, z_B = x_B x y_B out of the back. Every segment i has a frame
// S_i with origin at its proximal joint; at zero joint angles (standing: arms hanging
// along the trunk, palms forward, legs straight, feet flat) every S_i is parallel to B.
//
// Joints and positive senses (docs/body.md has the figure-free description):
//   neck_flexion             about y_B, chin toward the chest (head toward -z_B)
//   shoulder_flexion         about y, arm forward (toward -z_B)
//   shoulder_abduction       about z, arm away from the trunk (right arm toward +y_B)
//   shoulder_rotation        about the upper arm's long axis, external rotation positive
//   elbow_flexion            about the upper arm's y axis, forearm toward the biceps
//   hip_flexion              about y, thigh forward (toward -z_B)
//   hip_abduction            about z, leg away from the midline
//   hip_rotation             about the thigh's long axis, external rotation positive
//   knee_flexion             about the thigh's y axis, heel toward the buttock (+z_B)
//   ankle_plantarflexion     about the shank's y axis, toes pointed (foot toward +x_B)
// The shoulder and hip are intrinsic Z-Y'-X'' sequences (abduction, then flexion, then
// axial rotation): R_B_S = Rz(s a) Ry(f) Rx(s r), s = +1 right, -1 left (the left side
// is the mirror image of the right in the sagittal plane).
//
// Use:
//   const Jumper jumper = make_jumper(70.0, 1.7);             // paper's table, 8 kg rig
//   const Pose pose = find_pose("sitfly-a", pose_dir);
//   const MassProperties mp = mass_properties(jumper, pose);
//   const MassState ms = mass_state(jumper, schedule, t_s);    // with rates, for the 6-DOF
//
// Units: SI (kg, m, rad, s); degrees only in pose files and the CLI.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "body/mass_properties.hpp"
#include "common/json.hpp"

namespace sitfly::body {

// ---------------------------------------------------------------------------------------
// Anthropometry: the segment chain from stature
// ---------------------------------------------------------------------------------------

/// Joint locations and segment lengths as fractions of stature H (standing). Defaults:
/// Drillis & Contini (1966) proportions as drawn in Winter, Biomechanics and Motor
/// Control of Human Movement, 4th ed. (2009), Fig. 4.1; joint spacings documented in
/// docs/body.md.
struct Proportions {
  double ankle_height = 0.039;         ///< ankle joint above the sole
  double shank = 0.246;                ///< knee - ankle   (0.285 - 0.039)
  double thigh = 0.245;                ///< hip - knee     (0.530 - 0.285)
  double trunk = 0.288;                ///< shoulder level - hip joint centres (0.818 - 0.530)
  double head_neck = 0.182;            ///< vertex - shoulder level (neck joint at shoulder level)
  double upper_arm = 0.186;            ///< shoulder - elbow
  double forearm = 0.146;              ///< elbow - wrist
  double hand = 0.108;                 ///< wrist - fingertip
  double foot = 0.152;                 ///< heel - toe tip
  double heel_behind_ankle = 0.035;    ///< heel point behind the ankle joint (+z_B)
  double shoulder_half_width = 0.105;  ///< shoulder joint centres at +-this from the midline
  double hip_half_width = 0.050;       ///< hip joint centres at +-this from Ro
  double shoulder_depth = 0.0;         ///< shoulder joints behind Ro (+z_B)
};

// ---------------------------------------------------------------------------------------
// Segments and tables
// ---------------------------------------------------------------------------------------

/// The 15 mass elements. Right side before left; the rig is last.
enum class Segment : int {
  kHead,
  kTrunk,
  kRightUpperArm,
  kLeftUpperArm,
  kRightForearm,
  kLeftForearm,
  kRightHand,
  kLeftHand,
  kRightThigh,
  kLeftThigh,
  kRightShank,
  kLeftShank,
  kRightFoot,
  kLeftFoot,
  kRig,
};
inline constexpr int kSegmentCount = 15;
/// "head", "trunk", "right_upper_arm", ..., "rig".
std::string_view name(Segment s);

/// The eight kinds of body segment a table describes (both sides share an entry).
enum class SegmentKind : int { kHead, kTrunk, kUpperArm, kForearm, kHand, kThigh, kShank, kFoot };
inline constexpr int kSegmentKindCount = 8;
std::string_view name(SegmentKind k);

/// Inertial parameters of one kind of segment, all dimensionless.
struct SegmentParameters {
  double mass_fraction = 0.0;  ///< of the body mass (rig excluded)
  /// Reference length as a fraction of stature; 0 = the joint-to-joint length of the
  /// chain (Proportions). The CoM fraction and the radii of gyration are relative to it.
  double length_fraction = 0.0;
  /// CoM distance from the proximal landmark along the segment, fraction of the reference
  /// length (head: from the vertex; trunk: from the top of the trunk; foot: from the heel;
  /// limbs: from the proximal joint).
  double com_fraction = 0.0;
  /// Radii of gyration about the CoM, fraction of the reference length, about the
  /// segment's own x, y, z axes (parallel to B when standing: x longitudinal for every
  /// segment but the foot, whose long axis is z).
  Eigen::Vector3d radius_of_gyration_fraction = Eigen::Vector3d::Zero();
};

enum class TableSource { kPaper, kDeLeva };

/// One anthropometric table: parameters for each SegmentKind.
struct SegmentTable {
  TableSource source = TableSource::kPaper;
  std::string name;      ///< "paper" or "de-leva"
  std::string citation;  ///< where the numbers come from
  std::array<SegmentParameters, kSegmentKindCount> kinds;

  const SegmentParameters& operator[](SegmentKind k) const {
    return kinds[static_cast<std::size_t>(k)];
  }
};

/// The paper's table (mass %: head 7, trunk 43, upper arm 3, forearm 2, hand 1, thigh 12,
/// shank 5, foot 2; CoM 0.50, 0.44, 0.47, 0.42, 0.47, 0.44, 0.42, 0.44 of the segment
/// length from the proximal end). The paper gives no segment inertia; each segment is
/// given a documented uniform solid (docs/body.md) whose radii of gyration are computed
/// here from `proportions`: head ellipsoid, trunk elliptic cylinder, limbs circular frusta
/// (tapered so that their centroid is the table's CoM), hand and foot rectangular boxes.
SegmentTable paper_segment_table(const Proportions& proportions = {});
/// de Leva (1996), J. Biomech. 29(9):1223-1230, Table 4, adult male.
SegmentTable de_leva_segment_table();
/// "paper" or "de-leva".
std::string_view name(TableSource source);
/// "paper" or "de-leva"; nullopt otherwise.
std::optional<TableSource> table_source_from_name(std::string_view name);

/// A jumper: body mass, stature, and the 15 segments with their inertia, built once and
/// then posed any number of times.
struct Jumper {
  struct Options {
    TableSource table = TableSource::kPaper;
    Proportions proportions;
    /// Parachute container (rig), a uniform rectangular box fixed to the trunk. Default:
    /// 8 kg sport rig (container + main + reserve).
    double rig_mass_kg = 8.0;
    /// Rig CoM from Ro in B, fraction of stature: upper back, 0.16 H above the hips,
    /// 0.105 H behind the hip joint line (back surface + half the rig thickness).
    Eigen::Vector3d rig_position_per_stature{-0.16, 0.0, 0.105};
    /// Rig box edges along x_B, y_B, z_B, fraction of stature (0.54 x 0.36 x 0.15 m at
    /// 1.7 m).
    Eigen::Vector3d rig_size_per_stature{0.32, 0.21, 0.09};
  };

  /// One mass element in its own frame S_i (origin at its proximal joint).
  struct SegmentData {
    Segment segment = Segment::kTrunk;
    double mass_kg = 0.0;
    /// Parent segment (the trunk for head, upper arms, thighs and rig; itself for trunk).
    Segment parent = Segment::kTrunk;
    /// Proximal joint from the parent's joint, in the parent's frame (zero pose).
    Eigen::Vector3d p_parent_joint_m = Eigen::Vector3d::Zero();
    /// CoM from the joint, in S_i.
    Eigen::Vector3d p_joint_com_m = Eigen::Vector3d::Zero();
    /// Inertia about the segment's CoM in S_i.
    Eigen::Matrix3d inertia_about_com_kgm2 = Eigen::Matrix3d::Zero();
  };

  double total_mass_kg = 0.0;  ///< body + rig
  double body_mass_kg = 0.0;   ///< total - rig
  double stature_m = 0.0;
  Options options;
  SegmentTable table;
  std::array<SegmentData, kSegmentCount> segments;

  const SegmentData& operator[](Segment s) const { return segments[static_cast<std::size_t>(s)]; }
};

/// Build a jumper. `total_mass_kg` is the exit mass, body + rig (the paper's 70 kg case
/// is read as total: that is the mass that flies); the body gets total - rig.
/// Throws sitfly::Error when mass or stature is not positive or the rig is heavier than
/// the total.
Jumper make_jumper(double total_mass_kg, double stature_m, const Jumper::Options& options = {});

// ---------------------------------------------------------------------------------------
// Poses
// ---------------------------------------------------------------------------------------

/// The 19 joint angles. Per side: right first, then left.
enum class Joint : int {
  kNeckFlexion,
  kRightShoulderFlexion,
  kRightShoulderAbduction,
  kRightShoulderRotation,
  kRightElbowFlexion,
  kRightHipFlexion,
  kRightHipAbduction,
  kRightHipRotation,
  kRightKneeFlexion,
  kRightAnklePlantarflexion,
  kLeftShoulderFlexion,
  kLeftShoulderAbduction,
  kLeftShoulderRotation,
  kLeftElbowFlexion,
  kLeftHipFlexion,
  kLeftHipAbduction,
  kLeftHipRotation,
  kLeftKneeFlexion,
  kLeftAnklePlantarflexion,
};
inline constexpr int kJointCount = 19;
inline constexpr int kJointsPerSide = 9;
/// "neck_flexion", "right_shoulder_flexion", ... (the pose-file key, see docs/body.md).
std::string_view name(Joint j);
std::optional<Joint> joint_from_name(std::string_view name);

/// Joint angles (rad) or joint rates (rad/s), indexed by Joint.
using JointVector = Eigen::Matrix<double, kJointCount, 1>;

/// A named configuration of the body: joint angles in radians, zero = standing.
struct Pose {
  std::string name;
  std::string description;
  JointVector angles_rad = JointVector::Zero();

  double& operator[](Joint j) { return angles_rad(static_cast<int>(j)); }
  double operator[](Joint j) const { return angles_rad(static_cast<int>(j)); }
};

/// Read a pose file (TOML, format in docs/body.md). Throws sitfly::Error naming the file
/// and the key at fault.
Pose read_pose(const std::filesystem::path& path);
/// Parse pose TOML text; `source` names it in messages.
Pose parse_pose(std::string_view toml_text, const std::string& source);
/// `<directory>/<name>.toml`. Throws sitfly::Error listing the available poses when
/// there is no such file.
Pose find_pose(std::string_view name, const std::filesystem::path& directory);
/// Names of the poses in `directory` (sorted).
std::vector<std::string> list_poses(const std::filesystem::path& directory);
/// The pose directory: $SITFLY_DATA_DIR/poses when the variable is set; else the first
/// `data/poses` found walking up from `executable`'s directory; else the source tree's
/// data/poses (compiled in). Does not check that the result exists.
std::filesystem::path default_pose_directory(const std::filesystem::path& executable = {});
/// The pose a pose argument names: a file when it holds a '/' or ends in .toml
/// (read_pose), else a pose of `directory` by name (find_pose); the file is
/// named_file(name_or_file, ".toml", directory) (common/data_directory.hpp).
Pose resolve_pose(std::string_view name_or_file, const std::filesystem::path& directory);

// ---------------------------------------------------------------------------------------
// Pose schedules (limbs moving in flight)
// ---------------------------------------------------------------------------------------

/// Joint angles as functions of time: keyframes interpolated piecewise linearly (or with
/// a smoothstep, which makes the rates continuous). Before the first keyframe the first
/// pose holds, after the last the last pose holds (rates zero there).
struct PoseSchedule {
  enum class Interpolation {
    kLinear,      ///< q = q0 + u (q1 - q0), rate (q1 - q0)/(t1 - t0) (right-sided at knots)
    kSmoothstep,  ///< q = q0 + (3u^2 - 2u^3)(q1 - q0): zero rate at every keyframe
  };
  struct Keyframe {
    double time_s = 0.0;
    Pose pose;
  };
  std::string name;
  Interpolation interpolation = Interpolation::kLinear;
  std::vector<Keyframe> keyframes;  ///< strictly increasing time_s, at least one

  /// Joint angles (rad) at t_s.
  JointVector angles_rad(double t_s) const;
  /// Joint rates (rad/s) at t_s.
  JointVector rates_radps(double t_s) const;
};

/// Read a schedule file (TOML, format in docs/body.md); named poses are looked up in
/// `pose_directory`. Throws sitfly::Error naming the file and the key at fault.
PoseSchedule read_pose_schedule(const std::filesystem::path& path,
                                const std::filesystem::path& pose_directory);
PoseSchedule parse_pose_schedule(std::string_view toml_text, const std::string& source,
                                 const std::filesystem::path& pose_directory);

// ---------------------------------------------------------------------------------------
// Mass properties
// ---------------------------------------------------------------------------------------

/// Mass, CoM, inertia about the CoM and about Ro, static moments in `pose`.
MassProperties mass_properties(const Jumper& jumper, const Pose& pose);

/// Mass properties with their rates for joint angles `angles_rad` moving at
/// `rates_radps` (analytic, chain rule through the joint rates).
MassState mass_state(const Jumper& jumper, const JointVector& angles_rad,
                     const JointVector& rates_radps);
/// mass_state at time t_s of a schedule.
MassState mass_state(const Jumper& jumper, const PoseSchedule& schedule, double t_s);

/// Where every segment is in a pose (for plotting, exports and tests).
struct SegmentPlacement {
  Segment segment = Segment::kTrunk;
  double mass_kg = 0.0;
  Eigen::Matrix3d R_BS = Eigen::Matrix3d::Identity();  ///< segment frame -> B
  Eigen::Vector3d p_RoJoint_B_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_RoScm_B_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_about_com_B_kgm2 = Eigen::Matrix3d::Zero();
};
std::array<SegmentPlacement, kSegmentCount> place_segments(const Jumper& jumper,
                                                           const JointVector& angles_rad);

/// Principal moments (ascending) and axes (columns, right-handed) of a symmetric tensor.
struct PrincipalAxes {
  Eigen::Vector3d moments_kgm2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< column k = axis of moments(k)
};
PrincipalAxes principal_axes(const Eigen::Matrix3d& inertia_kgm2);

/// The paper's six numbers of a tensor: Jx, Jy, Jz and the positive products Jxy, Jyz,
/// Jxz (J(0,1) = -Jxy ...).
struct InertiaComponents {
  double Jx = 0, Jy = 0, Jz = 0, Jxy = 0, Jyz = 0, Jxz = 0;
};
InertiaComponents components(const Eigen::Matrix3d& inertia_kgm2);

/// The JSON form printed by `sitfly body --json` (keys in docs/body.md).
Json to_json(const Jumper& jumper, const Pose& pose, const MassProperties& mp);
Json to_json(const MassState& ms);

}  // namespace sitfly::body
