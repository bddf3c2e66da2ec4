// The Monte Carlo of the bundled campaign's committed identification (identification/
// sitfly-2010/): the same with one and two threads.
#include <gtest/gtest.h>

#include <filesystem>

#include "aero/model.hpp"
#include "uncertainty/montecarlo_flight.hpp"

namespace sitfly::uncertainty {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::path(SITFLY_SOURCE_DIR) / "identification" / "sitfly-2010";

TEST(Bundled, MonteCarloIsTheSameWithOneAndTwoThreads) {
  const aero::Model m = aero::read_model_json(kDir / "A.json");
  validation::FlightSetup setup;
  setup.request.jumper.pose_directory = fs::path(SITFLY_SOURCE_DIR) / "data" / "poses";
  setup.request.initial.altitude_m = 600.0;  // short flights: the property, not the figures
  setup.numerics.step_s = 5e-3;
  MonteCarloOptions o;
  o.draws = 6;
  o.altitudes_m = {500.0, 250.0};
  o.threads = 1;
  const auto one = run_montecarlo(m, setup, o);
  o.threads = 2;
  const auto two = run_montecarlo(m, setup, o);
  ASSERT_EQ(one.size(), 6U);
  ASSERT_EQ(two.size(), 6U);
  EXPECT_EQ(montecarlo_csv(one, o.altitudes_m), montecarlo_csv(two, o.altitudes_m));
  for (const auto& d : one) {
    EXPECT_TRUE(d.metrics.ok) << d.metrics.message;
  }
}

}  // namespace
}  // namespace sitfly::uncertainty
