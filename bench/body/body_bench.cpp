// How long the body model takes per call: the simulator evaluates mass_state once per
// derivative evaluation when the limbs move, so this is on its hot path.
//   build-<you>/bench/body/bench_body
#include <benchmark/benchmark.h>

#include "body/body.hpp"

namespace {

using namespace sitfly::body;

const std::filesystem::path kPoseDir = std::filesystem::path(SITFLY_SOURCE_DIR) / "data/poses";

void BM_MakeJumper(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(make_jumper(70.0, 1.7));
  }
}
BENCHMARK(BM_MakeJumper);

void BM_MassProperties(benchmark::State& state) {
  const Jumper j = make_jumper(70.0, 1.7);
  const Pose pose = find_pose("sitfly-a", kPoseDir);
  for (auto _ : state) {
    benchmark::DoNotOptimize(mass_properties(j, pose));
  }
}
BENCHMARK(BM_MassProperties);

void BM_MassStateFromSchedule(benchmark::State& state) {
  const Jumper j = make_jumper(70.0, 1.7);
  PoseSchedule s;
  s.keyframes.push_back({0.0, find_pose("sitfly-a", kPoseDir)});
  s.keyframes.push_back({2.0, find_pose("belly-to-earth", kPoseDir)});
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mass_state(j, s, t));
    t = t > 2.0 ? 0.0 : t + 1e-3;
  }
}
BENCHMARK(BM_MassStateFromSchedule);

}  // namespace

BENCHMARK_MAIN();
