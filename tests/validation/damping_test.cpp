// Pitch damping of the bundled jumper A with the body's cross-flow model
// (simulation/identified_aero.hpp, "Body model"): started 15 deg off trim in steady fall,
// the oscillation halves in the time the linearised model predicts (stability.hpp's
// eigenvalue), and no slower than the pitch-only estimate from Cmq and the inertia.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aero/model.hpp"
#include "atmosphere/atmosphere.hpp"
#include "atmosphere/wind.hpp"
#include "body/body.hpp"
#include "common/units.hpp"
#include "simulation/flight_request.hpp"
#include "simulation/identified_aero.hpp"
#include "simulation/simulate.hpp"
#include "validation/quasi_steady.hpp"
#include "validation/stability.hpp"

namespace sitfly::validation {
namespace {

namespace fs = std::filesystem;

TEST(BodyDamping, PitchOscillationOfModelAHalvesAsTheLinearisedModelSays) {
  const fs::path dir = fs::path(SITFLY_SOURCE_DIR) / "identification" / "sitfly-2010";
  const aero::Model model = aero::read_model_json(dir / "A.json");
  const body::Jumper jumper = body::make_jumper(70.0, 1.7);
  const body::Pose pose =
      body::find_pose(model.pose, fs::path(SITFLY_SOURCE_DIR) / "data" / "poses");
  body::MassState mass;
  mass.properties = body::mass_properties(jumper, pose);
  simulation::IdentifiedAero::Options o;
  o.stature_m = 1.7;
  o.body = std::make_shared<const simulation::BodyCrossflow>(
      simulation::BodyCrossflow::of_jumper(jumper, pose.angles_rad));
  o.p_RoCm_B_m = mass.properties.com_m;
  const auto aero = std::make_shared<const simulation::IdentifiedAero>(model, o);
  const simulation::Environment calm;
  const auto dyn = std::make_shared<const simulation::Dynamics>(
      simulation::MassModel(mass), aero, calm, simulation::Mode::kLongitudinal);

  // The linearised model at 1000 m: its longitudinal oscillation.
  FlightCase fc;
  fc.mass_kg = mass.properties.mass_kg;
  fc.stature_m = 1.7;
  fc.p_RoBcm_B_m = mass.properties.com_m;
  const QuasiSteadyResult qs = predict_quasi_steady(model, fc, atmosphere::Us1976(), {});
  ASSERT_TRUE(qs.ok) << qs.message;
  StabilityOptions so;
  so.altitude_m = 1000.0;
  const StabilityResult st = analyse_stability(*dyn, qs, so);
  ASSERT_TRUE(st.ok) << st.message;
  const EigenMode* pitch = nullptr;
  for (const auto& m : st.modes) {
    if (m.kind == "longitudinal damped oscillation" && (pitch == nullptr || m.im_radps > 1.0)) {
      pitch = &m;
    }
  }
  ASSERT_NE(pitch, nullptr);
  // Pitch-only bound: J_y theta'' = M_q theta' + ..., decay rate |M_q| / (2 J_y) with
  // M_q = qbar S L (L / 2V) Cmq about the CoM; the heave adds damping, so the actual
  // half time is shorter than ln 2 / (|M_q| / 2 J_y).
  const double V = st.airspeed_mps;
  const double rho = atmosphere::Us1976().at(1000.0).density_kgm3;
  const double Mq = 0.5 * rho * V * V * aero->area_m2() * 1.7 * (1.7 / (2 * V)) *
                    aero->body_derivatives_about_cm().Cmq;
  ASSERT_LT(Mq, 0.0);
  const double pitch_only_half_s =
      std::numbers::ln2 / (-Mq / (2 * mass.properties.inertia_about_com_kgm2(1, 1)));

  // The nonlinear flight: steady fall at 1000 m, pitched 15 deg off the equilibrium.
  simulation::Scenario sc;
  sc.dynamics = dyn;
  sc.initial.altitude_m = 1400.0;
  sc.initial.theta_rad = st.theta_rad + deg_to_rad(15.0);
  const Eigen::Matrix3d R =
      simulation::quaternion_from_euler_zyx(0, st.theta_rad, 0).toRotationMatrix();
  sc.initial.v_WRo_W_mps =
      R * (V * Eigen::Vector3d(std::cos(st.alpha_rad), 0.0, std::sin(st.alpha_rad)));
  sc.ground_altitude_m = 600.0;  // +-400 m: the density within 4 %, the decay rate within 2 %
  simulation::Options op;
  op.output_interval_s = 0.002;
  const simulation::Result res = simulation::simulate(sc, op);
  ASSERT_EQ(res.status, simulation::Status::kOk) << res.message;
  // Peaks of |alpha - alpha_eq| below 5 deg (the linear range), log-linear fit.
  std::vector<std::pair<double, double>> peaks;
  const auto& T = res.trajectory;
  for (std::size_t i = 1; i + 1 < T.size(); ++i) {
    const double d = std::abs(T[i].air.alpha_rad - st.alpha_rad);
    if (d >= std::abs(T[i - 1].air.alpha_rad - st.alpha_rad) &&
        d >= std::abs(T[i + 1].air.alpha_rad - st.alpha_rad) && d < deg_to_rad(5.0)) {
      peaks.emplace_back(T[i].t_s, std::log(d));
    }
  }
  ASSERT_GT(peaks.size(), 10u) << T.size() << " samples to t = " << T.back().t_s << " s";
  double st_ = 0, sy = 0, stt = 0, sty = 0;
  for (const auto& [t, y] : peaks) {
    st_ += t;
    sy += y;
    stt += t * t;
    sty += t * y;
  }
  const double n = static_cast<double>(peaks.size());
  const double slope = (n * sty - st_ * sy) / (n * stt - st_ * st_);
  const double half_s = std::numbers::ln2 / -slope;
  // The linearisation of the same model: within 10 % (density +-4 % over the window and
  // the amplitude up to 5 deg, where the cross-flow damping is still nearly linear).
  EXPECT_NEAR(half_s, pitch->time_to_half_s, 0.10 * pitch->time_to_half_s)
      << "pitch-only bound " << pitch_only_half_s << " s, period " << pitch->period_s << " s";
  EXPECT_LT(half_s, pitch_only_half_s);
  RecordProperty("half_time_s", std::to_string(half_s));
  std::cout << "pitch oscillation of A: half time " << half_s << " s (linearised "
            << pitch->time_to_half_s << " s, pitch-only bound " << pitch_only_half_s
            << " s), period " << pitch->period_s << " s, Cmq about the CoM "
            << aero->body_derivatives_about_cm().Cmq << "\n";
}

}  // namespace
}  // namespace sitfly::validation

