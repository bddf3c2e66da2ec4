// Building the 15-element jumper from stature and mass, and posing it.
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "body/body.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"

namespace sitfly::body {

namespace {

constexpr std::size_t idx(Segment s) {
  return static_cast<std::size_t>(s);
}

/// Joint angles enter each joint as elementary rotations Ra(sign * q[joint]).
struct ElementaryRotation {
  int axis;     ///< 0 = x, 1 = y, 2 = z of the parent-side joint frame
  double sign;  ///< +1 or -1 (mirror for the left side, or the joint's positive sense)
  Joint joint;
};

/// Up to three elementary rotations per joint, applied left to right (intrinsic).
struct JointModel {
  std::array<ElementaryRotation, 3> rotations{};
  int count = 0;
};

Joint side_joint(Joint right_joint, bool left) {
  return left ? static_cast<Joint>(static_cast<int>(right_joint) + kJointsPerSide) : right_joint;
}

/// The joint of each segment (see the header for axes and senses).
JointModel joint_model(Segment s) {
  JointModel m;
  auto add = [&m](int axis, double sign, Joint j) { m.rotations[m.count++] = {axis, sign, j}; };
  const int i = static_cast<int>(s);
  // Paired segments alternate right, left from kRightUpperArm to kLeftFoot.
  const int first = static_cast<int>(Segment::kRightUpperArm);
  const bool left = i >= first && i < static_cast<int>(Segment::kRig) && (i - first) % 2 == 1;
  const double mirror = left ? -1.0 : 1.0;
  switch (s) {
    case Segment::kHead:
      add(1, -1.0, Joint::kNeckFlexion);  // flexion tips the head (along -x) toward -z
      break;
    case Segment::kRightUpperArm:
    case Segment::kLeftUpperArm:  // Rz(s a) Ry(f) Rx(s r)
      add(2, mirror, side_joint(Joint::kRightShoulderAbduction, left));
      add(1, 1.0, side_joint(Joint::kRightShoulderFlexion, left));
      add(0, mirror, side_joint(Joint::kRightShoulderRotation, left));
      break;
    case Segment::kRightForearm:
    case Segment::kLeftForearm:  // Ry(e): forearm (along +x) toward -z
      add(1, 1.0, side_joint(Joint::kRightElbowFlexion, left));
      break;
    case Segment::kRightThigh:
    case Segment::kLeftThigh:
      add(2, mirror, side_joint(Joint::kRightHipAbduction, left));
      add(1, 1.0, side_joint(Joint::kRightHipFlexion, left));
      add(0, mirror, side_joint(Joint::kRightHipRotation, left));
      break;
    case Segment::kRightShank:
    case Segment::kLeftShank:  // Ry(-k): shank toward +z (heel to buttock)
      add(1, -1.0, side_joint(Joint::kRightKneeFlexion, left));
      break;
    case Segment::kRightFoot:
    case Segment::kLeftFoot:  // Ry(-p): foot (along -z) toward +x (toes pointed)
      add(1, -1.0, side_joint(Joint::kRightAnklePlantarflexion, left));
      break;
    default:  // trunk, hands (rigid wrist), rig
      break;
  }
  return m;
}

Eigen::Matrix3d hat(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  // Skew part of m (exactly skew for Rdot R^T up to rounding).
  return Eigen::Vector3d(0.5 * (m(2, 1) - m(1, 2)), 0.5 * (m(0, 2) - m(2, 0)),
                         0.5 * (m(1, 0) - m(0, 1)));
}

Eigen::Matrix3d elementary(int axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

/// One segment, posed, with the time derivatives of its pose (all in B).
struct Kinematics {
  Eigen::Matrix3d R_BS = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R_BS_dot = Eigen::Matrix3d::Zero();
  Eigen::Vector3d p_joint = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_joint_dot = Eigen::Vector3d::Zero();
};

/// R of a joint and its time derivative (product rule over the elementary rotations;
/// d/dt Ra(theta) = Ra(theta) hat(e_a) theta_dot).
void joint_rotation(const JointModel& jm, const JointVector& q, const JointVector& qdot,
                    Eigen::Matrix3d& R, Eigen::Matrix3d& R_dot) {
  std::array<Eigen::Matrix3d, 3> Rk;
  std::array<Eigen::Matrix3d, 3> Rk_dot;
  for (int k = 0; k < jm.count; ++k) {
    const auto& e = jm.rotations[k];
    const int j = static_cast<int>(e.joint);
    Rk[k] = elementary(e.axis, e.sign * q(j));
    Rk_dot[k] = Rk[k] * hat(Eigen::Vector3d::Unit(e.axis)) * (e.sign * qdot(j));
  }
  R.setIdentity();
  R_dot.setZero();
  for (int k = 0; k < jm.count; ++k) {
    R_dot = R_dot * Rk[k] + R * Rk_dot[k];
    R = R * Rk[k];
  }
}

std::array<Kinematics, kSegmentCount> pose_chain(const Jumper& jumper, const JointVector& q,
                                                 const JointVector& qdot) {
  std::array<Kinematics, kSegmentCount> k{};
  // The trunk is B itself; every parent is listed before its children in Segment, except
  // the head, whose parent (the trunk) is constant.
  for (int i = 0; i < kSegmentCount; ++i) {
    const auto s = static_cast<Segment>(i);
    if (s == Segment::kTrunk) {
      continue;
    }
    const auto& seg = jumper[s];
    const Kinematics& parent = k[idx(seg.parent)];
    Eigen::Matrix3d R_j;
    Eigen::Matrix3d R_j_dot;
    joint_rotation(joint_model(s), q, qdot, R_j, R_j_dot);
    Kinematics& c = k[idx(s)];
    c.R_BS = parent.R_BS * R_j;
    c.R_BS_dot = parent.R_BS_dot * R_j + parent.R_BS * R_j_dot;
    c.p_joint = parent.p_joint + parent.R_BS * seg.p_parent_joint_m;
    c.p_joint_dot = parent.p_joint_dot + parent.R_BS_dot * seg.p_parent_joint_m;
  }
  return k;
}

/// m (|p|^2 1 - p p^T): the point-mass tensor of the parallel-axis theorem.
Eigen::Matrix3d point_mass_tensor(double m, const Eigen::Vector3d& p) {
  return m * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
}

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw Error(
        fmt::format("jumper: {} must be a positive number, got {}", what, format_double(value)));
  }
}

}  // namespace

