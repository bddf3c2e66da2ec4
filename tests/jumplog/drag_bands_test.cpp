// The freefall fit's default drag model, CdS/m per band (piecewise linear on the wind's
// knots, jumplog/fit.hpp), held to a truth that does not share the fit's code: a jump
// flown here by a second model and integrator (the point mass's drag and gravity written
// out below, Kutta's third-order method, not round_trip.cpp's RK4 and
// detail::point_mass_acceleration), whose drag area changes with altitude as a jumper's
// does when he changes position, with the climb and the canopy around it, analysed as
// `sitfly log` does with its defaults; GNSS velocity errors white, then colored as a
// receiver's (AR(1), 1 s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "atmosphere/atmosphere.hpp"
#include "jumplog/climb_and_canopy.hpp"
#include "jumplog/jumplog.hpp"

namespace sitfly::jumplog {
namespace {

constexpr double kMass_kg = 80.0;
constexpr double kExit_m = 4000.0, kDeploy_m = 1000.0;

/// The truth's CdS/m: 0.0040 m^2/kg at 2500 m, 0.0045 at the exit and 0.0035 at the
/// opening (linear in altitude, so the fit's piecewise-linear bands can hold it exactly).
double drag_area_per_kg(double h_m) {
  return 0.0040 * (1.0 + 0.25 * (h_m - 2500.0) / 3000.0);
}

/// The wind, NED north and east, linear in altitude.
Eigen::Vector2d wind_NE_mps(double h_m) {
  return Eigen::Vector2d(2.0, -3.0) + (h_m / 5000.0) * Eigen::Vector2d(13.0, 11.0);
}

struct State {
  Eigen::Vector3d p_NEh;  // north, east, altitude
  Eigen::Vector3d v_NED;
};

/// The freefall from the exit (35 m/s north, as the aircraft) to the opening at 1000 m,
/// without lift: 10 Hz rows (with_climb_and_canopy adds the climb before and the canopy
/// after).
std::vector<TrackPoint> fly_freefall() {
  const atmosphere::Us1976 air;
  const double dt = 0.002;
  const int per_row = 50;
  std::vector<TrackPoint> rows;
  State s{Eigen::Vector3d(0.0, 0.0, kExit_m), Eigen::Vector3d(35.0, 0.0, 0.0)};
  double t = 0.0;
  // dv/dt = g(h) e_D - 1/2 rho(h) |v_a| k(h) v_a, v_a = v - w(h); dp/dt = (v_N, v_E, -v_D).
  const auto rate = [&](const State& x) {
    const double h = x.p_NEh.z();
    Eigen::Vector3d v_a = x.v_NED;
    v_a.head<2>() -= wind_NE_mps(h);
    State d;
    d.p_NEh = Eigen::Vector3d(x.v_NED.x(), x.v_NED.y(), -x.v_NED.z());
    d.v_NED = -0.5 * air.at(h).density_kgm3 * v_a.norm() * drag_area_per_kg(h) * v_a;
    d.v_NED.z() += atmosphere::gravity_mps2(h);
    return d;
  };
  const auto plus = [](const State& x, double c, const State& d) {
    return State{x.p_NEh + c * d.p_NEh, x.v_NED + c * d.v_NED};
  };
  for (int step = 0;; ++step) {
    if (step % per_row == 0) {
      rows.push_back(track_point(t, s.p_NEh.x(), s.p_NEh.y(), s.p_NEh.z(), s.v_NED, 41.4, -88.79));
      if (s.p_NEh.z() <= kDeploy_m) {
        return rows;
      }
    }
    // Kutta's third-order method (Hairer, Norsett & Wanner, Solving ODEs I, II.1, Table 1.1).
    const State k1 = rate(s);
    const State k2 = rate(plus(s, dt / 2, k1));
    const State k3 = rate(plus(plus(s, -dt, k1), 2 * dt, k2));
    s.p_NEh += dt / 6 * (k1.p_NEh + 4 * k2.p_NEh + k3.p_NEh);
    s.v_NED += dt / 6 * (k1.v_NED + 4 * k2.v_NED + k3.v_NED);
    t += dt;
  }
}

WindKnots wind_knots() {
  WindKnots k;
  k.altitude_m = {0.0, 5000.0};
  k.wind_NE_mps = {wind_NE_mps(0.0), wind_NE_mps(5000.0)};
  return k;
}

struct Coverage {
  int band_in = 0, band_n = 0, mean_in = 0, ordered = 0, seeds = 0;
  double z2_band = 0.0, z2_mean = 0.0;
  double rms_band() const { return std::sqrt(z2_band / band_n); }
  double rms_mean() const { return std::sqrt(z2_mean / seeds); }
};

/// 50 seeds of the jump with the climb and the canopy, GNSS velocity errors of
/// correlation time `correlation_s` (0: white), analysed with sitfly log's defaults (drag
/// per band, the steady phase, the winds of the climb and the canopy held at the knots).
Coverage run(double correlation_s, bool steady_phase_only = true) {
  const std::vector<TrackPoint> freefall = fly_freefall();
  double shift_s = 0.0;
  const std::vector<TrackPoint> track = with_climb_and_canopy(freefall, wind_knots(), {}, &shift_s);
  NoiseModel noise;
  noise.velocity_correlation_s = correlation_s;
  AnalysisOptions o;
  o.mass_kg = kMass_kg;
  EXPECT_TRUE(o.fit.drag_per_band);
  o.fit_steady_phase_only = steady_phase_only;
  Coverage c;
  for (int seed = 1; seed <= 50; ++seed) {
    SCOPED_TRACE(seed);
    const std::string text =
        flysight2_track_csv(add_gnss_noise(track, noise, static_cast<std::uint64_t>(seed)));
    const Analysis a = analyse(parse_track(text, fmt::format("bands-{}.csv", seed), {}), o);
    EXPECT_TRUE(a.fit && a.fit->ok) << (a.fit ? a.fit->message : "no fit");
    if (!a.fit || !a.fit->ok) {
      continue;
    }
    const FitResult& r = *a.fit;
    const auto& knots = r.wind.altitude_m;
    EXPECT_EQ(r.drag_band_per_kg_m2pkg.size(), knots.size());
    for (std::size_t k = 0; k < knots.size() && k < r.drag_band_per_kg_m2pkg.size(); ++k) {
      const double z = (r.drag_band_per_kg_m2pkg[k] - drag_area_per_kg(knots[k])) /
                       r.u_drag_band_per_kg_m2pkg[k];
      c.band_in += std::abs(z) <= 2.0 ? 1 : 0;
      c.z2_band += z * z;
      ++c.band_n;
    }
    // The bands see the change: the highest knot's value above the lowest's.
    const bool top_higher = r.drag_band_per_kg_m2pkg.front() < r.drag_band_per_kg_m2pkg.back();
    c.ordered += top_higher == (knots.front() < knots.back()) ? 1 : 0;
    // The mean over the window: the truth's average over the window's rows.
    double sum = 0.0;
    int count = 0;
    for (const TrackPoint& p : freefall) {
      if (p.t_s + shift_s >= r.t_start_s && p.t_s + shift_s <= r.t_end_s) {
        sum += drag_area_per_kg(p.hmsl_m);
        ++count;
      }
    }
    EXPECT_GT(count, 100);
    const double zm = (r.drag_area_per_kg_m2pkg - sum / count) / r.u_drag_area_per_kg_m2pkg;
    c.mean_in += std::abs(zm) <= 2.0 ? 1 : 0;
    c.z2_mean += zm * zm;
    ++c.seeds;
  }
  std::cout << fmt::format(
      "drag per band, velocity errors' correlation {} s, {}, over {} seeds: knots within 2 u "
      "{}/{}, z RMS {:.3f}; mean within 2 u {}/{}, z RMS {:.3f}; top above bottom in {}\n",
      correlation_s, steady_phase_only ? "steady phase" : "whole freefall", c.seeds, c.band_in,
      c.band_n, c.rms_band(), c.mean_in, c.seeds, c.rms_mean(), c.ordered);
  return c;
}

// White GNSS velocity errors: the knots' values within 2 u of the truth at their
// altitudes (a seed's knots share its noise, so the count is not binomial: as in the
// other round trips, at least 88 % and z RMS within [0.7, 1.3]); the mean over the window
// within 2 u in at least 44 of 50 (the binomial 1 % bound at p = 0.954) and z RMS within
// [0.7, 1.3]; the change with altitude seen in every seed. Measured: knots 209/222 within
// 2 u, z RMS 0.960; mean 46/50, z RMS 1.218; 50/50 ordered.
/// The bounds above: every seed fitted and ordered, the knots at least 88 % within 2 u,
/// the mean at least 44 of 50, each z RMS within [0.7, 1.3] (`bands`: the knots' too).
void expect_covered(const Coverage& c, bool bands) {
  EXPECT_EQ(c.seeds, 50);
  EXPECT_EQ(c.ordered, 50);
  if (bands) {
    EXPECT_GE(c.band_in, 0.88 * c.band_n);
    EXPECT_GT(c.rms_band(), 0.7);
    EXPECT_LT(c.rms_band(), 1.3);
  }
  EXPECT_GE(c.mean_in, 44);
  EXPECT_GT(c.rms_mean(), 0.7);
  EXPECT_LT(c.rms_mean(), 1.3);
}

TEST(JumpDragBands, TheDefaultPerBandDragAreaHoldsADragThatChangesWithAltitude) {
  expect_covered(run(0.0), true);
}

// The receiver's colored errors (AR(1), 1 s: a FlySight's, round_trip.hpp). The model is
// the truth's here, so the residuals are the noise less what the 20-odd parameters absorb
// of its slow part; the sandwich's AR(1) noise is found from them by the method of
// moments, which undoes that absorption (colored_residuals.hpp; the residuals' own lag-1
// correlation left the u ~1.5x too small: knots z RMS 1.47, mean 1.48). Measured: the
// mean over the window within 2 u in 46/50, z RMS 1.17, inside the white-noise test's
// bounds, asserted as those. The knots' values are still short: 200/230 within 2 u, z RMS
// 1.32; over the whole freefall instead of the steady phase they are covered (324/350,
// z RMS 1.07; the mean 48/50, 1.16), so the rest is the steady phase's window, cut where
// the noise lets the drag look steady: a choice made on the same data. Asserted: the
// steady phase's known shortfall, z RMS within [1.15, 1.5], and the whole freefall within
// the white-noise test's bounds, with the change seen in every seed.
TEST(JumpDragBands, WithTheReceiversColoredErrorsTheMeanIsCoveredAndTheBandsUIsAThirdShort) {
  const Coverage c = run(1.0);
  expect_covered(c, false);
  EXPECT_GT(c.rms_band(), 1.15);
  EXPECT_LT(c.rms_band(), 1.5);
  expect_covered(run(1.0, false), true);
}

}  // namespace
}  // namespace sitfly::jumplog
