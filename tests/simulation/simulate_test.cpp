// The flight driver: outputs, modes, divergence reporting, wind drift, errors.
#include "simulation/simulate.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/units.hpp"
#include "simulation/output.hpp"
#include "test_support.hpp"

namespace sitfly::simulation {
namespace {

using testing::constant_air;
using testing::jumper_like;
using testing::rigid_body;

Scenario drag_drop(Eigen::Vector3d p_RoCp_B, Mode mode = Mode::kFull6Dof,
                   Environment env = Environment{}) {
  Scenario sc;
  sc.dynamics = std::make_shared<const Dynamics>(MassModel(jumper_like()),
                                                 std::make_shared<QuadraticDragAero>(0.3, p_RoCp_B),
                                                 std::move(env), mode);
  sc.initial.altitude_m = 2000.0;
  sc.initial.theta_rad = -0.5 * kPi;
  return sc;
}

const Eigen::Vector3d kCom = jumper_like().properties.com_m;

TEST(Simulate, OutputsAreByteIdenticalAndSampledAtExactTimes) {
  Scenario sc = drag_drop(kCom + Eigen::Vector3d(-0.3, 0, 0));
  sc.initial.w_WB_B_radps = {0.0, 0.2, 0.05};
  Options opt;
  opt.output_interval_s = 0.1;
  const Result a = simulate(sc, opt);
  const Result b = simulate(sc, opt);
  const std::string csv = trajectory_csv(a);
  EXPECT_EQ(csv, trajectory_csv(b));
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t_s,north_m,east_m,altitude_m,U_mps,V_mps,W_mps,v_north_mps,v_east_mps,v_down_mps,"
            "vertical_speed_mps,P_radps,Q_radps,R_radps,phi_deg,theta_deg,psi_deg,alpha_deg,"
            "beta_deg,airspeed_mps,q_Pa,rho_kgm3,mach");
  EXPECT_NE(csv.find("\n0.3,"), std::string::npos);  // k/10, not 0.30000000000000004
  const Json prov{{"tool", "sitfly"}};
  EXPECT_EQ(dump_json(summary_json(a, sc, opt, Json::object(), prov)),
            dump_json(summary_json(b, sc, opt, Json::object(), prov)));
  for (std::size_t i = 1; i + 1 < a.trajectory.size(); ++i) {
    EXPECT_NEAR(a.trajectory[i].t_s, 0.1 * static_cast<double>(i), 1e-12);
  }
  const Json j = summary_json(a, sc, opt, Json::object(), prov);
  for (const char* key :
       {"fall_time_s", "drift_m", "max_speed_mps", "end_speed_mps", "speed_at", "trim_alpha_deg",
        "time_outside_alpha_range_s", "integrator", "provenance", "lateral_divergence"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["speed_at"].size(), 7U);  // 1750, 1500, ..., 250 m
}

TEST(Simulate, LongitudinalModeStaysInThePlane) {
  // Asymmetric mass, a crosswind and a lateral kick: none may leave the vertical plane.
  Eigen::Matrix3d J;
  J << 6.0, -0.4, -0.8, -0.4, 9.5, -0.3, -0.8, -0.3, 7.0;
  Environment env;
  env.wind = atmosphere::WindProfile({{0.0, {3.0, 8.0, 0.0}}, {3000.0, {5.0, -6.0, 0.0}}});
  Scenario sc;
  sc.dynamics = std::make_shared<const Dynamics>(
      MassModel(rigid_body(70.0, J, {-0.1, 0.03, 0.05})),
      std::make_shared<QuadraticDragAero>(0.3, Eigen::Vector3d(-0.4, 0.1, 0.05)), env,
      Mode::kLongitudinal);
  sc.initial.altitude_m = 1000.0;
  sc.initial.theta_rad = -1.3;
  sc.initial.phi_rad = 0.2;  // dropped: phi = 0 in this mode
  sc.initial.v_WRo_W_mps = {20.0, 5.0, 0.0};
  sc.initial.w_WB_B_radps = {0.3, 0.1, -0.2};
  const Result r = simulate(sc, Options{});
  ASSERT_EQ(r.status, Status::kOk);
  for (const Sample& s : r.trajectory) {
    EXPECT_EQ(s.state.p_WRo_W.y(), 0.0);
    EXPECT_EQ(s.vel.w_WB_B.x(), 0.0);
    EXPECT_EQ(s.vel.w_WB_B.z(), 0.0);
    EXPECT_EQ(s.air.beta_rad, 0.0);
  }
  EXPECT_GT(r.summary.drift_north_m, 10.0);
}

TEST(Simulate, YawDivergenceIsReportedNotHidden) {
  // Drag acting ahead of the CoM (toward the motion, +x) is statically unstable; a
  // 1e-6 rad/s yaw-rate seed grows to a sideslip past the threshold. Behind: stable.
  const Eigen::Vector3d ahead = kCom + Eigen::Vector3d(0.3, 0, 0);
  const Eigen::Vector3d behind = kCom + Eigen::Vector3d(-0.3, 0, 0);
  Scenario unstable = drag_drop(ahead);
  unstable.initial.w_WB_B_radps = {0.0, 0.0, 1e-6};
  const Result r = simulate(unstable, Options{});
  EXPECT_TRUE(r.summary.lateral.detected);
  EXPECT_GT(r.summary.lateral.t_s, 1.0);
  bool diagnosed = false;
  for (const auto& d : r.diagnostics) {
    diagnosed = diagnosed || d.rule == "lateral_divergence";
  }
  EXPECT_TRUE(diagnosed);
  EXPECT_NE(r.summary.lateral.statement.find("lateral divergence: |beta| exceeded 15 deg"),
            std::string::npos);
  // Quiet at first (the seed is 1e-6 rad/s), in calm air: the sideslip grew.
  EXPECT_EQ(r.summary.lateral.cause, Divergence::Cause::kGrowth);
  EXPECT_TRUE(r.summary.lateral.growth_detected);
  EXPECT_EQ(r.summary.lateral.growth_t_s, r.summary.lateral.t_s);
  EXPECT_EQ(r.summary.lateral.statement.find("initial condition"), std::string::npos);

  Scenario stable = drag_drop(behind);
  stable.initial.w_WB_B_radps = {0.0, 0.0, 1e-6};
  const Result s = simulate(stable, Options{});
  EXPECT_FALSE(s.summary.lateral.detected);
  EXPECT_LT(s.summary.lateral.max_abs_beta_deg, 1e-3);
}

TEST(Simulate, UniformWindCarriesTheJumper) {
  // Galilean invariance: in a uniform wind W the flight relative to the air is the
  // calm-air flight of a jumper thrown at -W, so p_wind(t) = p_calm(t) + W t exactly.
  const Eigen::Vector3d W(0.0, 10.0, 0.0);
  Environment env;
  env.wind = atmosphere::WindProfile({{0.0, W}});
  const Eigen::Vector3d cp = kCom + Eigen::Vector3d(-0.3, 0, 0);
  Scenario windy = drag_drop(cp, Mode::kFull6Dof, env);
  Scenario calm = drag_drop(cp);
  calm.initial.v_WRo_W_mps = -W;
  const Result a = simulate(windy, Options{});
  const Result b = simulate(calm, Options{});
  ASSERT_EQ(a.status, Status::kOk);
  EXPECT_NEAR(a.final_time_s, b.final_time_s, 1e-9);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    const Sample& sa = a.trajectory[i];
    const Sample& sb = b.trajectory[i];
    EXPECT_LT((sa.state.p_WRo_W - (sb.state.p_WRo_W + W * sb.t_s)).norm(), 1e-8) << sa.t_s;
    EXPECT_NEAR(sa.air.airspeed_mps, sb.air.airspeed_mps, 1e-9);
  }
  EXPECT_NEAR(a.trajectory.back().v_Bcm_W.y(), 10.0, 0.1);  // nearly moving with the air
  EXPECT_GT(a.summary.drift_east_m, 200.0);
}

TEST(Simulate, MaxTimeAndFlightFailureAreStatuses) {
  Scenario sc = drag_drop(kCom + Eigen::Vector3d(-0.3, 0, 0));
  Options opt;
  opt.max_time_s = 3.0;
  const Result r = simulate(sc, opt);
  EXPECT_EQ(r.status, Status::kMaxTime);
  EXPECT_NEAR(r.final_time_s, 3.0, 1e-12);
  // Shot upward out of the atmosphere's range: a failed flight with the reason.
  Scenario up = drag_drop(kCom);
  up.initial.altitude_m = 85000.0;
  up.initial.v_WRo_W_mps = {0.0, 0.0, -2000.0};
  const Result f = simulate(up, Options{});
  EXPECT_EQ(f.status, Status::kFailed);
  EXPECT_NE(f.message.find("outside [-5000, 86000] m"), std::string::npos) << f.message;
}

TEST(Simulate, StepThatCannotResolveTheRotationStopsTheFlight) {
  // Options::max_rotation_per_step_rad (1 rad): a body spinning at 1200 rad/s with a 1 ms
  // step would turn 1.2 rad per step: refused at the first step, with the step, its start
  // and the rule; at 800 rad/s (0.8 rad per step) it flies on.
  Scenario sc = drag_drop(kCom);
  sc.initial.w_WB_B_radps = {0.0, 0.0, 1200.0};
  Options opt;
  opt.max_time_s = 0.5;
  const Result r = simulate(sc, opt);
  EXPECT_EQ(r.status, Status::kFailed);
  EXPECT_EQ(r.end_event, "failed");
  EXPECT_EQ(r.message.rfind("flight failed: step 1 from t = 0 s at altitude 2000 m: the body "
                            "would turn 1.2 rad in one step",
                            0),
            0U)
      << r.message;
  EXPECT_NE(r.message.find("above max_rotation_per_step_rad = 1 rad"), std::string::npos);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics.front().rule, "rotation_unresolved");
  EXPECT_EQ(r.final_time_s, 0.0);
  sc.initial.w_WB_B_radps = {0.0, 0.0, 800.0};
  EXPECT_EQ(simulate(sc, opt).status, Status::kMaxTime);
  // The limit is an option: raised, the 1200 rad/s body flies on too.
  opt.max_rotation_per_step_rad = 1.5;
  sc.initial.w_WB_B_radps = {0.0, 0.0, 1200.0};
  EXPECT_EQ(simulate(sc, opt).status, Status::kMaxTime);
}

TEST(Simulate, RefusesImpossibleSettings) {
  Scenario sc = drag_drop(kCom);
  Options bad;
  bad.step_s = -1.0;
  try {
    (void)simulate(sc, bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "simulation options: 'step_s' must be a positive number (got -1)");
  }
  sc.open_altitude_m = 2500.0;
  try {
    (void)simulate(sc, Options{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "simulation scenario: initial altitude 2000 m must be above the open altitude "
                 "2500 m, or at it and climbing (v_down < 0)");
  }
}

}  // namespace
}  // namespace sitfly::simulation