Jumper make_jumper(double total_mass_kg, double stature_m, const Jumper::Options& options) {
  require_positive(total_mass_kg, "mass");
  require_positive(stature_m, "stature");
  if (!(options.rig_mass_kg >= 0.0) || !(options.rig_mass_kg < total_mass_kg)) {
    throw Error(fmt::format("jumper: rig mass {} kg must be >= 0 and below the total mass {} kg",
                            format_double(options.rig_mass_kg), format_double(total_mass_kg)));
  }
  Jumper j;
  j.total_mass_kg = total_mass_kg;
  j.stature_m = stature_m;
  j.body_mass_kg = total_mass_kg - options.rig_mass_kg;
  j.options = options;
  const Proportions& pr = options.proportions;
  j.table =
      options.table == TableSource::kPaper ? paper_segment_table(pr) : de_leva_segment_table();
  const double H = stature_m;
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();

  // Reference length of a segment kind: the table's own, or else the chain's.
  auto length_m = [&](SegmentKind kind, double chain_fraction) {
    const double f = j.table[kind].length_fraction;
    return (f > 0.0 ? f : chain_fraction) * H;
  };
  auto com_fraction = [&](SegmentKind kind) { return j.table[kind].com_fraction; };
  // One segment: mass from the table, CoM `p_joint_com_m` from its joint (in S), own
  // inertia m k^2 with k = radius-of-gyration fraction x reference length.
  auto set = [&](Segment s, SegmentKind kind, Segment parent, const Eigen::Vector3d& joint_m,
                 double reference_length_m, const Eigen::Vector3d& p_joint_com_m) {
    const SegmentParameters& p = j.table[kind];
    auto& d = j.segments[idx(s)];
    d.segment = s;
    d.parent = parent;
    d.mass_kg = p.mass_fraction * j.body_mass_kg;
    d.p_parent_joint_m = joint_m;
    d.p_joint_com_m = p_joint_com_m;
    const Eigen::Vector3d k_m = p.radius_of_gyration_fraction * reference_length_m;
    d.inertia_about_com_kgm2 = (d.mass_kg * k_m.cwiseProduct(k_m)).asDiagonal();
  };

  // Trunk (joint = Ro): CoM com_fraction L below its top at shoulder level.
  const double L_trunk = length_m(SegmentKind::kTrunk, pr.trunk);
  set(Segment::kTrunk, SegmentKind::kTrunk, Segment::kTrunk, Eigen::Vector3d::Zero(), L_trunk,
      -(1.0 - com_fraction(SegmentKind::kTrunk)) * L_trunk * ex);
  // Head: joint at the neck (shoulder level, midline), vertex head_neck H above it, CoM
  // com_fraction L below the vertex.
  const double L_head = length_m(SegmentKind::kHead, pr.head_neck);
  set(Segment::kHead, SegmentKind::kHead, Segment::kTrunk, -pr.trunk * H * ex, L_head,
      (-pr.head_neck * H + com_fraction(SegmentKind::kHead) * L_head) * ex);
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? 1.0 : -1.0;
    auto seg = [side](Segment right) {
      return static_cast<Segment>(static_cast<int>(right) + side);
    };
    // A limb segment: CoM com_fraction L down its axis (+x of S) from its joint.
    auto limb = [&](Segment right, SegmentKind kind, Segment parent, const Eigen::Vector3d& joint,
                    double chain_fraction) {
      const double L = length_m(kind, chain_fraction);
      set(seg(right), kind, parent, joint, L, com_fraction(kind) * L * ex);
    };
    const Eigen::Vector3d shoulder(-pr.trunk * H, y * pr.shoulder_half_width * H,
                                   pr.shoulder_depth * H);
    limb(Segment::kRightUpperArm, SegmentKind::kUpperArm, Segment::kTrunk, shoulder, pr.upper_arm);
    limb(Segment::kRightForearm, SegmentKind::kForearm, seg(Segment::kRightUpperArm),
         pr.upper_arm * H * ex, pr.forearm);
    limb(Segment::kRightHand, SegmentKind::kHand, seg(Segment::kRightForearm), pr.forearm * H * ex,
         pr.hand);
    const Eigen::Vector3d hip(0.0, y * pr.hip_half_width * H, 0.0);
    limb(Segment::kRightThigh, SegmentKind::kThigh, Segment::kTrunk, hip, pr.thigh);
    limb(Segment::kRightShank, SegmentKind::kShank, seg(Segment::kRightThigh), pr.thigh * H * ex,
         pr.shank);
    // Foot: heel-to-toe axis (-z of S) at half the ankle height, heel behind the ankle,
    // CoM com_fraction L forward of the heel.
    const double L_foot = length_m(SegmentKind::kFoot, pr.foot);
    const Eigen::Vector3d p_ankle_heel =
        0.5 * pr.ankle_height * H * ex + pr.heel_behind_ankle * H * ez;
    set(seg(Segment::kRightFoot), SegmentKind::kFoot, seg(Segment::kRightShank), pr.shank * H * ex,
        L_foot, p_ankle_heel - com_fraction(SegmentKind::kFoot) * L_foot * ez);
  }
  // Rig: a uniform box fixed to the trunk (its joint is Ro).
  {
    auto& d = j.segments[idx(Segment::kRig)];
    d.segment = Segment::kRig;
    d.parent = Segment::kTrunk;
    d.mass_kg = options.rig_mass_kg;
    d.p_parent_joint_m.setZero();
    d.p_joint_com_m = options.rig_position_per_stature * H;
    const Eigen::Vector3d e = options.rig_size_per_stature * H;
    // Uniform box: I_x = m (ly^2 + lz^2)/12, cyclic.
    d.inertia_about_com_kgm2 =
        (d.mass_kg / 12.0 *
         Eigen::Vector3d(e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(),
                         e.x() * e.x() + e.y() * e.y()))
            .asDiagonal();
  }
  return j;
}

