// Moving limbs: the analytic rates of mass_state against finite differences, and pose
// schedules.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "body/body.hpp"
#include "common/units.hpp"

namespace sitfly::body {
namespace {

const std::filesystem::path kPoseDir = std::filesystem::path(SITFLY_SOURCE_DIR) / "data/poses";

Jumper::Options with_table(TableSource table) {
  Jumper::Options o;
  o.table = table;
  return o;
}

/// Uniform in [-1, 1) from the raw 64-bit draws (portable, unlike std:: distributions).
double uniform_pm1(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2.0 - 1.0;
}

/// A moving configuration q(t) = q0 + t qdot.
struct Motion {
  JointVector q0;
  JointVector qdot;
  JointVector at(double t) const { return q0 + t * qdot; }
};

Motion random_motion(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Motion m;
  for (int i = 0; i < kJointCount; ++i) {
    m.q0(i) = 1.4 * uniform_pm1(rng);
    m.qdot(i) = 3.0 * uniform_pm1(rng);
  }
  return m;
}

TEST(BodyMassStateRates, AgreeWithCentralDifferences) {
  const double h = 1e-6;
  for (const auto table : {TableSource::kPaper, TableSource::kDeLeva}) {
    const Jumper j = make_jumper(70.0, 1.7, with_table(table));
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Motion m = random_motion(seed);
      const MassState ms = mass_state(j, m.q0, m.qdot);
      const MassProperties plus = mass_state(j, m.at(h), JointVector::Zero()).properties;
      const MassProperties minus = mass_state(j, m.at(-h), JointVector::Zero()).properties;
      const Eigen::Matrix3d dJ_fd =
          (plus.inertia_about_ref_kgm2 - minus.inertia_about_ref_kgm2) / (2 * h);
      const Eigen::Vector3d dS_fd = (plus.static_moments_kgm - minus.static_moments_kgm) / (2 * h);
      // Central differences: error ~ h^2 |d3/dt3| ~ 1e-12 plus rounding ~ 1e-16/h ~ 1e-10.
      EXPECT_NEAR((ms.inertia_about_ref_rate_kgm2ps - dJ_fd).norm(), 0.0, 1e-7) << seed;
      EXPECT_NEAR((ms.static_moments_rate_kgmps - dS_fd).norm(), 0.0, 1e-7) << seed;
      EXPECT_GT(ms.inertia_about_ref_rate_kgm2ps.norm(), 0.1);  // the test is not vacuous
    }
  }
}

TEST(BodyMassStateRates, RelativeAngularMomentumFromFiniteDifferences) {
  // h_rel = sum m_i p_i x v_i + I_i w_i, with v_i and w_i (hat(w) = Rdot R^T)
  // differenced from the placements.
  const double h = 1e-6;
  const Jumper j = make_jumper(70.0, 1.7);
  for (std::uint64_t seed = 11; seed <= 14; ++seed) {
    const Motion m = random_motion(seed);
    const auto now = place_segments(j, m.q0);
    const auto plus = place_segments(j, m.at(h));
    const auto minus = place_segments(j, m.at(-h));
    Eigen::Vector3d h_fd = Eigen::Vector3d::Zero();
    for (int i = 0; i < kSegmentCount; ++i) {
      const Eigen::Vector3d v = (plus[i].p_RoScm_B_m - minus[i].p_RoScm_B_m) / (2 * h);
      const Eigen::Matrix3d W = (plus[i].R_BS - minus[i].R_BS) / (2 * h) * now[i].R_BS.transpose();
      const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
      EXPECT_NEAR((W + W.transpose()).norm(), 0.0, 1e-7);  // skew
      h_fd += now[i].mass_kg * now[i].p_RoScm_B_m.cross(v) + now[i].inertia_about_com_B_kgm2 * w;
    }
    const MassState ms = mass_state(j, m.q0, m.qdot);
    EXPECT_NEAR((ms.relative_angular_momentum_kgm2ps - h_fd).norm(), 0.0, 1e-7) << seed;
    EXPECT_GT(ms.relative_angular_momentum_kgm2ps.norm(), 0.1);
  }
}

TEST(BodyMassStateRates, RigidPoseHasNoRates) {
  const Jumper j = make_jumper(70.0, 1.7);
  const MassState ms =
      mass_state(j, find_pose("sitfly-a", kPoseDir).angles_rad, JointVector::Zero());
  EXPECT_EQ(ms.inertia_about_ref_rate_kgm2ps.norm(), 0.0);
  EXPECT_EQ(ms.static_moments_rate_kgmps.norm(), 0.0);
  EXPECT_EQ(ms.relative_angular_momentum_kgm2ps.norm(), 0.0);
}

TEST(BodyMassStateRates, HandComputedSwingingThigh) {
  // Only the right thigh has mass m, a point at distance d down the thigh from the hip
  // at (0, y_h, 0). Hip flexion q at rate r: p = (d cos q, y_h, -d sin q),
  // v = r (-d sin q, 0, -d cos q), h = m p x v: h_y = m r d^2 (the thigh swings about
  // +y_B), h_x = m y_h (-d cos q) r, h_z = -m y_h (-d sin q) r.
  Jumper j = make_jumper(70.0, 1.7);
  for (auto& s : j.segments) {
    s.mass_kg = 0.0;
    s.inertia_about_com_kgm2.setZero();
  }
  auto& thigh = j.segments[static_cast<int>(Segment::kRightThigh)];
  const double m = 5.0, d = 0.2, yh = 0.1, q = 0.3, r = 2.0;
  thigh.mass_kg = m;
  thigh.p_parent_joint_m = Eigen::Vector3d(0.0, yh, 0.0);
  thigh.p_joint_com_m = Eigen::Vector3d(d, 0.0, 0.0);
  JointVector angles = JointVector::Zero();
  JointVector rates = JointVector::Zero();
  angles(static_cast<int>(Joint::kRightHipFlexion)) = q;
  rates(static_cast<int>(Joint::kRightHipFlexion)) = r;
  const MassState ms = mass_state(j, angles, rates);
  const Eigen::Vector3d h = ms.relative_angular_momentum_kgm2ps;
  EXPECT_NEAR(h.y(), m * r * d * d, 1e-14);
  EXPECT_NEAR(h.x(), -m * yh * d * std::cos(q) * r, 1e-14);
  EXPECT_NEAR(h.z(), m * yh * d * std::sin(q) * r, 1e-14);
  EXPECT_NEAR((ms.static_moments_rate_kgmps -
               m * r * Eigen::Vector3d(-d * std::sin(q), 0.0, -d * std::cos(q)))
                  .norm(),
              0.0, 1e-14);
}

PoseSchedule two_pose_schedule(PoseSchedule::Interpolation interp) {
  PoseSchedule s;
  s.interpolation = interp;
  s.keyframes.push_back({1.0, find_pose("sitfly-a", kPoseDir)});
  s.keyframes.push_back({3.0, find_pose("belly-to-earth", kPoseDir)});
  s.keyframes.push_back({4.0, find_pose("sitfly-b", kPoseDir)});
  return s;
}

TEST(BodyPoseSchedule, LinearInterpolationAndHolds) {
  const PoseSchedule s = two_pose_schedule(PoseSchedule::Interpolation::kLinear);
  const JointVector a = s.keyframes[0].pose.angles_rad;
  const JointVector b = s.keyframes[1].pose.angles_rad;
  EXPECT_EQ(s.angles_rad(0.0), a);  // before the first keyframe: hold
  EXPECT_EQ(s.rates_radps(0.0), JointVector::Zero());
  EXPECT_NEAR((s.angles_rad(2.0) - 0.5 * (a + b)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.rates_radps(2.0) - (b - a) / 2.0).norm(), 0.0, 1e-15);
  EXPECT_EQ(s.angles_rad(9.0), s.keyframes[2].pose.angles_rad);  // after the last: hold
  EXPECT_EQ(s.rates_radps(9.0), JointVector::Zero());
  // At a knot the rate is the right-sided one.
  EXPECT_NEAR((s.rates_radps(3.0) - (s.keyframes[2].pose.angles_rad - b)).norm(), 0.0, 1e-15);
}

TEST(BodyPoseSchedule, MassStateRatesAlongScheduleMatchDifferences) {
  const Jumper j = make_jumper(70.0, 1.7);
  const double h = 1e-6;
  for (const auto interp :
       {PoseSchedule::Interpolation::kLinear, PoseSchedule::Interpolation::kSmoothstep}) {
    const PoseSchedule s = two_pose_schedule(interp);
    for (double t : {1.3, 2.2, 3.5}) {
      const MassState ms = mass_state(j, s, t);
      const auto props = [&](double tt) {
        return mass_state(j, s.angles_rad(tt), JointVector::Zero()).properties;
      };
      const Eigen::Vector3d dS =
          (props(t + h).static_moments_kgm - props(t - h).static_moments_kgm) / (2 * h);
      const Eigen::Matrix3d dJ =
          (props(t + h).inertia_about_ref_kgm2 - props(t - h).inertia_about_ref_kgm2) / (2 * h);
      EXPECT_NEAR((ms.static_moments_rate_kgmps - dS).norm(), 0.0, 1e-7) << t;
      EXPECT_NEAR((ms.inertia_about_ref_rate_kgm2ps - dJ).norm(), 0.0, 1e-7) << t;
    }
    if (interp == PoseSchedule::Interpolation::kSmoothstep) {
      EXPECT_NEAR(s.rates_radps(1.0).norm(), 0.0, 1e-15);  // zero rate at keyframes
      EXPECT_NEAR(s.rates_radps(3.0).norm(), 0.0, 1e-15);
    }
  }
}

}  // namespace
}  // namespace sitfly::body
