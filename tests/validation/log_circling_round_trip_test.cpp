// The round trip with the climb and the canopy (jumplog/climb_and_canopy.hpp): the
// bundled tunnel jumper flown by the 6-DOF simulator through a known wind, turned 7.2 deg
// further each seed (a truth that shares no equation with the point-mass fit: a body
// that glides along its axes and yaws in the fall), written as FlySight 2 logs it, with an aircraft
// climbing in turns before it and a canopy descending in turns after it, GNSS noise colored as a
// receiver's (AR(1), 1 s) drawn per seed, analysed as `sitfly log` does with its defaults (drag per
// band, the wind from the climb and the canopy, the fit over the steady phase).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "aero/model.hpp"
#include "atmosphere/wind.hpp"
#include "common/units.hpp"
#include "jumplog/climb_and_canopy.hpp"
#include "jumplog/jumplog.hpp"
#include "thrown_jumper.hpp"
#include "validation/flysight.hpp"
#include "validation/log_comparison.hpp"

namespace sitfly::validation {
namespace {

constexpr double kMass_kg = 70.0;

/// v (north, east) turned by `a` rad toward the east.
Eigen::Vector2d turned(const Eigen::Vector2d& v, double a) {
  return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
}

/// Wind linear in altitude, NED, (3, -2) at 0 m and (12, 6) at 5 km turned by `a` rad.
atmosphere::WindProfile wind_profile(double a) {
  const Eigen::Vector2d w0 = turned({3.0, -2.0}, a), w1 = turned({12.0, 6.0}, a);
  return atmosphere::WindProfile(
      {{0.0, Eigen::Vector3d(w0.x(), w0.y(), 0.0)}, {5000.0, Eigen::Vector3d(w1.x(), w1.y(), 0.0)}},
      "linear test wind");
}

jumplog::WindKnots wind_knots(double a) {
  jumplog::WindKnots k;
  k.altitude_m = {0.0, 5000.0};
  k.wind_NE_mps = {turned({3.0, -2.0}, a), turned({12.0, 6.0}, a)};
  return k;
}

/// The simulator's drag area per kg at a sample (log_round_trip_test.cpp's definition).
double drag_area_per_kg(const simulation::Sample& s, const atmosphere::WindProfile& wind) {
  const Eigen::Vector3d F_W = s.state.q_WB * s.aero.F_B;
  const Eigen::Vector3d v_a = s.v_Bcm_W - wind.at(s.altitude_m);
  const double V = v_a.norm();
  return -F_W.dot(v_a) / (0.5 * s.air.density_kgm3 * V * V * V * kMass_kg);
}

struct Coverage {
  int drag_in = 0, seeds = 0, wind_in = 0, wind_n = 0, band_in = 0, band_n = 0;
  int drag_far = 0;  ///< seeds with |z| > 4
  /// Freefall knots held at the nearest determined band's wind (source circling_neighbour)
  /// and, of their components, those within 2 u.
  int nearest_n = 0, nearest_in = 0;
  double z_drag = 0.0, z2_drag = 0.0, z2_wind = 0.0, z2_band = 0.0;
  double rms(double z2, int n) const { return std::sqrt(z2 / n); }
};

/// 50 seeds of the round trip, with or without the unit's SENSOR.CSV.
Coverage run(bool with_sensor) {
  const aero::Model model = aero::read_model_json(test_support::kThrownModel);
  jumplog::NoiseModel noise;
  noise.velocity_correlation_s = 1.0;
  jumplog::AnalysisOptions ao;
  ao.mass_kg = kMass_kg;
  Coverage c;
  for (int seed = 1; seed <= 50; ++seed) {
    SCOPED_TRACE(seed);
    // Each seed its own truth: the wind turned by 7.2 deg a seed (a full turn over the 50),
    // so the point mass's misfit to the 6-DOF glide differs from seed to seed.
    const double turn_rad = 2.0 * kPi * seed / 50.0;
    const atmosphere::WindProfile wind = wind_profile(turn_rad);
    const simulation::Result flight = test_support::fly_thrown_in_trim(model, wind, kMass_kg);
    EXPECT_EQ(flight.status, simulation::Status::kOk) << flight.message;
    double shift_s = 0.0;
    const auto track =
        jumplog::with_climb_and_canopy(flysight_track(flight), wind_knots(turn_rad), {}, &shift_s);
    std::vector<jumplog::SensorPoint> sensor = flysight_sensor(flight, kMass_kg);
    for (auto& p : sensor) {
      p.t_s += shift_s;
    }
    const auto s = static_cast<std::uint64_t>(seed);
    const std::string text = jumplog::flysight2_track_csv(jumplog::add_gnss_noise(track, noise, s));
    const std::string sensor_text =
        with_sensor ? jumplog::flysight2_sensor_csv(jumplog::add_sensor_noise(sensor, {}, s + 1000))
                    : std::string();
    const jumplog::Analysis a = jumplog::analyse(
        jumplog::parse_track(text, "TRACK.CSV", {}, sensor_text, "SENSOR.CSV"), ao);
    EXPECT_TRUE(a.fit && a.fit->ok) << (a.fit ? a.fit->message : "no fit");
    if (!a.fit || !a.fit->ok) {
      continue;
    }
    const jumplog::FitResult& r = *a.fit;
    double sum = 0.0;
    int count = 0;
    for (const auto& x : flight.trajectory) {
      if (x.t_s + shift_s >= r.t_start_s && x.t_s + shift_s <= r.t_end_s) {
        sum += drag_area_per_kg(x, wind);
        ++count;
      }
    }
    const double zd = (r.drag_area_per_kg_m2pkg - sum / count) / r.u_drag_area_per_kg_m2pkg;
    c.z_drag += zd;
    c.z2_drag += zd * zd;
    c.drag_far += std::abs(zd) > 4.0 ? 1 : 0;
    c.drag_in += std::abs(zd) <= 2.0 ? 1 : 0;
    ++c.seeds;
    for (std::size_t k = 0; k < r.wind.altitude_m.size(); ++k) {
      const Eigen::Vector3d w = wind.at(r.wind.altitude_m[k]);
      for (int i = 0; i < 2; ++i) {
        const double z = (r.wind.wind_NE_mps[k][i] - w[i]) / r.u_wind_NE_mps[k][i];
        c.wind_in += std::abs(z) <= 2.0 ? 1 : 0;
        c.z2_wind += z * z;
        ++c.wind_n;
        if (r.wind_source[k] == "circling_neighbour") {
          ++c.nearest_n;
          c.nearest_in += std::abs(z) <= 2.0 ? 1 : 0;
        }
      }
    }
    for (const auto& prof : a.circling) {
      for (const auto& b : prof.bands) {
        if (!b.determined) {
          continue;
        }
        const Eigen::Vector3d w = wind.at(b.altitude_m);
        const Eigen::Vector2d u = b.u_wind_NE_mps();
        for (int i = 0; i < 2; ++i) {
          const double z = (b.wind_NE_mps[i] - w[i]) / u[i];
          c.band_in += std::abs(z) <= 2.0 ? 1 : 0;
          c.z2_band += z * z;
          ++c.band_n;
        }
      }
    }
  }
  std::cout << fmt::format(
      "round trip with climb and canopy{} over {} seeds: CdS/m within 2u in {}, z RMS {:.3f}, "
      "mean z {:.3f} ({} beyond 4 u); freefall wind within 2u in {}/{}, z RMS {:.3f} (knots "
      "held at the nearest band's wind: {} components, {} within 2u); circling bands within 2u "
      "in {}/{}, z RMS {:.3f}\n",
      with_sensor ? " and the sensor file" : " (GNSS only)", c.seeds, c.drag_in,
      c.rms(c.z2_drag, c.seeds), c.z_drag / c.seeds, c.drag_far, c.wind_in, c.wind_n,
      c.rms(c.z2_wind, c.wind_n), c.nearest_n, c.nearest_in, c.band_in, c.band_n,
      c.rms(c.z2_band, c.band_n));
  return c;
}

// The covariance (both fits, the freefall's and the circles'): the sandwich of Morelli &
// Klein (1997) with the residuals' noise an AR(1) found from them by the method of
// moments (colored_residuals.hpp). Measured (RelWithDebInfo, seeds 1-50, both tests): the
// freefall knots' winds within 2 u in 659 of 700 (94 %), z RMS 1.09; the circling bands'
// 760 of 800 (95 %), z RMS 0.99. The winds' knots and bands of one seed share the climb's
// noise (the counts are not binomial): asserted, z RMS within [0.7, 1.3] and at least 88
// % within 2 u. ~15 s CPU (GNSS only), ~30 s (with the sensors): 50 6-DOF flights each.

// GNSS only: the lift in the vertical plane, the wind held at the climb's (and the
// canopy's) at the freefall's knots. The climb's top band (a partial arc, under 200 deg)
// is not determined, and the knot above the top determined band is held at that band's
// wind with the wind's change across the next spacing as its u (circling_neighbour,
// fit.cpp); fitted free, such a knot can go to a 94 m/s wind and a negative drag band at
// the least-squares optimum (measured once: CdS/m 13 % low, z = -12). Measured (RelWithDebInfo,
// seeds 1-50): the drag area within 2 u in 49 of 50, z RMS 0.67, mean z 0.08, none beyond 4 u; the
// neighbour-held knots' components 96 of 100 within 2 u. With one truth flight for every seed (the
// wind not turned) the same u gave z RMS 0.43 about a common offset (mean z -0.27): the misfit
// below is then the same in every seed and shows as that offset. The u is conservative, and
// rightly: the point mass cannot follow the 6-DOF jumper's turning glide (chi2/dof 69-90 in the
// unturned flight, lag-1 autocorrelation 0.99), and the stated u holds that misfit's effect on the
// drag area as if it were noise (the AR(1) sandwich at a = 0.99). Asserted: the binomial 1 % bound
// (44 of 50) and none beyond 4 u; z RMS within [0.4, 1.3] (twice as conservative, or too small,
// fails).
TEST(LogCirclingRoundTrip, GnssOnlyGivesTheWindAndTheDragAreaWithinTheirUncertainty) {
  const Coverage c = run(false);
  EXPECT_EQ(c.seeds, 50);
  EXPECT_GE(c.drag_in, 44);
  EXPECT_EQ(c.drag_far, 0);
  EXPECT_GT(c.rms(c.z2_drag, c.seeds), 0.4);
  EXPECT_LT(c.rms(c.z2_drag, c.seeds), 1.3);
  EXPECT_GE(c.nearest_n, 2);
  EXPECT_GE(c.nearest_in, 0.88 * c.nearest_n);
  EXPECT_GT(c.wind_n, 500);
  EXPECT_GE(c.wind_in, 0.88 * c.wind_n);
  EXPECT_GT(c.rms(c.z2_wind, c.wind_n), 0.7);
  EXPECT_LT(c.rms(c.z2_wind, c.wind_n), 1.3);
  EXPECT_GE(c.band_n, 700);  // the climb's 7 full bands and the canopy's 1, x 2 x 50
  EXPECT_GE(c.band_in, 0.88 * c.band_n);
  EXPECT_GT(c.rms(c.z2_band, c.band_n), 0.7);
  EXPECT_LT(c.rms(c.z2_band, c.band_n), 1.3);
}

// With the unit's SENSOR.CSV: the lift from the attitude (chi2/dof ~0.9); the winds are
// the circling ones as above. The drag area is covered: 47 of 50 within 2 u, z RMS 1.18,
// mean z 0.35 (measured; with one truth flight for every seed, the AR(1) coefficient
// taken as the residuals' own lag-1 correlation gave 44 of 50, z RMS 1.25, their
// autocorrelation summed to Geyer's cutoff 36 of 50, z RMS 1.75; the moments 48 of 50,
// 1.01). Asserted: the binomial 1 % bound (p = 0.954: 44 of 50) and z
// RMS within [0.7, 1.3].
TEST(LogCirclingRoundTrip, WithTheSensorFileGivesTheWindAndTheDragAreaWithinTheirUncertainty) {
  const Coverage c = run(true);
  EXPECT_EQ(c.seeds, 50);
  EXPECT_GE(c.wind_in, 0.88 * c.wind_n);
  EXPECT_LT(c.rms(c.z2_wind, c.wind_n), 1.3);
  EXPECT_GE(c.drag_in, 44);
  EXPECT_GT(c.rms(c.z2_drag, c.seeds), 0.7);
  EXPECT_LT(c.rms(c.z2_drag, c.seeds), 1.3);
}

}  // namespace
}  // namespace sitfly::validation
