// Tests of the model-to-full-scale reference values (src/aero/full_scale.hpp).
#include <gtest/gtest.h>

#include "aero/full_scale.hpp"

namespace sitfly::aero {
namespace {

TEST(FullScale, MatchesAHandComputation) {
  // A 1:4 model: h = 0.425 m, S = 0.02 m^2, MRC 0.05 m along x and -0.01 m along z of
  // the mid-hip point; a jumper of stature L = 1.7 m. By hand: L/h = 4,
  // S_full = 0.02 * 16 = 0.32 m^2, reference length 1.7 m, MRC (0.2, 0, -0.04) m.
  Reference ref;
  ref.area_m2 = 0.02;
  ref.length_m = 0.425;
  ref.p_RoMrc_B_m = Eigen::Vector3d(0.05, 0.0, -0.01);
  const FullScale f = full_scale(ref, 1.7);
  EXPECT_DOUBLE_EQ(f.L_over_h, 4.0);
  EXPECT_DOUBLE_EQ(f.area_m2, 0.32);
  EXPECT_DOUBLE_EQ(f.length_m, 1.7);
  EXPECT_DOUBLE_EQ(f.p_RoMrc_B_m.x(), 0.2);
  EXPECT_DOUBLE_EQ(f.p_RoMrc_B_m.y(), 0.0);
  EXPECT_DOUBLE_EQ(f.p_RoMrc_B_m.z(), -0.04);
}

TEST(FullScale, AreaGoesWithTheSquareOfTheStature) {
  Reference ref;
  ref.area_m2 = 0.5;
  ref.length_m = 1.0;
  // Twice the stature: four times the area, twice every length.
  const FullScale a = full_scale(ref, 1.5);
  const FullScale b = full_scale(ref, 3.0);
  EXPECT_DOUBLE_EQ(b.area_m2, 4.0 * a.area_m2);
  EXPECT_DOUBLE_EQ(b.length_m, 2.0 * a.length_m);
  EXPECT_DOUBLE_EQ(a.area_m2, 1.125);
}

}  // namespace
}  // namespace sitfly::aero
