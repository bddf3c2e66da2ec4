// The simulator with `sitfly body`'s moving limbs (mass_state of a pose schedule): in free
// space the momenta must be conserved, which checks the rates dS/dt and h_rel that the
// body stage supplies against the equations of motion.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "body/body.hpp"
#include "simulation/simulate.hpp"
#include "test_support.hpp"

namespace sitfly::simulation {
namespace {

TEST(BodyLimbs, PoseScheduleInFreeSpaceConservesMomenta) {
  const auto pose_dir = std::filesystem::path(SITFLY_SOURCE_DIR) / "data" / "poses";
  const auto jumper = std::make_shared<const body::Jumper>(body::make_jumper(70.0, 1.7));
  auto schedule = std::make_shared<body::PoseSchedule>();
  schedule->interpolation = body::PoseSchedule::Interpolation::kSmoothstep;
  schedule->keyframes = {{0.0, body::find_pose("sitfly-a", pose_dir)},
                         {0.8, body::find_pose("belly-to-earth", pose_dir)},
                         {1.6, body::find_pose("sitfly-c", pose_dir)}};
  Scenario sc;
  sc.dynamics = std::make_shared<const Dynamics>(
      MassModel(std::function<body::MassState(double)>(
          [jumper, schedule](double t) { return body::mass_state(*jumper, *schedule, t); })),
      nullptr, testing::constant_air(1.2, 0.0));
  sc.initial.altitude_m = 3000.0;
  sc.initial.theta_rad = -1.4;
  sc.initial.v_WRo_W_mps = {0.5, 0.0, 20.0};
  sc.initial.w_WB_B_radps = {0.1, 0.05, -0.08};
  Options opt;
  opt.step_s = 1e-3;
  opt.max_time_s = 2.0;
  opt.output_interval_s = 0.1;
  const Result r = simulate(sc, opt);
  ASSERT_EQ(r.status, Status::kMaxTime) << r.message;
  const Sample& a = r.trajectory.front();
  for (const Sample& s : r.trajectory) {
    EXPECT_LT((s.P_W - a.P_W).norm(), 1e-9 * a.P_W.norm()) << s.t_s;
    EXPECT_LT((s.H_O_W - a.H_O_W).norm(), 1e-7 * a.H_O_W.norm()) << s.t_s;
  }
  // The limbs did move: the CoM shifted in B, and the trunk's rates changed.
  const auto m0 = sc.dynamics->mass_state(0.0).properties;
  const auto m1 = sc.dynamics->mass_state(0.8).properties;  // belly-to-earth
  EXPECT_GT((m1.inertia_about_ref_kgm2 - m0.inertia_about_ref_kgm2).norm(), 0.5);
  EXPECT_GT((r.trajectory.back().vel.w_WB_B - a.vel.w_WB_B).norm(), 0.01);
}

}  // namespace
}  // namespace sitfly::simulation
