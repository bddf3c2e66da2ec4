// The circling wind's determination rule (wind_circling.hpp) against a truth: an aircraft
// climbing in slow turns (1 deg/s: about 100 deg of heading per 500 m band) through a
// known sheared wind (climb_and_canopy.hpp), around a point-mass freefall, GNSS noise
// colored as a receiver's drawn per seed.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <utility>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "common/random.hpp"
#include "common/units.hpp"
#include "jumplog/air_data.hpp"
#include "jumplog/climb_and_canopy.hpp"
#include "jumplog/events.hpp"
#include "jumplog/reader.hpp"
#include "jumplog/round_trip.hpp"
#include "jumplog/wind_circling.hpp"

namespace sitfly::jumplog {
namespace {

WindKnots truth_wind() {
  WindKnots k;
  k.altitude_m = {0.0, 5000.0};
  k.wind_NE_mps = {Eigen::Vector2d(3.0, -2.0), Eigen::Vector2d(12.0, 6.0)};
  return k;
}

/// A point-mass freefall from 4000 m to the opening at 1000 m (exit to deployment).
std::vector<TrackPoint> freefall() {
  PointMassFlight f;
  f.drag_area_per_kg_m2pkg = 0.004;
  f.v0_W_mps = Eigen::Vector3d(40.0, 0.0, 0.0);
  f.before_exit_s = 0.0;
  f.wind = truth_wind();
  std::vector<TrackPoint> out;
  for (const auto& p : fly_point_mass(f)) {
    if (p.hmsl_m < f.deploy_altitude_m) {
      break;
    }
    out.push_back(p);
  }
  return out;
}

/// `track` with the GNSS noise of `seed`, read as a FlySight 2 log, its densities and
/// events.
struct NoisyLog {
  NoisyLog(const std::vector<TrackPoint>& track, const NoiseModel& noise, int seed)
      : track(parse_track(
            flysight2_track_csv(add_gnss_noise(track, noise, static_cast<std::uint64_t>(seed))),
            "TRACK.CSV", {}, "", "SENSOR.CSV")),
        rho(densities(this->track, DensitySource::kUs1976)),
        events(find_events(this->track, rho)) {}
  Track track;
  std::vector<double> rho;
  Events events;
};

/// The climb's bands over 50 seeds, with the given options.
std::vector<CirclingBand> climb_bands(const CirclingOptions& options) {
  ClimbAndCanopy o;
  o.aircraft_turn_rate_dps = 1.0;
  const auto track = with_climb_and_canopy(freefall(), truth_wind(), o);
  NoiseModel noise;
  noise.velocity_correlation_s = 1.0;
  std::vector<CirclingBand> out;
  for (int seed = 1; seed <= 50; ++seed) {
    const NoisyLog log(track, noise, seed);
    const CirclingProfile p =
        circling_wind(log.track, log.rho, log.events, CirclingFlight::kClimb, options);
    out.insert(out.end(), p.bands.begin(), p.bands.end());
  }
  return out;
}

// A partial arc is not determined, and its covariance is why. Measured (50 seeds, the arc
// rule off, the bands that pass the airspeed and residual rules; the error along the
// covariance's major axis over its u): the bands whose heading turned 90-120 deg about
// the fitted centre are covered, 247 of 263 within 2 u (z RMS 0.98); those of 120-150 deg
// are not, 0 of 27 (z RMS 3.66): there the fit converged to a smaller circle (airspeed
// 27-34 m/s for the truth's 42, the least-squares optimum: a restart at other radii finds
// no lower one) whose centre lies nearer the arc, so the arc about it looks wider than
// the heading turned, and its stated u is no larger than a good band's. The band's model
// holds the wind's change across the band (w', a spiral); over a partial arc at a steady
// turn rate the altitude, and so w' (h - h_ref), is linear in the heading and trades
// against the curvature. With w' held at zero (a check made while choosing the rule, 100
// seeds) the partial arcs in a constant wind are covered (92 %, z RMS 1.1) but in this
// sheared wind are biased (40 % within 2 u, z RMS 2.9). So a rule on the covariance
// alone would pass the wrong circles with a confident u, and the rule is an arc (of 200
// deg: TheClimbsAndTheCanopysBandsCoverTheWindOverFiftySeeds). Asserted: with the rule no band of
// this climb is determined and each says so; without it fewer than 80 % of the 120-150 deg bands
// are within 2 u, at least 85 % of the 90-120 deg ones.
TEST(CirclingWind, APartialArcIsNotDeterminedItsCovarianceWouldNotCoverIt) {
  for (const auto& b : climb_bands({})) {
    EXPECT_FALSE(b.determined) << b.statement;
    EXPECT_NE(b.statement.find("not determined"), std::string::npos) << b.statement;
  }
  CirclingOptions without_arc;
  without_arc.min_arc_deg = 0.0;
  int n_mid = 0, in_mid = 0, n_wide = 0, in_wide = 0;
  double z2_mid = 0.0, z2_wide = 0.0;
  for (const auto& b : climb_bands(without_arc)) {
    if (!b.determined) {
      continue;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(b.cov_wind_NE_mps2);
    const Eigen::Vector2d d = b.wind_NE_mps - truth_wind().at(b.altitude_m);
    const double z = es.eigenvectors().col(1).dot(d) / std::sqrt(es.eigenvalues()[1]);
    if (b.arc_deg >= 90.0 && b.arc_deg < 120.0) {
      ++n_mid;
      in_mid += std::abs(z) <= 2.0 ? 1 : 0;
      z2_mid += z * z;
    } else if (b.arc_deg >= 120.0 && b.arc_deg < 150.0) {
      ++n_wide;
      in_wide += std::abs(z) <= 2.0 ? 1 : 0;
      z2_wide += z * z;
    }
  }
  std::cout << fmt::format(
      "partial arcs' major-axis errors within 2 u: 90-120 deg {}/{} (z RMS {:.2f}), 120-150 deg "
      "{}/{} (z RMS {:.2f})\n",
      in_mid, n_mid, std::sqrt(z2_mid / n_mid), in_wide, n_wide, std::sqrt(z2_wide / n_wide));
  ASSERT_GT(n_wide, 10);
  EXPECT_LT(in_wide, 0.8 * n_wide);
  ASSERT_GT(n_mid, 100);
  EXPECT_GE(in_mid, 0.85 * n_mid);
}

struct BandCoverage {
  int n = 0, within = 0;  ///< bands, and those inside the 95.45 % ellipse
  double d2 = 0.0;        ///< sum of the Mahalanobis distances squared (2 dof each)
  double rms() const { return std::sqrt(d2 / (2.0 * n)); }
};

/// The determined bands of the climb (3 deg/s) and the canopy (5 deg/s) around the
/// freefall, over 50 seeds of GNSS noise of correlation `correlation_s` (0: white),
/// against the truth wind at each band's mean altitude.
std::pair<BandCoverage, BandCoverage> climb_and_canopy_coverage(double correlation_s,
                                                                const CirclingOptions& options) {
  const auto track = with_climb_and_canopy(freefall(), truth_wind(), {});
  NoiseModel noise;
  noise.velocity_correlation_s = correlation_s;
  std::pair<BandCoverage, BandCoverage> out;
  for (int seed = 1; seed <= 50; ++seed) {
    const NoisyLog log(track, noise, seed);
    for (const CirclingFlight f : {CirclingFlight::kClimb, CirclingFlight::kCanopy}) {
      BandCoverage& c = f == CirclingFlight::kClimb ? out.first : out.second;
      for (const CirclingBand& b :
           circling_wind(log.track, log.rho, log.events, f, options).bands) {
        if (!b.determined) {
          continue;
        }
        const Eigen::Vector2d d = b.wind_NE_mps - truth_wind().at(b.altitude_m);
        const double d2 = d.dot(b.cov_wind_NE_mps2.inverse() * d);
        ++c.n;
        c.within += d2 <= 6.18 ? 1 : 0;  // chi-squared, 2 dof: P(d2 <= 6.18) = 0.9545
        c.d2 += d2;
      }
    }
  }
  return out;
}

// The bands the rule determines hold the truth within their covariance: the climb's and
// the canopy's winds, white and AR(1) (1 s) GNSS noise, 50 seeds each. Asserted per
// flight and noise: z RMS (the Mahalanobis distance per degree of freedom) within [0.8,
// 1.2] and at least 90 % inside the 95.45 % ellipse (a seed's bands share its noise, so
// not a binomial count). Measured: climb 335/350 and 331/350 inside, z RMS 1.00 and 1.02
// (white, AR(1)); canopy 48/50 and 47/50, 0.93 and 1.01. With the arc rule at 150 deg
// the partial top bands passed (arcs of 182-195 deg about smaller, wrong circles: the
// canopy's at 5.1-6.3 m/s for 9.2), canopy z RMS 1.44 with AR(1) noise: the rule is 200
// deg.
TEST(CirclingWind, TheClimbsAndTheCanopysBandsCoverTheWindOverFiftySeeds) {
  for (const double correlation_s : {0.0, 1.0}) {
    const auto [climb, canopy] = climb_and_canopy_coverage(correlation_s, {});
    for (const auto& [c, what] : {std::pair{climb, "climb"}, std::pair{canopy, "canopy"}}) {
      std::cout << fmt::format(
          "{} bands, GNSS noise correlation {} s, 50 seeds: {}/{} inside the 95.45 % ellipse, "
          "z RMS {:.3f}\n",
          what, correlation_s, c.within, c.n, c.rms());
      ASSERT_GT(c.n, 40) << what;
      EXPECT_GT(c.rms(), 0.8) << what << " " << correlation_s;
      EXPECT_LT(c.rms(), 1.2) << what << " " << correlation_s;
      EXPECT_GE(c.within, 0.9 * c.n) << what << " " << correlation_s;
    }
  }
}

// A sample off the circle (the aircraft already level on its jump run, 25 m/s from the
// circle: its climb rate pushed past the rule's 1 m/s by noise) is left out and counted;
// kept, it pulls a partial arc's centre metres per second away (the wrong circle of
// seed 43 of the drag-band round trip: 9 m/s off with a u of 0.3).
TEST(CirclingWind, ASampleOffTheCircleIsLeftOutAndCounted) {
  std::vector<Eigen::Vector2d> v;
  std::vector<double> rho, h;
  const Eigen::Vector2d w(5.0, -3.0);
  Rng rng(3);
  // A full circle of 3000 clean samples (normal noise): none is left out (5 robust
  // sigmas: P(|z| > 5) = 6e-7 a sample).
  for (int i = 0; i < 3000; ++i) {
    const double psi = deg_to_rad(0.3 * i);
    v.push_back(w + 45.0 * Eigen::Vector2d(std::cos(psi), std::sin(psi)) +
                0.3 * Eigen::Vector2d(rng.normal(), rng.normal()));
    rho.push_back(0.8);
    h.push_back(1000.0 + 0.5 * i);
  }
  const CirclingBand clean = fit_circle_band(v, rho, h, CirclingFlight::kClimb, {});
  EXPECT_TRUE(clean.determined) << clean.statement;
  EXPECT_EQ(clean.outliers, 0);
  EXPECT_EQ(clean.samples, 3000);
  v.clear();
  rho.clear();
  h.clear();
  for (int i = 0; i < 600; ++i) {
    const double psi = deg_to_rad(0.35 * i);  // 210 deg of heading
    v.push_back(w + 45.0 * Eigen::Vector2d(std::cos(psi), std::sin(psi)) +
                0.3 * Eigen::Vector2d(rng.normal(), rng.normal()));
    rho.push_back(0.8);
    h.push_back(3700.0 + 0.5 * i);
  }
  v.back() = Eigen::Vector2d(35.0, 0.0);  // the jump run's ground velocity
  const CirclingBand b = fit_circle_band(v, rho, h, CirclingFlight::kClimb, {});
  ASSERT_TRUE(b.determined) << b.statement;
  EXPECT_EQ(b.outliers, 1);
  EXPECT_EQ(b.samples, 599);
  EXPECT_NE(b.statement.find("1 of the band's 600 samples left out"), std::string::npos)
      << b.statement;
  const Eigen::Vector2d d = b.wind_NE_mps - w;
  EXPECT_LT(d.dot(b.cov_wind_NE_mps2.inverse() * d), 6.18);
  CirclingOptions keep;
  keep.outlier_sigmas = std::numeric_limits<double>::infinity();
  const CirclingBand kept = fit_circle_band(v, rho, h, CirclingFlight::kClimb, keep);
  EXPECT_EQ(kept.outliers, 0);
  EXPECT_GT((kept.wind_NE_mps - w).norm(), 1.0);
}

}  // namespace
}  // namespace sitfly::jumplog
