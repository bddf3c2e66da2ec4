// The equations of motion against independent formulations of the same physics:
//  - a torque-free rigid body with its centre of mass off the body origin Ro and
//    products of inertia, against Euler's equations about the centre of mass
//    (J_c dw/dt = -w x J_c w, dq/dt = 1/2 q (x) (0, w); Goldstein 3rd ed. eq. 5.39);
//  - limbs moving on a free body, against a direct integration of its point masses: the
//    angular momentum about the system's CoM is constant in inertial space, so the
//    trunk's rate is w = J_c(t)^-1 (R^T H_c - sum m_i (r_i - c) x (dr_i/dt - dc/dt))
//    (Greenwood, "Principles of Dynamics", 2nd ed., sec. 7.2), integrated directly.
// Both references are integrated here by a plain RK4 at a tenth of the simulator's step,
// and both are blind to the simulator's momentum-about-Ro bookkeeping, which is what
// they check: the inertia about the CoM in the velocity recovery and the relative
// angular momentum h_rel of moving limbs (with its sign).
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "common/units.hpp"
#include "simulation/simulate.hpp"
#include "test_support.hpp"

namespace sitfly::simulation {
namespace {

using testing::constant_air;
using testing::rigid_body;

// Attitude and body rate, the reference's state: q (w, x, y, z) and w_B.
using Attitude = Eigen::Matrix<double, 7, 1>;

Attitude pack(const Eigen::Quaterniond& q, const Eigen::Vector3d& w) {
  Attitude a;
  a << q.w(), q.x(), q.y(), q.z(), w;
  return a;
}

// Classical RK4 of dy/dt = f(t, y) from t0 to t1 in n steps; the quaternion is
// renormalised after each step as the simulator does.
Attitude rk4(const std::function<Attitude(double, const Attitude&)>& f, Attitude y, double t0,
             double t1, int n) {
  const double h = (t1 - t0) / n;
  for (int i = 0; i < n; ++i) {
    const double t = t0 + i * h;
    const Attitude k1 = f(t, y);
    const Attitude k2 = f(t + 0.5 * h, y + 0.5 * h * k1);
    const Attitude k3 = f(t + 0.5 * h, y + 0.5 * h * k2);
    const Attitude k4 = f(t + h, y + h * k3);
    y += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    y.head<4>().normalize();
  }
  return y;
}

Eigen::Vector4d quaternion_rate(const Attitude& y, const Eigen::Vector3d& w) {
  const Eigen::Vector3d qv = y.segment<3>(1);
  Eigen::Vector4d d;
  d << -0.5 * qv.dot(w), 0.5 * (y(0) * w + qv.cross(w));
  return d;
}

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a.normalized().inverse() * b.normalized()).angle();
}

