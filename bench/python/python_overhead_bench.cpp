// The C++ side of the Python module's call overhead (bench/python/python_overhead.py runs
// this program and the same work through `import sitfly`, and prints both): one model
// value at each of 1000 angles of attack, and one flight of the paper's case (the
// bundled configuration A, 70 kg, the model's stature and pose, at rest at 2000 m to the
// ground: the default request of `sitfly simulate`, RK4 at 2 ms, trajectory every 0.1 s)
// built by simulation::build_flight and flown.
//
// Run: build/bench/python/bench_python_overhead
#include <vector>

#include <benchmark/benchmark.h>

#include "aero/model.hpp"
#include "common/units.hpp"
#include "simulation/flight_request.hpp"
#include "simulation/simulate.hpp"

namespace sitfly {
namespace {

aero::Model bundled_model() {
  return aero::read_model_json(std::string(SITFLY_SOURCE_DIR) +
                               "/identification/sitfly-2010/A.json");
}

/// The 1000 angles of python_overhead.py: -20 to 40 deg.
std::vector<double> angles_deg() {
  std::vector<double> a(1000);
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = -20.0 + 60.0 * static_cast<double>(i) / 999.0;
  }
  return a;
}

void BM_ModelValue1000(benchmark::State& state) {
  const aero::Model model = bundled_model();
  const std::vector<double> alpha = angles_deg();
  std::vector<double> out(alpha.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < alpha.size(); ++i) {
      out[i] = model.value(Coefficient::Cx, deg_to_rad(alpha[i]));
    }
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_ModelValue1000)->Unit(benchmark::kMicrosecond);

void BM_PaperFlight(benchmark::State& state) {
  simulation::FlightRequest request;
  request.aero.models.push_back(bundled_model());
  request.aero.model_source = "configuration A";
  simulation::Options options;
  options.step_s = 2e-3;  // `sitfly simulate`'s and sitfly.simulate's default step
  double fall = 0.0;
  for (auto _ : state) {
    const simulation::JumperFlight flight = simulation::build_flight(request);
    const simulation::Result r = simulation::simulate(flight.scenario, options);
    fall = r.summary.fall_time_s;
    benchmark::DoNotOptimize(r);
  }
  state.counters["fall_time_s"] = fall;
}
BENCHMARK(BM_PaperFlight)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sitfly
BENCHMARK_MAIN();