namespace sitfly::validation {
namespace {

// The crosswind release: model A, 70 kg, 1.7 m, released at rest heading
// north into a steady 10 m/s westerly at 2000 m: beta = -90 deg at t = 0. With the body
// model (its conservative residual pitch moment, simulation/identified_aero.hpp) the
// jumper weathervanes into the flow and what is left is the lateral oscillation of the
// steady fall (roll-yaw, ~0.8 s period), which decays. "Stopped tumbling": |w| below
// 0.2 rad/s (one turn in 30 s) from then on.
// Bounds derived from the model, not from the flight. Once the sideslip is quiet (|beta|
// < 5 deg from t_q on) the motion is the linearised fall's (stability.hpp), so
//  - the envelope of |w| halves in the time of the linearised lateral oscillation at the
//    middle altitude of the window (the density varies by +-7 % over it, its decay rate
//    ~ rho V ~ sqrt(rho) by +-4 %; with the amplitude: 10 %, as for the pitch test);
//  - |w| is below 0.2 rad/s by t_q + log2(A_q / 0.2) t_half(h_q) (1 + 10 %), A_q the
//    largest |w| in the first period after t_q, t_half at the altitude of t_q (the
//    thinnest air of the window: the slowest decay).
// Both fail with the non-conservative pitch moment (a steady spin of ~12 rad/s).
TEST(BodyDamping, CrosswindReleaseStopsTumblingAsTheLinearisedFallSays) {
  const fs::path src(SITFLY_SOURCE_DIR);
  simulation::FlightRequest js;
  js.aero.models = {aero::read_model_json(src / "identification" / "sitfly-2010" / "A.json")};
  js.jumper.mass_kg = 70.0;
  js.jumper.stature_m = 1.7;
  js.jumper.pose_directory = src / "data" / "poses";
  js.aero.rate_model = simulation::RateModel::kBody;
  js.initial.altitude_m = 2000.0;
  js.environment.wind = atmosphere::WindProfile(
      {{0.0, Eigen::Vector3d(0.0, 10.0, 0.0)}, {3000.0, Eigen::Vector3d(0.0, 10.0, 0.0)}});
  const simulation::JumperFlight flight = simulation::build_flight(js);
  simulation::Options op;
  op.output_interval_s = 0.01;
  const simulation::Result res = simulation::simulate(flight.scenario, op);
  ASSERT_EQ(res.status, simulation::Status::kOk) << res.message;
  const auto& T = res.trajectory;
  auto w_of = [&](std::size_t i) { return T[i].vel.w_WB_B.norm(); };
  const double w_stop = 0.2;
  double t_stop = 0.0, w_max = 0.0, t_q = 0.0;
  for (std::size_t i = 0; i < T.size(); ++i) {
    w_max = std::max(w_max, w_of(i));
    t_stop = w_of(i) > w_stop ? T[i].t_s : t_stop;
    t_q = std::abs(T[i].air.beta_rad) > deg_to_rad(5.0) ? T[i].t_s : t_q;
  }
  ASSERT_GT(w_max, 1.0);  // it did tumble
  ASSERT_LT(t_q, T.back().t_s - 10.0);

  // The linearised steady fall (calm) at an altitude: its fast lateral oscillation.
  simulation::FlightRequest calm = js;
  calm.environment.wind = {};
  const simulation::JumperFlight still = simulation::build_flight(calm);
  FlightCase fc;
  fc.mass_kg = still.mass.mass_kg;
  fc.stature_m = 1.7;
  fc.p_RoBcm_B_m = still.mass.com_m;
  const QuasiSteadyResult qs =
      predict_quasi_steady(js.aero.models.front(), fc, atmosphere::Us1976(), {});
  ASSERT_TRUE(qs.ok) << qs.message;
  auto lateral_oscillation = [&](double altitude_m) {
    StabilityOptions so;
    so.altitude_m = altitude_m;
    const StabilityResult st = analyse_stability(*still.scenario.dynamics, qs, so);
    EXPECT_TRUE(st.ok) << st.message;
    EigenMode mode;
    for (const auto& m : st.modes) {
      EXPECT_EQ(m.time_to_double_s, 0.0) << m.kind << " grows at " << altitude_m << " m";
      if (m.kind == "lateral damped oscillation" && m.im_radps > mode.im_radps) {
        mode = m;
      }
    }
    EXPECT_GT(mode.im_radps, 1.0) << altitude_m;
    return mode;
  };
  std::size_t iq = 0;
  while (T[iq].t_s < t_q) {
    ++iq;
  }
  const double h_q = T[iq].altitude_m;
  const EigenMode at_q = lateral_oscillation(h_q);
  const EigenMode at_mid = lateral_oscillation(0.5 * h_q);

  // Envelope: peaks of |w| after t_q, log-linear fit.
  double st_ = 0, sy = 0, stt = 0, sty = 0, n = 0, a_q = 0.0;
  for (std::size_t i = iq + 1; i + 1 < T.size(); ++i) {
    if (T[i].t_s <= t_q + at_q.period_s) {
      a_q = std::max(a_q, w_of(i));
    }
    if (w_of(i) >= w_of(i - 1) && w_of(i) >= w_of(i + 1)) {
      const double t = T[i].t_s, y = std::log(w_of(i));
      st_ += t, sy += y, stt += t * t, sty += t * y, n += 1;
    }
  }
  ASSERT_GT(n, 10);
  const double half_s = std::numbers::ln2 / -((n * sty - st_ * sy) / (n * stt - st_ * st_));
  EXPECT_NEAR(half_s, at_mid.time_to_half_s, 0.10 * at_mid.time_to_half_s);
  const double bound = t_q + std::log2(a_q / w_stop) * at_q.time_to_half_s * 1.10;
  EXPECT_LE(t_stop, bound);
  EXPECT_LT(t_stop, res.summary.fall_time_s);
  RecordProperty("stop_time_s", std::to_string(t_stop));
  std::cout << "crosswind release of A: |w| up to " << w_max << " rad/s, below " << w_stop
            << " rad/s from t = " << t_stop << " s (bound " << bound << " s); |beta| < 5 deg from "
            << t_q << " s (" << h_q << " m); envelope half time " << half_s << " s (linearised at "
            << 0.5 * h_q << " m: " << at_mid.time_to_half_s << " s, period " << at_mid.period_s
            << " s); fall " << res.summary.fall_time_s << " s, drift " << res.summary.drift_m
            << " m\n";
}

}  // namespace
}  // namespace sitfly::validation
