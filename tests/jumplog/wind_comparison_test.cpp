// The winds of two jumps side by side (jumplog/wind_comparison.hpp): the difference of
// two independent estimates and its standard uncertainty u_d = sqrt(u_1^2 + u_2^2) per
// component (GUM, JCGM 100:2008, eq. 10), held exactly and over many seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/random.hpp"
#include "jumplog/wind_comparison.hpp"

namespace sitfly::jumplog {
namespace {

constexpr double kKnotSpacing_m = 500.0;

/// A jump whose freefall fit gives the wind `truth + error` at knots 1000-3000 m, each
/// component's error N(0, u^2) from `rng` (nullptr: no error), exit at `start_time_utc`.
Analysis jump(const std::string& start_time_utc, const Eigen::Vector2d& truth_NE_mps,
              const Eigen::Vector2d& u_NE_mps, Rng* rng) {
  Analysis a;
  a.track.source = start_time_utc;
  a.track.start_time_utc = start_time_utc;
  FitResult f;
  f.ok = true;
  for (double h = 1000.0; h <= 3000.0; h += kKnotSpacing_m) {
    f.wind.altitude_m.push_back(h);
    Eigen::Vector2d w = truth_NE_mps;
    if (rng != nullptr) {
      w += Eigen::Vector2d(u_NE_mps.x() * rng->normal(), u_NE_mps.y() * rng->normal());
    }
    f.wind.wind_NE_mps.push_back(w);
    f.u_wind_NE_mps.push_back(u_NE_mps);
    GnssSample s;
    s.hmsl_m = h;
    a.track.samples.push_back(s);
  }
  a.fit = f;
  return a;
}

TEST(WindComparison, TheDifferencesUncertaintyIsBothJumpsCombined) {
  const Analysis first = jump("2024-09-17T10:00:00Z", {3.0, -2.0}, {2.0, 0.5}, nullptr);
  const Analysis second = jump("2024-09-17T11:30:00Z", {4.0, 1.0}, {1.5, 1.2}, nullptr);
  // Given out of time order: the comparison puts them in order of their exits.
  const WindComparison c = compare_winds({&second, &first}, kKnotSpacing_m);
  ASSERT_EQ(c.jumps.size(), 2U);
  EXPECT_EQ(c.jumps[0], first.track.source);
  EXPECT_NEAR(c.hours_after_first[1], 1.5, 1e-12);
  ASSERT_EQ(c.rows.size(), 5U);
  for (const WindComparisonRow& row : c.rows) {
    ASSERT_TRUE(row.difference_NE_mps[0] && row.u_difference_NE_mps[0]) << row.altitude_m;
    EXPECT_NEAR(row.difference_NE_mps[0]->x(), 1.0, 1e-12);
    EXPECT_NEAR(row.difference_NE_mps[0]->y(), 3.0, 1e-12);
    EXPECT_NEAR(row.u_difference_NE_mps[0]->x(), std::hypot(2.0, 1.5), 1e-12);
    EXPECT_NEAR(row.u_difference_NE_mps[0]->y(), std::hypot(0.5, 1.2), 1e-12);
  }
  EXPECT_EQ(c.rows_compared[0], 5);
  EXPECT_NEAR(c.rms_difference_mps[0], std::hypot(1.0, 3.0), 1e-12);
  // z per component: (d_N^2 / u_dN^2 + d_E^2 / u_dE^2) / 2 per row.
  EXPECT_NEAR(c.rms_z[0], std::sqrt((1.0 / 6.25 + 9.0 / 1.69) / 2.0), 1e-12);
}

// Between the freefall's knots a jump's wind is the linear interpolation of its two
// neighbours: a wind growing 1 m/s per km, read every 125 m, is h / 1000 m/s everywhere.
TEST(WindComparison, AFreefallWindBetweenKnotsIsInterpolatedLinearly) {
  Analysis a = jump("2024-09-17T11:00:00Z", {0.0, 0.0}, {1.0, 1.0}, nullptr);
  for (std::size_t k = 0; k < a.fit->wind.altitude_m.size(); ++k) {
    a.fit->wind.wind_NE_mps[k].x() = a.fit->wind.altitude_m[k] / 1000.0;
  }
  const Analysis calm = jump("2024-09-17T10:00:00Z", {0.0, 0.0}, {1.0, 1.0}, nullptr);
  const WindComparison c = compare_winds({&calm, &a}, 125.0);
  ASSERT_EQ(c.rows.size(), 17U);
  for (const WindComparisonRow& row : c.rows) {
    ASSERT_TRUE(row.difference_NE_mps[0]) << row.altitude_m;
    EXPECT_NEAR(row.difference_NE_mps[0]->x(), row.altitude_m / 1000.0, 1e-12) << row.altitude_m;
  }
}

// Where the climb or the canopy determines the wind, that is the jump's wind (it holds
// the freefall's knots there); elsewhere the freefall's own.
TEST(WindComparison, TheClimbsOrTheCanopysWindIsTheJumpsWhereItIsDetermined) {
  Analysis a = jump("2024-09-17T11:00:00Z", {3.0, -2.0}, {1.0, 1.0}, nullptr);
  CirclingProfile canopy;
  canopy.flight = CirclingFlight::kCanopy;
  canopy.available = true;
  CirclingBand b;
  b.altitude_lo_m = 1500.0;
  b.altitude_hi_m = 2000.0;
  b.altitude_m = 1750.0;
  b.determined = true;
  b.wind_NE_mps = Eigen::Vector2d(7.0, 6.0);
  b.cov_wind_NE_mps2 = 0.25 * Eigen::Matrix2d::Identity();
  canopy.bands.push_back(b);
  a.circling.push_back(canopy);
  const auto held = jump_wind_at(a, 1750.0);
  ASSERT_TRUE(held);
  EXPECT_EQ(held->source, "climb_canopy");
  EXPECT_EQ(held->wind.wind_NE_mps, Eigen::Vector2d(7.0, 6.0));
  EXPECT_EQ(held->wind.cov_NE_mps2, b.cov_wind_NE_mps2);
  const auto fitted = jump_wind_at(a, 2500.0);
  ASSERT_TRUE(fitted);
  EXPECT_NE(fitted->source, "climb_canopy");
  EXPECT_EQ(fitted->wind.wind_NE_mps, Eigen::Vector2d(3.0, -2.0));
}

// Two jumps through the same wind, each knot's error drawn with its stated u: the
// difference's z (Mahalanobis length over its u_d, chi with 2 dof, per component) has an
// rms of 1. Over 400 seeds of 5 rows (4000 components) the rms z lies within 1 +- 0.05
// (its sampling sd is about 1/sqrt(2 x 4000) = 0.011, so +-0.05 is 4.5 sd), and the share
// of components within 2 u_d is 95.45 % +- 1.5 % (binomial sd 0.33 %).
TEST(WindComparison, TheDifferencesUncertaintyCoversOverManySeeds) {
  double z2 = 0.0;
  int n = 0, within = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    Rng rng(seed);
    const Eigen::Vector2d truth(5.0, -3.0);
    const Analysis a = jump("2024-09-17T10:00:00Z", truth, {2.0, 0.5}, &rng);
    const Analysis b = jump("2024-09-17T11:00:00Z", truth, {0.7, 1.6}, &rng);
    const WindComparison c = compare_winds({&a, &b}, kKnotSpacing_m);
    for (const WindComparisonRow& row : c.rows) {
      for (int k = 0; k < 2; ++k) {
        const double z = (*row.difference_NE_mps[0])[k] / (*row.u_difference_NE_mps[0])[k];
        z2 += z * z;
        within += std::abs(z) <= 2.0 ? 1 : 0;
        ++n;
      }
    }
  }
  ASSERT_EQ(n, 4000);
  EXPECT_NEAR(std::sqrt(z2 / n), 1.0, 0.05);
  EXPECT_NEAR(static_cast<double>(within) / n, 0.9545, 0.015);
}

}  // namespace
}  // namespace sitfly::jumplog