std::array<SegmentPlacement, kSegmentCount> place_segments(const Jumper& jumper,
                                                           const JointVector& angles_rad) {
  const auto k = pose_chain(jumper, angles_rad, JointVector::Zero());
  std::array<SegmentPlacement, kSegmentCount> out{};
  for (int i = 0; i < kSegmentCount; ++i) {
    const auto& seg = jumper.segments[i];
    auto& o = out[i];
    o.segment = seg.segment;
    o.mass_kg = seg.mass_kg;
    o.R_BS = k[i].R_BS;
    o.p_RoJoint_B_m = k[i].p_joint;
    o.p_RoScm_B_m = k[i].p_joint + k[i].R_BS * seg.p_joint_com_m;
    o.inertia_about_com_B_kgm2 = k[i].R_BS * seg.inertia_about_com_kgm2 * k[i].R_BS.transpose();
  }
  return out;
}

MassState mass_state(const Jumper& jumper, const JointVector& angles_rad,
                     const JointVector& rates_radps) {
  const auto k = pose_chain(jumper, angles_rad, rates_radps);
  MassState ms;
  MassProperties& mp = ms.properties;
  for (int i = 0; i < kSegmentCount; ++i) {
    const auto& seg = jumper.segments[i];
    const auto& ki = k[i];
    const double m = seg.mass_kg;
    const Eigen::Vector3d p = ki.p_joint + ki.R_BS * seg.p_joint_com_m;
    const Eigen::Vector3d v = ki.p_joint_dot + ki.R_BS_dot * seg.p_joint_com_m;
    const Eigen::Matrix3d I = ki.R_BS * seg.inertia_about_com_kgm2 * ki.R_BS.transpose();
    const Eigen::Matrix3d I_dot = ki.R_BS_dot * seg.inertia_about_com_kgm2 * ki.R_BS.transpose() +
                                  ki.R_BS * seg.inertia_about_com_kgm2 * ki.R_BS_dot.transpose();
    const Eigen::Vector3d w = vee(ki.R_BS_dot * ki.R_BS.transpose());  // w_BS_B
    mp.mass_kg += m;
    mp.static_moments_kgm += m * p;  // paper eq. 2
    // Parallel-axis theorem (paper eqs. 3-4; Goldstein 3rd ed. sec. 5.3); its rate by the
    // product rule.
    mp.inertia_about_ref_kgm2 += I + point_mass_tensor(m, p);
    ms.static_moments_rate_kgmps += m * v;
    ms.inertia_about_ref_rate_kgm2ps += I_dot + m * (2.0 * p.dot(v) * Eigen::Matrix3d::Identity() -
                                                     v * p.transpose() - p * v.transpose());
    // Relative angular momentum about Ro: moment of the CoM momentum plus spin, m p x v +
    // I w, summed over the rigid segments (Goldstein 3rd ed. secs. 1.2 and 5.1).
    ms.relative_angular_momentum_kgm2ps += m * p.cross(v) + I * w;
  }
  mp.com_m = mp.static_moments_kgm / mp.mass_kg;
  mp.inertia_about_com_kgm2 = mp.inertia_about_ref_kgm2 - point_mass_tensor(mp.mass_kg, mp.com_m);
  return ms;
}

