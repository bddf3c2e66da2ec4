// The acceleration smoother: exact on quadratics, its noise as documented, gaps respected.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "jumplog/reader.hpp"
#include "jumplog/smoother.hpp"

namespace sitfly::jumplog {
namespace {

std::vector<GnssSample> series(int n, double dt, const std::function<Eigen::Vector3d(double)>& v) {
  std::vector<GnssSample> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    out[static_cast<std::size_t>(i)].t_s = i * dt;
    out[static_cast<std::size_t>(i)].v_W_mps = v(i * dt);
  }
  return out;
}

TEST(Smoother, ExactForAQuadraticAlsoOnUnevenTimes) {
  const auto v = [](double t) {
    return Eigen::Vector3d(1 + 2 * t, -3 * t * t, 5 + t - 0.5 * t * t);
  };
  auto s = series(60, 0.1, v);
  for (std::size_t i = 0; i < s.size(); i += 3) {
    s[i].t_s += 0.03;  // uneven steps
    s[i].v_W_mps = v(s[i].t_s);
  }
  const auto a = smoothed_acceleration(s, 1.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double t = s[i].t_s;
    ASSERT_TRUE(a[i].allFinite()) << i;
    EXPECT_NEAR(a[i].x(), 2.0, 1e-9);
    EXPECT_NEAR(a[i].y(), -6.0 * t, 1e-9);
    EXPECT_NEAR(a[i].z(), 1.0 - t, 1e-9);
  }
}

TEST(Smoother, NoiseOfTheSlopeIsAsDocumentedOverManySeeds) {
  // sd(c1) = sigma / sqrt(h^2 n(n+1)(2n+1)/3) at an inner sample (n points each side).
  const double sigma = 0.3, h = 0.1, half = 1.0;
  const int n = 10;
  const double expected = sigma / std::sqrt(h * h * n * (n + 1) * (2 * n + 1) / 3.0);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  double sum2 = 0.0;
  int count = 0;
  for (int seed = 0; seed < 400; ++seed) {
    auto s = series(41, h, [](double) { return Eigen::Vector3d::Zero(); });
    for (auto& x : s) {
      x.v_W_mps = Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    }
    const auto a = smoothed_acceleration(s, half);
    for (int c = 0; c < 3; ++c) {
      sum2 += a[20][c] * a[20][c];
      ++count;
    }
  }
  const double sd = std::sqrt(sum2 / count);
  // 1200 draws: the sample sd is within ~2 % (1 sigma) of the true one; allow 4 sigma.
  EXPECT_NEAR(sd / expected, 1.0, 0.08) << sd << " vs " << expected;
}

TEST(Smoother, DoesNotReachAcrossAGapOrUseFlaggedSamples) {
  auto s = series(40, 0.1, [](double t) { return Eigen::Vector3d(0, 0, t < 2.0 ? 0.0 : 100.0); });
  for (std::size_t i = 20; i < s.size(); ++i) {
    s[i].t_s += 0.5;  // a 0.6 s step before sample 20
  }
  s[20].flags |= kAfterGap;
  s[10].flags |= kPoorSpeed;
  s[10].v_W_mps.z() = 1e6;  // would ruin its neighbours if used
  const auto a = smoothed_acceleration(s, 1.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i == 10) {
      EXPECT_FALSE(a[i].allFinite());
      continue;
    }
    ASSERT_TRUE(a[i].allFinite()) << i;
    EXPECT_NEAR(a[i].z(), 0.0, 1e-9) << i;
  }
  // Fewer than 5 points in the window: no value.
  auto few = series(4, 0.1, [](double t) { return Eigen::Vector3d(t, 0, 0); });
  for (const auto& x : smoothed_acceleration(few, 1.0)) {
    EXPECT_FALSE(x.allFinite());
  }
}

}  // namespace
}  // namespace sitfly::jumplog