TEST(RigidBodyReference, TorqueFreeBodyWithOffsetComFollowsEulersEquationsAboutTheCom) {
  Eigen::Matrix3d J_c;  // products of inertia in every pair
  J_c << 6.0, -0.4, -0.9, -0.4, 9.5, -0.3, -0.9, -0.3, 7.0;
  const Eigen::Vector3d com(-0.35, 0.12, 0.2);  // well off Ro
  const body::MassState mass = rigid_body(70.0, J_c, com);
  Scenario sc;
  sc.dynamics = std::make_shared<const Dynamics>(MassModel(mass), nullptr, constant_air(1.2, 0.0));
  sc.initial.altitude_m = 5000.0;
  sc.initial.v_WRo_W_mps = {2.0, -1.0, 0.5};
  sc.initial.phi_rad = 0.4;
  sc.initial.theta_rad = -0.9;
  sc.initial.psi_rad = 1.1;
  sc.initial.w_WB_B_radps = {0.9, -1.3, 1.7};
  Options opt;
  opt.step_s = 1e-3;
  opt.max_time_s = 10.0;
  opt.record_trajectory = false;
  const Result r = simulate(sc, opt);
  ASSERT_EQ(r.status, Status::kMaxTime) << r.message;
  ASSERT_NEAR(r.final_time_s, 10.0, 1e-12);

  const Eigen::Matrix3d J_inv = J_c.inverse();
  const auto euler = [&](double /*t*/, const Attitude& y) {
    const Eigen::Vector3d w = y.tail<3>();
    Attitude d;
    d << quaternion_rate(y, w), J_inv * (-w.cross(J_c * w));
    return d;
  };
  const Eigen::Quaterniond q0 = quaternion_from_euler_zyx(0.4, -0.9, 1.1);
  const Attitude ref = rk4(euler, pack(q0, sc.initial.w_WB_B_radps), 0.0, 10.0, 100000);

  const Velocities v = velocities(r.final_state, mass);
  EXPECT_LT((v.w_WB_B - ref.tail<3>()).norm(), 1e-9) << v.w_WB_B.transpose();
  const Eigen::Quaterniond q_ref(ref(0), ref(1), ref(2), ref(3));
  EXPECT_LT(angle_between(r.final_state.q_WB, q_ref), 1e-9);
  // It tumbles: far from the start and from a plain spin.
  EXPECT_GT(angle_between(q0, q_ref), 0.5);
}

// Trunk: a rigid body of 50 kg (inertia J1 about its CoM c1). Limbs: two point masses
// moving in B on prescribed paths (one circling, one swinging), so that the limbs'
// relative angular momentum is large and not along one axis.
struct PointMassBody {
  double m1 = 50.0;
  Eigen::Vector3d c1{-0.15, 0.02, 0.04};
  Eigen::Matrix3d J1 = Eigen::Vector3d(3.5, 5.0, 2.5).asDiagonal();
  double m2 = 12.0, m3 = 8.0;
  double w2 = 2.5, w3 = 1.7;