MassProperties mass_properties(const Jumper& jumper, const Pose& pose) {
  return mass_state(jumper, pose.angles_rad, JointVector::Zero()).properties;
}

MassState mass_state(const Jumper& jumper, const PoseSchedule& schedule, double t_s) {
  return mass_state(jumper, schedule.angles_rad(t_s), schedule.rates_radps(t_s));
}

PrincipalAxes principal_axes(const Eigen::Matrix3d& inertia_kgm2) {
  const Eigen::Matrix3d sym = 0.5 * (inertia_kgm2 + inertia_kgm2.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(sym);
  PrincipalAxes out;
  out.moments_kgm2 = eig.eigenvalues();
  out.axes = eig.eigenvectors();
  // Deterministic signs: the largest component of the first two axes is positive; the
  // third completes a right-handed set.
  for (int c = 0; c < 2; ++c) {
    Eigen::Index r = 0;
    out.axes.col(c).cwiseAbs().maxCoeff(&r);
    if (out.axes(r, c) < 0.0) {
      out.axes.col(c) = -out.axes.col(c);
    }
  }
  out.axes.col(2) = out.axes.col(0).cross(out.axes.col(1));
  return out;
}

InertiaComponents components(const Eigen::Matrix3d& J) {
  InertiaComponents c;
  c.Jx = J(0, 0);
  c.Jy = J(1, 1);
  c.Jz = J(2, 2);
  c.Jxy = -J(0, 1);
  c.Jyz = -J(1, 2);
  c.Jxz = -J(0, 2);
  return c;
}

}  // namespace sitfly::body
