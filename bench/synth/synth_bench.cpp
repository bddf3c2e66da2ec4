// Virtual-tunnel throughput: the bundled campaign in memory, and the per-sample cost of
// each calibration form (the direct form needs a Newton solve per sample).
#include <benchmark/benchmark.h>
#include <Eigen/LU>

#include "synth/synth.hpp"

namespace {

using namespace sitfly::synth;

const char* const kBundled = SITFLY_SOURCE_DIR "/tunnel_data/sitfly-2010.synth.toml";

void BM_SynthesizeBundledCampaign(benchmark::State& state) {
  const Spec spec = read_spec(kBundled);
  long samples = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const Result r = synthesize(spec, {spec.seed});
    samples = r.samples;
    bytes = 0;
    for (const auto& f : r.files) {
      bytes += f.content.size();
    }
    benchmark::DoNotOptimize(r.files.data());
  }
  state.counters["sample_lines"] = static_cast<double>(samples);
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SynthesizeBundledCampaign)->Unit(benchmark::kMillisecond);

void BM_SynthesizeByForm(benchmark::State& state) {
  Spec spec = read_spec(kBundled);
  if (state.range(0) == 1) {
    spec.balance.form = CalibrationForm::kIterative;
    spec.balance.linear = spec.balance.linear.inverse().eval();
    spec.balance.quadratic.setZero();
    spec.balance.quadratic(2, 11) = 3e-7;
  }
  long samples = 0;
  for (auto _ : state) {
    const Result r = synthesize(spec, {1});
    samples = r.samples;
    benchmark::DoNotOptimize(r.files.data());
  }
  state.SetLabel(state.range(0) == 1 ? "iterative" : "direct");
  state.counters["time_per_sample"] =
      benchmark::Counter(static_cast<double>(samples) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SynthesizeByForm)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