  void limbs(double t, Eigen::Vector3d* r2, Eigen::Vector3d* v2, Eigen::Vector3d* r3,
             Eigen::Vector3d* v3) const {
    *r2 = Eigen::Vector3d(0.3, 0.25, -0.1) +
          0.35 * Eigen::Vector3d(std::cos(w2 * t), std::sin(w2 * t), 0.2 * std::sin(w2 * t));
    *v2 = 0.35 * w2 * Eigen::Vector3d(-std::sin(w2 * t), std::cos(w2 * t), 0.2 * std::cos(w2 * t));
    *r3 = Eigen::Vector3d(-0.5, -0.2, 0.1) +
          0.3 * Eigen::Vector3d(0.0, std::sin(w3 * t), std::cos(w3 * t) - 1.0);
    *v3 = 0.3 * w3 * Eigen::Vector3d(0.0, std::cos(w3 * t), -std::sin(w3 * t));
  }
  static Eigen::Matrix3d point(double m, const Eigen::Vector3d& r) {
    return m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  double mass() const { return m1 + m2 + m3; }

  // The simulator's view, from the definitions of dynamics.hpp (about Ro).
  body::MassState mass_state(double t) const {
    Eigen::Vector3d r2, v2, r3, v3;
    limbs(t, &r2, &v2, &r3, &v3);
    body::MassState s;
    auto& p = s.properties;
    p.mass_kg = mass();
    p.static_moments_kgm = m1 * c1 + m2 * r2 + m3 * r3;
    p.com_m = p.static_moments_kgm / p.mass_kg;
    p.inertia_about_ref_kgm2 = J1 + point(m1, c1) + point(m2, r2) + point(m3, r3);
    s.static_moments_rate_kgmps = m2 * v2 + m3 * v3;
    s.relative_angular_momentum_kgm2ps = m2 * r2.cross(v2) + m3 * r3.cross(v3);
    return s;
  }

  // The reference's view, about the moving CoM c: J_c and sum m_i (r_i - c) x (v_i - dc/dt).
  void about_com(double t, Eigen::Matrix3d* J_c, Eigen::Vector3d* h_c) const {
    Eigen::Vector3d r2, v2, r3, v3;
    limbs(t, &r2, &v2, &r3, &v3);
    const Eigen::Vector3d c = (m1 * c1 + m2 * r2 + m3 * r3) / mass();
    const Eigen::Vector3d c_dot = (m2 * v2 + m3 * v3) / mass();
    *J_c = J1 + point(m1, c1 - c) + point(m2, r2 - c) + point(m3, r3 - c);
    *h_c = m1 * (c1 - c).cross(-c_dot) + m2 * (r2 - c).cross(v2 - c_dot) +
           m3 * (r3 - c).cross(v3 - c_dot);
  }
};

TEST(RigidBodyReference, MovingLimbsOnAFreeBodyFollowTheDirectPointMassIntegration) {
  const PointMassBody body;
  for (Integrator integ : {Integrator::kRk4, Integrator::kDormandPrince}) {
    Scenario sc;
    sc.dynamics =
        std::make_shared<const Dynamics>(MassModel(std::function<body::MassState(double)>(
                                             [&body](double t) { return body.mass_state(t); })),
                                         nullptr, constant_air(1.2, 0.0));
    sc.initial.altitude_m = 5000.0;
    sc.initial.v_WRo_W_mps = {1.0, 0.5, -0.3};
    sc.initial.phi_rad = -0.3;
    sc.initial.theta_rad = 0.5;
    sc.initial.psi_rad = 2.0;
    sc.initial.w_WB_B_radps = {0.2, -0.1, 0.3};
    Options opt;
    opt.integrator = integ;
    opt.step_s = 1e-3;
    opt.relative_tolerance = 1e-12;
    opt.absolute_tolerance = 1e-12;
    opt.max_time_s = 6.0;
    opt.record_trajectory = false;
    const Result r = simulate(sc, opt);
    ASSERT_EQ(r.status, Status::kMaxTime) << r.message;

    // Reference: H_c (inertial, about the system CoM) from the initial rates, then
    // w = J_c^-1 (R^T H_c - h_c), R integrated from w.
    const Eigen::Quaterniond q0 = quaternion_from_euler_zyx(-0.3, 0.5, 2.0);
    Eigen::Matrix3d J_c;
    Eigen::Vector3d h_c;
    body.about_com(0.0, &J_c, &h_c);
    const Eigen::Vector3d H_c_W = q0.toRotationMatrix() * (J_c * sc.initial.w_WB_B_radps + h_c);
    const auto rate = [&](double t, const Eigen::Vector4d& qv) {
      Eigen::Matrix3d J;
      Eigen::Vector3d h;
      body.about_com(t, &J, &h);
      const Eigen::Quaterniond q(qv(0), qv(1), qv(2), qv(3));
      return Eigen::Vector3d(J.inverse() *
                             (q.normalized().toRotationMatrix().transpose() * H_c_W - h));
    };
    const auto f = [&](double t, const Attitude& y) {
      const Eigen::Vector3d w = rate(t, y.head<4>());
      Attitude d;
      d << quaternion_rate(y, w), Eigen::Vector3d::Zero();
      return d;
    };
    Attitude ref = rk4(f, pack(q0, Eigen::Vector3d::Zero()), 0.0, 6.0, 60000);
    const Eigen::Quaterniond q_ref(ref(0), ref(1), ref(2), ref(3));
    const Eigen::Vector3d w_ref = rate(6.0, ref.head<4>());

    const Velocities v = velocities(r.final_state, body.mass_state(r.final_time_s));
    EXPECT_LT(angle_between(r.final_state.q_WB, q_ref), 1e-8) << name(integ);
    EXPECT_LT((v.w_WB_B - w_ref).norm(), 1e-8) << name(integ);
    // The trunk really turns.
    EXPECT_GT(angle_between(q0, q_ref), 0.3);
  }
}

}  // namespace
}  // namespace sitfly::simulation
