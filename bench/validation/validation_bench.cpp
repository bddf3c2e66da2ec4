// Cost of the validation pieces on the bundled campaign's configuration A (the paper's
// case: 70 kg, 1.7 m, 2000 m from rest): the quasi-steady prediction, one Monte Carlo
// flight (longitudinal 6-DOF) with the Monte Carlo's default numerics (Dormand-Prince
// 1e-6) and with RK4 at 1 ms, each with the body and the strip rate model, and Monte Carlo runs
// with the default settings (every jumper input, calm air), fit-only, and with the variance shares,
// on 1 and 2 threads: items_per_second is draws (flights) per second of wall time.
//   build/bench/validation/bench_validation
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "uncertainty/montecarlo_flight.hpp"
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
  s.request.jumper.pose_directory = fs::path(SITFLY_SOURCE_DIR) / "data" / "poses";
  s.request.mode = simulation::Mode::kLongitudinal;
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

/// One Monte Carlo flight of the nominal jumper, its set-up included (body, identified
/// aerodynamics, trim): Arg 0 the integrator (0: Dormand-Prince 1e-6, the Monte Carlo's
/// default; 1: RK4 1 ms), Arg 1 the rate model (0: body, the default; 1: strip).
void BM_OneFlight(benchmark::State& state) {
  uncertainty::MonteCarloNumerics f;
  if (state.range(0) == 1) {
    f.integrator = simulation::Integrator::kRk4;
    f.step_s = 1e-3;
  }
  simulation::FlightRequest j = uncertainty::nominal_request(model(), setup());
  j.aero.rate_model =
      state.range(1) == 0 ? simulation::RateModel::kBody : simulation::RateModel::kStrip;
  const std::vector<double> altitudes_m = uncertainty::MonteCarloOptions{}.altitudes_m;
  for (auto _ : state) {
    benchmark::DoNotOptimize(uncertainty::fly_draw(j, f, altitudes_m));
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(state.range(0) == 0 ? "dormand-prince 1e-6" : "rk4 1 ms") + ", " +
                 std::string(simulation::name(j.aero.rate_model)));
}
BENCHMARK(BM_OneFlight)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond);

/// 1000 draws of the paper's case; Arg(0) threads, Arg(1): 0 every input (the default of
/// `sitfly validate`), 1 fit only. Sobol off: items are the interval draws.
void BM_MonteCarlo1000(benchmark::State& state) {
  uncertainty::MonteCarloOptions o;
  o.draws = 1000;
  o.threads = static_cast<int>(state.range(0));
  o.inputs = state.range(1) == 0 ? uncertainty::drawable_inputs(uncertainty::InputSet::all(), {})
                                 : uncertainty::InputSet::fit_only();
  for (auto _ : state) {
    benchmark::DoNotOptimize(uncertainty::run_montecarlo(model(), setup(), o));
  }
  state.SetItemsProcessed(state.iterations() * o.draws);
}
BENCHMARK(BM_MonteCarlo1000)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
