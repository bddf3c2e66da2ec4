// Sutherland's law against the US Standard Atmosphere 1976's tabulated viscosities.
#include <gtest/gtest.h>

#include "common/sutherland.hpp"

namespace sitfly {
namespace {

TEST(Sutherland, MatchesTheUs1976Tables) {
  // US Standard Atmosphere 1976, Table I: mu at sea level (288.15 K) 1.7894e-5 Pa s, at
  // 11 km (216.65 K) 1.4216e-5 Pa s, at 47 km (270.65 K) 1.7037e-5 Pa s.
  EXPECT_NEAR(sutherland_viscosity_Pas(288.15), 1.7894e-5, 5e-10);
  EXPECT_NEAR(sutherland_viscosity_Pas(216.65), 1.4216e-5, 5e-10);
  EXPECT_NEAR(sutherland_viscosity_Pas(270.65), 1.7037e-5, 5e-10);
}

}  // namespace
}  // namespace sitfly
