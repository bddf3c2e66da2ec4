// A body whose mass geometry changes in flight (limbs moving relative to the trunk):
// in free space the total linear and angular momentum are conserved while the trunk's
// attitude changes (the "falling cat": a closed limb stroke turns the trunk).
#include <cmath>

#include <gtest/gtest.h>

#include "common/units.hpp"
#include "simulation/simulate.hpp"
#include "simulation/trim.hpp"
#include "test_support.hpp"

namespace sitfly::simulation {
namespace {

// Trunk: 55 kg, inertia J1 about its CoM at c1. Limb: a 15 kg point mass circling in
// the trunk's x-y plane, r2(t) = a + rho (cos wt, sin wt, 0) - which sweeps area, so
// the trunk counter-rotates about z. All terms by hand from their definitions
// (dynamics.hpp): S, dS/dt, J_o about Ro, h_rel = m2 r2 x dr2/dt.
struct CirclingLimb {
  double m1 = 55.0, m2 = 15.0, w = 2.0, rho = 0.4;
  Eigen::Vector3d c1{-0.2, 0.0, 0.05};
  Eigen::Vector3d a{0.3, 0.25, -0.1};
  Eigen::Matrix3d J1 = Eigen::Vector3d(4.0, 5.0, 3.0).asDiagonal();

  body::MassState operator()(double t) const {
    const Eigen::Vector3d r2 = a + rho * Eigen::Vector3d(std::cos(w * t), std::sin(w * t), 0.0);
    const Eigen::Vector3d v2 = rho * w * Eigen::Vector3d(-std::sin(w * t), std::cos(w * t), 0.0);
    auto point = [](double m, const Eigen::Vector3d& r) {
      return Eigen::Matrix3d(m *
                             (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose()));
    };
    body::MassState s;
    auto& p = s.properties;
    p.mass_kg = m1 + m2;
    p.static_moments_kgm = m1 * c1 + m2 * r2;
    p.com_m = p.static_moments_kgm / p.mass_kg;
    p.inertia_about_ref_kgm2 = J1 + point(m1, c1) + point(m2, r2);
    s.static_moments_rate_kgmps = m2 * v2;
    s.relative_angular_momentum_kgm2ps = m2 * r2.cross(v2);
    return s;
  }
};

TEST(MovingLimbs, MomentaConservedWhileTheTrunkTurns) {
  const CirclingLimb limb;
  for (Integrator integ : {Integrator::kRk4, Integrator::kDormandPrince}) {
    Environment env = testing::constant_air(1.2, 0.0);  // free space: no gravity, no air
    Scenario sc;
    sc.dynamics = std::make_shared<const Dynamics>(
        MassModel(std::function<body::MassState(double)>(limb)), nullptr, env);
    sc.initial.altitude_m = 3000.0;
    sc.initial.theta_rad = 0.2;
    sc.initial.v_WRo_W_mps = {1.0, 0.5, -0.3};
    sc.initial.w_WB_B_radps = {0.05, -0.02, 0.1};
    Options opt;
    opt.integrator = integ;
    opt.step_s = 1e-3;
    opt.relative_tolerance = 1e-11;
    opt.absolute_tolerance = 1e-11;
    opt.max_time_s = 2.0 * kPi / limb.w;  // one full stroke: the limb is back where it was
    opt.output_interval_s = 0.05;
    const Result r = simulate(sc, opt);
    const Sample& a = r.trajectory.front();
    for (const Sample& s : r.trajectory) {
      EXPECT_LT((s.P_W - a.P_W).norm(), 1e-10 * a.P_W.norm()) << s.t_s;
      EXPECT_LT((s.H_O_W - a.H_O_W).norm(), 1e-9 * a.H_O_W.norm()) << s.t_s;
    }
    // The CoM moves uniformly: p_cm(t) = p_cm(0) + t P / m.
    const Sample& e = r.trajectory.back();
    auto cm = [&](const Sample& s) {
      return Eigen::Vector3d(s.state.p_WRo_W +
                             s.state.q_WB.toRotationMatrix() * limb(s.t_s).properties.com_m);
    };
    EXPECT_LT((cm(e) - cm(a) - e.t_s * a.P_W / 70.0).norm(), 1e-8);

    // Same run with the limb frozen at its start position (same initial momenta): the
    // difference in attitude after one stroke is the rotation the stroke produced.
    const body::MassState frozen = limb(0.0);
    body::MassState still = frozen;
    still.static_moments_rate_kgmps.setZero();
    still.relative_angular_momentum_kgm2ps.setZero();
    Scenario sc2 = sc;
    sc2.dynamics = std::make_shared<const Dynamics>(MassModel(still), nullptr, env);
    // Start from the same momenta: the initial velocities differ, the momenta do not.
    const State s0 = initial_state(sc);
    sc2.initial.w_WB_B_radps = velocities(s0, still).w_WB_B;
    sc2.initial.v_WRo_W_mps = s0.q_WB.toRotationMatrix() * velocities(s0, still).v_WRo_B;
    const Result r2 = simulate(sc2, opt);
    const Eigen::AngleAxisd turn(r2.final_state.q_WB.inverse() * r.final_state.q_WB);
    EXPECT_GT(rad_to_deg(turn.angle()), 5.0) << name(integ);
  }
}

}  // namespace
}  // namespace sitfly::simulation
