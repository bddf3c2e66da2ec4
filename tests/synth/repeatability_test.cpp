// Repeatability from repeated set conditions (reduction/repeatability.hpp), on a virtual
// campaign with a known scatter from one setting of a condition to the next
// (tests/synth/repeatability.synth.toml: four repeat runs of eight angles, no Type B).
// Over many seeds the reported expanded uncertainty U95 = t_0.975(nu) u covers the
// truth at its stated rate; the within-point Type A alone (one run, no repeats) does
// not, because the samples of a point do not see the between-setting scatter.
#include <cmath>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "campaign/campaign.hpp"
#include "common/student_t.hpp"
#include "common/units.hpp"
#include "reduction/reduce.hpp"
#include "reduction/statistics.hpp"
#include "synth/synth.hpp"

namespace sitfly::synth {
namespace {

namespace fs = std::filesystem;

struct Coverage {
  PerCoefficient<long> covered{};
  long points = 0;
};

void count(const Spec& spec, const std::vector<reduction::ReducedPoint>& points, Coverage& c) {
  for (const auto& p : points) {
    const PerCoefficient<double> truth =
        spec.configuration("R").truth.evaluate(deg_to_rad(p.alpha_deg));
    for (const Coefficient k : kAllCoefficients) {
      const double nu = reduction::welch_satterthwaite(p.u[k], p.uA[k], p.nu_A[k]);
      const double U95 = student_t_coverage_factor(nu) * p.u[k];
      c.covered[k] += std::abs(p.C[k] - truth[k]) <= U95 ? 1 : 0;
    }
    ++c.points;
  }
}

TEST(Repeatability, PooledRepeatScatterCoversTheTruthOverManySeeds) {
  const Spec spec = read_spec(SITFLY_SOURCE_DIR "/tests/synth/repeatability.synth.toml");
  const fs::path dir = fs::path(SITFLY_BINARY_DIR) / "test-synth" / "repeatability";
  constexpr int kSeeds = 100;
  Coverage repeats;
  Coverage within;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    fs::remove_all(dir);
    write_campaign(synthesize(spec, {static_cast<std::uint64_t>(seed)}), dir);
    campaign::Campaign c = campaign::read_campaign(dir);
    const reduction::Result all = reduction::reduce_campaign(c);
    ASSERT_EQ(all.points.size(), 32U);
    for (const auto& p : all.points) {
      ASSERT_EQ(p.repeats, 4U) << p.run << "/" << p.point;
      ASSERT_EQ(p.nu_A[Coefficient::Cx], 24.0);  // 8 groups of 4: sum (n_g - 1)
      ASSERT_NE(std::find(p.flags.begin(), p.flags.end(), "repeatability"), p.flags.end());
    }
    count(spec, all.points, repeats);
    c.runs.resize(1);  // one run: no repeats, the within-point Type A only
    const reduction::Result one = reduction::reduce_campaign(c);
    ASSERT_EQ(one.points.size(), 8U);
    EXPECT_EQ(one.points[0].repeats, 0U);
    count(spec, one.points, within);
  }
  for (const Coefficient k : kAllCoefficients) {
    const double rate =
        static_cast<double>(repeats.covered[k]) / static_cast<double>(repeats.points);
    const double rate_within =
        static_cast<double>(within.covered[k]) / static_cast<double>(within.points);
    std::cout << fmt::format(
        "{}: U95 from the repeats covers {:.3f} of {} points ({} seeds); "
        "the within-point U95 alone {:.3f}\n",
        name(k), rate, repeats.points, kSeeds, rate_within);
    // 3200 points in 100 seeds (the u of a seed is shared by its 32 points): the rate
    // lies within 0.95 +- 0.02 unless the estimate is wrong.
    EXPECT_GE(rate, 0.93) << name(k);
    EXPECT_LE(rate, 0.97) << name(k);
    EXPECT_LT(rate_within, 0.80) << name(k) << ": the between-setting scatter is not there";
  }
}

}  // namespace
}  // namespace sitfly::synth
