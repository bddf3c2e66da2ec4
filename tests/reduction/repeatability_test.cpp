// Repeat groups and the pooled repeatability (reduction/repeatability.hpp) on
// hand-made points: which points count as repeats of one set condition, and the pooled
// standard deviation each repeated point gets as its Type A.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "campaign/campaign.hpp"
#include "reduction/reduce.hpp"
#include "reduction/repeatability.hpp"

namespace sitfly::reduction {
namespace {

ReducedPoint point(const std::string& configuration, double alpha_deg, double beta_deg, double q_Pa,
                   double Cx) {
  ReducedPoint p;
  p.configuration = configuration;
  p.alpha_set_deg = alpha_deg;
  p.beta_deg = beta_deg;
  p.q_Pa = q_Pa;
  p.C[Coefficient::Cx] = Cx;
  p.uA = PerCoefficient<double>::filled(0.5);  // within-point, replaced when repeated
  p.uB = PerCoefficient<double>::filled(0.25);
  return p;
}

TEST(RepeatGroups, SameConfigurationAnglesWithinToleranceAndQWithinFivePercent) {
  const std::vector<ReducedPoint> points = {
      point("A", 5.0, 0.0, 980.0, 0.1),  point("A", 5.04, 0.0, 1000.0, 0.1),  // repeat
      point("B", 5.0, 0.0, 980.0, 0.1),                                       // other configuration
      point("A", 5.06, 0.0, 980.0, 0.1),                                      // alpha 0.06 off
      point("A", 5.0, 0.06, 980.0, 0.1),                                      // beta 0.06 off
      point("A", 5.0, 0.0, 1030.0, 0.1),                                      // q 5.1 % off
  };
  const auto groups = repeat_groups(points, 0.05);
  ASSERT_EQ(groups.size(), 5U);
  EXPECT_EQ(groups[0], (std::vector<std::size_t>{0, 1}));
  for (std::size_t g = 1; g < 5; ++g) {
    EXPECT_EQ(groups[g].size(), 1U) << g;
  }
}

TEST(RepeatGroups, PooledStandardDeviationIsEachRepeatedPointsTypeA) {
  // Two groups of A (Cx 1, 3 and 2, 4, 6) and a lone point; B repeated on its own.
  std::vector<ReducedPoint> points = {
      point("A", 0.0, 0.0, 900.0, 1.0), point("A", 0.0, 0.0, 900.0, 3.0),
      point("A", 5.0, 0.0, 900.0, 2.0), point("A", 5.0, 0.0, 900.0, 4.0),
      point("A", 5.0, 0.0, 900.0, 6.0), point("A", 10.0, 0.0, 900.0, 7.0),
      point("B", 0.0, 0.0, 900.0, 1.0), point("B", 0.0, 0.0, 900.0, 1.5),
  };
  points[6].nu_A = PerCoefficient<double>::filled(9.0);
  points[7].uA = PerCoefficient<double>::filled(0.1);
  campaign::Facility facility;
  apply_repeatability(points, facility);
  // GUM 4.2.8: s_p^2 = ((1-2)^2 + (3-2)^2 + (2-4)^2 + (4-4)^2 + (6-4)^2) / (1 + 2) = 10/3.
  const double s_A = std::sqrt(10.0 / 3.0);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(points[i].uA[Coefficient::Cx], s_A) << i;
    EXPECT_EQ(points[i].nu_A[Coefficient::Cx], 3.0);
    EXPECT_DOUBLE_EQ(points[i].u[Coefficient::Cx], std::sqrt(s_A * s_A + 0.0625));
    EXPECT_EQ(points[i].flags, (std::vector<std::string>{"repeatability"}));
  }
  EXPECT_EQ(points[0].repeats, 2U);
  EXPECT_EQ(points[2].repeats, 3U);
  EXPECT_EQ(points[5].repeats, 0U);  // not repeated: keeps its within-point Type A
  EXPECT_EQ(points[5].uA[Coefficient::Cx], 0.5);
  EXPECT_TRUE(points[5].flags.empty());
  // B pools only its own group: (0.25^2 + 0.25^2) / 1 = 0.125, below B's within-point
  // 0.5 for point 6 (it keeps its own) and above point 7's 0.1 (it takes the pooled).
  EXPECT_EQ(points[6].uA[Coefficient::Cx], 0.5);
  EXPECT_EQ(points[6].nu_A[Coefficient::Cx], 9.0);
  EXPECT_DOUBLE_EQ(points[7].uA[Coefficient::Cx], std::sqrt(0.125));
  EXPECT_EQ(points[7].nu_A[Coefficient::Cx], 1.0);
}

}  // namespace
}  // namespace sitfly::reduction
