// The equations of motion against closed-form solutions and conservation laws.
#include "simulation/dynamics.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/units.hpp"
#include "simulation/simulate.hpp"
#include "test_support.hpp"

namespace sitfly::simulation {
namespace {

using testing::constant_air;
using testing::jumper_like;
using testing::rigid_body;

std::shared_ptr<const Dynamics> make_dynamics(body::MassState mass,
                                              std::shared_ptr<const AeroModel> aero,
                                              Environment env, Mode mode = Mode::kFull6Dof) {
  return std::make_shared<const Dynamics>(MassModel(std::move(mass)), std::move(aero),
                                          std::move(env), mode);
}

// ---- Vertical fall with quadratic drag: v = v_t tanh(g t / v_t) -------------------------

TEST(VerticalFall, QuadraticDragMatchesTanhLaw) {
  const double m = 70.0, g = 9.81, rho = 1.2, cda = 0.25;
  const double vt = std::sqrt(2.0 * m * g / (rho * cda));
  Scenario sc;
  sc.dynamics = make_dynamics(rigid_body(m, Eigen::Matrix3d::Identity() * 8.0),
                              std::make_shared<QuadraticDragAero>(cda), constant_air(rho, g));
  sc.initial.altitude_m = 2000.0;
  sc.initial.theta_rad = -0.5 * kPi;
  Options opt;
  opt.step_s = 1e-3;
  opt.output_interval_s = 0.5;
  const Result r = simulate(sc, opt);
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  ASSERT_GT(r.trajectory.size(), 20U);
  for (const Sample& s : r.trajectory) {
    if (s.t_s < 0.5) {
      continue;
    }
    const double expected = vt * std::tanh(g * s.t_s / vt);
    EXPECT_LT(std::abs(s.v_Bcm_W.z() - expected) / expected, 1e-6) << "t = " << s.t_s;
  }
  // Ground event: fallen distance d(t) = (vt^2/g) ln cosh(g t / vt), inverted.
  const double t_ground = (vt / g) * std::acosh(std::exp(2000.0 * g / (vt * vt)));
  EXPECT_NEAR(r.final_time_s, t_ground, 1e-6);
  EXPECT_EQ(r.end_event, "ground");
}

TEST(VerticalFall, VacuumEventTimeIsExactForBothIntegrators) {
  // h = h0 - g t^2 / 2: RK4 and Dormand-Prince integrate a quadratic exactly, so the
  // root-found opening time must match sqrt(2 (h0 - h_open) / g) to round-off.
  for (Integrator integ : {Integrator::kRk4, Integrator::kDormandPrince}) {
    Scenario sc;
    sc.dynamics = make_dynamics(jumper_like(), nullptr, constant_air(1.2, 9.80665));
    sc.initial.altitude_m = 1000.0;
    sc.initial.theta_rad = 0.0;
    sc.open_altitude_m = 200.0;
    Options opt;
    opt.integrator = integ;
    opt.step_s = 1e-2;
    const Result r = simulate(sc, opt);
    ASSERT_EQ(r.status, Status::kOk);
    EXPECT_EQ(r.end_event, "open");
    EXPECT_NEAR(r.final_time_s, std::sqrt(2.0 * 800.0 / 9.80665), 1e-9) << name(integ);
    EXPECT_NEAR(r.events.back().altitude_m, 200.0, 1e-9);
  }
}

// ---- Conservation laws ---------------------------------------------------------------------

Scenario tumbling(Environment env, Integrator integ = Integrator::kRk4) {
  Scenario sc;
  sc.dynamics = make_dynamics(jumper_like(), nullptr, std::move(env));
  sc.initial.altitude_m = 30000.0;
  sc.initial.v_WRo_W_mps = {3.0, -2.0, 1.0};
  sc.initial.phi_rad = 0.3;
  sc.initial.theta_rad = -1.2;
  sc.initial.psi_rad = 0.7;
  sc.initial.w_WB_B_radps = {1.5, -0.7, 2.2};
  (void)integ;
  return sc;
}

TEST(Conservation, EnergyIsConservedWithoutAerodynamics) {
  for (Integrator integ : {Integrator::kRk4, Integrator::kDormandPrince}) {
    Scenario sc = tumbling(constant_air(1.2, 9.80665));
    Options opt;
    opt.integrator = integ;
    opt.step_s = 1e-3;
    opt.relative_tolerance = 1e-11;
    opt.absolute_tolerance = 1e-11;
    opt.max_time_s = 20.0;
    const Result r = simulate(sc, opt);
    ASSERT_EQ(r.status, Status::kMaxTime);
    const double e0 =
        r.trajectory.front().kinetic_energy_J + r.trajectory.front().potential_energy_J;
    double worst = 0.0;
    double ke_max = 0.0;
    for (const Sample& s : r.trajectory) {
      worst = std::max(worst, std::abs(s.kinetic_energy_J + s.potential_energy_J - e0));
      ke_max = std::max(ke_max, s.kinetic_energy_J);
    }
    // 20 s of tumbling free fall: the kinetic energy grows to ~1.4 MJ.
    EXPECT_LT(worst, 1e-9 * ke_max) << name(integ);
    // Gravity acts at the CoM: horizontal momentum is conserved.
    const Eigen::Vector3d p0 = r.trajectory.front().P_W;
    const Eigen::Vector3d p1 = r.trajectory.back().P_W;
    EXPECT_LT(std::hypot(p1.x() - p0.x(), p1.y() - p0.y()), 1e-9 * p1.norm()) << name(integ);
  }
}

TEST(Conservation, TorqueFreeRotationConservesMomentaAndEnergy) {
  Scenario sc = tumbling(constant_air(1.2, 0.0));
  Options opt;
  opt.step_s = 1e-3;
  opt.max_time_s = 30.0;
  const Result r = simulate(sc, opt);
  const Sample& a = r.trajectory.front();
  for (const Sample& s : r.trajectory) {
    EXPECT_LT((s.H_O_W - a.H_O_W).norm(), 1e-9 * a.H_O_W.norm()) << s.t_s;
    EXPECT_LT((s.P_W - a.P_W).norm(), 1e-10 * a.P_W.norm()) << s.t_s;
    EXPECT_NEAR(s.kinetic_energy_J, a.kinetic_energy_J, 1e-8 * a.kinetic_energy_J) << s.t_s;
  }
  // It really tumbles: the attitude has turned far from the start.
  EXPECT_LT(std::abs(a.state.q_WB.dot(r.trajectory.back().state.q_WB)), 0.99);
}

// Spin about principal axis k (CoM at Ro, J = diag(2, 3, 4)) with a small perturbation:
// the returned value is min over time of w_k(t)/w_k(0).
double spin_retention(int axis) {
  const Eigen::Matrix3d J = Eigen::Vector3d(2.0, 3.0, 4.0).asDiagonal();
  Scenario sc;
  sc.dynamics = make_dynamics(rigid_body(10.0, J), nullptr, constant_air(1.2, 0.0));
  sc.initial.altitude_m = 10000.0;
  sc.initial.theta_rad = 0.0;
  Eigen::Vector3d w = Eigen::Vector3d::Constant(1e-3);
  w(axis) = 2.0;
  sc.initial.w_WB_B_radps = w;
  Options opt;
  opt.step_s = 1e-3;
  opt.max_time_s = 40.0;
  opt.output_interval_s = 0.05;
  const Result r = simulate(sc, opt);
  double lowest = 1.0;
  for (const Sample& s : r.trajectory) {
    lowest = std::min(lowest, s.vel.w_WB_B(axis) / 2.0);
  }
  return lowest;
}

TEST(Conservation, IntermediateAxisSpinIsUnstableTheOthersStable) {
  EXPECT_GT(spin_retention(0), 0.999);  // minor axis: stable
  EXPECT_GT(spin_retention(2), 0.999);  // major axis: stable
  EXPECT_LT(spin_retention(1), -0.9);   // intermediate: the spin flips over
}

// ---- Quaternion and Euler output ------------------------------------------------------------

TEST(Attitude, QuaternionStaysUnitAndPitchPassesNinetyDegrees) {
  // Steady pitch rotation about the principal y axis from theta = 60 deg: exact solution
  // q(t) = q0 (x) (cos(w t / 2), sin(w t / 2) y).
  const double w = 0.8;
  Scenario sc;
  sc.dynamics = make_dynamics(rigid_body(70.0, Eigen::Vector3d(6.0, 9.0, 7.0).asDiagonal()),
                              nullptr, constant_air(1.2, 0.0));
  sc.initial.altitude_m = 5000.0;
  sc.initial.theta_rad = deg_to_rad(60.0);
  sc.initial.w_WB_B_radps = {0.0, w, 0.0};
  Options opt;
  opt.step_s = 1e-3;
  opt.max_time_s = 6.0;
  opt.output_interval_s = 0.01;
  const Result r = simulate(sc, opt);
  EXPECT_LT(r.summary.max_quaternion_norm_error, 1e-12);
  const Eigen::Quaterniond q0 = quaternion_from_euler_zyx(0.0, deg_to_rad(60.0), 0.0);
  int beyond = 0;
  for (const Sample& s : r.trajectory) {
    ASSERT_TRUE(s.euler_rad.allFinite()) << s.t_s;
    EXPECT_NEAR(s.state.q_WB.norm(), 1.0, 1e-14);
    const Eigen::Quaterniond exact =
        q0 * Eigen::Quaterniond(Eigen::AngleAxisd(w * s.t_s, Eigen::Vector3d::UnitY()));
    EXPECT_LT((s.state.q_WB.toRotationMatrix() - exact.toRotationMatrix()).norm(), 1e-10);
    // True pitch angle theta_t = 60 deg + w t. For theta_t in (90, 270) deg ZYX shows
    // theta = 180 deg - theta_t with phi = psi = 180 deg; otherwise theta = theta_t.
    const double tt = std::remainder(deg_to_rad(60.0) + w * s.t_s, 2.0 * kPi);  // (-pi, pi]
    if (std::abs(std::abs(tt) - 0.5 * kPi) < 1e-3) {
      continue;  // at the lock itself phi and psi are not defined separately
    }
    if (std::abs(tt) > 0.5 * kPi) {
      ++beyond;
      EXPECT_NEAR(s.euler_rad.y(), std::remainder(kPi - tt, 2.0 * kPi), 1e-9) << s.t_s;
      EXPECT_NEAR(std::abs(s.euler_rad.x()), kPi, 1e-9) << s.t_s;
      EXPECT_NEAR(std::abs(s.euler_rad.z()), kPi, 1e-9) << s.t_s;
    } else {
      EXPECT_NEAR(s.euler_rad.y(), tt, 1e-9) << s.t_s;
      EXPECT_NEAR(s.euler_rad.x(), 0.0, 1e-9) << s.t_s;
    }
  }
  EXPECT_GT(beyond, 100);  // the run spends ~4 s beyond +-90 deg
}

TEST(Attitude, EulerRoundTripAndGimbalLock) {
  for (double th : {-89.0, -45.0, 0.0, 30.0, 89.9}) {
    const Eigen::Vector3d e = euler_zyx_rad(quaternion_from_euler_zyx(0.4, deg_to_rad(th), -2.0));
    EXPECT_NEAR(e.x(), 0.4, 1e-9);
    EXPECT_NEAR(rad_to_deg(e.y()), th, 1e-9);
    EXPECT_NEAR(e.z(), -2.0, 1e-9);
  }
  const Eigen::Vector3d lock = euler_zyx_rad(quaternion_from_euler_zyx(0.0, -0.5 * kPi, 1.0));
  EXPECT_TRUE(lock.allFinite());
  EXPECT_NEAR(lock.y(), -0.5 * kPi, 1e-7);
}

TEST(State, VelocitiesAndMomentaRoundTrip) {
  const body::MassState m = jumper_like();
  const Velocities v{{1.0, -2.0, 40.0}, {0.3, -0.2, 0.5}};
  const State s = state_from_velocities({1, 2, -3}, Eigen::Quaterniond::Identity(), v, m);
  const Velocities back = velocities(s, m);
  EXPECT_LT((back.v_WRo_B - v.v_WRo_B).norm(), 1e-12);
  EXPECT_LT((back.w_WB_B - v.w_WB_B).norm(), 1e-12);
  EXPECT_EQ(State::from_vector(s.to_vector()).to_vector(), s.to_vector());
}

TEST(Mass, RefusesUnphysicalInertia) {
  body::MassState m = rigid_body(70.0, Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal());
  try {
    Dynamics d(MassModel(m), nullptr, constant_air(1.2, 9.8));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
  m.properties.mass_kg = 0.0;
  EXPECT_THROW(Dynamics(MassModel(m), nullptr, constant_air(1.2, 9.8)), Error);
}

}  // namespace
}  // namespace sitfly::simulation
