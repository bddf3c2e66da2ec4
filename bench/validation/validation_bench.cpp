// Cost of the validation pieces on the bundled campaign's configuration A: the
// quasi-steady prediction, one Monte Carlo flight (longitudinal 6-DOF, 2000 m, RK4 2 ms)
// and a 16-draw Monte Carlo with 1 and 2 threads.
//   build-*/bench/validation/bench_validation
#include <benchmark/benchmark.h>

#include <filesystem>

#include "validation/validate.hpp"

namespace {

namespace fs = std::filesystem;
using namespace sitfly;

const aero::Model& model() {
  static const aero::Model m = aero::read_model_json(fs::path(SITFLY_SOURCE_DIR) /
                                                     "identification" / "sitfly-2010" / "A.json");
  return m;
}

validation::FlightSetup setup() {
  validation::FlightSetup s;
  s.pose_directory = fs::path(SITFLY_SOURCE_DIR) / "data" / "poses";
  s.mode = simulation::Mode::kLongitudinal;
  return s;
}

void BM_QuasiSteady(benchmark::State& state) {
  const validation::Flight f = validation::make_flight(model(), setup());
  const atmosphere::Us1976 air;
  for (auto _ : state) {
    benchmark::DoNotOptimize(validation::predict_quasi_steady(model(), f.flight_case, air));
  }
}
BENCHMARK(BM_QuasiSteady)->Unit(benchmark::kMillisecond);

void BM_OneFlight(benchmark::State& state) {
  const validation::Flight f = validation::make_flight(model(), setup());
  for (auto _ : state) {
    benchmark::DoNotOptimize(validation::fly_draw(model(), f, setup(), {1000.0}));
  }
}
BENCHMARK(BM_OneFlight)->Unit(benchmark::kMillisecond);

void BM_MonteCarlo16(benchmark::State& state) {
  validation::MonteCarloOptions o;
  o.draws = 16;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(validation::run_montecarlo(model(), setup(), o));
  }
}
BENCHMARK(BM_MonteCarlo16)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
